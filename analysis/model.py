"""The paper's frequency-corrected Amdahl model (section 2.2):

    speedup(c) = freq(c) / freq(1) / (1 - tau + tau / c)

c the vector width in 32-bit lanes, tau the vectorised fraction of the scalar run time, freq(c)
the core clock while code of that width runs. tau is measured two ways from a results file:

1. from the scalar backend's stage times: the share of the time in the vectorised stages;
2. fitted to the measured speed-ups of every backend, with freq(c) from the harness's probes.

Vectorised stages: seeding and extending, the tracker compiled per backend (reco/Tracking-inl.h),
whose loops run over hit and candidate lanes, and the Kalman fit (reco/Fit-inl.h, lanes are
tracks). Preparation (the SP clustering, scalar lookup-table code shared by every backend, plus
the per-backend phi pass) and merging (joining and extending tracks, overlap and shared-hit seeds:
scalar loops around per-backend kernels, the closest-hit search and the shared-hit searches) are
counted as not vectorised; each stage's own tau, fitted to its own speed-ups, shows how far that
holds.
"""
import math
import statistics

import numpy as np
from scipy.optimize import curve_fit

import results

STAGES = ("preparation", "seeding", "extending", "merging", "fit")
VECTORISED_STAGES = ("seeding", "extending", "fit")

# Each backend's lanes (kernels/simd/Targets.h) and the probe class whose clock it runs at: the
# FMA backends at their width's heavy class, SSE (no FMA) at 128-light.
BACKENDS = {
    "scalar": (1, "scalar"),
    "sse": (4, "128-light"),
    "avx2": (8, "256-heavy"),
    "avx512": (16, "512-heavy"),
    "avx256": (8, "256-heavy"),
    "avx128": (4, "128-heavy"),
}

# Published all-core frequencies (GHz) per probe class, for machines the model can predict
# without a run there. Each entry cites its source.
PUBLISHED_FREQUENCIES = {
    "Intel Xeon Gold 6130 (turbo, all cores)": {
        "source": "the paper's table 1, from Intel's Xeon Scalable specification update (its reference xeon6130freq): "
                  "non-AVX / light AVX2 2.8, heavy AVX2 / light AVX-512 2.4, heavy AVX-512 1.9",
        "ghz": {"scalar": 2.8, "128-light": 2.8, "128-heavy": 2.8, "256-light": 2.8, "256-heavy": 2.4, "512-light": 2.4, "512-heavy": 1.9},
    },
    "Intel Xeon Gold 6130 (base, all cores)": {
        "source": "the paper's table 1 (base column): 2.1, 1.7, 1.3",
        "ghz": {"scalar": 2.1, "128-light": 2.1, "128-heavy": 2.1, "256-light": 2.1, "256-heavy": 1.7, "512-light": 1.7, "512-heavy": 1.3},
    },
    "AMD EPYC 7702 (as run in the paper)": {
        "source": "the paper, section 3.1: every AMD figure at a fixed 2.0 GHz; the CPU has no AVX-512",
        "ghz": {"scalar": 2.0, "128-light": 2.0, "128-heavy": 2.0, "256-light": 2.0, "256-heavy": 2.0},
    },
}

READOUT_HZ = 30e6  # the LHCb Upgrade 1 detector is read out at 30 MHz (paper, section 1)


def amdahl(tau, lanes, freq_ratio=1.0):
    return freq_ratio / (1.0 - tau + tau / lanes)


def _median(xs):
    return statistics.median(xs) if xs else None


def cell_frequencies(cell):
    """Median over the cell's repetitions of each class's probed clock (GHz), before and after."""
    by_class = {}
    for r in cell.get("repetitions", []):
        for when in ("before", "after"):
            probe = (r.get("frequency") or {}).get(when) or {}
            for cls, ghz in (probe.get("median_ghz") or {}).items():
                by_class.setdefault(cls, []).append(ghz)
    return {cls: _median(v) for cls, v in by_class.items()}


def machine_frequencies(data):
    """The clock per class: the machine probe of the file, overridden by the median of the
    probes around the cells where they have that class."""
    freq = dict(((data.get("machine") or {}).get("frequencies") or {}).get("median_ghz") or {})
    per_class = {}
    for c in results.simd_cells(data):
        for cls, ghz in cell_frequencies(c).items():
            per_class.setdefault(cls, []).append(ghz)
    freq.update({cls: _median(v) for cls, v in per_class.items()})
    return freq


def freq_ratio(freq, backend):
    lanes, cls = BACKENDS[backend]
    if cls not in freq or "scalar" not in freq or not freq["scalar"]:
        return None
    return freq[cls] / freq["scalar"]


def group_key(cell):
    c = cell["config"]
    return (c["threads"], c["candidates"], c["processes"], c.get("bind", ""), c["source"], c["instrumentation"], c.get("pileup_mix", 1))


def groups(data):
    """Cells that differ only in the backend, {key: {backend: cell}}."""
    out = {}
    for c in results.simd_cells(data):
        out.setdefault(group_key(c), {})[c["config"]["backend"]] = c
    return out


def repetition_stage_times(rep):
    """A repetition's seconds per event of each stage (summed over workers), or None where it was
    not instrumented."""
    procs = [p for p in rep.get("processes", []) if "stage_seconds" in p and p.get("events")]
    if not procs:
        return None
    events = sum(p["events"] for p in procs)
    return {s: sum(p["stage_seconds"][s] for p in procs) / events for s in STAGES}


def stage_times(cell):
    """Per instrumented repetition, each stage's seconds per event (summed over workers)."""
    return [st for st in map(repetition_stage_times, cell["repetitions"]) if st is not None]


