#!/usr/bin/python3
"""The VeloBench report: one self-contained HTML page (figures embedded, no server, no network)
and every figure as PNG and SVG, from one or more results files (results/README.md). Each
section appears where the files hold its data, else one line says what run would fill it. With
two or more files (two machines, or two settings of one), a comparison section.

usage: analysis/report.py RESULTS.json... -o DIR
       analysis/report.py --compare A.json B.json [--fail-if-slower PCT]   (terminal table; exit 1
       when B is slower than A on a common cell by more than PCT% and beyond both files' spread)
"""
import argparse
import base64
import html
import io
import pathlib
import statistics
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from atomic_file import write_atomically  # noqa: E402
import figures  # noqa: E402
import model  # noqa: E402
import occupancy  # noqa: E402
import results  # noqa: E402

CSS = """body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}
table{border-collapse:collapse;margin:0.5em 0 1em}td,th{border:1px solid #ccc;padding:2px 6px;font-size:13px;text-align:right}
th{background:#f0f0f0}td.l,th.l{text-align:left}.missing{color:#888;font-style:italic}img{max-width:100%}
h2{border-bottom:1px solid #ddd;margin-top:1.6em}.flag{color:#a33}"""

# Marks the page once loaded with how many images loaded and how many errors were raised or
# logged (the browser test reads both back).
SCRIPT = """var vbErrors=0;window.addEventListener('error',function(){vbErrors++;});
(function(){var ce=console.error;console.error=function(){vbErrors++;ce.apply(console,arguments);};})();
window.addEventListener('load',function(){var im=document.images,ok=0;for(var i=0;i<im.length;i++)
{if(im[i].complete&&im[i].naturalWidth>0)ok++;}document.body.setAttribute('data-images-loaded',ok+'/'+im.length);
document.body.setAttribute('data-console-errors',String(vbErrors));});"""


def esc(x):
    return html.escape(str(x))


def table(head, rows, left=1):
    out = ["<table><tr>" + "".join(f"<th class='l'>{esc(h)}</th>" if i < left else f"<th>{esc(h)}</th>" for i, h in enumerate(head)) + "</tr>"]
    for r in rows:
        out.append("<tr>" + "".join(f"<td class='l'>{esc(v)}</td>" if i < left else f"<td>{esc(v)}</td>" for i, v in enumerate(r)) + "</tr>")
    return "\n".join(out) + "</table>"


def fmt(x, spec=".2f"):
    return "-" if x is None else format(x, spec)


class Page:
    def __init__(self, out_dir):
        self.out = pathlib.Path(out_dir)
        if self.out.exists() and not self.out.is_dir():
            raise results.ResultsError(f"{out_dir}: is a file, not a folder for the report")
        self.out.mkdir(parents=True, exist_ok=True)
        self.parts = []
        self.prefix = ""  # per results file, so that their figures do not overwrite each other

    def h(self, title):
        self.parts.append(f"<h2>{esc(title)}</h2>")

    def p(self, text, cls=None):
        self.parts.append(f"<p{' class=' + chr(39) + cls + chr(39) if cls else ''}>{esc(text)}</p>")

    def missing(self, what):
        self.p(what, "missing")

    def raw(self, text):
        self.parts.append(text)

    def figure(self, name, fig, caption):
        if fig is None:
            return False
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=100)
        name = self.prefix + name
        fig.savefig(self.out / f"{name}.png", dpi=100)
        fig.savefig(self.out / f"{name}.svg")
        figures.plt.close(fig)
        data = base64.b64encode(buf.getvalue()).decode()
        self.parts.append(f"<figure><img alt='{esc(name)}' src='data:image/png;base64,{data}'><figcaption>{esc(caption)}</figcaption></figure>")
        return True

    def write(self, title):
        text = (f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{esc(title)}</title><style>{CSS}</style>"
                f"<script>{SCRIPT}</script></head><body><h1>{esc(title)}</h1>" + "\n".join(self.parts) + "</body></html>\n")
        write_atomically(self.out / "index.html", text)
        return self.out / "index.html"


def machine_label(data, path):
    m = data.get("machine") or {}
    cpu = ((m.get("topology") or {}).get("cpu") or {}).get("model", "").strip()
    return f"{m.get('hostname', '?')} ({cpu or 'unknown CPU'}) - {pathlib.Path(path).name}"


