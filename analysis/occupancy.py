"""Cost against occupancy: each stage's time per event against the reconstructed hits per event,
on log-log axes, from the cells that carry `occupancy` (velobench run or matrix --pileup-mix K,
and other samples such as the Upgrade 2 events: a matrix's --extra-inputs, or other results
files). The exponent of a stage is the slope of the least-squares line through log(time) against
log(hits): 1 is a cost linear in the hits, 2 one that tests every pair. Where every point of a
curve comes from one matrix, the exponent is also fitted round by round (each round ran every
point within minutes, in a shuffled order), and the median and range of those per-round
exponents are printed beside the fit of the medians: a shared machine's noise that moves over
minutes shifts whole rounds, not the points of one round against each other.

    /usr/bin/python3 analysis/occupancy.py RESULTS.json...   prints the points and exponents
"""
import argparse
import math
import os
import statistics
import sys

import model
import results

STAGES_AND_TOTAL = tuple(model.STAGES) + ("total",)


def curve_key(cell):
    """Cells on one curve differ only in their occupancy (the mix or the sample)."""
    c = cell["config"]
    return (c.get("tracker", "simd"), c["backend"], c["threads"], c["candidates"], c["processes"], c["source"]) + results.variant_of(cell)


def points(datas):
    """{curve key: [point]} with point = {hits_per_event, pileup_mix, sample, us: {stage: median
    us per event over the repetitions}, file: the index of its results file, rounds: {round: {stage:
    us per event}} (a matrix's)}, sorted by hits."""
    out = {}
    for index, data in enumerate(datas):
        for cell in results.ok_cells(data, every_input=True):
            occ = cell.get("occupancy")
            reps = model.stage_times(cell) if occ else None
            if not reps:
                continue
            us = {s: 1e6 * statistics.median(r[s] for r in reps) for s in model.STAGES}
            us["total"] = sum(us[s] for s in model.STAGES)
            walls = [r["wall_seconds"] for r in cell["repetitions"] if r.get("wall_seconds")]
            rounds = {}
            if data.get("kind") == "matrix":
                for r in cell["repetitions"]:
                    st = model.repetition_stage_times(r)
                    if st is not None and "round" in r:
                        rounds[r["round"]] = {s: 1e6 * st[s] for s in model.STAGES}
                        rounds[r["round"]]["total"] = sum(rounds[r["round"]].values())
            out.setdefault(curve_key(cell), []).append(
                {"hits_per_event": occ["hits_per_event"], "pileup_mix": occ["pileup_mix"], "sample": results.sample_of(cell, data), "us": us,
                 "seconds": statistics.median(walls) if walls else None, "file": index, "rounds": rounds})
    for pts in out.values():
        pts.sort(key=lambda p: p["hits_per_event"])
    return out


def exponent(xs, ys):
    """Least-squares slope of log(y) against log(x), with its standard error (None with fewer
    than three points)."""
    lx, ly = [math.log(x) for x in xs], [math.log(y) for y in ys]
    n = len(lx)
    mx, my = sum(lx) / n, sum(ly) / n
    sxx = sum((x - mx) ** 2 for x in lx)
    if n < 2 or sxx == 0:
        return None, None
    slope = sum((x - mx) * (y - my) for x, y in zip(lx, ly)) / sxx
    if n < 3:
        return slope, None
    residual = sum((y - my - slope * (x - mx)) ** 2 for x, y in zip(lx, ly))
    return slope, math.sqrt(residual / (n - 2) / sxx)


# A repetition shorter than this is one burst of a shared machine's noise long: such points pull a
# curve's exponent (a K = 1 cell of 300 events lasts 0.1 s), so they are named (matrix --min-time).
SHORT_SECONDS = 0.5


def short_points(pts):
    """The points whose repetitions lasted under SHORT_SECONDS (median wall time)."""
    return [p for p in pts if p.get("seconds") is not None and p["seconds"] < SHORT_SECONDS]


