#!/usr/bin/env python3
"""`fastnav bridge` and `fastnav telemetry` end to end on the host, against fastnav-robot-sim.

usage: check_bridge.py FASTNAV ROBOT_SIM CASE
  tunnel     robot-sim <-tcp-> bridge 1 <-udpcan (the stand-in for vcan)-> bridge 2 <-tcp-listen->
             fastnav probe --drive; the counters of both bridges and the telemetry of bridge 1
  errors     bad endpoints exit 2 with the reason; with --exit-on-loss a missing device and a refused
             connection exit 1 (without it they are waited for: check_services.py)
  no-af-can  can:vcan0 on this kernel: exit 1 and the clear SocketCAN message (skipped if it has AF_CAN)
  run-telemetry
             fastnav run --telemetry udpcan against robot-sim over TCP, read by fastnav telemetry: known
             navigator states, the run's goal, a pose that moves to it; then over tcp-listen with a
             reader that leaves mid-run: the run still arrives and counts the failed records
  run-telemetry-errors
             bad --telemetry endpoints exit 2 before the robot is connected
"""
import json
import math
import os
import re
import socket
import subprocess
import sys
import time


def fail(msg, *procs):
    print("FAIL:", msg)
    for p in procs:
        print("exit", p.returncode, "\nstdout:\n", (p.stdout or "")[-3000:], "\nstderr:\n", (p.stderr or "")[-3000:])
    sys.exit(1)


def free_udp_ports(n):
    socks, ports = [], []
    for _ in range(n):
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        s.bind(("127.0.0.1", 0))
        socks.append(s)
        ports.append(s.getsockname()[1])
    for s in socks:
        s.close()
    return ports


class Proc:
    """A background program whose stderr is watched for a line."""

    def __init__(self, argv, wait_for, timeout=15):
        self.proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        self.lines = []
        deadline = time.monotonic() + timeout
        stream = self.proc.stdout if wait_for.startswith("stdout:") else self.proc.stderr
        want = wait_for.split(":", 1)[1]
        while time.monotonic() < deadline:
            line = stream.readline()
            if not line:
                break
            self.lines.append(line)
            if want in line:
                return
        _, out, err = self.stop()
        fail(f"{argv[0]} {argv[1]} did not say {want!r}: {self.lines} {out[-1000:]} {err[-2000:]}")

    def stop(self):
        if self.proc.poll() is None:
            self.proc.terminate()
        try:
            out, err = self.proc.communicate(timeout=15)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            fail("a program did not stop on SIGTERM")
        return self.proc.returncode, out, err