def section_summary(page, data, path):
    m = data.get("machine") or {}
    t = m.get("topology") or {}
    b = data.get("build") or {}
    inp = data.get("input") or {}
    cells = data.get("cells", [])
    ok = results.ok_cells(data)
    rows = [("file", path), ("kind", data.get("kind")), ("created", data.get("created")),
            ("machine", f"{m.get('hostname', '?')}: {((t.get('cpu') or {}).get('model') or '').strip()}"),
            ("topology", f"{t.get('packages')} package(s), {t.get('numa_nodes')} NUMA node(s), {t.get('dies')} die(s), {t.get('l3_domains')} L3, "
                         f"{t.get('cores')} cores, {t.get('hardware_threads')} hardware threads"),
            ("kernel", (t.get("kernel") or {}).get("release")), ("oneTBB", f"{(m.get('tbb') or {}).get('version')}, tbbbind {(m.get('tbb') or {}).get('tbbbind')}"),
            ("build", f"{b.get('compiler')} {b.get('build_type')}, commit {str(b.get('commit'))[:12]}{' (dirty)' if b.get('dirty') else ''}"),
            ("input", f"{inp.get('file')} ({inp.get('events')} events, {inp.get('events_after_gec')} after the GEC {inp.get('gec', '')}), truth {inp.get('has_truth')}"),
            ("cells", f"{len(ok)} measured, {sum(c.get('status') == 'skipped' for c in cells)} skipped, {sum(c.get('status') == 'failed' for c in cells)} failed"),
            ("seed", (data.get("matrix") or {}).get("seed"))]
    page.raw(table(("", ""), rows, left=2))
    skipped = [c for c in cells if c.get("status") in ("skipped", "failed")]
    if skipped:
        reasons = {}
        for c in skipped:
            reasons.setdefault(c.get("reason", ""), []).append(c["id"])
        page.raw(table(("skipped or failed cells", "reason"), [(", ".join(v[:6]) + (f" and {len(v) - 6} more" if len(v) > 6 else ""), k) for k, v in reasons.items()], left=2))


def section_model(page, data):
    page.h("Frequency-corrected Amdahl model")
    page.p("speedup(c) = freq(c)/freq(1) / (1 - tau + tau/c) (paper, section 2.2). tau from the scalar backend's stage times "
           "(vectorised stages: seeding and extending, the tracker compiled per backend, and the fit, lanes of tracks; preparation and merging count as scalar) "
           "and tau fitted to every backend's measured speed-up with the probed clocks; each stage's own tau fitted to its own speed-ups.")
    reps = model.model_report(data)
    if not reps:
        page.missing("No scalar cell beside other backends: run a matrix with --backends all (or scalar and others).")
        return None
    first = reps[0]
    for g in reps[:4]:
        t, n, p, bind, source, instr, mix = g["group"]
        m1, m2 = g["tau_stages"], g["tau_fit"]
        page.p(f"{p} process(es) x {t} thread(s), N = {n}, --bind {bind}, source {source}" + (f", pile-up x{mix}" if mix > 1 else "") + ": "
               f"tau from the stages {fmt(m1 and m1['tau'], '.3f')} +- {fmt(m1 and m1['tau_sd'], '.3f')}; "
               f"fitted {fmt(m2 and m2[0], '.3f')} +- {fmt(m2 and m2[1], '.3f')}; per stage (fitted): "
               + ", ".join(f"{s} {v[0]:.2f}" for s, v in g["stage_tau"].items()))
        page.raw(table(("backend", "lanes", "freq(c)/freq(1)", "measured", "+-", "predicted (stage tau)", "error", "predicted (fitted tau)", "error"),
                       [(r["backend"], r["lanes"], fmt(r["freq_ratio"], ".3f"), fmt(r["measured"]), fmt(r["measured_sd"]), fmt(r["predicted_stage_tau"]),
                         fmt(r["error_stage_tau"] and 100 * r["error_stage_tau"], "+.0f") + "%", fmt(r["predicted_fitted_tau"]),
                         fmt(r["error_fitted_tau"] and 100 * r["error_fitted_tau"], "+.0f") + "%") for r in g["rows"]]))
    page.figure("amdahl", figures.amdahl(data, first), "The paper's figure 6 for this machine: the curves at the probed light and heavy clocks, the measured backends at both taus.")
    page.p("Published clocks the model can predict with without a run (GHz per probe class):")
    page.raw(table(("machine", "source") + tuple(c for c in ("scalar", "128-heavy", "256-heavy", "512-light", "512-heavy")),
                   [(k, v["source"]) + tuple(fmt(v["ghz"].get(c), ".1f") for c in ("scalar", "128-heavy", "256-heavy", "512-light", "512-heavy"))
                    for k, v in model.PUBLISHED_FREQUENCIES.items()], left=2))
    if first["tau_fit"]:
        tau = first["tau_fit"][0]
        rows = []
        for name, v in model.PUBLISHED_FREQUENCIES.items():
            f = v["ghz"]
            rows.append((name,) + tuple(fmt(model.amdahl(tau, model.BACKENDS[b][0], f[model.BACKENDS[b][1]] / f["scalar"]) if model.BACKENDS[b][1] in f else None)
                                        for b in ("sse", "avx2", "avx512", "avx256", "avx128")))
        page.p(f"Predicted speed-ups over scalar there, at this machine's fitted tau {tau:.3f} (a prediction, not a measurement):")
        page.raw(table(("machine", "sse", "avx2", "avx512", "avx256", "avx128"), rows))
    return first


