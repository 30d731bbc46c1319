"""The report's figures (matplotlib, Agg): each function takes parsed results and returns a
Figure, or None when the results hold no data for it."""
import statistics

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter  # noqa: E402

import model  # noqa: E402
import occupancy as occ  # noqa: E402
import results  # noqa: E402

ORDER = ("scalar", "sse", "avx2", "avx512", "avx256", "avx128")
COLOURS = dict(zip(ORDER, ("#555555", "#1f77b4", "#2ca02c", "#d62728", "#9467bd", "#ff7f0e")))


def _cells(data, **want):
    """SIMD cells with the given config values; at the sample's own occupancy unless pileup_mix
    is asked for (the occupancy figure has the mixed cells)."""
    mix = want.pop("pileup_mix", 1)
    out = []
    for c in results.simd_cells(data):
        cfg = c["config"]
        if cfg.get("pileup_mix", 1) == mix and all(cfg.get(k) == v for k, v in want.items()):
            out.append(c)
    return out


def common_setting(data):
    """The most frequent (N, source, instrumentation) among the cells: what the threads and
    backend figures hold fixed."""
    keys = [(c["config"]["candidates"], c["config"]["source"], c["config"]["instrumentation"]) for c in results.simd_cells(data)]
    if not keys:
        return None
    n3 = [k for k in keys if k[0] == 3 and k[1] == "buffered" and k[2]]
    return n3[0] if n3 else max(set(keys), key=keys.count)


def _rate(c):
    s = c["summary"]
    return s["median"], s["median"] - s["min"], s["max"] - s["median"]


