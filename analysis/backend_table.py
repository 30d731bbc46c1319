#!/usr/bin/python3
"""Throughput of the backends of one machine, side by side, from one results file (a
`velobench matrix` or `run` file, results/README.md): per group of cells that differ only in the
backend (threads, N, processes, source, instrumentation), each backend's median events/s, its
speed-up over scalar as the median of the ratios within each round (both measured minutes apart
at most; the ratio of medians where the file has no rounds to pair), the tracking stages' speed-up,
and the time per event of each stage. With --csv OUT also writes the table as CSV (atomically).

Usage: analysis/backend_table.py RESULTS.json [--csv OUT]
"""
import argparse
import csv
import io
import pathlib
import statistics
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import results  # noqa: E402
from atomic_file import write_atomically  # noqa: E402
from model import group_key  # noqa: E402 (cells that differ only in the backend)

STAGES = ("preparation", "seeding", "extending", "merging", "fit")
ORDER = ("scalar", "sse", "avx2", "avx512", "avx256", "avx128")


def stage_us(cell):
    """Median over repetitions of each stage's time per event (summed over workers: CPU time)."""
    out = {}
    for s in STAGES:
        values = []
        for r in cell["repetitions"]:
            for p in r.get("processes", []):
                if "stage_seconds" in p and p.get("events"):
                    values.append(1e6 * p["stage_seconds"][s] / p["events"])
        out[s] = statistics.median(values) if values else None
    return out


def table(data):
    rows = []
    cells = results.simd_cells(data)
    for key in sorted({group_key(c) for c in cells}):
        group = [c for c in cells if group_key(c) == key]
        scalar = next((c for c in group if c["config"]["backend"] == "scalar"), None)
        for c in sorted(group, key=lambda c: ORDER.index(c["config"]["backend"]) if c["config"]["backend"] in ORDER else len(ORDER)):
            st = stage_us(c)
            ratio = c["summary"].get("speedup_vs_scalar", {}).get("median")
            if ratio is None and scalar is not None and c is not scalar:
                ratio = c["summary"]["median"] / scalar["summary"]["median"]
            if c is scalar:
                ratio = 1.0
            tracking = None
            if scalar is not None and st["seeding"] is not None:
                s0 = stage_us(scalar)
                if s0["seeding"] is not None and st["seeding"] + st["extending"] > 0:
                    tracking = (s0["seeding"] + s0["extending"]) / (st["seeding"] + st["extending"])
            rows.append({"group": key, "id": c["id"], "backend": c["config"]["backend"], "events_per_s": c["summary"]["median"],
                         "cv": c["summary"]["cv"], "ratio": ratio, "tracking_ratio": tracking, "stage_us": st, "flags": c.get("flags", [])})
    return rows


def fmt(x, spec):
    return format(x, spec) if x is not None else "-"


def refuse(message):
    """Bad input: one line on stderr, exit status 2, as velobench itself."""
    print(f"velobench: {message}", file=sys.stderr)
    return 2


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results")
    ap.add_argument("--csv")
    a = ap.parse_args(argv)
    try:
        rows = table(results.load(a.results))
    except results.ResultsError as e:
        return refuse(str(e))
    except (KeyError, TypeError, ValueError) as e:
        return refuse(f"{a.results}: not a complete results file ({e.__class__.__name__}: {e})")
    if not rows:
        return refuse(f"{a.results}: no measured cells")
    last = None
    for r in rows:
        if r["group"] != last:
            t, n, p, bind, source, instr, mix = r["group"]
            print(f"\n{p} process(es) x {t} thread(s), N = {n}, --bind {bind}, source {source}{'' if instr else ', uninstrumented'}{f', pile-up x{mix}' if mix > 1 else ''}")
            print(f"  {'backend':8s} {'events/s':>10s} {'cv':>6s} {'x scalar':>9s} {'tracking x':>10s} " + " ".join(f"{s[:8]:>8s}" for s in STAGES) + "  (us/event)")
            last = r["group"]
        flags = f"  [{'; '.join(r['flags'])}]" if r["flags"] else ""
        print(f"  {r['backend']:8s} {r['events_per_s']:10.1f} {100 * r['cv']:5.1f}% {fmt(r['ratio'], '.2f'):>9s} {fmt(r['tracking_ratio'], '.2f'):>10s} "
              + " ".join(f"{fmt(r['stage_us'][s], '8.1f'):>8s}" for s in STAGES) + flags)
    if a.csv:
        text = io.StringIO(newline="")
        w = csv.writer(text)
        w.writerow(["cell", "backend", "events_per_s", "cv", "ratio_to_scalar", "tracking_ratio_to_scalar"] + [f"{s}_us_per_event" for s in STAGES])
        for r in rows:
            w.writerow([r["id"], r["backend"], r["events_per_s"], r["cv"], r["ratio"], r["tracking_ratio"]] + [r["stage_us"][s] for s in STAGES])
        try:
            write_atomically(a.csv, text.getvalue(), newline="")
        except OSError as e:
            return refuse(f"--csv {a.csv}: cannot be written ({e.strerror or e.__class__.__name__})")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