def short_note(pts):
    """One line naming the short points, or None."""
    short = short_points(pts)
    if not short:
        return None
    where = ", ".join(f"K={p['pileup_mix']} at {p['hits_per_event']:.0f} hits/event ({p['seconds']:.2f} s)" for p in short)
    return (f"short repetitions: {where}: a burst of the machine's noise weighs on a whole run of them; "
            f"velobench matrix --min-time S runs the cheap cells longer")


def per_round_exponents(pts):
    """{stage: [slope of each round]} over the rounds every point has, where all the points come
    from one matrix and there are three or more distinct occupancies; {} otherwise."""
    if len({p["file"] for p in pts}) != 1 or len({round(p["hits_per_event"]) for p in pts}) < 3:
        return {}
    common = set.intersection(*(set(p["rounds"]) for p in pts))
    xs = [p["hits_per_event"] for p in pts]
    out = {}
    for s in STAGES_AND_TOTAL:
        slopes = [exponent(xs, [p["rounds"][r][s] for p in pts])[0] for r in sorted(common) if all(p["rounds"][r][s] > 0 for p in pts)]
        if slopes:
            out[s] = slopes
    return out


def curves(datas):
    """{curve key: {"points": [...], "exponents": {stage: (slope, error)}, "per_round": {stage:
    [slope per round]}}} for the curves with two or more distinct occupancies."""
    out = {}
    for key, pts in points(datas).items():
        if len({round(p["hits_per_event"]) for p in pts}) < 2:
            continue
        xs = [p["hits_per_event"] for p in pts]
        exps = {}
        for s in STAGES_AND_TOTAL:
            if all(p["us"][s] > 0 for p in pts):
                exps[s] = exponent(xs, [p["us"][s] for p in pts])
        out[key] = {"points": pts, "exponents": exps, "per_round": per_round_exponents(pts)}
    return out


def per_round_note(per_round):
    """One line: each stage's median (min-max) exponent over the rounds, or None."""
    if not per_round:
        return None
    n = len(next(iter(per_round.values())))
    return (f"per round ({n} rounds, median (min-max)): " +
            ", ".join(f"{s} {statistics.median(v):.3f} ({min(v):.3f}-{max(v):.3f})" for s, v in per_round.items()))


def label(key):
    tracker, backend, threads, n, processes, source, search, window = key
    variant = ("" if search == "all" else f"/{search}") + ("" if window is None else f"/tw{window:g}")
    return f"{'' if tracker == 'simd' else tracker + '/'}{backend}/t{threads}/N{n}/p{processes}/{source}" + (variant if tracker == "simd" else "")


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", nargs="+", help="results files (velobench run or matrix --json)")
    a = ap.parse_args(argv)
    try:
        found = curves([results.load(p) for p in a.results])
    except results.ResultsError as e:
        print(f"velobench: {e}", file=sys.stderr)
        return 2
    except (KeyError, TypeError, ValueError) as e:
        print(f"velobench: {' '.join(a.results)}: not complete results files ({e.__class__.__name__}: {e})", file=sys.stderr)
        return 2
    if not found:
        print("no curve: give cells at two or more occupancies (velobench matrix --pileup-mix 1,2,4,8, or several samples)", file=sys.stderr)
        return 1
    for key, c in found.items():
        print(label(key))
        for p in c["points"]:
            print(f"  K={p['pileup_mix']:<2} {p['hits_per_event']:8.0f} hits/event  " + "  ".join(f"{s} {p['us'][s]:8.1f}" for s in STAGES_AND_TOTAL) +
                  f"  (us)  {os.path.basename(p['sample'])}")
        print("  exponents: " + ", ".join(f"{s} {e[0]:.3f}" + (f" +- {e[1]:.3f}" if e[1] is not None else "") for s, e in c["exponents"].items() if e[0] is not None))
        note = per_round_note(c["per_round"])
        if note:
            print("  " + note)
        note = short_note(c["points"])
        if note:
            print("  " + note)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
