#!/usr/bin/python3
"""Throughput of the backends of one machine, side by side: reads the `velobench run --json`
files of a folder (results/latest/ by default) and prints, per backend that ran, events/s, the
ratio to the scalar backend, and the time per event of each stage, so that speed-ups are read
as ratios within one run. With --csv OUT also writes the table as CSV (atomically).

Usage: analysis/backend_table.py [FOLDER] [--csv OUT]
"""
import argparse
import csv
import json
import os
import sys
import tempfile

STAGES = ("preparation", "seeding", "extending", "merging", "fit")
ORDER = ("scalar", "sse", "avx2", "avx512", "avx256", "avx128")


def load_runs(folder):
    runs = []
    for name in sorted(os.listdir(folder)):
        if not (name.startswith("run") and name.endswith(".json")):
            continue
        path = os.path.join(folder, name)
        try:
            with open(path) as f:
                j = json.load(f)
            runs.append({
                "file": name,
                "backend": j["backend"],
                "requested": j.get("backend_requested", j["backend"]),
                "events_per_s": float(j["events_per_s"]),
                "events": int(j["events"]),
                "threads": int(j["threads"]),
                "stage_us": {s: 1e6 * float(j["stage_seconds"].get(s, 0.0)) / max(int(j["events"]), 1) for s in STAGES},
            })
        except (OSError, ValueError, KeyError, TypeError) as e:
            raise SystemExit(f"{path}: not a velobench run result ({e.__class__.__name__}: {e})")
    return runs


def table(runs):
    """Rows in backend order; a run whose backend fell back is kept under the one that ran."""
    scalar = next((r for r in runs if r["backend"] == "scalar"), None)
    rows = []
    for r in sorted(runs, key=lambda r: (ORDER.index(r["backend"]) if r["backend"] in ORDER else len(ORDER), r["file"])):
        ratio = r["events_per_s"] / scalar["events_per_s"] if scalar and scalar["events_per_s"] > 0 else None
        tracking = r["stage_us"]["seeding"] + r["stage_us"]["extending"]
        scalar_tracking = scalar["stage_us"]["seeding"] + scalar["stage_us"]["extending"] if scalar else None
        rows.append(dict(r, ratio=ratio, tracking_ratio=(scalar_tracking / tracking) if scalar and tracking > 0 else None))
    return rows


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder", nargs="?", default="results/latest")
    ap.add_argument("--csv")
    a = ap.parse_args(argv)
    if not os.path.isdir(a.folder):
        raise SystemExit(f"{a.folder}: no such folder")
    rows = table(load_runs(a.folder))
    if not rows:
        raise SystemExit(f"{a.folder}: no run*.json files")
    head = f"{'backend':8s} {'events/s':>10s} {'x scalar':>9s} {'tracking x':>10s} " + " ".join(f"{s[:8]:>8s}" for s in STAGES) + "  (us/event)"
    print(head)
    for r in rows:
        ratio = f"{r['ratio']:.2f}" if r["ratio"] is not None else "-"
        tr = f"{r['tracking_ratio']:.2f}" if r["tracking_ratio"] is not None else "-"
        note = "" if r["requested"] == r["backend"] else f"  (asked {r['requested']})"
        print(f"{r['backend']:8s} {r['events_per_s']:10.1f} {ratio:>9s} {tr:>10s} " + " ".join(f"{r['stage_us'][s]:8.1f}" for s in STAGES) + note)
    if a.csv:
        fd, tmp = tempfile.mkstemp(dir=os.path.dirname(os.path.abspath(a.csv)) or ".", suffix=".tmp")
        with os.fdopen(fd, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["backend", "requested", "events_per_s", "ratio_to_scalar", "tracking_ratio_to_scalar"] + [f"{s}_us_per_event" for s in STAGES])
            for r in rows:
                w.writerow([r["backend"], r["requested"], r["events_per_s"], r["ratio"], r["tracking_ratio"]] + [r["stage_us"][s] for s in STAGES])
        os.replace(tmp, a.csv)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
