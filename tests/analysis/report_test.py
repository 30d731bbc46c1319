#!/usr/bin/python3
"""analysis/report.py on a committed results file (tests/analysis/data/small-matrix.json: a real
matrix of this project's development VM, 4 backends x threads 1,2 x N 1,3, 2 rounds, with two
kernels): every section whose data the file holds is there with its figure (PNG and SVG), the
sections it cannot fill say what run would; two files give the comparison; --compare and
--fail-if-slower; another schema version is refused with one line."""
import json
import os
import re
import subprocess
import sys
import tempfile

src = sys.argv[1]
tool = os.path.join(src, "analysis", "report.py")
golden = os.path.join(src, "tests", "analysis", "data", "small-matrix.json")
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402


def run(*args):
    return subprocess.run([sys.executable, tool, *args], capture_output=True, text=True)


with tempfile.TemporaryDirectory() as d:
    out = os.path.join(d, "one")
    r = run(golden, "-o", out)
    check("report exits 0", r.returncode == 0)
    page = open(os.path.join(out, "index.html")).read()
    for section in ("Machine and run", "Throughput", "Frequency-corrected Amdahl model", "Capacity at the 30 MHz readout", "Counters per event",
                    "Physics against the Monte-Carlo truth", "Flagged cells", "Comparison"):
        check(f"section: {section}", f"<h2>{section}" in page)
    for fig in ("threads", "candidates", "frequencies", "stages", "kernels", "amdahl", "efficiency_vs_n", "efficiency_vs_eta_docaz"):
        check(f"figure {fig}: PNG, SVG and embedded", os.path.getsize(os.path.join(out, fig + ".png")) > 1000 and
              os.path.exists(os.path.join(out, fig + ".svg")) and f"alt='{fig}'" in page)
    check("self-contained: images are data URIs, no external reference", "src='data:image/png;base64," in page and not re.search(r"(src|href)=['\"]https?:", page))
    check("one file: the comparison says what would fill it", "Give two or more results files" in page)
    check("tau from both methods printed", re.search(r"tau from the stages 0\.\d{3} \+- 0\.\d{3}; fitted 0\.\d{3}", page) is not None)
    check("counters: the unavailable ones and why", "Unavailable here" in page or "perf_event" in page)

    # A second 'machine': the same cells at half the rate.
    slow = json.load(open(golden))
    for c in slow["cells"]:
        for rep in c.get("repetitions", []):
            rep["events_per_s"] *= 0.5
        if "summary" in c:
            for k in ("median", "min", "max", "mean"):
                c["summary"][k] *= 0.5
    slow_path = os.path.join(d, "slow.json")
    json.dump(slow, open(slow_path, "w"))
    r = run(golden, slow_path, "-o", os.path.join(d, "two"))
    two = open(os.path.join(d, "two", "index.html")).read()
    check("two files: the comparison table", r.returncode == 0 and "B events/s" in two and "0.50" in two)
    r = run("--compare", golden, slow_path, "--fail-if-slower", "10")
    check("--fail-if-slower: exit 1 when B is slower beyond the spread", r.returncode == 1 and "SLOWER" in r.stdout)
    r = run("--compare", golden, golden, "--fail-if-slower", "10")
    check("--compare of a file with itself passes", r.returncode == 0 and "1.00" in r.stdout)

    check("one variant: no variants section", "Searches and time windows" not in page)

    # The same cells again as the window search at 1.2x the rate in every round: the variants
    # section gives each cell's ratio, and the backend figures and the model keep to one variant.
    sys.path.insert(0, os.path.join(src, "analysis"))
    import results as results_module
    both = json.load(open(golden))
    extra = []
    for c in both["cells"]:
        w = json.loads(json.dumps(c))
        w["id"] += "/window"
        w["config"]["search"] = "window"
        for rep in w.get("repetitions", []):
            rep["events_per_s"] *= 1.2
        if "physics" in w:  # as on the Upgrade 2 sample: no B decays listed
            w["physics"]["categories"]["from_b"] = dict.fromkeys(w["physics"]["categories"]["from_b"], 0)
        if "summary" in w:
            for k in ("median", "min", "max", "mean"):
                w["summary"][k] *= 1.2
        extra.append(w)
    both["cells"] += extra
    both_path = os.path.join(d, "variants.json")
    json.dump(both, open(both_path, "w"))
    r = run(both_path, "-o", os.path.join(d, "variants"))
    vpage = open(os.path.join(d, "variants", "index.html")).read()
    section = vpage[vpage.find("<h2>Searches and time windows"):]
    section = section[:section.find("<h2>", 4)]
    golden_data = json.load(open(golden))
    check("two variants: the section with the ratio per cell", r.returncode == 0 and "search window" in section and
          section.count("<td>1.20</td>") == len(results_module.simd_cells(golden_data)))
    rows = {re.sub("<[^>]+>", "", row.split("</td>")[0]): re.findall("<td>([^<]*)</td>", row) for row in section.split("<tr>")[1:]}
    head = re.findall("<th>([^<]*)</th>", section[section.find("Physics of each variant"):])
    at = head.index("from_b eff.") if "from_b eff." in head else None
    check("a category with nothing reconstructible: '-', not a measured 0.00",
          at is not None and rows.get("search window", [""] * 9)[at] == "-" and re.fullmatch(r"\d+\.\d\d", rows.get("search all", [""] * 9)[at]) is not None)
    check("the backend figures and the model hold the main variant (the paper's search)",
          results_module.main_variant(both) == ("all", None) and len(results_module.simd_cells(both)) == len(results_module.simd_cells(golden_data))
          and len(results_module.simd_cells(both, every_variant=True)) == 2 * len(results_module.simd_cells(golden_data)))

    old = json.load(open(golden))
    old["schema_version"] = 0
    old_path = os.path.join(d, "old.json")
    json.dump(old, open(old_path, "w"))
    r = run(old_path, "-o", os.path.join(d, "old"))
    check("an older schema version: refused, one line naming the file and both versions",
          r.returncode == 2 and "old.json" in r.stderr and "version 0" in r.stderr and len(r.stderr.strip().splitlines()) == 1)

finish()