def tunnel(fastnav, robot_sim):
    sim = Proc([robot_sim, "--tcp", "127.0.0.1:0", "--quiet"], "stdout:listening on")
    port = re.search(r"tcp 127\.0\.0\.1:(\d+)", "".join(sim.lines)).group(1)
    u1, u2, t1, t2 = free_udp_ports(4)
    b1 = Proc([fastnav, "bridge", "--a", f"tcp:127.0.0.1:{port}", "--b", f"udpcan:{u1}:{u2}:0x601:0x600",
               "--telemetry", f"udpcan:{t1}:{t2}", "--json"], "stderr:relaying")
    b2 = Proc([fastnav, "bridge", "--a", f"udpcan:{u2}:{u1}", "--b", "tcp-listen:127.0.0.1:0", "--json", "--interval", "1"],
              "stderr:relaying")
    listen = re.search(r"listening on tcp 127\.0\.0\.1:(\d+)", "".join(b2.lines))
    if not listen:
        fail(f"bridge 2 did not say its port: {b2.lines}")
    t0 = time.monotonic()
    p = subprocess.run([fastnav, "probe", "--robot", f"tcp:127.0.0.1:{listen.group(1)}", "--seconds", "2", "--drive", "--json"],
                       capture_output=True, text=True, timeout=120)
    probe_s = time.monotonic() - t0
    tel = subprocess.run([fastnav, "telemetry", "--from", f"udpcan:{t2}:{t1}", "--count", "3", "--seconds", "10", "--json"],
                         capture_output=True, text=True, timeout=60)
    rc1, out1, err1 = b1.stop()
    rc2, out2, err2 = b2.stop()
    sim.stop()
    if p.returncode != 0:
        fail("probe through the bridges failed", p)
    j = json.loads(p.stdout)
    if not (j["connected"] and j["subclass"] == "p2dx" and 9.0 <= j["sip_hz"] <= 11.0 and j["sonars"] == list(range(16))):
        fail(f"probe through the bridges: {j}", p)
    if not (300.0 <= j["drive_dx_mm"] <= 470.0 and 32.0 <= j["drive_dtheta_deg"] <= 46.0):
        fail(f"the drive through the bridges is not the 200 mm/s x 2 s drive: {j}", p)
    if rc1 != 0 or rc2 != 0:
        fail(f"bridges must exit 0 on SIGTERM, got {rc1} and {rc2}: {err1[-1500:]} {err2[-1500:]}")
    c1 = json.loads(out1.strip().splitlines()[-1])
    lines2 = [json.loads(x) for x in out2.strip().splitlines()]
    c2 = lines2[-1]
    if not c1["final"] or not c2["final"] or len(lines2) < 3:
        fail(f"a final JSON line after periodic ones expected: {out2[-2000:]}")
    for c in (c1, c2):
        for d in ("a_to_b", "b_to_a"):
            if c[d]["drops"] != 0 or c[d]["errors"] != 0:
                fail(f"no drops or errors expected on a clean tunnel: {c}")
    # Bridge 1 relays the robot's SIPs (a -> b) and the client's commands (b -> a); bridge 2 the reverse.
    if not (c1["a_to_b"]["bytes"] == c2["a_to_b"]["bytes"] > 2000 and c1["b_to_a"]["bytes"] == c2["b_to_a"]["bytes"] > 100):
        fail(f"the two bridges must agree on the bytes: {c1} {c2}")
    if not (c1["b"]["frames_out"] > 300 and c1["b"]["frames_out"] == c2["a"]["frames_in"] and c1["b"]["dropped_messages"] == 0):
        fail(f"CAN frame counters: {c1['b']} {c2['a']}")
    if c1["telemetry_records"] < 5 or c1["sips_seen"] < 20:
        fail(f"bridge 1 telemetry: {c1}")
    if tel.returncode != 0:
        fail("telemetry reader", tel)
    recs = [json.loads(x) for x in tel.stdout.strip().splitlines()]
    if len(recs) != 3 or not all(r["link_up"] and r["state"] == "unknown" and r["goal"] is None for r in recs):
        fail(f"telemetry records: {recs}", tel)
    if not abs(recs[-1]["x_m"] - j["drive_dx_mm"] / 1000.0) < 0.1:
        fail(f"telemetry pose {recs[-1]} against the probe's odometry {j['drive_dx_mm']} mm", tel)
    print(f"tunnel: probe {probe_s:.1f} s, {j}; bridge 1 {c1}; telemetry {recs[-1]}")


def errors(fastnav):
    for bad, why in (("udp:1:2", "unknown scheme 'udp'"), ("can:", "missing interface"), ("tcp:h:0", "out of range")):
        p = subprocess.run([fastnav, "bridge", "--a", bad, "--b", "tcp-listen:127.0.0.1:0"], capture_output=True, text=True, timeout=30)
        if p.returncode != 2 or why not in p.stderr:
            fail(f"--a {bad} must exit 2 naming the reason", p)
    p = subprocess.run([fastnav, "bridge", "--exit-on-loss", "--a", "serial:/dev/fastnav-no-such-tty", "--b", "tcp-listen:127.0.0.1:0"],
                       capture_output=True, text=True, timeout=30)
    if p.returncode != 1 or "No such file or directory" not in p.stderr:
        fail("a missing serial device must exit 1 with the reason", p)
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    p = subprocess.run([fastnav, "bridge", "--exit-on-loss", "--a", f"tcp:127.0.0.1:{port}", "--b", "tcp-listen:127.0.0.1:0"],
                       capture_output=True, text=True, timeout=30)
    if p.returncode != 1 or "refused" not in p.stderr.lower():
        fail("a refused connection at start must exit 1 with the reason", p)
    p = subprocess.run([fastnav, "telemetry", "--from", "tcp-listen:127.0.0.1:1"], capture_output=True, text=True, timeout=30)
    if p.returncode != 2 or "unknown scheme 'tcp-listen'" not in p.stderr:
        fail("the reader connects; tcp-listen is the bridge's form", p)
    print("errors: ok")


