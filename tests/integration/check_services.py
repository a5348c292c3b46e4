#!/usr/bin/env python3
"""The bridge and the robot link as services (issue 18): any start order, restarts survived.

usage: check_services.py FASTNAV ROBOT_SIM CASE
  bridge-first  the robot-side bridge (tcp: -> udpcan) started before fastnav-robot-sim: it waits
                (one "waiting" line, not one per retry), connects when the robot is up, and the
                tunnel carries probe --drive; SIGHUP prints the counters
  restarts      robot first; the robot-side bridge killed and started again under a running
                `fastnav run` (which arrives, in the simulator's ground truth), then the simulator
                restarted under a bridge that stays up: a full probe --drive afterwards, and the
                counters say what happened
  pty           a bridge on serial:LINK started before the simulator's pty exists, the pty gone
                (the simulator stops) and back (it starts again): probe --drive works each time
  exit-on-loss  --exit-on-loss: a refused connection or a missing device at start, a serial
                device that vanishes, each exit 1 with the reason; without it the bridge waits
  signals       SIGHUP/SIGUSR1 print the counters and SIGTERM/SIGINT stop cleanly (exit 0, final
                counters) while waiting for a peer and while connected
  connect-timeout
                fastnav probe started before its robot connects when the robot comes up within
                --connect-timeout; a robot that never answers is a clear error after it
"""
import json
import math
import os
import re
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_bridge import Proc, fail, free_udp_ports  # noqa: E402
from check_probe import write_map  # noqa: E402


def free_tcp_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def start_sim(robot_sim, *args):
    return Proc([robot_sim, *args, "--quiet"], "stdout:" + ("serving pty" if "--pty" in args else "listening on"))


def probe(fastnav, robot, *extra):
    return subprocess.run([fastnav, "probe", "--robot", robot, "--seconds", "1", "--drive", "--json", *extra],
                          capture_output=True, text=True, timeout=120)


def check_drive(p, where):
    if p.returncode != 0:
        fail(f"probe --drive {where} failed", p)
    j = json.loads(p.stdout)
    if not (j["connected"] and j["subclass"] == "p2dx" and 8.0 <= j["sip_hz"] <= 12.0):
        fail(f"probe {where}: {j}", p)
    if not (300.0 <= j["drive_dx_mm"] <= 470.0 and 32.0 <= j["drive_dtheta_deg"] <= 46.0):
        fail(f"the drive {where} is not the 200 mm/s x 2 s drive: {j}", p)
    return j


def stop(proc, sig=signal.SIGTERM, within=5.0):
    """Sends `sig`, expects exit 0 within `within` s; returns (stdout, all of stderr)."""
    t0 = time.monotonic()
    proc.proc.send_signal(sig)
    follow(proc)
    try:
        out = proc.proc.stdout.read()
        proc.proc.wait(timeout=15)
    except subprocess.TimeoutExpired:
        proc.proc.kill()
        fail(f"{proc.proc.args[:2]} did not stop on {sig.name}")
    took = time.monotonic() - t0
    proc.reader.join(timeout=5)
    err = "".join(proc.lines)
    if proc.proc.returncode != 0 or took > within:
        fail(f"{proc.proc.args[:4]} must exit 0 within {within} s of {sig.name}: exit {proc.proc.returncode} "
             f"after {took:.1f} s\nstdout {out[-1500:]}\nstderr {err[-2500:]}")
    return out, err


def final(out):
    j = json.loads(out.strip().splitlines()[-1])
    if not j["final"]:
        fail(f"the last JSON line must be the final one: {out[-1500:]}")
    return j


