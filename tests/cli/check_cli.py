#!/usr/bin/env python3
"""End-to-end checks of the fastnav tool: exit codes, messages and the JSON contract."""
import json
import math
import pathlib
import subprocess
import sys


def run(fastnav, *args):
    return subprocess.run([fastnav, *args], capture_output=True, text=True, timeout=600)


def fail(msg, proc=None):
    print("FAIL:", msg)
    if proc is not None:
        print("exit", proc.returncode, "\nstdout:\n", proc.stdout[-3000:], "\nstderr:\n", proc.stderr[-3000:])
    sys.exit(1)


def json_of(proc):
    try:
        return json.loads(proc.stdout)
    except json.JSONDecodeError as e:
        fail(f"not one JSON object: {e}", proc)


def scen_json(fastnav, map_path):
    p = run(fastnav, "scen", map_path, map_path + ".scen", "--json")
    if p.returncode != 0:
        fail("scen exited non-zero", p)
    j = json_of(p)
    for key in ("queries", "mismatches", "median_us", "mean_us", "mean_expansions"):
        if key not in j:
            fail(f"key {key} missing", p)
    queries = sum(1 for line in open(map_path + ".scen") if line.strip()) - 1
    if j["queries"] != queries or j["mismatches"] != 0 or j["found"] != queries:
        fail(f"expected {queries} queries, all found, no mismatch", p)
    if not (j["median_us"] > 0 and j["mean_us"] > 0 and j["mean_expansions"] >= 1):
        fail("figures must be positive", p)


def scen_sweep(fastnav, map_path):
    # Every heuristic and weight keeps what it promises (exit 0); the looser ones expand less.
    expansions = {}
    for h in ("octile", "chebyshev", "euclidean", "manhattan", "squared_euclidean"):
        for w in ("0", "1", "1.5", "4"):
            p = run(fastnav, "scen", map_path, map_path + ".scen", "--heuristic", h, "--weight", w, "--json")
            if p.returncode != 0:
                fail(f"{h} w={w} broke its guarantee", p)
            j = json_of(p)
            expansions[(h, w)] = j["mean_expansions"]
            if w == "0" and j["max_abs_error"] > 1e-4:
                fail("Dijkstra must be optimal", p)
    if not expansions[("octile", "1")] < expansions[("octile", "0")]:
        fail(f"A* must expand less than Dijkstra: {expansions}")
    if not expansions[("octile", "4")] <= expansions[("octile", "1")]:
        fail(f"weighted A* must expand no more than A*: {expansions}")


def bench_json(fastnav, map_path):
    p = run(fastnav, "bench", map_path, map_path + ".scen", "--json", "--textbook-budget", "3")
    if p.returncode != 0:
        fail("bench exited non-zero", p)
    j = json_of(p)
    for key in ("fastnav_median_us", "boost_median_us", "textbook_median_us", "ratio_vs_boost", "ratio_vs_textbook",
                "jps_median_us", "ratio_jps_vs_astar", "jps_alone_median_us", "jps_alone_p99_us"):
        if key not in j or not isinstance(j[key], (int, float)) or not math.isfinite(j[key]) or j[key] <= 0:
            fail(f"key {key} missing or not a positive number", p)
    if j["disagreements"] != 0 or j["textbook_queries"] < 1:
        fail("the three planners must agree on every optimal cost", p)
    # Weighted (a cost band round every obstacle): the A* and the jump points still agree.
    p = run(fastnav, "bench", map_path, map_path + ".scen", "--json", "--no-boost", "--textbook-max", "0",
            "--band", "48,32,16", "--planner", "jps")
    if p.returncode != 0 or json_of(p)["disagreements"] != 0 or json_of(p)["planner"] != "jps":
        fail("bench --band 48,32,16 --planner jps: the planners must agree", p)
    # The bucket queue beside the heap: same costs and statuses, its keys, uniform and weighted.
    for band in ([], ["--band", "48,32,16"]):
        p = run(fastnav, "bench", map_path, map_path + ".scen", "--json", "--no-boost", "--textbook-max", "0",
                "--bucket-queue", *band)
        j = json_of(p)
        if p.returncode != 0 or j["disagreements"] != 0:
            fail(f"bench --bucket-queue {band}: the heap and the buckets must agree", p)
        for key in ("bucket_median_us", "ratio_bucket_vs_heap", "heap_ns_per_expansion", "bucket_ns_per_expansion"):
            if not isinstance(j.get(key), (int, float)) or not j[key] > 0:
                fail(f"bench --bucket-queue: key {key} missing or not a positive number", p)
        if not isinstance(j.get("bucket_other_expansions"), int):
            fail("bench --bucket-queue: bucket_other_expansions", p)