def tau_from_stages(scalar_cell):
    """Method 1: the vectorised stages' share of the scalar run time, with each stage's share;
    mean and standard deviation over the repetitions. None without instrumented repetitions."""
    reps = stage_times(scalar_cell)
    if not reps:
        return None
    shares = {s: [r[s] / sum(r.values()) for r in reps] for s in STAGES}
    tau = [sum(shares[s][i] for s in VECTORISED_STAGES) for i in range(len(reps))]
    sd = lambda v: statistics.stdev(v) if len(v) > 1 else 0.0
    return {"tau": statistics.mean(tau), "tau_sd": sd(tau), "repetitions": len(reps),
            "stage_share": {s: {"mean": statistics.mean(v), "sd": sd(v)} for s, v in shares.items()}}


def speedups(group):
    """Each backend's speed-up over scalar: the median of the ratios within each round (the
    harness's pairing), with their spread; ratio of medians when no round pairs."""
    scalar = group.get("scalar")
    if scalar is None:
        return {}
    base = {r["round"]: r["events_per_s"] for r in scalar["repetitions"]}
    out = {}
    for b, cell in group.items():
        if b == "scalar" or b not in BACKENDS:
            continue
        ratios = [r["events_per_s"] / base[r["round"]] for r in cell["repetitions"] if r["round"] in base and base[r["round"]] > 0]
        if not ratios:
            ratios = [cell["summary"]["median"] / scalar["summary"]["median"]]
        out[b] = {"median": statistics.median(ratios), "sd": statistics.stdev(ratios) if len(ratios) > 1 else 0.0, "n": len(ratios)}
    return out


def fit_tau(points):
    """Method 2: least squares over backends of speedup = f / (1 - tau + tau / c).
    points: [(lanes, freq_ratio, speedup, sd)]. Returns (tau, sd) or None with fewer than 1 point.
    With a single point tau is solved exactly and its sd comes from the point's."""
    pts = [p for p in points if p[0] > 1 and p[1] and p[2] > 0]
    if not pts:
        return None
    c = np.array([p[0] for p in pts], float)
    f = np.array([p[1] for p in pts], float)
    s = np.array([p[2] for p in pts], float)
    sigma = np.array([max(p[3], 0.01 * p[2]) for p in pts], float)
    model = lambda x, tau: f[x.astype(int)] / (1 - tau + tau / c[x.astype(int)])
    x = np.arange(len(pts), dtype=float)
    popt, pcov = curve_fit(model, x, s, p0=[0.8], sigma=sigma, absolute_sigma=True, bounds=(0.0, 1.0))
    tau = float(popt[0])
    sd = float(math.sqrt(pcov[0][0])) if np.isfinite(pcov[0][0]) else float("nan")
    return tau, sd


def stage_tau(group):
    """Each stage's own tau, fitted to that stage's time ratios scalar/backend (probe
    frequencies as for the whole). {stage: (tau, sd)}."""
    scalar = group.get("scalar")
    if scalar is None or not stage_times(scalar):
        return {}
    s0 = {s: statistics.median(r[s] for r in stage_times(scalar)) for s in STAGES}
    out = {}
    for s in STAGES:
        pts = []
        for b, cell in group.items():
            if b == "scalar" or b not in BACKENDS or not stage_times(cell):
                continue
            t = [r[s] for r in stage_times(cell)]
            med = statistics.median(t)
            if med <= 0:
                continue
            fr = freq_ratio(cell_frequencies(cell) or {}, b) or 1.0
            ratios = [s0[s] / x for x in t if x > 0]
            pts.append((BACKENDS[b][0], fr, s0[s] / med, statistics.stdev(ratios) if len(ratios) > 1 else 0.0))
        fit = fit_tau(pts)
        if fit:
            out[s] = fit
    return out


def model_report(data):
    """Everything the report needs from one file: per group, tau both ways, predicted against
    measured speed-ups, per-stage tau."""
    freq = machine_frequencies(data)
    out = []
    for key, group in sorted(groups(data).items()):
        sp = speedups(group)
        if not sp:
            continue
        m1 = tau_from_stages(group["scalar"])
        pts = [(BACKENDS[b][0], freq_ratio(freq, b), v["median"], v["sd"]) for b, v in sp.items()]
        m2 = fit_tau(pts)
        rows = []
        for b, v in sp.items():
            fr = freq_ratio(freq, b)
            pred1 = amdahl(m1["tau"], BACKENDS[b][0], fr) if m1 and fr else None
            pred2 = amdahl(m2[0], BACKENDS[b][0], fr) if m2 and fr else None
            rows.append({"backend": b, "lanes": BACKENDS[b][0], "freq_ratio": fr, "measured": v["median"], "measured_sd": v["sd"],
                         "predicted_stage_tau": pred1, "predicted_fitted_tau": pred2,
                         "error_stage_tau": (pred1 / v["median"] - 1) if pred1 else None,
                         "error_fitted_tau": (pred2 / v["median"] - 1) if pred2 else None})
        out.append({"group": key, "tau_stages": m1, "tau_fit": m2, "stage_tau": stage_tau(group), "rows": rows, "frequencies": freq})
    return out


def capacity(events_per_s, kept_fraction=1.0, readout_hz=READOUT_HZ):
    """Servers the VELO reconstruction alone needs for the readout rate. The GEC's rejected
    events cost next to nothing (their SP count is known before any decoding), so a server
    accepting every crossing runs at events_per_s / kept_fraction."""
    if events_per_s <= 0:
        return None
    return readout_hz * kept_fraction / events_per_s
