"""The fake rate against every particle, estimated where a sample's truth lists only some: the
Upgrade 2 sample lists the particles of at least 4 hits on 4 modules, so a track made only of
clusters of no listed particle (`fakes_of_unlisted_clusters` in `velobench validate --json`) may
be a real 3-hit particle or a random combination, and its truth cannot tell which.

A sample whose truth lists every particle can: `validate --truth-min-hits 4` cuts its truth to
the same shape and matches its fakes against the whole list as well. Run at several occupancies
(`--pileup-mix K`), it gives a calibration of two fractions: of the fakes of unlisted clusters,
those that match no particle of the whole list (random combinations), and of the other fakes
(with a listed cluster), those that match none either (a track of three hits of a left-out
particle and one of a listed one is not a fake), both against the fake rate of the tracks with a
listed cluster (`fake_rate_listed`), which measures how many random combinations the tracker
lets through at that occupancy. For a target (a validate JSON of the short-listed sample) the
fractions are interpolated at its listed fake rate, linearly between the two calibration points
around it, and

    estimated fakes = fraction_listed x other fakes + fraction_unlisted x fakes of unlisted clusters

over its tracks. The statistical error adds the binomial errors of the counts (a calibration's
K times binomial: each event is in K mixed events); the method's own error shows in the spread
between calibration samples and in a closure test, a calibration applied to a target whose whole
truth is known (its measured figure is printed beside).

    /usr/bin/python3 analysis/unlisted_fakes.py --calibration CAL.json... --target TARGET.json...
"""
import argparse
import json
import math
import pathlib
import sys

from atomic_file import write_atomically


class InputError(Exception):
    """A file this cannot use; str() names it and says why."""


def load(path, calibration):
    path = pathlib.Path(path)
    try:
        data = json.loads(path.read_text())
    except OSError as e:
        raise InputError(f"{path}: cannot be read ({e.strerror or e.__class__.__name__})") from None
    except (UnicodeDecodeError, ValueError) as e:
        raise InputError(f"{path}: not readable as JSON ({e.__class__.__name__})") from None
    need = ("tracks", "fakes", "fakes_of_unlisted_clusters", "fake_rate_listed", "categories")
    if not isinstance(data, dict) or any(k not in data for k in need):
        raise InputError(f"{path}: not the JSON of velobench validate --json (it needs {', '.join(need)})")
    if calibration and "fakes_whole_truth" not in data:
        raise InputError(f"{path}: a calibration must be validated with --truth-min-hits on a sample that lists every particle")
    if "fakes_whole_truth" in data and "fakes_of_unlisted_clusters_matching_a_particle" not in data:
        raise InputError(f"{path}: it has fakes_whole_truth without fakes_of_unlisted_clusters_matching_a_particle")
    counts = [data["tracks"], data["fakes"], data["fakes_of_unlisted_clusters"]] + (
        [data["fakes_of_unlisted_clusters_matching_a_particle"], data["fakes_whole_truth"]] if "fakes_whole_truth" in data else [])
    if not all(isinstance(c, int) and c >= 0 for c in counts) or not data["tracks"] >= data["fakes"] >= data["fakes_of_unlisted_clusters"]:
        raise InputError(f"{path}: its track and fake counts are not counts (tracks >= fakes >= fakes of unlisted clusters >= 0)")
    rate = data["fake_rate_listed"]
    if isinstance(rate, bool) or not isinstance(rate, (int, float)) or not 0 <= rate <= 1:
        raise InputError(f"{path}: its fake_rate_listed is not a fraction between 0 and 1")
    velo = data["categories"].get("velo") if isinstance(data["categories"], dict) else None
    if not isinstance(velo, dict) or not isinstance(velo.get("reconstructible"), int) or velo["reconstructible"] < 0 \
            or isinstance(velo.get("efficiency"), bool) or not isinstance(velo.get("efficiency"), (int, float)) \
            or not 0 <= velo["efficiency"] <= 1:
        raise InputError(f"{path}: its categories have no velo category with a reconstructible count and an efficiency between 0 and 1")
    k = data.get("pileup_mix", 1)
    if isinstance(k, bool) or not isinstance(k, int) or k < 1:
        raise InputError(f"{path}: its pileup_mix is not a whole number of at least 1")
    window = data.get("parameters", {}).get("time_window") if isinstance(data.get("parameters", {}), dict) else "not a dict"
    if window is not None and (isinstance(window, bool) or not isinstance(window, (int, float))):
        raise InputError(f"{path}: its parameters have a time_window that is not a number of ns")
    if calibration and data["fakes_of_unlisted_clusters"] == 0:
        raise InputError(f"{path}: no fake of unlisted clusters to calibrate on (was --truth-min-hits 0?)")
    data["path"] = str(path)
    return data


