#!/usr/bin/python3
"""analysis/backend_table.py and analysis/results.py on hand-made results files: ratios within
rounds, the ratio of medians without rounds, the schema version check, bad input (also that of
analysis/occupancy.py)."""
import json
import os
import subprocess
import sys
import tempfile

src = sys.argv[1]
tool = os.path.join(src, "analysis", "backend_table.py")
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402


def run(path, *extra):
    return subprocess.run([sys.executable, tool, path, *extra], capture_output=True, text=True)


def cell(backend, rates, seeding, extending, speedup=None):
    reps = [{"round": i, "events_per_s": r, "processes": [{"events": 1000, "stage_seconds": {"preparation": 0.1, "seeding": seeding, "extending": extending, "merging": 0.0, "fit": 0.01}}]}
            for i, r in enumerate(rates)]
    summary = {"median": sorted(rates)[len(rates) // 2], "cv": 0.01}
    if speedup is not None:
        summary["speedup_vs_scalar"] = {"median": speedup}
    return {"id": backend + "/t1", "status": "ok", "repetitions": reps, "summary": summary, "flags": [],
            "config": {"backend": backend, "threads": 1, "candidates": 3, "processes": 1, "bind": "core", "source": "buffered", "instrumentation": True}}


def results_file(cells, version=1):
    return {"schema": "velobench-results", "schema_version": version, "kind": "matrix", "cells": cells}


with tempfile.TemporaryDirectory() as d:
    p = os.path.join(d, "m.json")
    json.dump(results_file([cell("scalar", [100.0], 4.0, 2.0), cell("avx2", [400.0], 0.5, 0.25), cell("avx512", [300.0], 0.5, 0.25, speedup=3.5)]), open(p, "w"))
    r = run(p, "--csv", os.path.join(d, "table.csv"))
    check("exits 0", r.returncode == 0)
    rows = {l.split()[0]: l.split() for l in r.stdout.splitlines() if l.strip().startswith(("scalar", "avx2", "avx512"))}
    check("no rounds to pair: ratio of medians (400 / 100)", rows.get("avx2", [None] * 4)[3] == "4.00")
    check("the within-round median where the file has it (3.5, not 300 / 100)", rows.get("avx512", [None] * 4)[3] == "3.50")
    check("tracking ratio ((4 + 2) / (0.5 + 0.25))", rows.get("avx2", [None] * 5)[4] == "8.00")
    lines = open(os.path.join(d, "table.csv")).read().splitlines()
    check("CSV has a header and three rows", len(lines) == 4 and lines[0].startswith("cell,"))
    os.mkdir(os.path.join(d, "folder.csv"))
    before = sorted(os.listdir(d))
    for where, target in (("onto a folder", os.path.join(d, "folder.csv")), ("into a missing folder", os.path.join(d, "no", "such", "t.csv"))):
        r = run(p, "--csv", target)
        check(f"--csv {where}: exit 2, one line naming it, no temporary file left",
              r.returncode == 2 and "--csv" in r.stderr and len(r.stderr.strip().splitlines()) == 1 and sorted(os.listdir(d)) == before)
    json.dump(results_file([], version=2), open(p, "w"))
    r = run(p)
    check("another schema version: one line naming the file and the versions", r.returncode != 0 and "m.json" in r.stderr and "version 2" in r.stderr and len(r.stderr.strip().splitlines()) == 1)
    open(p, "w").write("{\"schema\": ")
    r = run(p)
    check("bad JSON: non-zero exit and one line naming the file", r.returncode != 0 and "m.json" in r.stderr and len(r.stderr.strip().splitlines()) == 1)
    r = run(os.path.join(d, "missing.json"))
    check("missing file: exit 2 and one line saying it cannot be read", r.returncode == 2 and "missing.json: cannot be read" in r.stderr
          and len(r.stderr.strip().splitlines()) == 1)
    open(p, "wb").write(bytes(range(128, 256)))
    r = run(p)
    check("a binary file: exit 2 and one line naming the file", r.returncode == 2 and "m.json" in r.stderr and len(r.stderr.strip().splitlines()) == 1)
    json.dump(results_file([]), open(p, "w"))
    r = run(p)
    check("no measured cells: exit 2 and one line", r.returncode == 2 and "m.json: no measured cells" in r.stderr and len(r.stderr.strip().splitlines()) == 1)

    # analysis/occupancy.py: the same refusals, and its usage.
    occupancy = os.path.join(src, "analysis", "occupancy.py")
    occ = lambda *args: subprocess.run([sys.executable, occupancy, *args], capture_output=True, text=True)
    r = occ("--help")
    check("occupancy --help: usage, exit 0", r.returncode == 0 and r.stdout.startswith("usage:"))
    r = occ(os.path.join(d, "missing.json"))
    check("occupancy, missing file: exit 2, one line", r.returncode == 2 and "missing.json: cannot be read" in r.stderr and len(r.stderr.strip().splitlines()) == 1)
    open(p, "w").write("{\"schema\": ")
    r = occ(p)
    check("occupancy, bad JSON: exit 2, one line", r.returncode == 2 and "m.json" in r.stderr and len(r.stderr.strip().splitlines()) == 1)
    partial = cell("avx2", [400.0], 0.5, 0.25)
    partial["occupancy"] = {"hits_per_event": 1800}  # no pileup_mix
    json.dump(results_file([partial]), open(p, "w"))
    r = occ(p)
    check("occupancy, a cell's occupancy incomplete: exit 2, one line", r.returncode == 2 and "m.json" in r.stderr and len(r.stderr.strip().splitlines()) == 1)
    json.dump(results_file([cell("avx2", [400.0], 0.5, 0.25)]), open(p, "w"))
    r = occ(p)
    check("occupancy, no cell at two occupancies: exit 1, said", r.returncode == 1 and "no curve" in r.stderr)

finish()
