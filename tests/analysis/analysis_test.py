#!/usr/bin/python3
"""analysis/backend_table.py on hand-made run results: ratios, fallback note, bad input."""
import json
import os
import subprocess
import sys
import tempfile

src = sys.argv[1]
tool = os.path.join(src, "analysis", "backend_table.py")
failures = 0


def check(name, ok):
    global failures
    print(("ok   " if ok else "FAIL ") + name)
    failures += not ok


def run(folder, *extra):
    return subprocess.run([sys.executable, tool, folder, *extra], capture_output=True, text=True)


def result(backend, rate, seeding, extending, requested=None):
    return {"backend": backend, "backend_requested": requested or backend, "events_per_s": rate, "events": 1000, "threads": 1,
            "stage_seconds": {"preparation": 0.1, "seeding": seeding, "extending": extending, "merging": 0.0, "fit": 0.01}}


with tempfile.TemporaryDirectory() as d:
    for name, j in {"run-scalar.json": result("scalar", 100.0, 4.0, 2.0), "run-avx2.json": result("avx2", 400.0, 0.5, 0.25),
                    "run-avx512.json": result("avx2", 390.0, 0.5, 0.25, requested="avx512")}.items():
        with open(os.path.join(d, name), "w") as f:
            json.dump(j, f)
    r = run(d, "--csv", os.path.join(d, "table.csv"))
    check("exits 0", r.returncode == 0)
    lines = r.stdout.splitlines()
    avx2 = [l.split() for l in lines if l.startswith("avx2") and "asked" not in l]
    check("events/s ratio to scalar (400 / 100)", avx2 and avx2[0][2] == "4.00")
    check("tracking ratio ((4 + 2) / (0.5 + 0.25))", avx2 and avx2[0][3] == "8.00")
    check("a fallback is shown under the backend that ran", any("asked avx512" in l for l in lines))
    rows = open(os.path.join(d, "table.csv")).read().splitlines()
    check("CSV has a header and three rows", len(rows) == 4 and rows[0].startswith("backend,"))
    with open(os.path.join(d, "run-broken.json"), "w") as f:
        f.write("{\"backend\": ")
    r = run(d)
    check("bad JSON: non-zero exit and one line naming the file", r.returncode != 0 and "run-broken.json" in r.stderr and len(r.stderr.strip().splitlines()) == 1)
    r = run(os.path.join(d, "missing"))
    check("missing folder is refused", r.returncode != 0 and "no such folder" in r.stderr)

sys.exit(1 if failures else 0)