def section_capacity(page, data):
    page.h("Capacity at the 30 MHz readout")
    ok = results.ok_cells(data)
    if not ok:
        page.missing("No measured cells.")
        return
    inp = data.get("input") or {}
    kept = (inp.get("events_after_gec") or 1) / (inp.get("events") or 1)
    cores = ((data.get("machine") or {}).get("topology") or {}).get("cores")
    rows = []
    for b in figures.ORDER:
        cells = [c for c in ok if c["config"]["backend"] == b]
        if not cells:
            continue
        best = max(cells, key=lambda c: c["summary"]["median"])
        rate = best["summary"]["median"]
        workers = best["config"]["threads"] * best["config"]["processes"]
        pred = [fmt(model.capacity(rate / workers * k, kept), ".0f") for k in (64, 128)]
        rows.append((b, best["id"], fmt(rate, ".0f"), fmt(model.capacity(rate, kept), ".0f"), *pred))
    page.p(f"Servers the VELO reconstruction alone needs for 30 MHz of crossings, from each backend's best cell here; the GEC keeps "
           f"{100 * kept:.0f}% of events and its rejected ones cost next to nothing. Machine: {cores} cores. The last two columns are predictions "
           "for the same per-worker speed on 64 and 128 workers (no memory or frequency effects: marked as predictions).")
    page.raw(table(("backend", "best cell", "events/s", "servers", "servers, 64 workers (predicted)", "servers, 128 workers (predicted)"), rows, left=2))


def section_counters(page, data):
    page.h("Counters per event")
    m = data.get("machine") or {}
    avail = [c for c in m.get("counters", []) if c["source"] != "unavailable"]
    unavail = [c for c in m.get("counters", []) if c["source"] == "unavailable"]
    rows = []
    for c in results.ok_cells(data):
        r = c["repetitions"][0]
        ce = (r.get("counters") or {}).get("per_event") or {}
        if ce:
            rows.append((c["id"],) + tuple(fmt(ce.get(a["name"]), ".3g") for a in avail) + (fmt((r.get("counters") or {}).get("ipc")),))
    if rows:
        page.raw(table(("cell",) + tuple(f"{a['name']} ({a['source']})" for a in avail) + ("IPC",), rows[:40]))
    else:
        page.missing("No instrumented cells with counters: run with instrumentation on.")
    if unavail:
        page.p(f"Unavailable here (PAPI: {m.get('papi', '?')}):")
        page.raw(table(("counter", "why"), [(c["name"], c["detail"]) for c in unavail], left=2))


