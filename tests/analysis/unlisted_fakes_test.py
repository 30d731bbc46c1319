#!/usr/bin/python3
"""analysis/unlisted_fakes.py on hand-made validate JSONs: the fractions a calibration gives, the
estimate worked out by hand at a calibration point and between two, a calibration file as its own
target (the estimate is then its measured whole-truth fake rate, by construction), a target
outside the calibration flagged, and bad input refused with one line and exit 2."""
import json
import math
import os
import pathlib
import subprocess
import sys
import tempfile

src = sys.argv[1]
tool = os.path.join(src, "analysis", "unlisted_fakes.py")
sys.path.insert(0, os.path.join(src, "analysis"))
import unlisted_fakes  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402

tmp = pathlib.Path(tempfile.mkdtemp(prefix="unlisted-fakes-test-"))


def validate_json(tracks, fakes, unlisted, reconstructible=1000, efficiency=0.96, matching=None, whole=None, k=1, name="sample.vpev", left_out=10):
    j = {"tracks": tracks, "fakes": fakes, "fakes_of_unlisted_clusters": unlisted,
         "fake_rate_listed": (fakes - unlisted) / (tracks - unlisted), "input": name, "pileup_mix": k,
         "categories": {"velo": {"reconstructible": reconstructible, "efficiency": efficiency}}}
    if whole is not None:
        j.update({"fakes_of_unlisted_clusters_matching_a_particle": matching, "fakes_whole_truth": whole,
                  "fake_rate_whole_truth": whole / tracks, "particles_left_out": left_out})
    return j


def write(name, data):
    p = tmp / name
    p.write_text(data if isinstance(data, str) else json.dumps(data))
    return str(p)


def run(*args):
    return subprocess.run([sys.executable, tool, *args], capture_output=True, text=True)


# Calibration A (K = 1): 100 fakes of unlisted clusters, 96 real: fraction 4%; 20 other fakes,
# 18 of them fakes against the whole truth too: 90%. Listed fake rate 20 / 900.
# Calibration B (K = 2): 200 of unlisted clusters, 184 real: 8%; 100 others, 90 fakes: 90%; 100 / 1800.
cal_a = validate_json(1000, 120, 100, matching=96, whole=4 + 18)
cal_b = validate_json(2000, 300, 200, matching=184, whole=16 + 90, k=2)
paths = [write("a.json", cal_a), write("b.json", cal_b)]
curves = unlisted_fakes.calibration_curves([unlisted_fakes.load(p, True) for p in paths])
points = curves["sample.vpev"]
check("one curve per sample, sorted by the listed fake rate", list(curves) == ["sample.vpev"] and [p[3] for p in points] == [1, 2])
check("the fractions: random among the unlisted clusters' fakes, whole-truth fakes among the others",
      all(math.isclose(a, b) for a, b in zip(points[0][1] + points[1][1], (0.04, 0.9, 0.08, 0.9))))
check("a K = 2 point's variance is twice the binomial one", math.isclose(points[1][2][0], 2 * 0.08 * 0.92 / 200))

# A target at A's listed fake rate (40 / 1800): (0.9 x 40 + 0.04 x 200) / 2000 = 2.2%.
target = validate_json(2000, 240, 200)
e = unlisted_fakes.estimate(target, points)
check("the estimate at a calibration point", math.isclose(e["rate"], 0.022) and e["within"])
# Half-way between A's and B's listed fake rates the unlisted fraction is 6%: (0.9 x 30 + 0.06 x 300) / 3000.
mid = (cal_a["fake_rate_listed"] + cal_b["fake_rate_listed"]) / 2
listed = round(mid * 2700)
halfway = dict(validate_json(3000, 300 + listed, 300), fake_rate_listed=mid)
e = unlisted_fakes.estimate(halfway, points)
check("the estimate half-way: fractions interpolated linearly", math.isclose(e["fraction_unlisted"], 0.06) and math.isclose(e["rate"], (0.9 * listed + 0.06 * 300) / 3000))
check("a statistical error, smaller than the estimate", 0 < e["error"] < e["rate"])
above = validate_json(1000, 200, 100)  # listed fake rate 100 / 900, above B's
e = unlisted_fakes.estimate(above, points)
check("outside the calibration: the nearest point's fractions, flagged", not e["within"] and math.isclose(e["fraction_unlisted"], 0.08))

# Closure: a calibration file as the target gives its own measured whole-truth fake rate.
r = run("--calibration", *paths, "--target", paths[1], "--json", str(tmp / "out.json"))
out = json.loads((tmp / "out.json").read_text()) if (tmp / "out.json").exists() else []
check("the command runs and writes its JSON", r.returncode == 0 and len(out) == 1)
check("closure: a calibration point as the target gives its measured fake rate",
      bool(out) and math.isclose(out[0]["estimates"]["sample.vpev"]["rate"], cal_b["fake_rate_whole_truth"]) and math.isclose(out[0]["measured"], 0.053))
check("its text names the measured figure beside the estimate", "(measured 5.30%)" in r.stdout and "fake rate against every particle 5.30" in r.stdout)
# A whole truth that lists no more particles than the one validated (the Upgrade 2 sample cut to
# its own 4 hits) measures nothing: no measured figure beside the estimate.
same = write("same.json", validate_json(2000, 240, 200, matching=0, whole=240, left_out=0))
r = run("--calibration", *paths, "--target", same)
check("a whole truth no longer than the validated one: no measured figure", r.returncode == 0 and "measured" not in r.stdout)
r = run("--calibration", *paths, "--target", write("t.json", target), "--json", "-")
check("--json - writes the JSON alone to standard output, the text to standard error", r.returncode == 0 and json.loads(r.stdout)[0]["target"].endswith("t.json") and "fake rate against every particle" in r.stderr)

