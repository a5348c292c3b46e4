#!/usr/bin/env python3
"""fastnav-firmware.elf on qemu-system-arm -M mps2-an386, driving fastnav-robot-sim for real.

Usage: run_firmware_test.py --qemu QEMU --image ELF --robot-sim SIM --fastnav FASTNAV
                            [--timeout S] paper-room [--obstacles N]

paper-room  the simulator serves the paper's room with O1 and O2 (the firmware's compiled-in
            map lacks them) and the robot at R; UART0 of the board is the simulator's TCP
            client, UART1 a TCP server the host side (`fastnav mcu status --json`) polls. No
            host command is sent: the image drives its compiled-in default run, R to D. Passes
            when the board reports `arrived` and the simulator's ground truth (its JSON line
            on SIGTERM) is within 0.25 m of D with no collision.

At the end the board's stack is read through QEMU's monitor (pmemsave of the image's .stack
section, which the startup paints with 0xDEADBEEF) and its high-water mark printed; a mark
above 90 % of the stack fails the test (firmware.ld's STACK_SIZE needs more margin).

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
import struct
import subprocess
import sys
import tempfile
import threading
import time

GOAL_D = (5.0, 7.0)
ARRIVAL_TOLERANCE_M = 0.25
TERMINAL = {"arrived", "unreachable", "fault"}
STACK_PAINT = 0xDEADBEEF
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


def mcu_status(fastnav: str, port: int) -> dict | None:
    """One `fastnav mcu status --json`, or None when the host link did not answer."""
    try:
        r = subprocess.run([fastnav, "mcu", "status", "--link", f"tcp:127.0.0.1:{port}", "--json",
                            "--connect-timeout", "2"], capture_output=True, text=True, timeout=20)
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


def elf_section(image: str, name: str) -> tuple[int, int]:
    """(address, size) of a section of a little-endian ELF32 image."""
    with open(image, "rb") as f:
        data = f.read()
    if data[:4] != b"\x7fELF" or data[4] != 1:
        raise Failure(f"{image} is not an ELF32 image")
    shoff, = struct.unpack_from("<I", data, 0x20)
    shentsize, shnum, shstrndx = struct.unpack_from("<HHH", data, 0x2E)
    def header(i: int) -> tuple:
        return struct.unpack_from("<IIIIIIIIII", data, shoff + i * shentsize)
    strtab_offset = header(shstrndx)[4]
    for i in range(shnum):
        h = header(i)
        start = strtab_offset + h[0]
        if data[start:data.index(b"\0", start)].decode() == name:
            return h[3], h[5]
    raise Failure(f"{image} has no {name} section")


def stack_high_water(monitor: str, image: str) -> tuple[int, int]:
    """(bytes used, stack size): the board's .stack read through QEMU's monitor socket."""
    address, size = elf_section(image, ".stack")
    with tempfile.TemporaryDirectory() as tmp:
        dump = os.path.join(tmp, "stack.bin")
        with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as s:
            s.connect(monitor)
            s.settimeout(5.0)
            greeting = b""
            while b"(qemu)" not in greeting:
                greeting += s.recv(4096)
            # The file name quoted: unquoted, "SIZE /path" would parse as a division.
            s.sendall(f'pmemsave {address:#x} {size} "{dump}"\n'.encode())
            deadline = time.monotonic() + 10
            while time.monotonic() < deadline and (not os.path.exists(dump) or os.path.getsize(dump) < size):
                time.sleep(0.1)
        with open(dump, "rb") as f:
            words = struct.unpack(f"<{size // 4}I", f.read(size))
    untouched = 0
    while untouched < len(words) and words[untouched] == STACK_PAINT:  # the stack grows down
        untouched += 1
    return size - 4 * untouched, size


def paper_room(args: argparse.Namespace, deadline: float) -> None:
    robot_port, host_port = free_port(), free_port()
    sim = Process("robot-sim", [args.robot_sim, "--tcp", f"127.0.0.1:{robot_port}", "--scenario", "paper-room",
                                "--obstacles", str(args.obstacles)])
    qemu = None
    tmp = tempfile.TemporaryDirectory()
    monitor = os.path.join(tmp.name, "monitor")
    try:
        sim.wait_for_line("listening on tcp", min(deadline, time.monotonic() + 10))
        qemu = Process("qemu", [args.qemu, "-M", "mps2-an386", "-nographic", "-monitor", f"unix:{monitor},server,nowait",
                                "-serial", f"tcp:127.0.0.1:{robot_port}",
                                "-serial", f"tcp:127.0.0.1:{host_port},server,nowait", "-kernel", args.image])
        last: dict | None = None
        answered = False
        started = time.monotonic()
        states: list[str] = []
        while time.monotonic() < deadline:
            if qemu.process.poll() is not None:
                raise Failure(f"qemu exited {qemu.process.returncode} during the run")
            status = mcu_status(args.fastnav, host_port)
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
        used, size = stack_high_water(monitor, args.image)
        print(f"run_firmware_test: stack high-water mark {used} of {size} bytes ({100.0 * used / size:.0f} %)")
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
        if used > STACK_LIMIT * size:
            raise Failure(f"the stack's high-water mark {used} B is above {STACK_LIMIT:.0%} of its {size} B")
    except Failure as f:
        print(f"run_firmware_test: FAIL: {f}")
        print(sim.tail())
        if qemu is not None:
            print(qemu.tail())
        raise
    finally:
        if qemu is not None:
            qemu.stop(signal.SIGKILL)
        sim.stop()
        tmp.cleanup()


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--qemu", required=True)
    parser.add_argument("--image", required=True)
    parser.add_argument("--robot-sim", required=True)
    parser.add_argument("--fastnav", required=True)
    parser.add_argument("--timeout", type=float, default=240.0)
    parser.add_argument("--obstacles", type=int, default=2)
    parser.add_argument("test", choices=["paper-room"])
    args = parser.parse_args()
    deadline = time.monotonic() + args.timeout
    try:
        paper_room(args, deadline)
    except Failure:
        return 1
    print("run_firmware_test: PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