def section_physics(page, data):
    page.h("Physics against the Monte-Carlo truth")
    cells = [c for c in results.ok_cells(data) if "physics" in c]
    if not cells:
        page.missing("The input had no truth (or physics was skipped): run a matrix on data/bsphiphi.vpev for the paper's tables 2-4.")
        return
    # The paper's tables are for N = 3; of those cells, the fastest backend's (the physics of the
    # FMA backends is identical, tests/reco/BackendAgreementTest.cpp).
    n3 = [c for c in cells if c["config"]["candidates"] == 3] or cells
    pick = max(n3, key=lambda c: c["summary"]["median"])
    ph = pick["physics"]
    cats = ("velo", "long", "from_b", "from_d", "strange")
    page.p(f"{pick['id']}: {ph.get('tracks')} tracks, fake rate {100 * ph.get('fake_rate', 0):.2f}% (2 < eta < 5, not electrons).")
    page.raw(table(("category", "reconstructible", "efficiency %", "clone rate %", "hit efficiency %", "first 3 hits %", "last hit %"),
                   [(c, ph["categories"][c]["reconstructible"]) +
                    tuple(fmt(results.category_percent(ph, c, key))
                          for key in ("efficiency", "clone_rate", "hit_efficiency", "first3_hit_efficiency", "last_hit_efficiency"))
                    for c in cats if c in ph["categories"]]))
    if not page.figure("efficiency_vs_n", figures.physics_vs_n(data), "Efficiency and fake rate against N (the paper's figure 16)."):
        page.missing("Efficiency against N needs cells at several N (--candidates 1,3,6).")
    page.figure("efficiency_vs_eta_docaz", figures.physics_vs_eta_docaz(ph), "Velo efficiency against eta and docaz (the paper's figure 15).")


TRACKERS = ("sbp-fast", "sbp-best")


def _by_round(cell):
    return {r["round"]: r["events_per_s"] for r in cell["repetitions"]}


def _tracking_us(cell):
    st = model.stage_times(cell)
    return statistics.median(1e6 * (r["seeding"] + r["extending"]) for r in st) if st else None


def section_trackers(page, data):
    page.h("SIMD tracking against the Search by Pair baseline")
    cells = results.ok_cells(data)
    base = {}
    for c in cells:
        t = results.tracker_of(c)
        if t in TRACKERS:
            cfg = c["config"]
            base[(t, cfg["threads"], cfg["processes"], cfg["source"], cfg["instrumentation"])] = c
    if not base:
        page.missing("No Search by Pair cells: run a matrix with --trackers simd,sbp-fast,sbp-best.")
        return
    rows = []
    for c in results.simd_cells(data):
        cfg = c["config"]
        if cfg["candidates"] != 3:
            continue
        row = [c["id"], fmt(c["summary"]["median"], ".0f")]
        for t in TRACKERS:
            b = base.get((t, cfg["threads"], cfg["processes"], cfg["source"], cfg["instrumentation"]))
            if b is None:
                row += ["-", "-", "-"]
                continue
            ra, rb = _by_round(c), _by_round(b)
            ratios = [ra[k] / rb[k] for k in ra if k in rb and rb[k] > 0]
            ta, tb = _tracking_us(c), _tracking_us(b)
            row += [fmt(b["summary"]["median"], ".0f"), fmt(statistics.median(ratios) if ratios else None),
                    fmt(tb / ta if ta and tb else None)]
        rows.append(row)
    page.p("Events/s of every SIMD cell at N = 3 beside the Search by Pair cell of the same threads, processes and source; the speed-up is the median "
           "of the ratios within each round; the tracking speed-up is the ratio of the seeding + extending time per event (the Search by Pair's "
           "tracking is all counted as seeding). The Search by Pair is scalar code, so it runs on one backend.")
    page.raw(table(("SIMD cell", "events/s") + sum(((f"{t} events/s", f"x over {t}", f"tracking x over {t}") for t in TRACKERS), ()), rows))
    phys = {}
    for c in cells:
        if "physics" not in c:
            continue
        t = results.tracker_of(c)
        if t == "simd" and c["config"]["candidates"] != 3:
            continue
        if t not in phys or c["summary"]["median"] > phys[t]["summary"]["median"]:
            phys[t] = c
    if len(phys) < 2:
        page.missing("The physics side by side needs an input with truth (e.g. data/bsphiphi.vpev) in the matrix.")
        return
    cats = ("velo", "from_b", "from_d", "strange")
    order = [t for t in ("sbp-fast", "sbp-best", "simd") if t in phys]
    label = lambda t: t if t != "simd" else f"SIMD ({phys[t]['config']['backend']}, N = 3)"
    page.p("The paper's tables 2 (efficiency, fakes), 3 (clones) and 4 (hit efficiencies), 2 < eta < 5, not electrons, in %:")
    page.raw(table(("tracker", "fakes") + cats, [(label(t), fmt(100 * phys[t]["physics"]["fake_rate"])) +
                                                  tuple(fmt(results.category_percent(phys[t]["physics"], k)) for k in cats) for t in order]))
    page.raw(table(("tracker",) + tuple(f"{k} clones" for k in cats), [(label(t),) + tuple(fmt(results.category_percent(phys[t]["physics"], k, "clone_rate")) for k in cats)
                                                                       for t in order]))
    for key, name in (("hit_efficiency", "all hits"), ("first3_hit_efficiency", "first 3 hits"), ("last_hit_efficiency", "last hit")):
        page.raw(table((f"hit efficiency, {name}",) + cats, [(label(t),) + tuple(fmt(results.category_percent(phys[t]["physics"], k, key)) for k in cats) for t in order]))