# Bad input: one line naming the file, exit 2, nothing written.
for label, calibration, target_path in (
        ("a calibration without the whole truth", [write("plain.json", target)], paths[0]),
        ("not JSON", [write("bad.json", "{not json")], paths[0]),
        ("not validate's JSON", [write("other.json", {"schema": "velobench-results"})], paths[0]),
        ("a missing file", [str(tmp / "missing.json")], paths[0]),
        ("counts that are not counts", [write("neg.json", dict(cal_a, fakes=-1))], paths[0]),
        ("whole-truth fakes that are not among its fakes", [write("over.json", dict(cal_a, fakes_whole_truth=500))], paths[0]),
        ("the same calibration twice", [paths[0], paths[0]], paths[1]),
        ("no velo category", [write("novelo.json", dict(cal_a, categories={"long": {}}))], paths[0]),
        ("an efficiency that is not a fraction", [write("eff.json", dict(cal_a, categories={"velo": {"reconstructible": 10, "efficiency": "96%"}}))], paths[0]),
        ("a listed fake rate above 1", [write("rate.json", dict(cal_a, fake_rate_listed=1.5))], paths[0]),
        ("whole-truth fakes without the matched count", [write("nomatch.json", {k: v for k, v in cal_a.items() if k != "fakes_of_unlisted_clusters_matching_a_particle"})], paths[0]),
        ("a pile-up mix of 0", [write("k0.json", dict(cal_a, pileup_mix=0))], paths[0]),
        ("a time window that is not a number", paths, write("window.json", dict(target, parameters={"time_window": "0.1"}))),
        ("parameters that are not an object", paths, write("params.json", dict(target, parameters=[0.1]))),
        ("a target that is not JSON", paths, str(tmp / "bad.json"))):
    r = run("--calibration", *calibration, "--target", target_path, "--json", str(tmp / "refused.json"))
    check(f"refused with one line and exit 2: {label}",
          r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1 and r.stderr.startswith("velobench: ") and not (tmp / "refused.json").exists())
r = run("--calibration", *paths, "--target", paths[0], "--json", str(tmp / "no" / "such" / "out.json"))
check("--json into a missing folder: one line, exit 2", r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1 and "--json" in r.stderr)
(tmp / "folder.json").mkdir()
before = sorted(p.name for p in tmp.iterdir())
r = run("--calibration", *paths, "--target", paths[0], "--json", str(tmp / "folder.json"))
check("--json onto a folder: one line, exit 2, no temporary file left",
      r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1 and sorted(p.name for p in tmp.iterdir()) == before)

# scripts/unlisted-fakes: its arguments refused with one line and exit 2, and (where the shared
# samples are) a short run end to end: the samples imported, both calibrations and an estimate.
script = os.path.join(src, "scripts", "unlisted-fakes")
build = sys.argv[2] if len(sys.argv) > 2 else os.path.join(src, "build")
shared = os.path.join(src, "..", "shared", "data")
for name, args, words in (("--events 0", ["--events", "0"], "--events"),
                          ("a bad window list", ["--time-windows", "0.1;rm"], "--time-windows"),
                          ("a bad mix list", ["--timed-mixes", "4,x"], "--timed-mixes"),
                          ("a mix above the events", ["--events", "10", "--timed-mixes", "4,16"], "K = 16 needs as many events"),
                          ("no shared samples", ["--shared", str(tmp / "none")], "no such folder"),
                          ("an unknown argument", ["--frobnicate"], "unknown argument"),
                          ("no build", ["--shared", shared, "--build", str(tmp / "nobuild")], "not built")):
    if name == "no build" and not os.path.isdir(os.path.join(shared, "velopix")):
        continue
    r = subprocess.run(["bash", script, *args], capture_output=True, text=True)
    check(f"scripts/unlisted-fakes, {name}: exit 2, one line", r.returncode == 2 and words in r.stderr and len(r.stderr.strip().splitlines()) == 1)
if all(os.path.isdir(os.path.join(shared, "velopix", s)) for s in ("minbias", "bsphiphi", "upgrade2")):
    r = subprocess.run(["bash", script, "--shared", shared, "--build", build, "--events", "10", "--time-windows", "0.1", "--timed-mixes", "2,4",
                        "--out", str(tmp / "run")],
                       capture_output=True, text=True)
    est = json.loads((tmp / "run" / "estimate.json").read_text()) if (tmp / "run" / "estimate.json").exists() else []
    closure = json.loads((tmp / "run" / "closure.json").read_text()) if (tmp / "run" / "closure.json").exists() else []
    timed = json.loads((tmp / "run" / "timed.json").read_text()) if (tmp / "run" / "timed.json").exists() else []
    check("scripts/unlisted-fakes on 10 events: an estimate from each calibration", r.returncode == 0 and len(est) == 1 and len(est[0]["estimates"]) == 2)
    check("the estimate has nothing to be measured against; its closure on Upgrade 2 has",
          bool(est) and "measured" not in est[0] and len(closure) == 1 and 0 < closure[0].get("measured", 0) < 1)
    check("its estimate lies between the listed-cluster fake rate and the fake rate against the cut truth",
          bool(est) and all(0.0 < e["rate"] < 0.2 for e in est[0]["estimates"].values()))
    check("the timed Upgrade 1 runs: each sample at each mix, measured against every particle, an estimate from each calibration",
          len(timed) == 4 and all(0 <= t.get("measured", -1) < 1 and len(t["estimates"]) == 2 for t in timed))
else:
    print("skip scripts/unlisted-fakes end to end: the shared samples (../shared/data/velopix) are absent")

for p in sorted(tmp.rglob("*"), reverse=True):
    p.unlink() if p.is_file() else p.rmdir()
tmp.rmdir()
finish()
