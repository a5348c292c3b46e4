#!/usr/bin/env python3
"""fastnav-firmware.elf on qemu-system-arm -M mps2-an386, driving fastnav-robot-sim for real.

Usage: run_firmware_test.py --qemu QEMU --image ELF --robot-sim SIM --fastnav FASTNAV
                            [--timeout S] paper-room [--obstacles N]
       run_firmware_test.py ... rooms --seeds N,N,... [--parallel K]

paper-room  the simulator serves the paper's room with O1 and O2 (the firmware's compiled-in
            map lacks them) and the robot at R; UART0 of the board is the simulator's TCP
            client, UART1 a TCP server the host side (`fastnav mcu status --json`) polls. No
            host command is sent: the image drives its compiled-in default run, R to D. Passes
            when the board reports `arrived` and the simulator's ground truth (its JSON line
            on SIGTERM) is within 0.25 m of D with no collision. With --host-link can the host
            side reaches UART1 only through `fastnav bridge` (ISO-TP over udpcan:, CAN's UDP
            stand-in).

rooms       for each seed, `fastnav scenario random --seed N` writes the room's known map; the
            simulator serves its ground truth (unknown boxes included) with the robot at its
            start; `fastnav mcu upload` sends the map and the start over UART1 and `fastnav mcu
            goal` the goal (asked again while the board answers no_robot, its robot link still
            handshaking). Passes when every room's verdict is right: a goal the truth lets the
            robot reach is `arrived` within 0.25 m in truth, any other is `unreachable` (issue
            13's bar for the rooms). Collisions in the ground truth are reported per room, not
            failed on: the boards run in real time beside each other, and a room's run is not
            the same twice (seed 51 grazed a wall once in five runs). K rooms run at once.

After the paper room, `fastnav mcu health` reads the board's figures: its cycle count must be
the status's, and its stack high-water mark (the startup paints the stack) at most 90 % of the
stack (else firmware.ld's STACK_SIZE needs more margin).

Everything runs under the hard time-out; a failure says which part failed (the robot's UART,
the host link, the controller's state) with the last status and the simulator's log.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import signal
import socket
import subprocess
import sys
import threading
import time

GOAL_D = (5.0, 7.0)
ARRIVAL_TOLERANCE_M = 0.25
TERMINAL = {"arrived", "unreachable", "fault"}
# The host side's patience: QEMU delivers a UART's bytes one by one from its event loop, so on a
# loaded machine (many boards at once in CI) a reply can take longer than the tool's 0.5 s.
PATIENT = ["--reply-timeout", "2", "--attempts", "5"]
# The stack's high-water mark (`fastnav mcu health`: the startup paints the stack) may reach
# this share of firmware.ld's STACK_SIZE at most.
STACK_LIMIT = 0.9


class Failure(Exception):
    pass


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Process:
    """A child whose output lines are collected as they come."""

    def __init__(self, name: str, command: list[str]):
        self.name = name
        self.process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        self.lines: list[str] = []
        self._reader = threading.Thread(target=self._read, daemon=True)
        self._reader.start()

    def _read(self) -> None:
        assert self.process.stdout is not None
        for raw in self.process.stdout:
            self.lines.append(raw.decode(errors="replace").rstrip("\n"))

    def wait_for_line(self, text: str, deadline: float) -> None:
        while time.monotonic() < deadline:
            if any(text in line for line in self.lines):
                return
            if self.process.poll() is not None:
                raise Failure(f"{self.name} exited {self.process.returncode} before saying '{text}'")
            time.sleep(0.05)
        raise Failure(f"{self.name} did not say '{text}' in time")

    def stop(self, sig: int = signal.SIGTERM, wait_s: float = 10.0) -> int | None:
        if self.process.poll() is None:
            self.process.send_signal(sig)
            try:
                self.process.wait(timeout=wait_s)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        self._reader.join(timeout=2.0)
        return self.process.returncode

    def tail(self, n: int = 15) -> str:
        return "\n".join(f"  {self.name}: {line}" for line in self.lines[-n:]) or f"  {self.name}: (no output)"


def qemu_command(args: argparse.Namespace, robot_port: int, host_port: int) -> list[str]:
    """The contract's command line: UART0 the robot (a client of the simulator), UART1 the host link
    (a server); with --icount, QEMU's virtual clock counts instructions (1 ns each), so the board's
    own clock times its control cycles in instructions."""
    command = [args.qemu, "-M", "mps2-an386", "-nographic", "-monitor", "none",
               "-serial", f"tcp:127.0.0.1:{robot_port}", "-serial", f"tcp:127.0.0.1:{host_port},server,nowait"]
    if args.icount:
        command += ["-icount", "shift=0,align=off,sleep=on"]
    return command + ["-kernel", args.image]


def mcu_status(fastnav: str, link: str | int) -> dict | None:
    """One `fastnav mcu status --json` (a port: QEMU's UART1 on TCP), or None when the host link did not answer."""
    if isinstance(link, int):
        link = f"tcp:127.0.0.1:{link}"
    try:
        r = subprocess.run([fastnav, "mcu", "status", "--link", link, "--json", "--connect-timeout", "2",
                            *PATIENT], capture_output=True, text=True, timeout=30)
    except subprocess.TimeoutExpired:
        return None
    if r.returncode != 0:
        return None
    try:
        return json.loads(r.stdout.strip().splitlines()[-1])
    except (json.JSONDecodeError, IndexError):
        return None


def uart0_state(sim: Process) -> str:
    if any("opened the session" in line for line in sim.lines):
        return "UART0 (the robot) had handshaken with the simulator"
    if any("client connected" in line for line in sim.lines):
        return "UART0 (the robot) connected to the simulator but never finished the handshake"
    return "UART0 (the robot) never connected to the simulator"


def truth_of(sim: Process) -> dict:
    for line in reversed(sim.lines):
        if line.startswith("{") and "true_x_m" in line:
            return json.loads(line)
    raise Failure("the simulator printed no ground truth on SIGTERM")


def paper_room(args: argparse.Namespace, deadline: float) -> None:
    robot_port, host_port = free_port(), free_port()
    sim = Process("robot-sim", [args.robot_sim, "--tcp", f"127.0.0.1:{robot_port}", "--scenario", "paper-room",
                                "--obstacles", str(args.obstacles)])
    qemu = None
    bridge = None
    try:
        sim.wait_for_line("listening on tcp", min(deadline, time.monotonic() + 10))
        qemu = Process("qemu", qemu_command(args, robot_port, host_port))
        link = f"tcp:127.0.0.1:{host_port}"
        if args.host_link == "can":
            # fastnav bridge between QEMU's UART1 and ISO-TP over the UDP stand-in for CAN:
            # the host then reaches the board only through the bridge.
            local, peer = free_port(), free_port()
            bridge = Process("bridge", [args.fastnav, "bridge", "--a", link, "--b",
                                        f"udpcan:{local}:{peer}:0x601:0x600"])
            bridge.wait_for_line("relaying", min(deadline, time.monotonic() + 15))
            link = f"udpcan:{peer}:{local}"
        last: dict | None = None
        answered = False
        started = time.monotonic()
        states: list[str] = []
        while time.monotonic() < deadline:
            if qemu.process.poll() is not None:
                raise Failure(f"qemu exited {qemu.process.returncode} during the run")
            status = mcu_status(args.fastnav, link)
            if status is not None:
                answered = True
                last = status
                if not states or states[-1] != status["state"]:
                    states.append(status["state"])
                    print(f"run_firmware_test: {time.monotonic() - started:6.1f} s  state {status['state']}  "
                          f"pose {status['x_m']:.2f} {status['y_m']:.2f}  reason '{status['reason']}'", flush=True)
                if status["state"] in TERMINAL:
                    break
            time.sleep(1.0)
        else:
            if not answered:
                raise Failure("UART1 (the host link) never answered `fastnav mcu status`")
            raise Failure(f"time-out: the controller was still in state '{last['state']}' (states seen: "
                          f"{' -> '.join(states)}); {uart0_state(sim)}; last status {json.dumps(last)}")
        health = run([args.fastnav, "mcu", "health", "--link", link, "--json", *PATIENT], timeout=60)
        if health.returncode != 0:
            raise Failure(f"UART1 (the host link): `fastnav mcu health` failed: {health.stderr.strip()}")
        figures = json.loads(health.stdout)
        print(f"run_firmware_test: board health {json.dumps(figures)}")
        if args.health_json:
            with open(args.health_json, "w") as out:
                json.dump({"health": figures, "status": last}, out)
        if figures["cycles"] != last["cycles"]:
            raise Failure(f"the board measured {figures['cycles']} cycles but ran {last['cycles']}")
        used, size = figures["stack_used_bytes"], figures["stack_bytes"]
        print(f"run_firmware_test: stack high-water mark {used} of {size} bytes ({100.0 * used / size:.0f} %)")
        if not 0 < used <= STACK_LIMIT * size:
            raise Failure(f"stack use {used} of {size} bytes: above {STACK_LIMIT:.0%} (firmware.ld's STACK_SIZE needs more margin)")
        sim.stop()
        truth = truth_of(sim)
        error = math.hypot(truth["true_x_m"] - GOAL_D[0], truth["true_y_m"] - GOAL_D[1])
        print(f"run_firmware_test: board says {json.dumps(last)}")
        print(f"run_firmware_test: simulator's truth {json.dumps(truth)}; {error:.3f} m from D")
        if last["state"] != "arrived":
            raise Failure(f"the board ended in state '{last['state']}' ({last['reason']}), not arrived")
        if error > ARRIVAL_TOLERANCE_M:
            raise Failure(f"the robot truly stands {error:.3f} m from D (at most {ARRIVAL_TOLERANCE_M} m)")
        if truth["collisions"] != 0:
            raise Failure(f"{truth['collisions']} collisions in the simulator's ground truth")
    except Failure as f:
        print(f"run_firmware_test: FAIL: {f}")
        print(sim.tail())
        if qemu is not None:
            print(qemu.tail())
        if bridge is not None:
            print(bridge.tail())
        raise
    finally:
        if bridge is not None:
            bridge.stop()
        if qemu is not None:
            qemu.stop(signal.SIGKILL)
        sim.stop()


def wait_for_port(port: int, qemu: Process, deadline: float) -> None:
    """Until QEMU's UART1 server accepts (it listens once QEMU is up)."""
    while time.monotonic() < deadline:
        if qemu.process.poll() is not None:
            raise Failure(f"qemu exited {qemu.process.returncode} at start")
        try:
            with socket.create_connection(("127.0.0.1", port), timeout=1.0):
                return
        except OSError:
            time.sleep(0.05)
    raise Failure("UART1 (the host link): QEMU never listened")


def run(command: list[str], timeout: float = 30.0) -> subprocess.CompletedProcess:
    return subprocess.run(command, capture_output=True, text=True, timeout=timeout)


def room(args: argparse.Namespace, seed: int, workdir: str, deadline: float) -> str:
    """One random room over the host link; returns a line saying how it went, raises Failure."""
    info = run([args.fastnav, "scenario", "random", "--seed", str(seed), "--json",
                "--write-known", os.path.join(workdir, f"room-{seed}.yaml")])
    if info.returncode != 0:
        raise Failure(f"seed {seed}: fastnav scenario failed: {info.stderr.strip()}")
    scenario = json.loads(info.stdout)
    robot_port, host_port = free_port(), free_port()
    link = f"tcp:127.0.0.1:{host_port}"
    sim = Process(f"robot-sim {seed}", [args.robot_sim, "--tcp", f"127.0.0.1:{robot_port}", "--scenario", "random",
                                        "--scenario-seed", str(seed), "--seed", str(seed)])
    qemu = None
    state = "not started"
    try:
        sim.wait_for_line("listening on tcp", min(deadline, time.monotonic() + 10))
        qemu = Process(f"qemu {seed}", qemu_command(args, robot_port, host_port))
        wait_for_port(host_port, qemu, deadline)
        start = f"{scenario['start_x_m']:.4f},{scenario['start_y_m']:.4f},{scenario['start_heading_deg']:.3f}"
        up = run([args.fastnav, "mcu", "upload", "--link", link, "--map", os.path.join(workdir, f"room-{seed}.yaml"),
                  "--start", start, "--connect-timeout", "5", *PATIENT], timeout=300)
        if up.returncode != 0:
            raise Failure(f"seed {seed}: UART1 (the host link): the upload failed: {up.stderr.strip()}")
        goal = f"{scenario['goal_x_m']:.4f},{scenario['goal_y_m']:.4f}"
        while True:
            g = run([args.fastnav, "mcu", "goal", "--link", link, "--goal", goal, *PATIENT], timeout=60)
            if g.returncode == 0:
                break
            if "no_robot" not in g.stderr:
                raise Failure(f"seed {seed}: UART1 (the host link): the goal was refused: {g.stderr.strip()}")
            if time.monotonic() > deadline:
                raise Failure(f"seed {seed}: UART0 (the robot): the board's robot link never opened; {uart0_state(sim)}")
            time.sleep(0.5)
        last = None
        while time.monotonic() < deadline:
            status = mcu_status(args.fastnav, host_port)
            if status is not None:
                last = status
                state = status["state"]
                if state in TERMINAL:
                    break
            time.sleep(1.0)
        else:
            raise Failure(f"seed {seed}: time-out in state '{state}'; {uart0_state(sim)}; last status {json.dumps(last)}")
        sim.stop()
        truth = truth_of(sim)
        error = math.hypot(truth["true_x_m"] - scenario["goal_x_m"], truth["true_y_m"] - scenario["goal_y_m"])
        reachable = scenario["goal_reachable_in_truth"]
        said = (f"seed {seed} ({scenario['width']} x {scenario['height']}, goal {'reachable' if reachable else 'unreachable'}"
                f" in truth): board '{state}' after {last['time_s']:.1f} s, {last['replans']} replans, "
                f"{last['recoveries']} recoveries{', reason ' + repr(last['reason']) if last['reason'] else ''}; "
                f"truth {error:.3f} m from the goal, {truth['collisions']} collisions")
        if reachable and state != "arrived":
            raise Failure(said + ": WRONG, the goal is reachable")
        if reachable and error > ARRIVAL_TOLERANCE_M:
            raise Failure(said + f": the robot truly stands farther than {ARRIVAL_TOLERANCE_M} m from the goal")
        if not reachable and state != "unreachable":
            raise Failure(said + ": WRONG, the goal is unreachable in truth")
        return said, truth["collisions"]
    except Failure as f:
        raise Failure(f"{f}\n{sim.tail()}" + (f"\n{qemu.tail()}" if qemu is not None else ""))
    finally:
        if qemu is not None:
            qemu.stop(signal.SIGKILL)
        sim.stop()


def rooms(args: argparse.Namespace, deadline: float) -> None:
    import concurrent.futures
    import tempfile
    seeds = [int(s) for s in args.seeds.split(",") if s]
    failures: list[str] = []
    collisions: dict[int, int] = {}
    with tempfile.TemporaryDirectory() as workdir, \
            concurrent.futures.ThreadPoolExecutor(max_workers=args.parallel) as pool:
        futures = {pool.submit(room, args, seed, workdir, deadline): seed for seed in seeds}
        for future in concurrent.futures.as_completed(futures):
            try:
                said, contacts = future.result()
                print(f"run_firmware_test: {said}", flush=True)
                if contacts:
                    collisions[futures[future]] = contacts
            except Failure as f:
                print(f"run_firmware_test: FAIL: {f}", flush=True)
                failures.append(str(futures[future]))
            except (subprocess.TimeoutExpired, OSError, KeyError, ValueError) as e:
                print(f"run_firmware_test: FAIL: seed {futures[future]}: {e!r}", flush=True)
                failures.append(str(futures[future]))
    if failures:
        raise Failure(f"{len(failures)} of {len(seeds)} rooms failed: seeds {', '.join(failures)}")
    print(f"run_firmware_test: all {len(seeds)} rooms right; collisions in the ground truth: "
          + (", ".join(f"seed {k}: {v}" for k, v in sorted(collisions.items())) if collisions else "none"))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--qemu", required=True)
    parser.add_argument("--image", required=True)
    parser.add_argument("--robot-sim", required=True)
    parser.add_argument("--fastnav", required=True)
    parser.add_argument("--timeout", type=float, default=240.0)
    parser.add_argument("--obstacles", type=int, default=2)
    parser.add_argument("--icount", action="store_true",
                        help="run QEMU with -icount shift=0: the board's clock counts instructions (scripts/firmware-bench)")
    parser.add_argument("--host-link", choices=["tcp", "can"], default="tcp",
                        help="paper-room: reach UART1 straight over TCP, or through `fastnav bridge` over udpcan: (CAN)")
    parser.add_argument("--health-json", default="", help="paper-room: write the board's health and status here")
    parser.add_argument("--seeds", default="", help="rooms: the random scenarios' seeds, comma-separated")
    parser.add_argument("--parallel", type=int, default=3, help="rooms: how many run at once")
    parser.add_argument("test", choices=["paper-room", "rooms"])
    args = parser.parse_args()
    deadline = time.monotonic() + args.timeout
    try:
        if args.test == "paper-room":
            paper_room(args, deadline)
        else:
            rooms(args, deadline)
    except Failure as f:
        if args.test == "rooms":
            print(f"run_firmware_test: FAIL: {f}")
        return 1
    print("run_firmware_test: PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