def section_variants(page, data):
    """The SIMD tracker's searches and time windows side by side, where the file has more than one
    (velobench matrix --searches all,window --time-windows 0,0.1)."""
    cells = results.simd_cells(data, every_variant=True)
    variants = list(dict.fromkeys(results.variant_of(c) for c in cells))
    if len(variants) < 2:
        return
    page.h("Searches and time windows")
    main = results.main_variant(data)
    variants.sort(key=lambda v: v != main)
    same = {}
    for c in cells:
        cfg = c["config"]
        key = (cfg["backend"], cfg["threads"], cfg["candidates"], cfg["processes"], cfg["source"], cfg["instrumentation"], cfg.get("pileup_mix", 1))
        same.setdefault(key, {})[results.variant_of(c)] = c
    rows = []
    for key, by in same.items():
        base = by.get(main)
        row = [f"{key[0]}/t{key[1]}/N{key[2]}/p{key[3]}/{key[4]}" + ("" if key[6] == 1 else f"/mix{key[6]}") + ("" if key[5] else "/uninstrumented")]
        for v in variants:
            c = by.get(v)
            if c is None:
                row += ["-"] if v == main else ["-", "-"]
                continue
            s = c["summary"]
            row.append(f"{s['median']:.0f} ({s['min']:.0f}-{s['max']:.0f})")
            if v != main:
                ra, rb = _by_round(c), _by_round(base) if base else {}
                ratios = [ra[k] / rb[k] for k in ra if k in rb and rb[k] > 0]
                row.append(fmt(statistics.median(ratios) if ratios else None))
        rows.append(row)
    head = ["cell", f"{results.variant_label(main)}: events/s median (min-max)"]
    for v in variants[1:]:
        head += [f"{results.variant_label(v)}: events/s", "x (median of the ratios per round)"]
    page.p("Events/s of the cells that differ only in the SIMD tracker's search and time window; the ratio is to the first variant, "
           "round by round (the rounds of a matrix are interleaved, so a ratio within a round sees the same machine).")
    page.raw(table(head, rows))
    phys = {}
    for c in cells:
        if "physics" in c and c["config"]["candidates"] == 3:
            v = results.variant_of(c)
            if v not in phys or c["summary"]["median"] > phys[v]["summary"]["median"]:
                phys[v] = c
    if not phys:
        page.missing("The physics of each variant needs an input with truth (data/bsphiphi.vpev, the Upgrade 2 sample) at N = 3.")
        return
    cats = ("velo", "long", "from_b", "strange")
    prow = []
    for v in variants:
        if v not in phys:
            continue
        ph = phys[v]["physics"]
        listed = ph.get("fake_rate_listed")
        prow.append((results.variant_label(v), ph.get("tracks"), fmt(100 * ph["fake_rate"]), fmt(None if listed is None else 100 * listed)) +
                    tuple(fmt(results.category_percent(ph, k)) for k in cats) + (fmt(results.category_percent(ph, "velo", "clone_rate")),))
    page.p("Physics of each variant (its fastest cell at N = 3), in %; the listed fake rate leaves out the fakes made only of clusters of "
           "no listed particle (the Upgrade 2 sample lists only particles of 4 hits or more).")
    page.raw(table(("variant", "tracks", "fakes", "fakes, listed") + tuple(f"{k} eff." for k in cats) + ("velo clones",), prow))