def no_af_can(fastnav):
    try:
        socket.socket(socket.AF_CAN, socket.SOCK_RAW, socket.CAN_RAW).close()
        print("this kernel has AF_CAN: the clear-error case does not apply here (scripts/vm-can-test covers it)")
        return
    except OSError:
        pass
    want = "SocketCAN is not available on this kernel (AF_CAN: Address family not supported"
    for argv in ([fastnav, "bridge", "--a", "can:vcan0", "--b", "tcp-listen:127.0.0.1:0"],
                 [fastnav, "probe", "--robot", "can:vcan0"],
                 [fastnav, "telemetry", "--from", "can:vcan0"]):
        p = subprocess.run(argv, capture_output=True, text=True, timeout=30)
        if p.returncode != 1 or want not in p.stderr:
            fail(f"{argv[1]} on can:vcan0 must exit 1 with the SocketCAN message", p)
    print("no-af-can: ok")


KNOWN_STATES = {"plan", "follow", "replan", "recover", "arrived"}


def room(d):
    """A walled 4 m x 3 m room (no obstacles the map lacks) for a short, sure run."""
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from check_probe import write_map
    known = os.path.join(d, "room.map")
    write_map(known, 40, 30, [])
    return known


def run_telemetry(fastnav, robot_sim):
    import tempfile
    start, goal = (1.0, 1.5), (3.2, 1.5)
    with tempfile.TemporaryDirectory() as d:
        known = room(d)
        config = os.path.join(d, "profile.json")
        with open(config, "w") as f:
            json.dump({"max_speed_mps": 0.35}, f)
        run_argv = [fastnav, "run", "--map", known, "--start", f"{start[0]},{start[1]},0", "--goal", f"{goal[0]},{goal[1]}",
                    "--config", config, "--json"]

        # 1. udpcan: every control cycle's record, read by `fastnav telemetry`.
        sim = Proc([robot_sim, "--tcp", "127.0.0.1:0", "--world", known, "--start", f"{start[0]},{start[1]},0",
                    "--realtime-factor", "2", "--quiet"], "stdout:listening on")
        port = re.search(r"tcp 127\.0\.0\.1:(\d+)", "".join(sim.lines)).group(1)
        t1, t2 = free_udp_ports(2)
        reader = subprocess.Popen([fastnav, "telemetry", "--from", f"udpcan:{t2}:{t1}", "--seconds", "280", "--json"],
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        time.sleep(0.5)  # the reader binds its port
        t0 = time.monotonic()
        p = subprocess.run(run_argv[:2] + ["--robot", f"tcp:127.0.0.1:{port}", "--telemetry", f"udpcan:{t1}:{t2}"] + run_argv[2:],
                           capture_output=True, text=True, timeout=300)
        run_s = time.monotonic() - t0
        time.sleep(0.3)
        reader.terminate()
        try:
            tout, terr = reader.communicate(timeout=15)
        except subprocess.TimeoutExpired:
            reader.kill()
            fail("fastnav telemetry did not stop on SIGTERM")
        sim.stop()
        if p.returncode != 0:
            fail("fastnav run with --telemetry must arrive", p)
        j = json.loads(p.stdout)
        recs = [json.loads(x) for x in tout.strip().splitlines() if x.strip()]
        if j.get("telemetry") != f"udpcan:{t1}:{t2}" or j.get("telemetry_errors") != 0 or j.get("telemetry_records", 0) < 10:
            fail(f"the run's telemetry counters: {j}", p)
        if len(recs) < 10 or len(recs) > j["telemetry_records"]:
            fail(f"{len(recs)} records read, {j['telemetry_records']} sent: {terr[-1000:]}")
        states = [r["state"] for r in recs]
        if not set(states) <= KNOWN_STATES or "follow" not in states:
            fail(f"navigator states must be known ones with 'follow' among them, got {sorted(set(states))}")
        if states[-1] != "arrived":
            fail(f"the last record (sent as the run ends) must say 'arrived', got {states[-8:]}")
        for r in recs:
            if r["goal"] is None or abs(r["goal"][0] - goal[0]) > 0.0015 or abs(r["goal"][1] - goal[1]) > 0.0015:
                fail(f"every record carries the run's goal {goal}: {r}")
        seqs = [r["sequence"] for r in recs]
        if any((b - a) % 256 != 1 for a, b in zip(seqs, seqs[1:])):
            fail(f"one record per sequence number, in order (none lost on loopback): {seqs}")
        dist = [math.hypot(r["x_m"] - goal[0], r["y_m"] - goal[1]) for r in recs]
        if not (dist[0] > 1.8 and dist[-1] < 0.3 and abs(recs[-1]["x_m"] - j["final_x_m"]) < 0.01):
            fail(f"the pose must move from the start to the goal (distance {dist[0]:.2f} -> {dist[-1]:.2f} m), "
                 f"ending at the run's final pose {j['final_x_m']}: {recs[-1]}")
        if not any(r["link_up"] and r["motors"] and r["v_mps"] > 0.1 for r in recs):
            fail(f"the robot state's motion and flags must be in the records: {recs[len(recs) // 2]}")
        print(f"udpcan: run {run_s:.1f} s, {j}; {len(recs)} records, states {sorted(set(states))}, last {recs[-1]}")

        # 2. tcp-listen at 5 Hz: a reader takes 3 records and leaves; the run goes on and arrives.
        sim = Proc([robot_sim, "--tcp", "127.0.0.1:0", "--world", known, "--start", f"{start[0]},{start[1]},0",
                    "--realtime-factor", "2", "--quiet"], "stdout:listening on")
        port = re.search(r"tcp 127\.0\.0\.1:(\d+)", "".join(sim.lines)).group(1)
        run = Proc(run_argv[:2] + ["--robot", f"tcp:127.0.0.1:{port}", "--telemetry", "tcp-listen:127.0.0.1:0",
                                   "--telemetry-hz", "5"] + run_argv[2:], "stderr:telemetry listening on")
        tport = re.search(r"listening on tcp 127\.0\.0\.1:(\d+)", "".join(run.lines)).group(1)
        tel = subprocess.run([fastnav, "telemetry", "--from", f"tcp:127.0.0.1:{tport}", "--count", "3", "--seconds", "60", "--json"],
                             capture_output=True, text=True, timeout=90)
        try:
            out, err = run.proc.communicate(timeout=300)
        except subprocess.TimeoutExpired:
            run.proc.kill()
            fail("fastnav run did not end")
        sim.stop()
        if tel.returncode != 0:
            fail("reading the run's telemetry over TCP", tel)
        trecs = [json.loads(x) for x in tel.stdout.strip().splitlines()]
        if len(trecs) != 3 or not all(r["state"] in KNOWN_STATES and r["goal"] is not None for r in trecs):
            fail(f"TCP telemetry records: {trecs}")
        if run.proc.returncode != 0:
            fail(f"a telemetry reader that leaves must not stop the run: exit {run.proc.returncode}: {out} {err[-2000:]}")
        j2 = json.loads(out)
        if not (j2["arrived"] and j2["telemetry_records"] >= 3 and j2["telemetry_errors"] >= 1):
            fail(f"the records to the reader that left must be counted as errors: {j2}")
        print(f"tcp-listen: {j2}; reader got {trecs[-1]}")


def run_telemetry_errors(fastnav):
    import tempfile
    with tempfile.TemporaryDirectory() as d:
        known = room(d)
        robot = socket.socket()  # a robot that would see a connection if run got that far
        robot.bind(("127.0.0.1", 0))
        robot.listen(4)
        robot.setblocking(False)
        base = [fastnav, "run", "--robot", f"tcp:127.0.0.1:{robot.getsockname()[1]}", "--map", known,
                "--start", "1.0,1.5,0", "--goal", "3.0,1.5"]
        cases = [(["--telemetry", "udp:1:2"], "unknown scheme 'udp'"),
                 (["--telemetry", "tcp:127.0.0.1:1"], "--telemetry"),  # the reader's form, not a publisher's
                 (["--telemetry", "udpcan:1"], "--telemetry"),
                 (["--telemetry-hz", "5"], "needs --telemetry")]
        for extra, words in cases:
            p = subprocess.run(base + extra, capture_output=True, text=True, timeout=30)
            if p.returncode != 2 or words not in p.stderr:
                fail(f"{extra} must exit 2 naming '{words}'", p)
            try:
                robot.accept()[0].close()
                fail(f"{extra}: the robot was connected before the endpoint was refused", p)
            except BlockingIOError:
                pass
        robot.close()
    print("run-telemetry-errors: ok")


def main():
    fastnav, robot_sim, case = sys.argv[1:4]
    if case == "tunnel":
        tunnel(fastnav, robot_sim)
    elif case == "errors":
        errors(fastnav)
    elif case == "no-af-can":
        no_af_can(fastnav)
    elif case == "run-telemetry":
        run_telemetry(fastnav, robot_sim)
    elif case == "run-telemetry-errors":
        run_telemetry_errors(fastnav)
    else:
        fail(f"unknown case {case}")


if __name__ == "__main__":
    main()