def bridges(fastnav, robot_port, u1, u2):
    """The robot-side bridge (tcp: to the robot, udpcan) and the controller-side one (udpcan, tcp-listen)."""
    b1_argv = [fastnav, "bridge", "--a", f"tcp:127.0.0.1:{robot_port}", "--b", f"udpcan:{u1}:{u2}:0x601:0x600", "--json"]
    b1 = Proc(b1_argv, "stderr:relaying")
    b2 = Proc([fastnav, "bridge", "--a", f"udpcan:{u2}:{u1}", "--b", "tcp-listen:127.0.0.1:0", "--json"], "stderr:relaying")
    port = re.search(r"listening on tcp 127\.0\.0\.1:(\d+)", "".join(b2.lines)).group(1)
    return b1_argv, b1, b2, f"tcp:127.0.0.1:{port}"


def follow(proc):
    """Reads proc's stderr into proc.lines from a thread (once per program)."""
    if getattr(proc, "reader", None) is None:
        def read():
            for line in proc.proc.stderr:
                proc.lines.append(line)
        proc.reader = threading.Thread(target=read, daemon=True)
        proc.reader.start()


def wait_line(proc, words, seconds):
    """The next line of proc's stderr (after the last one this found) that holds `words`."""
    follow(proc)
    deadline = time.monotonic() + seconds
    at = getattr(proc, "seen", 0)
    while time.monotonic() < deadline:
        while at < len(proc.lines):
            line = proc.lines[at]
            at += 1
            if words in line:
                proc.seen = at
                return line
        time.sleep(0.02)
    fail(f"{proc.proc.args[:4]} did not say {words!r} within {seconds} s: {proc.lines[-10:]}")


def bridge_first(fastnav, robot_sim):
    port = free_tcp_port()
    u1, u2 = free_udp_ports(2)
    _, b1, b2, client = bridges(fastnav, port, u1, u2)
    wait_line(b1, f"tcp:127.0.0.1:{port}: waiting: tcp 127.0.0.1:{port}: Connection refused", 5)
    time.sleep(2.5)  # several retries, each refused
    if b1.proc.poll() is not None:
        fail(f"the bridge must wait for its robot, not exit ({b1.proc.returncode}): {b1.lines}")
    sim = start_sim(robot_sim, "--tcp", f"127.0.0.1:{port}")
    t0 = time.monotonic()
    j = check_drive(probe(fastnav, client), "through a bridge started before its robot")
    took = time.monotonic() - t0
    b1.proc.send_signal(signal.SIGHUP)  # the counters, now, while it runs
    line = b1.proc.stdout.readline()
    live = json.loads(line)
    if live["final"] or not live["running"] or live["a"]["state"] != "up":
        fail(f"SIGHUP must print the running counters: {line}")
    out1, err1 = stop(b1)
    out2, err2 = stop(b2)
    sim.stop()
    c1 = final(out1)
    if c1["a"]["opens"] != 1 or c1["a"]["open_failures"] < 3 or c1["a"]["closes"] != 0:
        fail(f"the robot-side bridge: one open after several refused attempts: {c1['a']}")
    if err1.count(": waiting:") != 1 or err1.count(f"tcp:127.0.0.1:{port}: up") != 1:
        fail(f"each state change printed once (one 'waiting', one 'up'), not every retry:\n{err1}")
    if c1["a_to_b"]["bytes"] < 2000 or c1["a_to_b"]["drops"] != 0:
        fail(f"the robot's SIPs must all be relayed once it is up: {c1}")
    print(f"bridge-first: probe {took:.1f} s, dx {j['drive_dx_mm']:.0f} mm; robot side {c1['a']}")


def room(d):
    known = os.path.join(d, "room.map")
    write_map(known, 40, 30, [])
    return known