def section_flags(page, data):
    page.h("Flagged cells")
    flagged = [(c["id"], "; ".join(c["flags"])) for c in results.ok_cells(data) if c.get("flags")]
    if flagged:
        page.raw(table(("cell", "flags"), flagged, left=2))
    else:
        page.p("No cell was flagged (spread and clock within their thresholds).")


def one_file(page, data, path):
    page.h(f"Machine and run: {machine_label(data, path)}")
    section_summary(page, data, path)
    page.h("Throughput")
    if not page.figure("threads", figures.throughput_vs_threads(data), "Events/s against threads per backend (the paper's figures 12-13) and the clock the probes saw."):
        page.missing("Throughput against threads needs cells at two or more thread counts (--threads 1,2).")
    if not page.figure("candidates", figures.throughput_vs_n(data), "Events/s against N (the paper's figure 14)."):
        page.missing("Throughput against N needs cells at several N (--candidates 1,3,6).")
    page.figure("frequencies", figures.frequencies(data), "Probed core clock per class.")
    if not page.figure("stages", figures.stage_times(data), "Time per stage per backend."):
        page.missing("Stage times need instrumented single-thread cells.")
    if not page.figure("kernels", figures.kernels(data), "Kernel speed-ups and the stage each serves."):
        page.missing("Kernel speed-ups need the kernels section: velobench matrix --kernels REGEX (or velobench kernels).")
    section_model(page, data)
    section_capacity(page, data)
    section_counters(page, data)
    section_physics(page, data)
    section_trackers(page, data)
    section_variants(page, data)
    section_flags(page, data)


def per_core_ghz(data, cell):
    cores = cell["config"]["threads"] * cell["config"]["processes"]
    f = model.cell_frequencies(cell).get(model.BACKENDS.get(cell["config"]["backend"], (1, "scalar"))[1]) or model.machine_frequencies(data).get("scalar")
    rate = cell["summary"]["median"]
    return rate, rate / cores, (rate / cores / f if f else None), f


def comparison_rows(a, b):
    ca = {c["id"]: c for c in results.ok_cells(a, every_input=True)}  # the ids name an --extra-inputs sample
    cb = {c["id"]: c for c in results.ok_cells(b, every_input=True)}
    rows = []
    for cid in [i for i in ca if i in cb]:
        ra, pa, ga, fa = per_core_ghz(a, ca[cid])
        rb, pb, gb, fb = per_core_ghz(b, cb[cid])
        predicted = fb / fa if fa and fb else None
        rows.append({"id": cid, "a": ra, "b": rb, "ratio": rb / ra, "per_core_ratio": pb / pa, "per_ghz_ratio": (gb / ga) if ga and gb else None,
                     "predicted": predicted, "a_min": ca[cid]["summary"]["min"], "a_max": ca[cid]["summary"]["max"],
                     "b_min": cb[cid]["summary"]["min"], "b_max": cb[cid]["summary"]["max"]})
    return rows


def section_comparison(page, files):
    page.h("Comparison")
    (pa, a), rest = files[0], files[1:]
    for pb, b in rest:
        rows = comparison_rows(a, b)
        page.p(f"B = {machine_label(b, pb)} against A = {machine_label(a, pa)}: per cell, events/s, per core (worker), per GHz (the backend's probed clock), "
               "and the model's prediction of the ratio (same cycles per event: the clocks' ratio).")
        if not rows:
            page.missing("No cell id in common.")
            continue
        page.raw(table(("cell", "A events/s", "B events/s", "B/A", "per core", "per GHz", "predicted"),
                       [(r["id"], fmt(r["a"], ".0f"), fmt(r["b"], ".0f"), fmt(r["ratio"]), fmt(r["per_core_ratio"]), fmt(r["per_ghz_ratio"]), fmt(r["predicted"]))
                        for r in rows]))


