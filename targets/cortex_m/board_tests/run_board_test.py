#!/usr/bin/env python3
"""Runs one board test image on qemu-system-arm -M mps2-an386 and checks it.

Usage: run_board_test.py --qemu QEMU --image ELF [--timeout S] TEST

TEST is one of:
  uart_burst  UART0 and UART1 on Unix sockets: on each, answers every "send N" line with N
              bytes while the image is not reading, checks that the echo is what was sent (all
              of it, or the first bytes the ring kept) until "done"; then the exit status 0.
  clock       the image checks itself; exit status 0.
  watchdog    UART0 to a file: boot 1 hangs, the watchdog's warning writes the Pioneer STOP
              and resets; boot 2 hangs with last words that wedge, the watchdog itself resets;
              boot 3 exits 0. Checks the lines, the STOP bytes and each hang-to-reset time.
  fault       UART0 to a file: a HardFault sends what was queued, then the STOP, and resets;
              boot 2 exits 0. Checks UART0 holds exactly the queued line and the STOP.

Every step runs under the hard time-out; a failure prints what failed and the image's output,
and exits 1.
"""

from __future__ import annotations

import argparse
import os
import socket
import subprocess
import sys
import tempfile
import threading
import time

PIONEER_STOP = bytes([0xFA, 0xFB, 0x03, 0x1D, 0x00, 0x1D])
WATCHDOG_TIMEOUT_S = 0.2  # watchdog.cpp kTimeoutUs


class Failure(Exception):
    pass


