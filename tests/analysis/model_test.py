#!/usr/bin/python3
"""analysis/model.py on synthetic results with a known tau and known clocks: both methods
recover tau, each stage's own tau is what was built in, and the predictions meet the measured
speed-ups; capacity arithmetic."""
import os
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(sys.argv[1]) / "analysis"))
import model  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402


# The scalar run's shares of time per stage; tau is the vectorised stages' share.
SHARES = {"preparation": 0.05, "seeding": 0.55, "extending": 0.30, "merging": 0.06, "fit": 0.04}
TAU = sum(SHARES[s] for s in model.VECTORISED_STAGES)
FREQ = {"scalar": 3.0, "128-light": 3.0, "128-heavy": 2.9, "256-light": 2.9, "256-heavy": 2.6, "512-light": 2.6, "512-heavy": 2.2}
SCALAR_US = 1000.0  # scalar time per event


def probe():
    return {"before": {"cpus": [0], "ghz": {}, "median_ghz": FREQ}, "after": {"cpus": [0], "ghz": {}, "median_ghz": FREQ}}


def cell(backend, noise=(1.0, 1.0, 1.0)):
    lanes, cls = model.BACKENDS[backend]
    f = FREQ[cls] / FREQ["scalar"]
    # Vectorised stages run c lanes at freq(c); the others at freq(c) only.
    us = {s: SCALAR_US * share / f / (lanes if s in model.VECTORISED_STAGES else 1) for s, share in SHARES.items()}
    total = sum(us.values())
    reps = []
    for r, k in enumerate(noise):
        rate = 1e6 / total * k
        reps.append({"round": r, "events_per_s": rate, "frequency": probe(),
                     "processes": [{"events": 1000, "stage_seconds": {s: 1000 * v * 1e-6 for s, v in us.items()}}]})
    rates = sorted(x["events_per_s"] for x in reps)
    return {"id": backend, "status": "ok", "repetitions": reps, "summary": {"median": rates[len(rates) // 2], "min": rates[0], "max": rates[-1], "cv": 0.0},
            "config": {"backend": backend, "threads": 1, "candidates": 3, "processes": 1, "bind": "core", "source": "buffered", "instrumentation": True}}


data = {"schema": "velobench-results", "schema_version": 1, "kind": "matrix", "machine": {"frequencies": {"median_ghz": FREQ}},
        "cells": [cell(b) for b in model.BACKENDS]}
g = model.model_report(data)[0]
check("method 1 (stage shares of scalar) recovers tau", abs(g["tau_stages"]["tau"] - TAU) < 1e-9)
check("method 2 (fit to the speed-ups with the clocks) recovers tau", abs(g["tau_fit"][0] - TAU) < 1e-4)
check("each stage's own tau: 1 for the vectorised ones, 0 for the others",
      all(abs(g["stage_tau"][s][0] - (1.0 if s in model.VECTORISED_STAGES else 0.0)) < 1e-3 for s in model.STAGES))
check("predictions meet the measured speed-ups", all(abs(r["error_fitted_tau"]) < 1e-3 and abs(r["error_stage_tau"]) < 1e-6 for r in g["rows"]))
avx512 = next(r for r in g["rows"] if r["backend"] == "avx512")
check("the AVX-512 heavy clock is in its prediction (2.2 / 3.0)", abs(avx512["freq_ratio"] - 2.2 / 3.0) < 1e-12)
check("amdahl at tau = 1 is c times the clock ratio", abs(model.amdahl(1.0, 16, 0.5) - 8.0) < 1e-12)

# Noisy rounds: the speed-up is the median of the within-round ratios, and the fit still lands near tau.
noisy = {"schema": "velobench-results", "schema_version": 1, "kind": "matrix", "machine": {"frequencies": {"median_ghz": FREQ}},
         "cells": [cell("scalar", (1.0, 0.8, 1.1))] + [cell(b, (1.0, 0.8, 1.1)) for b in model.BACKENDS if b != "scalar"]}
gn = model.model_report(noisy)[0]
check("a VM speed change shared by a round cancels in the within-round ratios", abs(gn["tau_fit"][0] - TAU) < 1e-4)

check("capacity: 30 MHz at 10 kHz per server with every event kept is 3000 servers", abs(model.capacity(1e4) - 3000) < 1e-9)
check("capacity: the GEC's rejected events cost nothing", abs(model.capacity(1e4, 0.93) - 2790) < 1e-6)
check("every published frequency table cites a source", all(v["source"] for v in model.PUBLISHED_FREQUENCIES.values()))

# Occupancy (analysis/occupancy.py): stages built with known exponents against the hits are found
# back; cells of another mix or another file join the same curve; the figure and the report's
# grouping keep the mixes apart from the sample's own cells.
import occupancy  # noqa: E402

EXPONENTS = {"preparation": 1.0, "seeding": 2.0, "extending": 1.5, "merging": 1.8, "fit": 1.0}


def occupancy_cell(k, hits):
    c = cell("avx512")
    c["id"] = f"avx512/mix{k}"
    c["config"]["pileup_mix"] = k
    c["occupancy"] = {"pileup_mix": k, "super_pixels_per_event": hits / 2, "hits_per_event": hits, "mc_clusters_per_event": None}
    for r in c["repetitions"]:
        r["processes"] = [{"events": 100, "stage_seconds": {s: 100 * 1e-6 * 10 * (hits / 1000.0) ** e for s, e in EXPONENTS.items()}}]
    return c


mixes = {"schema": "velobench-results", "schema_version": 1, "kind": "matrix", "input": {"file": "minbias.vpev"},
         "cells": [occupancy_cell(k, 1800 * k) for k in (1, 2, 4)]}
upgrade2 = {"schema": "velobench-results", "schema_version": 1, "kind": "matrix", "input": {"file": "upgrade2.vpev"},
            "cells": [occupancy_cell(1, 13100)]}
curves = occupancy.curves([mixes, upgrade2])
check("occupancy: one curve of four points from two files", len(curves) == 1 and len(next(iter(curves.values()))["points"]) == 4)
exps = next(iter(curves.values()))["exponents"]
check("occupancy: every stage's exponent found back", all(abs(exps[s][0] - e) < 1e-9 for s, e in EXPONENTS.items()))
check("occupancy: the total's exponent lies between its stages'", 1.0 < exps["total"][0] < 2.0)
check("occupancy: a single occupancy gives no curve", occupancy.curves([upgrade2]) == {})
check("occupancy: exponent of a line through two points", abs(occupancy.exponent([1, 10], [2, 200])[0] - 2) < 1e-12)
check("the model groups cells of other mixes apart", len(model.groups(mixes)) == 3)
# Repetitions of a tenth of a second are named; those of seconds, or without a wall time, are not.
pts = next(iter(curves.values()))["points"]
check("occupancy: no wall times, no short points", occupancy.short_points(pts) == [] and occupancy.short_note(pts) is None)
for c in mixes["cells"]:
    for r in c["repetitions"]:
        r["wall_seconds"] = 0.1 if c["config"]["pileup_mix"] == 1 else 2.0
pts = next(iter(occupancy.curves([mixes, upgrade2]).values()))["points"]
check("occupancy: the 0.1 s K = 1 point is short, the others not",
      [p["pileup_mix"] for p in occupancy.short_points(pts)] == [1] and "K=1 at 1800 hits/event (0.10 s)" in occupancy.short_note(pts))

# A matrix of the mixes with the Upgrade 2 sample as an --extra-inputs cell (config.input): one
# curve in one file, the sample named by the cell; the other figures see the file's input only.
import results  # noqa: E402


def drifted(c, slow_round, factor):
    """The cell with every stage of one round `factor` slower, as a shared machine's noise that
    lasts minutes makes a whole round."""
    for r in c["repetitions"]:
        if r["round"] == slow_round:
            for p in r["processes"]:
                p["stage_seconds"] = {s: v * factor for s, v in p["stage_seconds"].items()}
    return c


one_run = {"schema": "velobench-results", "schema_version": 1, "kind": "matrix", "input": {"file": "minbias.vpev"},
           "cells": [drifted(occupancy_cell(k, 1800 * k), 1, 1.3) for k in (1, 2, 4)]}
u2_cell = drifted(occupancy_cell(1, 13100), 1, 1.3)
u2_cell["id"] += "/in:upgrade2"
u2_cell["config"]["input"] = "upgrade2.vpev"
one_run["cells"].append(u2_cell)
c1 = occupancy.curves([one_run])
pts = next(iter(c1.values()))["points"]
check("occupancy: an --extra-inputs cell joins its matrix's curve, named by its own file",
      len(c1) == 1 and [p["sample"] for p in pts] == ["minbias.vpev"] * 3 + ["upgrade2.vpev"])
check("the other figures see the file's input only", len(results.ok_cells(one_run)) == 3 and len(results.ok_cells(one_run, every_input=True)) == 4
      and u2_cell not in results.simd_cells(one_run) and len(model.groups(one_run)) == 3)
per_round = next(iter(c1.values()))["per_round"]
check("occupancy: a round slowed as a whole leaves every round's exponent exact",
      len(per_round["seeding"]) == 3 and all(abs(x - e) < 1e-9 for s, e in EXPONENTS.items() for x in per_round[s]))
# The same drift on the sample alone, as when the sample runs in a second matrix minutes later:
# the fit of the medians moves (the median round of the sample is the slow one), and a curve
# over two files has no rounds in common to fit.
split = {"schema": "velobench-results", "schema_version": 1, "kind": "matrix", "input": {"file": "upgrade2.vpev"},
         "cells": [drifted(occupancy_cell(1, 13100), 0, 1.3)]}
for c in split["cells"]:
    drifted(c, 2, 1.3)
plain = {"schema": "velobench-results", "schema_version": 1, "kind": "matrix", "input": {"file": "minbias.vpev"},
         "cells": [occupancy_cell(k, 1800 * k) for k in (1, 2, 4)]}
c2 = next(iter(occupancy.curves([plain, split]).values()))
check("occupancy: the sample slowed in its own run biases the fit; no per-round fit across files",
      c2["exponents"]["total"][0] > exps["total"][0] + 0.05 and c2["per_round"] == {})
check("occupancy: the per-round line gives each stage's median and range",
      occupancy.per_round_note(per_round).startswith("per round (3 rounds, median (min-max)): preparation 1.000 (1.000-1.000), seeding 2.000"))
finish()