def section_occupancy(page, datas):
    """The cost against occupancy over every file given (the mixes of a matrix, other samples)."""
    page.h("Cost against occupancy")
    found = occupancy.curves(datas)
    if not found:
        page.missing("The occupancy curve needs instrumented cells at two or more occupancies: velobench matrix --pileup-mix 1,2,4,8 "
                     "(and, for the Upgrade 2 sample, --extra-inputs upgrade2.vpev in the same matrix, or its own matrix given here too).")
        return
    page.figure("occupancy", figures.occupancy(datas), "Each stage's time per event against the reconstructed hits per event, log-log; "
                "the exponent is the slope of the least-squares line (1: linear in the hits, 2: every pair tested).")
    rows = []
    for key, c in found.items():
        pts = c["points"]
        rounds = c["per_round"].get("total")
        per_round = f"{statistics.median(rounds):.3f} ({min(rounds):.3f}-{max(rounds):.3f}, {len(rounds)})" if rounds else "-"
        rows.append([occupancy.label(key), f"{pts[0]['hits_per_event']:.0f}-{pts[-1]['hits_per_event']:.0f} ({len(pts)})"] +
                    [fmt(c["exponents"].get(s, (None, None))[0]) for s in occupancy.STAGES_AND_TOTAL] + [per_round])
    page.p("The total's exponent is also fitted round by round where every point ran in one matrix (its --pileup-mix and --extra-inputs): "
           "the median (min-max, rounds) of those, which a machine's noise lasting minutes moves less than it moves points run minutes apart.")
    page.raw(table(("cell", "hits per event (points)") + occupancy.STAGES_AND_TOTAL + ("total, per round",), rows))
    for key, c in found.items():
        note = occupancy.short_note(c["points"])
        if note:
            page.missing(f"{occupancy.label(key)}: {note}.")


def report(paths, out):
    files = [(p, results.load(p)) for p in paths]
    page = Page(out)
    for i, (p, d) in enumerate(files):
        page.prefix = f"{i + 1}-" if len(files) > 1 else ""
        one_file(page, d, p)
    page.prefix = ""
    section_occupancy(page, [d for _, d in files])
    if len(files) > 1:
        section_comparison(page, files)
    else:
        page.h("Comparison")
        page.missing("Give two or more results files (two machines, or two settings) for the comparison section.")
    return page.write("VeloBench report")


def compare(a_path, b_path, fail_pct):
    a, b = results.load(a_path), results.load(b_path)
    rows = comparison_rows(a, b)
    print(f"A = {machine_label(a, a_path)}\nB = {machine_label(b, b_path)}")
    print(f"{'cell':42s} {'A ev/s':>9s} {'B ev/s':>9s} {'B/A':>6s} {'/core':>6s} {'/GHz':>6s} {'pred':>6s}")
    slower = []
    for r in rows:
        beyond = r["b_max"] < r["a_min"]  # ranges of the repetitions do not overlap
        mark = ""
        if fail_pct is not None and r["ratio"] < 1 - fail_pct / 100 and beyond:
            slower.append(r["id"])
            mark = "  SLOWER"
        print(f"{r['id']:42s} {r['a']:9.0f} {r['b']:9.0f} {r['ratio']:6.2f} {fmt(r['per_core_ratio']):>6s} {fmt(r['per_ghz_ratio']):>6s} {fmt(r['predicted']):>6s}{mark}")
    if not rows:
        print("no cell in common")
    if slower:
        print(f"{len(slower)} cell(s) slower by more than {fail_pct}% beyond both files' spread", file=sys.stderr)
        return 1
    return 0


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("files", nargs="*")
    ap.add_argument("-o", "--out")
    ap.add_argument("--compare", nargs=2, metavar=("A", "B"))
    ap.add_argument("--fail-if-slower", type=float, metavar="PCT")
    a = ap.parse_args(argv)
    try:
        if a.compare:
            return compare(a.compare[0], a.compare[1], a.fail_if_slower)
        if not a.files or not a.out:
            ap.error("give RESULTS.json... and -o DIR (or --compare A B)")
        print(report(a.files, a.out))
        return 0
    except results.ResultsError as e:
        print(f"velobench: {e}", file=sys.stderr)
        return 2
    except OSError as e:  # the report's folder or a file in it cannot be written
        print(f"velobench: {e.filename or a.out}: {e.strerror or e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
