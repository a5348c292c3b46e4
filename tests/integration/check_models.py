#!/usr/bin/env python3
"""Every robot of the family, end to end (issue 12): `fastnav-robot-sim --model M` encodes every
SIP with model M's factors, reports M's subclass, body, ring and CONFIG; `fastnav run` and
`fastnav probe` must decode it with M's parameters. The simulator's ground truth (its final true
pose, printed on SIGTERM) is the judge, never the controller's own belief.

usage: check_models.py FASTNAV ROBOT_SIM CASE [MODEL]
  CASE: run MODEL, probe-drive MODEL, unknown-subclass, params-file, config-clamp
"""
import json
import math
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_probe import RobotSim, fail, write_map  # noqa: E402

TRUTH_TOLERANCE_M = 0.10
# A 12 m x 8 m room with one known box in the middle: room for a 0.5 m robot (p3at) round it.
ROOM = (120, 80, [(50, 30, 65, 50)])
START = "1.5,1.5,0"
GOAL = "10,6.5"


def sim_for(robot_sim, world, model, *extra):
    sim = RobotSim(robot_sim, "--tcp", "127.0.0.1:0", "--world", world, "--model", model, "--start", START,
                   "--quiet", *extra)
    port = re.search(r"tcp 127\.0\.0\.1:(\d+)", sim.line).group(1)
    return sim, f"tcp:127.0.0.1:{port}"


def final_truth(sim):
    sim.stop()
    out = sim.proc.stdout.read()
    m = re.search(r"final true pose (\S+) (\S+) (\S+), contact steps (\d+)", out)
    if not m:
        fail(f"fastnav-robot-sim printed no final pose: {out!r}")
    return float(m.group(1)), float(m.group(2)), float(m.group(3)), int(m.group(4))


def room(d):
    path = os.path.join(d, "room.map")
    write_map(path, *ROOM)
    return path


def case_run(fastnav, robot_sim, model):
    with tempfile.TemporaryDirectory() as d:
        world = room(d)
        sim, robot = sim_for(robot_sim, world, model, "--realtime-factor", "4")
        try:
            p = subprocess.run([fastnav, "run", "--robot", robot, "--map", world, "--start", START, "--goal", GOAL,
                                "--set", "goal_tolerance_m=0.05", "--json"], capture_output=True, text=True, timeout=400)
        finally:
            x, y, _, contacts = final_truth(sim)
        if p.returncode != 0:
            fail(f"{model}: fastnav run must arrive", p)
        j = json.loads(p.stdout)
        if j.get("model") != model:
            fail(f"{model}: the run must decode with the robot's own model: {j}")
        gx, gy = (float(v) for v in GOAL.split(","))
        error = math.hypot(x - gx, y - gy)
        if error > TRUTH_TOLERANCE_M:
            fail(f"{model}: the ground truth ({x:.3f}, {y:.3f}) is {error:.3f} m from the goal ({gx}, {gy}): {j}")
        if contacts != 0:
            fail(f"{model}: {contacts} contact steps in the ground truth: {j}")
        print(f"{model}: arrived, truth ({x:.3f}, {y:.3f}), {error:.3f} m from the goal, belief "
              f"({j['final_x_m']:.3f}, {j['final_y_m']:.3f}), {j['time_s']:.1f} s")


def case_probe_drive(fastnav, robot_sim, model):
    """What the probe says the robot drove against what it drove in the truth."""
    with tempfile.TemporaryDirectory() as d:
        world = room(d)
        sim, robot = sim_for(robot_sim, world, model)
        try:
            p = subprocess.run([fastnav, "probe", "--robot", robot, "--seconds", "1", "--drive", "--json"],
                               capture_output=True, text=True, timeout=120)
        finally:
            x, y, _, _ = final_truth(sim)
        if p.returncode != 0:
            fail(f"{model}: probe --drive failed", p)
        j = json.loads(p.stdout)
        sx, sy, _ = (float(v) for v in START.split(","))
        truth_mm = math.hypot(x - sx, y - sy) * 1000.0
        said_mm = math.hypot(j["drive_dx_mm"], j["drive_dy_mm"])
        if truth_mm < 300.0 or abs(said_mm - truth_mm) > 0.02 * truth_mm:
            fail(f"{model}: probe says {said_mm:.1f} mm, the robot drove {truth_mm:.1f} mm in truth (2 % allowed): {j}")
        if j["model"] != model or j["params_source"] != "built-in" or not j["config"]:
            fail(f"{model}: probe must report the model, the built-in parameters and CONFIG: {j}")
        print(f"{model}: probe says {said_mm:.1f} mm, truth {truth_mm:.1f} mm ({100 * (said_mm / truth_mm - 1):+.2f} %), "
              f"dist_conv {j['dist_conv']}, {j['sonar_count']} sonars, sonars seen {len(j['sonars'])}")