def restarts(fastnav, robot_sim):
    port = free_tcp_port()
    u1, u2 = free_udp_ports(2)
    with tempfile.TemporaryDirectory() as d:
        known = room(d)
        start, goal = (1.0, 1.5), (3.2, 1.5)
        sim_args = ["--tcp", f"127.0.0.1:{port}", "--world", known, "--start", f"{start[0]},{start[1]},0"]
        sim = start_sim(robot_sim, *sim_args)
        b1_argv, b1, b2, client = bridges(fastnav, port, u1, u2)
        wait_line(b1, f"tcp:127.0.0.1:{port}: up", 5)
        # 1. The robot-side bridge restarted under a running session.
        run = subprocess.Popen([fastnav, "run", "--robot", client, "--map", known, "--start", f"{start[0]},{start[1]},0",
                                "--goal", f"{goal[0]},{goal[1]}", "--set", "max_speed_mps=0.25",
                                "--set", "link_fault_timeout_s=20", "--json"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        time.sleep(3.0)  # driving
        if run.poll() is not None:
            fail(f"the run ended before the restart: {run.communicate()}")
        out1, _ = stop(b1)
        first = final(out1)
        time.sleep(1.0)  # the robot side is down for a second
        b1 = Proc(b1_argv, "stderr:relaying")
        try:
            rout, rerr = run.communicate(timeout=240)
        except subprocess.TimeoutExpired:
            run.kill()
            fail("fastnav run did not end after the bridge came back")
        if run.returncode != 0:
            fail(f"the run must survive the bridge's restart and arrive: exit {run.returncode}\n{rout}\n{rerr[-3000:]}")
        rj = json.loads(rout)
        if not rj["arrived"]:
            fail(f"the run must arrive: {rj}")
        # 2. The robot server restarted under a bridge that stays up.
        _, out, _ = sim.stop()
        truth = re.search(r"final true pose (\S+) (\S+) (\S+)", "".join(sim.lines) + out)
        if not truth or math.hypot(float(truth.group(1)) - goal[0], float(truth.group(2)) - goal[1]) > 0.25:
            fail(f"the simulator's ground truth must be at the goal {goal}: {truth.group(0) if truth else out!r}")
        wait_line(b1, "lost:", 5)
        time.sleep(1.0)
        sim = start_sim(robot_sim, *sim_args)
        j = check_drive(probe(fastnav, client), "after the robot server's restart")
        out1, err1 = stop(b1)
        out2, err2 = stop(b2)
        sim.stop()
    c1, c2 = final(out1), final(out2)
    if c1["a"]["opens"] < 2 or c1["a"]["closes"] < 1:
        fail(f"the restarted bridge must have reconnected to the restarted robot: {c1['a']}")
    if c2["b"]["opens"] < 3:
        fail(f"the controller side: the run's client, its reconnect, the probe: {c2['b']}")
    if first["a_to_b"]["bytes"] < 1000:
        fail(f"the first robot-side bridge relayed the run's start: {first}")
    print(f"restarts: run {rj['arrived']} after the bridge restart, truth {truth.group(0)}; probe after the "
          f"robot restart {j['drive_dx_mm']:.0f} mm; robot side {c1['a']} {c1['a_to_b']}; controller side {c2['b']}")


def pty(fastnav, robot_sim):
    with tempfile.TemporaryDirectory() as d:
        link = os.path.join(d, "robot")
        b = Proc([fastnav, "bridge", "--a", f"serial:{link}", "--b", "tcp-listen:127.0.0.1:0", "--json"], "stderr:relaying")
        client = "tcp:127.0.0.1:" + re.search(r"listening on tcp 127\.0\.0\.1:(\d+)", "".join(b.lines)).group(1)
        wait_line(b, f"serial:{link}: waiting: serial {link}: No such file or directory", 5)
        time.sleep(1.0)
        sim = start_sim(robot_sim, "--pty", link)
        check_drive(probe(fastnav, client), "over a pty that appeared after the bridge")
        sim.stop()  # the pty disappears
        wait_line(b, f"serial:{link}: lost:", 5)
        wait_line(b, f"serial:{link}: waiting:", 5)
        time.sleep(1.5)
        if b.proc.poll() is not None:
            fail(f"the bridge must wait for the device to come back: {b.lines}")
        sim = start_sim(robot_sim, "--pty", link)
        wait_line(b, f"serial:{link}: up again", 5)
        j = check_drive(probe(fastnav, client), "over the pty back again")
        out, err = stop(b)
        sim.stop()
    c = final(out)
    if c["a"]["opens"] != 2 or c["a"]["closes"] != 1 or c["a"]["open_failures"] < 2:
        fail(f"the serial endpoint: opened twice, lost once: {c['a']}")
    print(f"pty: {j['drive_dx_mm']:.0f} mm after the pty came back; {c['a']}")


def exit_on_loss(fastnav, robot_sim):
    port = free_tcp_port()
    for argv, words in (([f"tcp:127.0.0.1:{port}"], "refused"), (["serial:/dev/fastnav-no-such-tty"], "No such file or directory")):
        p = subprocess.run([fastnav, "bridge", "--exit-on-loss", "--a", *argv, "--b", "tcp-listen:127.0.0.1:0"],
                           capture_output=True, text=True, timeout=30)
        if p.returncode != 1 or words.lower() not in p.stderr.lower():
            fail(f"--exit-on-loss: {argv[0]} that cannot be opened at start must exit 1 with the reason", p)
    p = subprocess.run([fastnav, "bridge", "--a", "serial:/etc/hostname", "--b", "tcp-listen:127.0.0.1:0"],
                       capture_output=True, text=True, timeout=30)
    if p.returncode != 1 or "serial:/etc/hostname" not in p.stderr:
        fail("a file that is not a serial device is an error, not something to wait for", p)
    with tempfile.TemporaryDirectory() as d:
        link = os.path.join(d, "robot")
        sim = start_sim(robot_sim, "--pty", link)
        b = Proc([fastnav, "bridge", "--exit-on-loss", "--a", f"serial:{link}", "--b", "tcp-listen:127.0.0.1:0", "--json"],
                 "stderr:relaying")
        time.sleep(0.5)
        sim.stop()
        try:
            out, err = b.proc.communicate(timeout=10)
        except subprocess.TimeoutExpired:
            b.proc.kill()
            fail("--exit-on-loss: the bridge must exit when its serial device vanishes")
        err = "".join(b.lines) + err
        if b.proc.returncode != 1 or f"fastnav bridge: serial:{link}: closed" not in err:
            fail(f"--exit-on-loss: a vanished device exits 1 naming it: exit {b.proc.returncode}\n{err}")
        c = final(out)
        if c.get("failure", "").find(f"serial:{link}: closed") != 0:
            fail(f"the final counters name the failure: {c}")
    print("exit-on-loss: ok")


def signals(fastnav, robot_sim):
    port = free_tcp_port()
    # Waiting: a tcp: peer that is not up, a serial device that is not there.
    for sig in (signal.SIGTERM, signal.SIGINT):
        b = Proc([fastnav, "bridge", "--a", f"tcp:127.0.0.1:{port}", "--b", "serial:/dev/fastnav-no-such-tty", "--json"],
                 "stderr:relaying")
        wait_line(b, "waiting:", 5)
        b.proc.send_signal(signal.SIGUSR1)
        live = json.loads(b.proc.stdout.readline())
        if live["final"] or live["a"]["state"] != "waiting" or live["b"]["state"] != "waiting":
            fail(f"SIGUSR1 while waiting: both endpoints 'waiting': {live}")
        out, err = stop(b, sig, within=2.0)
        c = final(out)
        if c["a"]["up"] or c["a"]["open_failures"] < 1 or "failure" in c:
            fail(f"{sig.name} while waiting: a clean stop, the attempts counted: {c}")
    # Connected, text counters on SIGHUP.
    sim = start_sim(robot_sim, "--tcp", f"127.0.0.1:{port}")
    for sig in (signal.SIGTERM, signal.SIGINT):
        b = Proc([fastnav, "bridge", "--a", f"tcp:127.0.0.1:{port}", "--b", "tcp-listen:127.0.0.1:0"], "stderr:relaying")
        wait_line(b, f"tcp:127.0.0.1:{port}: up", 5)
        b.proc.send_signal(signal.SIGHUP)
        wait_line(b, "fastnav bridge: running after", 5)
        wait_line(b, f"a tcp:127.0.0.1:{port}: up, opened 1", 5)
        out, err = stop(b, sig, within=2.0)
        if "fastnav bridge: stopped after" not in out:
            fail(f"{sig.name} while connected: the final counters on stdout: {out}")
    sim.stop()
    print("signals: ok")


def connect_timeout(fastnav, robot_sim):
    port = free_tcp_port()
    t0 = time.monotonic()
    p = subprocess.run([fastnav, "probe", "--robot", f"tcp:127.0.0.1:{port}", "--connect-timeout", "1.5", "--json"],
                       capture_output=True, text=True, timeout=30)
    took = time.monotonic() - t0
    if p.returncode != 1 or "refused" not in (p.stdout + p.stderr).lower() or not 1.4 <= took <= 5.0:
        fail(f"a robot that never comes up: exit 1 naming the reason after --connect-timeout 1.5 (took {took:.1f} s)", p)
    for bad in ("0", "x"):
        q = subprocess.run([fastnav, "probe", "--robot", f"tcp:127.0.0.1:{port}", "--connect-timeout", bad],
                           capture_output=True, text=True, timeout=30)
        if q.returncode == 0 or "--connect-timeout" not in q.stderr:
            fail(f"--connect-timeout {bad} must be refused", q)
    # fastnav run takes the same option (one function adds every robot-link option).
    with tempfile.TemporaryDirectory() as d:
        run = [fastnav, "run", "--robot", f"tcp:127.0.0.1:{port}", "--map", room(d), "--start", "1.0,1.5,0",
               "--goal", "3.0,1.5"]
        q = subprocess.run(run + ["--connect-timeout", "0"], capture_output=True, text=True, timeout=30)
        if q.returncode != 2 or "--connect-timeout" not in q.stderr:
            fail("run --connect-timeout 0 must be refused", q)
        t1 = time.monotonic()
        q = subprocess.run(run + ["--connect-timeout", "1"], capture_output=True, text=True, timeout=30)
        run_took = time.monotonic() - t1
        if q.returncode != 1 or "refused" not in q.stderr.lower() or not 0.9 <= run_took <= 5.0:
            fail(f"run --connect-timeout 1 against a refused port: exit 1 with the reason after 1 s ({run_took:.1f} s)", q)
    # A robot that accepts the connection but never answers: a clear handshake error.
    silent = socket.socket()
    silent.bind(("127.0.0.1", 0))
    silent.listen(4)
    p = subprocess.run([fastnav, "probe", "--robot", f"tcp:127.0.0.1:{silent.getsockname()[1]}", "--connect-timeout", "2"],
                       capture_output=True, text=True, timeout=30)
    silent.close()
    if p.returncode != 1 or "handshake" not in (p.stdout + p.stderr):
        fail("a robot that never answers: exit 1, the handshake named", p)
    # The controller started before its robot.
    client = subprocess.Popen([fastnav, "probe", "--robot", f"tcp:127.0.0.1:{port}", "--seconds", "1", "--drive", "--json",
                               "--connect-timeout", "15"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(2.0)
    sim = start_sim(robot_sim, "--tcp", f"127.0.0.1:{port}")
    out, err = client.communicate(timeout=60)
    sim.stop()
    check_drive(subprocess.CompletedProcess(client.args, client.returncode, out, err), "started before its robot")
    print(f"connect-timeout: refused after {took:.1f} s; a probe started 2 s before its robot connected")


def main():
    fastnav, robot_sim, case = sys.argv[1:4]
    cases = {"bridge-first": bridge_first, "restarts": restarts, "pty": pty, "exit-on-loss": exit_on_loss,
             "signals": signals, "connect-timeout": connect_timeout}
    if case not in cases:
        fail(f"unknown case {case}")
    cases[case](fastnav, robot_sim)


if __name__ == "__main__":
    main()