def throughput_vs_threads(data):
    setting = common_setting(data)
    if setting is None:
        return None
    n, source, instr = setting
    cells = [c for c in _cells(data, candidates=n, source=source, instrumentation=instr) if c["config"]["processes"] == 1]
    threads = sorted({c["config"]["threads"] for c in cells})
    if len(threads) < 2:
        return None
    fig, (ax, axf) = plt.subplots(1, 2, figsize=(11, 4.2), gridspec_kw={"width_ratios": [2, 1]})
    freq_at = {}
    for b in ORDER:
        pts = sorted((c["config"]["threads"], _rate(c), c) for c in cells if c["config"]["backend"] == b)
        if not pts:
            continue
        t = [p[0] for p in pts]
        y = [p[1][0] for p in pts]
        err = np.array([[p[1][1] for p in pts], [p[1][2] for p in pts]])
        ax.errorbar(t, y, yerr=err, marker="o", capsize=3, color=COLOURS[b], label=b)
        if t[0] == 1:
            ax.plot(t, [y[0] * x for x in t], ls=":", color=COLOURS[b], lw=1)
        for tt, _, c in pts:
            f = model.cell_frequencies(c).get("scalar")
            if f:
                freq_at.setdefault(tt, []).append(f)
    # The Search by Pair baseline beside them (the paper's figures 12-13 left), dashed.
    for tracker, colour in (("sbp-fast", "#17becf"), ("sbp-best", "#bcbd22")):
        pts = sorted((c["config"]["threads"], _rate(c)) for c in results.ok_cells(data)
                     if results.tracker_of(c) == tracker and c["config"]["processes"] == 1 and c["config"]["source"] == source and c["config"]["instrumentation"] == instr)
        if pts:
            ax.errorbar([p[0] for p in pts], [p[1][0] for p in pts], yerr=np.array([[p[1][1] for p in pts], [p[1][2] for p in pts]]),
                        marker="s", ls="--", capsize=3, color=colour, label=f"{tracker} (scalar)")
    ax.set_xlabel("threads (1 process, pinned)")
    ax.set_ylabel("events/s (median; bars min-max)")
    ax.set_title(f"Throughput against threads, N = {n} (dotted: ideal from 1 thread)")
    ax.set_xticks(threads)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    ft = sorted(freq_at)
    axf.plot(ft, [statistics.median(freq_at[t]) for t in ft], marker="s", color="k")
    axf.set_xticks(ft)
    axf.set_xlabel("threads")
    axf.set_ylabel("GHz (scalar probe, median)")
    axf.set_title("Clock the probes saw")
    axf.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def throughput_vs_n(data):
    cells = [c for c in results.simd_cells(data) if c["config"]["threads"] == 1 and c["config"]["processes"] == 1]
    ns = sorted({c["config"]["candidates"] for c in cells})
    if len(ns) < 2:
        return None
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for b in ORDER:
        pts = sorted((c["config"]["candidates"], _rate(c)) for c in cells if c["config"]["backend"] == b and c["config"]["source"] == "buffered" and c["config"]["instrumentation"])
        if pts:
            ax.errorbar([p[0] for p in pts], [p[1][0] for p in pts], yerr=np.array([[p[1][1] for p in pts], [p[1][2] for p in pts]]),
                        marker="o", capsize=3, color=COLOURS[b], label=b)
    ax.set_xlabel("N (nearest-in-phi pair candidates)")
    ax.set_ylabel("events/s, 1 thread")
    ax.set_xticks(ns)
    ax.set_title("Throughput against N")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def amdahl(data, group_report):
    """The paper's figure 6 for this machine: speed-up against tau at widths 4, 8, 16, light
    and heavy clocks from the probes, with the measured backends at the two taus."""
    if not group_report:
        return None
    freq = group_report["frequencies"]
    if "scalar" not in freq:
        return None
    fig, ax = plt.subplots(figsize=(7.5, 5))
    tau = np.linspace(0, 1, 201)
    for lanes, bits, colour in ((4, 128, "#1f77b4"), (8, 256, "#2ca02c"), (16, 512, "#d62728")):
        for kind, ls in (("light", "-"), ("heavy", "--")):
            cls = f"{bits}-{kind}"
            if cls in freq:
                ax.plot(tau, model.amdahl(tau, lanes, freq[cls] / freq["scalar"]), ls=ls, color=colour, lw=1.2, label=f"c = {lanes}, {kind}")
    t1 = (group_report.get("tau_stages") or {}).get("tau")
    t2 = (group_report.get("tau_fit") or (None,))[0]
    for r in group_report["rows"]:
        for t, marker in ((t1, "o"), (t2, "^")):
            if t is not None:
                ax.errorbar([t], [r["measured"]], yerr=[r["measured_sd"]], marker=marker, color=COLOURS.get(r["backend"], "k"), ms=7, capsize=3)
                ax.annotate(r["backend"], (t, r["measured"]), textcoords="offset points", xytext=(5, 2), fontsize=7)
    ax.set_xlabel("tau (vectorised fraction)")
    ax.set_ylabel("speed-up over scalar")
    ax.set_title("Frequency-corrected Amdahl: measured backends at tau from the stages (o) and fitted (^)", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    return fig


def frequencies(data):
    freq = model.machine_frequencies(data)
    if not freq:
        return None
    classes = [c for c in ("scalar", "128-light", "128-heavy", "256-light", "256-heavy", "512-light", "512-heavy") if c in freq]
    fig, ax = plt.subplots(figsize=(7, 3.6))
    ax.bar(classes, [freq[c] for c in classes], color=["#555555"] + ["#1f77b4", "#aec7e8", "#2ca02c", "#98df8a", "#d62728", "#ff9896"][: len(classes) - 1])
    for i, c in enumerate(classes):
        ax.text(i, freq[c], f"{freq[c]:.2f}", ha="center", va="bottom", fontsize=8)
    ax.set_ylabel("GHz (probed)")
    ax.set_title("Core clock per instruction class and width")
    fig.tight_layout()
    return fig


def stage_times(data):
    setting = common_setting(data)
    if setting is None:
        return None
    n, source, instr = setting
    cells = {c["config"]["backend"]: c for c in _cells(data, candidates=n, source=source, instrumentation=True, threads=1, processes=1)}
    rows = [(b, model.stage_times(cells[b])) for b in ORDER if b in cells and model.stage_times(cells[b])]
    if not rows:
        return None
    fig, ax = plt.subplots(figsize=(8, 4.2))
    bottom = np.zeros(len(rows))
    for s, colour in zip(model.STAGES, ("#8c564b", "#1f77b4", "#2ca02c", "#ff7f0e", "#7f7f7f")):
        v = np.array([1e6 * statistics.median(r[s] for r in reps) for _, reps in rows])
        ax.bar([b for b, _ in rows], v, bottom=bottom, color=colour, label=s)
        bottom += v
    ax.set_ylabel("us per event (1 thread)")
    ax.set_title(f"Time per stage, N = {n}")
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


KERNEL_STAGE = {"compress": "seeding", "nearest_phi": "seeding", "atan2": "preparation", "seeding": "seeding",
                "extending": "extending", "closest_hit": "merging"}


def kernel_speedups(data):
    """Each kernel's speed-up per backend (Google Benchmark real time, scalar over backend) and
    the pipeline stage it serves. {(kernel, variant): {backend: x}}."""
    bench = (data.get("kernels") or {}).get("benchmarks") or []
    times = {}
    for b in bench:
        if b.get("run_type") != "iteration":
            continue
        parts = b["name"].split("/")
        if len(parts) < 2 or parts[1] not in ORDER:
            continue
        key = (parts[0], "/".join(parts[2:]))
        times.setdefault(key, {}).setdefault(parts[1], []).append(b["real_time"])
    out = {}
    for key, per in times.items():
        if "scalar" in per:
            s = statistics.median(per["scalar"])
            out[key] = {b: s / statistics.median(v) for b, v in per.items()}
    return out


def kernels(data):
    ks = kernel_speedups(data)
    if not ks:
        return None
    setting = common_setting(data)
    stage_x = {}
    if setting:
        n, source, _ = setting
        cells = {c["config"]["backend"]: c for c in _cells(data, candidates=n, source=source, instrumentation=True, threads=1, processes=1)}
        if "scalar" in cells and model.stage_times(cells["scalar"]):
            s0 = {s: statistics.median(r[s] for r in model.stage_times(cells["scalar"])) for s in model.STAGES}
            for b, c in cells.items():
                st = model.stage_times(c)
                if st:
                    stage_x[b] = {s: s0[s] / statistics.median(r[s] for r in st) for s in model.STAGES}
    keys = sorted(ks)
    labels = [f"{k}{'/' + v if v else ''}\n({KERNEL_STAGE.get(k, '?')})" for k, v in keys]
    backends = [b for b in ORDER if b != "scalar" and any(b in ks[k] for k in keys)]
    fig, ax = plt.subplots(figsize=(max(7, 1.4 * len(keys) + 2), 4.5))
    width = 0.8 / max(1, len(backends))
    for i, b in enumerate(backends):
        x = np.arange(len(keys)) + i * width
        ax.bar(x, [ks[k].get(b, 0) for k in keys], width, color=COLOURS[b], label=f"{b} kernel")
        if b in stage_x:
            ax.scatter(x, [stage_x[b].get(KERNEL_STAGE.get(k[0], ""), np.nan) for k in keys], marker="_", s=200, color="k", zorder=3)
    ax.set_xticks(np.arange(len(keys)) + 0.4 - width / 2)
    ax.set_xticklabels(labels, fontsize=7)
    ax.set_ylabel("speed-up over scalar")
    ax.set_title("Isolated kernels per backend (bars) and the pipeline stage they serve (black ticks)", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    return fig


def physics_vs_n(data):
    pts = {}
    for c in results.simd_cells(data):
        if "physics" in c and c["config"]["threads"] == 1 and c["config"]["processes"] == 1:
            pts.setdefault(c["config"]["backend"], {})[c["config"]["candidates"]] = c["physics"]
    best = max(pts.items(), key=lambda kv: len(kv[1]), default=(None, {}))
    if len(best[1]) < 2:
        return None
    b, per_n = best
    ns = sorted(per_n)
    fig, ax = plt.subplots(figsize=(7, 4))
    for cat in ("velo", "long", "from_b", "from_d", "strange"):
        eff = [results.category_percent(per_n[n], cat) for n in ns]
        if any(e is not None for e in eff):
            ax.plot(ns, [np.nan if e is None else e for e in eff], marker="o", label=cat)
    ax2 = ax.twinx()
    ax2.plot(ns, [100 * per_n[n]["fake_rate"] for n in ns], marker="x", color="k", ls="--", label="fakes")
    ax.set_xlabel("N")
    ax.set_ylabel("efficiency (%)")
    ax2.set_ylabel("fake rate (%)")
    ax.set_title(f"Efficiency against N ({b})")
    ax.legend(fontsize=8, loc="lower right")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def physics_vs_eta_docaz(physics):
    if not physics or "efficiency_vs_eta" not in physics:
        return None
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    for ax, key, label in ((axes[0], "efficiency_vs_eta", "eta"), (axes[1], "efficiency_vs_docaz", "docaz (mm)")):
        h = physics.get(key)
        if not h:
            continue
        e = np.array(h["edges"], float)
        centres = 0.5 * (e[1:] + e[:-1])
        eff = np.array([x if x is not None else np.nan for x in h["efficiency"]], float)
        ax.step(centres, 100 * eff, where="mid")
        ax.plot(centres, 100 * eff, "o", ms=3)
        ax.set_xlabel(label)
        ax.set_ylabel("Velo efficiency (%)")
        ax.grid(alpha=0.3)
    fig.suptitle("Efficiency against eta and docaz")
    fig.tight_layout()
    return fig


def occupancy(datas):
    """Time per event against hits per event, log-log, one panel per curve (at most four), each
    stage and the total with its fitted exponent."""
    found = occ.curves(datas)
    if not found:
        return None
    prefer = ("avx512", "avx2", "sse", "scalar", "avx256", "avx128")
    keys = sorted(found, key=lambda k: (k[2], prefer.index(k[1]) if k[1] in prefer else len(prefer), k))[:4]
    fig, axes = plt.subplots(1, len(keys), figsize=(4.6 * len(keys), 4.2), squeeze=False)
    for ax, key in zip(axes[0], keys):
        c = found[key]
        xs = [p["hits_per_event"] for p in c["points"]]
        for s, colour in zip(occ.STAGES_AND_TOTAL, ("#8c564b", "#1f77b4", "#2ca02c", "#ff7f0e", "#7f7f7f", "#000000")):
            ys = [p["us"][s] for p in c["points"]]
            slope = c["exponents"].get(s, (None, None))[0]
            if slope is None:
                continue
            ax.loglog(xs, ys, "o-", color=colour, lw=2 if s == "total" else 1, label=f"{s} ({slope:.2f})")
        # The curves span about one decade of hits: labelled ticks at 1, 2 and 5 of each decade,
        # in plain numbers, not matplotlib's minor labels, which run into each other there.
        ax.xaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
        ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:,.0f}"))
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.set_xlabel("reconstructed hits per event")
        ax.set_ylabel("us per event (worker time)")
        ax.set_title(occ.label(key), fontsize=9)
        ax.legend(fontsize=7, title="stage (exponent)", title_fontsize=7)
        ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    return fig