class Qemu:
    """qemu-system-arm with the image; collects semihosting output lines with host timestamps."""

    def __init__(self, qemu: str, image: str, serials: list[str]):
        command = [qemu, "-M", "mps2-an386", "-nographic", "-monitor", "none", "-semihosting"]
        for serial in serials:  # UART0, UART1, ... in order
            command += ["-serial", serial]
        command += ["-kernel", image]
        self.process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        self.lines: list[tuple[float, str]] = []
        self._reader = threading.Thread(target=self._read, daemon=True)
        self._reader.start()

    def _read(self) -> None:
        assert self.process.stdout is not None
        for raw in self.process.stdout:
            self.lines.append((time.monotonic(), raw.decode(errors="replace").rstrip("\n")))

    def wait(self, deadline: float) -> int:
        try:
            rc = self.process.wait(timeout=max(0.1, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:
            self.stop()
            raise Failure("the image did not end within the time-out")
        self._reader.join(timeout=5)
        return rc

    def stop(self) -> None:
        if self.process.poll() is None:
            self.process.terminate()  # QEMU then flushes what the image printed
            try:
                self.process.wait(timeout=5)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        self._reader.join(timeout=5)

    def output(self) -> str:
        return "\n".join(text for _, text in self.lines)

    def line_time(self, fragment: str) -> float | None:
        return next((t for t, text in self.lines if fragment in text), None)


def burst_pattern(n: int) -> bytes:
    # Bytes >= 0x80, so an echo is told apart from the image's ASCII requests.
    return bytes(0x80 | ((i * 7 + 3) & 0x7F) for i in range(n))


def connect_unix(path: str, qemu: Qemu, deadline: float) -> socket.socket:
    link = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    while True:
        try:
            link.connect(path)
            return link
        except (FileNotFoundError, ConnectionRefusedError):
            if time.monotonic() > deadline or qemu.process.poll() is not None:
                raise Failure(f"QEMU never listened on {path}")
            time.sleep(0.05)


def serve_bursts(link: socket.socket, name: str, deadline: float) -> None:
    """Answers the image's "send N" lines on one UART until its "done"."""
    pending = bytearray()

    def receive() -> None:
        link.settimeout(max(0.1, deadline - time.monotonic()))
        try:
            chunk = link.recv(4096)
        except socket.timeout:
            raise Failure(f"{name}: nothing more from the image within the time-out")
        if not chunk:
            raise Failure(f"{name}: the image's side closed")
        pending.extend(chunk)

    def next_line() -> str:
        while b"\n" not in pending:
            receive()
        end = pending.index(b"\n")
        line = bytes(pending[:end]).decode(errors="replace")
        del pending[:end + 1]
        return line

    bursts = 0
    while True:
        line = next_line()
        if line == "done":
            return
        if not line.startswith("send "):
            raise Failure(f"{name}: expected 'send N' or 'done', got {line!r}")
        sent = burst_pattern(int(line.split()[1]))
        link.sendall(sent)
        while not any(b < 0x80 for b in pending):
            receive()  # the echo ends where the image's next line begins
        end = next(i for i, b in enumerate(pending) if b < 0x80)
        echo = bytes(pending[:end])
        del pending[:end]
        bursts += 1
        if not echo or sent[:len(echo)] != echo:
            first_bad = next((i for i, (a, b) in enumerate(zip(sent, echo)) if a != b), len(echo))
            raise Failure(f"{name} burst {bursts}: the echo ({len(echo)} bytes) is not what was sent "
                          f"({len(sent)} bytes), first difference at byte {first_bad}")
        if bursts == 1 and echo != sent:
            raise Failure(f"{name} burst 1: {len(sent)} bytes sent, {len(echo)} echoed: bytes were lost")
        print(f"{name} burst {bursts}: {len(sent)} bytes sent, the first {len(echo)} echoed intact")


def uart_burst(qemu: Qemu, paths: list[str], deadline: float) -> None:
    links = [connect_unix(p, qemu, deadline) for p in paths]  # QEMU waits for each in turn
    try:
        for i, link in enumerate(links):
            serve_bursts(link, f"UART{i}", deadline)
    finally:
        for link in links:
            link.close()


def check_watchdog_resets(qemu: Qemu, uart0: bytes) -> None:
    """Boot 1's reset comes from the warning's handler, one time-out after the hang; boot 2's
    from the watchdog itself (its handler wedges), two time-outs after."""
    if uart0.count(PIONEER_STOP) < 2:
        raise Failure(f"UART0: {uart0.count(PIONEER_STOP)} Pioneer STOPs, expected one per watchdog reset (2)")
    for boot, (low, high) in ((1, (0.5, 1.0 + 2.0)), (2, (1.5, 2.0 + 2.0))):
        hung = qemu.line_time(f"watchdog: boot {boot} kicked")
        rebooted = qemu.line_time(f"watchdog: boot {boot + 1}, previous fault watchdog_warning")
        if hung is None or rebooted is None:
            raise Failure(f"boot {boot} did not hang and boot {boot + 1} did not read a watchdog reset")
        waited = rebooted - hung
        if not low * WATCHDOG_TIMEOUT_S <= waited <= high * WATCHDOG_TIMEOUT_S:
            raise Failure(f"boot {boot + 1} came {waited:.3f} s after boot {boot} hung, expected "
                          f"{low * WATCHDOG_TIMEOUT_S:.2f}..{high * WATCHDOG_TIMEOUT_S:.2f} s")
        print(f"watchdog: boot {boot} hung; reset {waited:.3f} s later "
              f"({'by the warning handler' if boot == 1 else 'by the watchdog itself, its handler wedged'})")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--qemu", required=True)
    parser.add_argument("--image", required=True)
    parser.add_argument("--timeout", type=float, default=60.0)
    parser.add_argument("test", choices=["uart_burst", "clock", "watchdog", "fault"])
    args = parser.parse_args()
    deadline = time.monotonic() + args.timeout
    folder = tempfile.mkdtemp(prefix="fastnav-board-")
    sockets = [os.path.join(folder, f"uart{i}.sock") for i in (0, 1)]
    uart0_file = os.path.join(folder, "uart0.bin") if args.test in ("watchdog", "fault") else None
    if args.test == "uart_burst":
        serials = [f"unix:{p},server=on,wait=on" for p in sockets]
    elif uart0_file is not None:
        serials = [f"file:{uart0_file}"]
    else:
        serials = ["none"]
    qemu = Qemu(args.qemu, args.image, serials)
    try:
        if args.test == "uart_burst":
            uart_burst(qemu, sockets, deadline)
        rc = qemu.wait(deadline)
        print(qemu.output())
        if rc != 0:
            raise Failure(f"the image exited {rc} (0: its own checks held)")
        if uart0_file is not None:
            with open(uart0_file, "rb") as f:
                uart0 = f.read()
            if PIONEER_STOP not in uart0:
                raise Failure(f"UART0: no Pioneer STOP ({PIONEER_STOP.hex(' ')}) among {uart0.hex(' ')!r}")
            print(f"UART0: the Pioneer STOP was written ({uart0.hex(' ')})")
        if args.test == "watchdog":
            check_watchdog_resets(qemu, uart0)
        if args.test == "fault":
            # The line boot 1 queued, whole, then the STOP: the handler finished the queue first.
            line_end = uart0.find(b"\n") + 1
            if not uart0.startswith(b"queued before the fault") or line_end == 0 or uart0[line_end:] != PIONEER_STOP:
                raise Failure(f"UART0: expected the queued line, whole, then the STOP; got {uart0!r}")
            print("UART0: the line queued before the fault, whole, then the STOP")
    except Failure as failure:
        qemu.stop()
        print(qemu.output())
        print(f"board test {args.test}: FAILED: {failure}")
        return 1
    finally:
        qemu.stop()  # whatever went wrong, no QEMU outlives the test
    print(f"board test {args.test}: PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