def calibration_curves(datas):
    """{input: [point]} with point = (listed fake rate, fractions, their variances, pileup_mix),
    sorted by the listed fake rate; fractions = (of the fakes of unlisted clusters, of the other
    fakes) that match no particle of the whole truth."""
    curves = {}
    for d in datas:
        u = d["fakes_of_unlisted_clusters"]
        listed = d["fakes"] - u
        random_unlisted = u - d["fakes_of_unlisted_clusters_matching_a_particle"]
        r = random_unlisted / u
        q = (d["fakes_whole_truth"] - random_unlisted) / listed if listed else 1.0
        if not (0 <= random_unlisted <= u and 0 <= d["fakes_whole_truth"] - random_unlisted <= listed):
            raise InputError(f"{d['path']}: its whole-truth fakes do not fit its fakes (each must be one of them)")
        k = d.get("pileup_mix", 1)
        # Each event is in K mixed events (events/PileupMix.h): K times the binomial variance.
        var = (k * r * (1 - r) / u, k * q * (1 - q) / listed if listed else 0.0)
        curves.setdefault(d.get("input", d["path"]), []).append((d["fake_rate_listed"], (r, q), var, k))
    for name, points in curves.items():
        points.sort()
        rates = [p[0] for p in points]
        if len(set(rates)) != len(rates):
            raise InputError(f"{name}: two calibration points at the same listed fake rate (the same file twice?)")
    return curves


def interpolate(points, x):
    """The fractions and their variances at listed fake rate x, and whether x lies within the
    calibration (outside it the nearest point's fractions are taken, not extrapolated)."""
    if x <= points[0][0]:
        return points[0][1], points[0][2], x == points[0][0]
    if x >= points[-1][0]:
        return points[-1][1], points[-1][2], x == points[-1][0]
    for a, b in zip(points, points[1:]):
        if a[0] <= x <= b[0]:
            w = (x - a[0]) / (b[0] - a[0])
            mix = tuple((1 - w) * fa + w * fb for fa, fb in zip(a[1], b[1]))
            var = tuple((1 - w) ** 2 * va + w ** 2 * vb for va, vb in zip(a[2], b[2]))
            return mix, var, True
    raise AssertionError("unreachable")


def estimate(target, points):
    """{rate, error, fraction_unlisted, fraction_listed, within} for one target against one
    calibration curve."""
    t = target["tracks"]
    u = target["fakes_of_unlisted_clusters"]
    listed = target["fakes"] - u
    (r, q), (var_r, var_q), within = interpolate(points, target["fake_rate_listed"])
    if not t:
        return {"rate": 0.0, "error": 0.0, "fraction_unlisted": r, "fraction_listed": q, "within": within}

    def binomial(n):
        p = n / t
        return p * (1 - p) / t

    rate = (q * listed + r * u) / t
    error = math.sqrt(q * q * binomial(listed) + r * r * binomial(u) + (listed / t) ** 2 * var_q + (u / t) ** 2 * var_r)
    return {"rate": rate, "error": error, "fraction_unlisted": r, "fraction_listed": q, "within": within}


def efficiency(target):
    velo = target["categories"]["velo"]
    n = velo["reconstructible"]
    e = velo["efficiency"]
    return e, math.sqrt(e * (1 - e) / n) if n else 0.0


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--calibration", nargs="+", required=True, help="validate --truth-min-hits --json files of samples listing every particle")
    ap.add_argument("--target", nargs="+", required=True, help="validate --json files of the sample whose truth lists only some")
    ap.add_argument("--json", help="write the estimates as JSON to this file")
    a = ap.parse_args(argv)
    try:
        curves = calibration_curves([load(p, True) for p in a.calibration])
        targets = [load(p, False) for p in a.target]
    except InputError as e:
        print(f"velobench: {e}", file=sys.stderr)
        return 2
    text_out = sys.stderr if a.json == "-" else sys.stdout  # standard output is the JSON's then

    def say(line):
        print(line, file=text_out)

    say("calibration: at each listed fake rate, the fractions of the fakes of unlisted clusters and of the other fakes that match no particle")
    for name, points in curves.items():
        say(f"  {name}: " + ", ".join(f"K={k} {100 * x:.2f}%: {100 * f[0]:.1f}%, {100 * f[1]:.1f}%" for x, f, _, k in points))
    out = []
    for t in targets:
        eff, eff_err = efficiency(t)
        window = t.get("parameters", {}).get("time_window") if "efficiency_vs_time" in t else None  # off without hit times
        say(f"{t['path']}" + (f" (time window {window:g} ns)" if window is not None else ""))
        say(f"  Velo efficiency {100 * eff:.2f} +- {100 * eff_err:.2f}%, fake rate {100 * t['fakes'] / max(t['tracks'], 1):.2f}%, "
            f"listed {100 * t['fake_rate_listed']:.2f}%, {t['fakes_of_unlisted_clusters']} fakes of unlisted clusters in {t['tracks']} tracks")
        row = {"target": t["path"], "time_window": window, "efficiency": eff, "efficiency_error": eff_err, "estimates": {}}
        # A whole truth that lists more particles than the one validated against measures the estimate.
        measured = t.get("fake_rate_whole_truth") if t.get("particles_left_out", 0) > 0 else None
        if measured is not None:
            row["measured"] = measured
        for name, points in curves.items():
            e = estimate(t, points)
            row["estimates"][name] = e
            shown = f" (measured {100 * measured:.2f}%)" if measured is not None else ""
            say(f"  with {name}: fractions {100 * e['fraction_unlisted']:.1f}%, {100 * e['fraction_listed']:.1f}%; fake rate against every particle "
                f"{100 * e['rate']:.2f} +- {100 * e['error']:.2f}%{shown}" + ("" if e["within"] else " [outside the calibration]"))
        out.append(row)
    if a.json:
        text = json.dumps(out, indent=1) + "\n"
        if a.json == "-":
            sys.stdout.write(text)
            return 0
        try:
            write_atomically(a.json, text)
        except OSError as e:
            print(f"velobench: --json {a.json}: cannot be written ({e.strerror or e.__class__.__name__})", file=sys.stderr)
            return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