def case_unknown_subclass(fastnav, robot_sim):
    """A robot the table does not know is refused, naming what it sent and how to say what it is."""
    with tempfile.TemporaryDirectory() as d:
        world = room(d)
        sim, robot = sim_for(robot_sim, world, "p3dx", "--subclass", "p9xx")
        try:
            p = subprocess.run([fastnav, "probe", "--robot", robot, "--seconds", "0.5"], capture_output=True, text=True,
                               timeout=60)
            r = subprocess.run([fastnav, "run", "--robot", robot, "--map", world, "--start", START, "--goal", GOAL],
                               capture_output=True, text=True, timeout=60)
            named = subprocess.run([fastnav, "probe", "--robot", robot, "--seconds", "0.5", "--robot-model", "p3dx",
                                    "--json"], capture_output=True, text=True, timeout=60)
        finally:
            sim.stop()
        for what, q in (("probe", p), ("run", r)):
            if q.returncode != 1 or "subclass 'p9xx'" not in q.stderr or "--robot-params" not in q.stderr \
                    or "--robot-model" not in q.stderr:
                fail(f"{what} of an unknown subclass must be refused naming it and the options", q)
        if named.returncode != 0 or json.loads(named.stdout)["model"] != "p3dx":
            fail("--robot-model p3dx must decode the unknown robot as a p3dx", named)
        print("unknown subclass refused:", r.stderr.strip().splitlines()[-1])


P_FILE = """; a Pioneer 2DX whose encoders were changed: ARIA's p2dx.p with its own DistConvFactor
ConfigVersion 2.0
Section General settings
Class   Pioneer
Subclass\tp2dx
Section Conversion factors
DistConvFactor 0.969   ; the p2de's
"""


def case_params_file(fastnav, robot_sim):
    """A parameter file over the built-in entry it names; a malformed one stops before the robot."""
    with tempfile.TemporaryDirectory() as d:
        world = room(d)
        good = os.path.join(d, "p2dx-modified.p")
        with open(good, "w") as f:
            f.write(P_FILE)
        bad = os.path.join(d, "broken.p")
        with open(bad, "w") as f:
            f.write(P_FILE.replace("0.969", "0.9x9"))
        # The robot encodes with 0.969 but says p2dx: the file is what makes the distances right.
        sim, robot = sim_for(robot_sim, world, "p2de", "--subclass", "p2dx")
        try:
            p = subprocess.run([fastnav, "probe", "--robot", robot, "--seconds", "0.5", "--drive", "--robot-params", good,
                                "--json"], capture_output=True, text=True, timeout=120)
        finally:
            x, y, _, _ = final_truth(sim)
        if p.returncode != 0:
            fail("probe with a parameter file failed", p)
        j = json.loads(p.stdout)
        truth_mm = math.hypot(x - 1.5, y - 1.5) * 1000.0
        said_mm = math.hypot(j["drive_dx_mm"], j["drive_dy_mm"])
        if j["params_source"] != good or j["dist_conv"] != 0.969 or abs(said_mm - truth_mm) > 0.02 * truth_mm:
            fail(f"the file's DistConvFactor must be used (truth {truth_mm:.1f} mm): {j}")
        # Malformed: exit 2 naming the file, the line and the key, before connecting (no robot here).
        for cmd in (["probe", "--robot", "tcp:127.0.0.1:9"], ["run", "--robot", "tcp:127.0.0.1:9", "--map", world,
                                                              "--start", START, "--goal", GOAL]):
            q = subprocess.run([fastnav, *cmd, "--robot-params", bad], capture_output=True, text=True, timeout=30)
            if q.returncode != 2 or f"{bad}:7: DistConvFactor" not in q.stderr or "refused" in q.stderr:
                fail(f"{cmd[0]} with a malformed parameter file must exit 2 naming file, line and key", q)
        q = subprocess.run([fastnav, "probe", "--robot", "tcp:127.0.0.1:9", "--robot-model", "p9xx"],
                           capture_output=True, text=True, timeout=30)
        if q.returncode != 2 or "p3dx-sh" not in q.stderr:
            fail("an unknown --robot-model must exit 2 listing the models", q)
        print(f"parameter file: truth {truth_mm:.1f} mm, probe {said_mm:.1f} mm; malformed: {q.stderr.strip()}")


def case_config_clamp(fastnav, robot_sim):
    """A profile faster than the robot (an AmigoBot: 1000 mm/s) is clamped to its CONFIG, and says so."""
    with tempfile.TemporaryDirectory() as d:
        world = room(d)
        sim, robot = sim_for(robot_sim, world, "amigo", "--realtime-factor", "4")
        try:
            p = subprocess.run([fastnav, "run", "--robot", robot, "--map", world, "--start", START, "--goal", GOAL,
                                "--set", "max_speed_mps=1.5", "--json"], capture_output=True, text=True, timeout=400)
        finally:
            sim.stop()
        if p.returncode != 0:
            fail("the amigo run must arrive", p)
        j = json.loads(p.stdout)
        if not any(line.startswith("max_speed_mps 1.5 -> 1") for line in j["profile_clamped"]) \
                or "profile clamped to the robot: max_speed_mps" not in p.stderr:
            fail("the clamp to the robot's speed must be reported", p)
        print("clamped:", j["profile_clamped"])


def main():
    fastnav, robot_sim, case = sys.argv[1:4]
    if case == "run":
        case_run(fastnav, robot_sim, sys.argv[4])
    elif case == "probe-drive":
        case_probe_drive(fastnav, robot_sim, sys.argv[4])
    elif case == "unknown-subclass":
        case_unknown_subclass(fastnav, robot_sim)
    elif case == "params-file":
        case_params_file(fastnav, robot_sim)
    elif case == "config-clamp":
        case_config_clamp(fastnav, robot_sim)
    else:
        fail(f"unknown case {case}")


if __name__ == "__main__":
    main()