def bad_input(fastnav, data):
    data = pathlib.Path(data)
    cases = [
        (["scen", str(data / "missing.map"), str(data / "tiny.map.scen")], "missing.map"),
        (["scen", str(data / "short_row.map"), str(data / "tiny.map.scen")], "line 7"),
        (["scen", str(data / "tiny.map"), str(data / "wrong_size.scen")], "5x3"),
        (["bench", str(data / "tiny.map"), str(data / "missing.scen")], "missing.scen"),
    ]
    for args, needle in cases:
        p = run(fastnav, *args)
        if p.returncode != 2 or needle not in p.stderr:
            fail(f"{args}: expected exit 2 and '{needle}' in stderr", p)
    p = run(fastnav, "scen", str(data / "tiny.map"), str(data / "tiny.map.scen"))
    if p.returncode != 0:
        fail("the tiny map must pass", p)
    p = run(fastnav, "scen", str(data / "tiny.map"), str(data / "wrong_optimum.scen"))
    if p.returncode != 1 or "mismatch" not in p.stderr:
        fail("a wrong published optimum must be reported as a mismatch with exit 1", p)


def occupancy_eval(fastnav):
    # Deterministic for a seed: behaviour, not timing. The targets on both worlds.
    for world in ("room", "office"):
        p = run(fastnav, "occupancy-eval", "--world", world, "--seed", "1", "--json")
        if p.returncode != 0:
            fail(f"occupancy-eval --world {world} exited non-zero", p)
        j = json_of(p)
        for key in ("occupied_precision", "occupied_recall", "false_lethal_cells", "sweeps_to_clear",
                    "update_median_us", "update_p99_us"):
            if key not in j:
                fail(f"key {key} missing", p)
        if not (j["occupied_precision"] >= 0.9 and j["occupied_recall"] >= 0.9):
            fail(f"{world}: precision and recall must reach 0.9", p)
        if j["sweeps_to_clear"] is None or not (1 <= j["sweeps_to_clear"] <= 15):
            fail(f"{world}: a removed box must clear within 15 sweeps", p)
    p = run(fastnav, "occupancy-eval", "--world", "garage")
    if p.returncode != 2:
        fail("an unknown world is a usage error", p)


def usage(fastnav):
    for args in ([], ["frobnicate"], ["scen"], ["scen", "a.map", "a.scen", "--heuristic", "nope"],
                 ["scen", "a.map", "a.scen", "--weight", "-1"], ["scen", "a.map", "a.scen", "--weight", "nan"],
                 ["bench", "a.map", "a.scen", "--textbook-budget", "nan"],
                 ["bench", "a.map", "a.scen", "--textbook-max", "-1"],
                 ["scen", "a.map", "a.scen", "--planner", "dijkstra"], ["bench", "a.map", "a.scen", "--band", "300"]):
        p = run(fastnav, *args)
        if p.returncode != 2:
            fail(f"{args}: expected exit 2", p)
    p = run(fastnav, "frobnicate")
    if "unknown command 'frobnicate'" not in p.stderr:
        fail("an unknown command must be named", p)
    p = run(fastnav, "--help")
    if p.returncode != 0 or "scen" not in p.stdout:
        fail("--help must list the commands", p)


if __name__ == "__main__":
    fastnav, what, *rest = sys.argv[1:]
    {"scen-json": scen_json, "scen-sweep": scen_sweep, "bench-json": bench_json,
     "bad-input": bad_input, "usage": usage, "occupancy-eval": occupancy_eval}[what](fastnav, *rest)
    print("ok")
