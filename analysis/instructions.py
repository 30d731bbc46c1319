"""Instructions per hit against occupancy: from callgrind profiles of `velobench run` (valgrind
--tool=callgrind), each stage's and each reconstruction function's instructions per reconstructed
event and hit, and their exponent against the hits per event, as analysis/occupancy.py gives it
for time. Instruction counts are exact and the same on a busy machine or a virtual one without
hardware counters; how time grows beyond them is the cost of each instruction (cache misses,
mispredicted branches), which this cannot see.

    /usr/bin/python3 analysis/instructions.py PROFILE:RESULTS ...   (in occupancy order)

PROFILE is a callgrind.out file of one `velobench run ... --json RESULTS` (scripts/instructions-
per-hit makes them). Every event must have weighed the same: with --events a multiple of the
input's events (the warm-up pass and the tracks' check run each once), the mean hits per call of
Reconstruction::run is the input's hits per event. Stages: preparation (clusterEvent,
hitsFromTruth, computePhi), seeding (seedTriplets), extending (the rest of findTracks: plane loads
and the extension; '-' with the seeding where the compiler inlined the seeding, and tracking their
sum), fit (fitTracks) and merging (the rest of Reconstruction::run: the merging stage and its
bookkeeping). Template instantiations share a row (f<>). Functions are those Reconstruction::run
reaches, with every call counted (some are called from elsewhere too).

--events picks other callgrind events: with valgrind's cache and branch simulation
(scripts/instructions-per-hit --simulate) D1mr (first-level data read misses), DLmr (last-level
ones), Bcm (mispredicted conditional branches) and the others callgrind names. They are those of
callgrind's model of a cache and a predictor, not this machine's: a hint where the time per
instruction goes, not a measurement of it.
"""
import argparse
import re
import sys

import results
from occupancy import exponent

RUN = "velobench::Reconstruction::run"
STAGES = ("preparation", "seeding", "extending", "tracking", "merging", "fit", "total")


class ProfileError(Exception):
    pass


def short_name(name):
    """The name without its parameters and return type: 'void ns::f<3, true>(int) const' -> 'ns::f<3, true>'."""
    name = name.replace("(anonymous namespace)", "{anonymous}")
    depth, cut = 0, len(name)
    for i, ch in enumerate(name):
        if ch == "<":
            depth += 1
        elif ch == ">":
            depth -= 1
        elif ch == "(" and depth == 0 and not name.startswith("operator()", max(0, i - 8)):
            cut = i
            break
    head = name[:cut]
    # A return type is separated by a space outside template brackets.
    depth, start = 0, 0
    for i, ch in enumerate(head):
        if ch == "<":
            depth += 1
        elif ch == ">":
            depth -= 1
        elif ch == " " and depth == 0:
            start = i + 1
    return head[start:].replace("{anonymous}", "(anonymous namespace)")


def grouped_name(name):
    """The short name with template arguments left out, so that instantiations (a backend's timed
    and untimed tracking, say) make one row: 'ns::f<3, true>' -> 'ns::f<>'."""
    out, depth = [], 0
    for ch in short_name(name):
        if ch == "<":
            if depth == 0:
                out.append("<>")
            depth += 1
        elif ch == ">":
            depth -= 1
        elif depth == 0:
            out.append(ch)
    return "".join(out)


def parse(path):
    """{"path", "events": [name], "self": {fn: [cost per event]}, "calls": {(caller, callee): (count,
    [inclusive cost per event])}} of a callgrind file (the format of valgrind's docs, 'Callgrind
    Format Specification': compressed names, any number of positions and events)."""
    names = {}
    selfcost, calls = {}, {}
    try:
        lines = open(path, encoding="utf-8", errors="replace").read().splitlines()
    except OSError as e:
        raise ProfileError(f"{path}: cannot read ({e.strerror})")
    if not lines or not lines[0].startswith("# callgrind format") and not any(l.startswith("events:") for l in lines[:40]):
        raise ProfileError(f"{path}: not a callgrind profile (no '# callgrind format' header)")
    events = None
    positions = 1  # 'positions: line' unless the file says otherwise ('instr line' with --dump-instr=yes)
    fn = callee = None
    pending = None  # the call count of a 'calls=' line, whose cost is on the next line

    def named(spec):
        m = re.match(r"\((\d+)\)(?:\s+(.*))?$", spec)
        if not m:
            return spec
        if m.group(2):
            names[m.group(1)] = m.group(2)
        if m.group(1) not in names:
            raise ProfileError(f"{path}: name ({m.group(1)}) used before it is defined")
        return names[m.group(1)]

    def costs(line, number, what):
        """The events' costs of a cost line, after its positions (0 for those it leaves out)."""
        if events is None:
            raise ProfileError(f"{path}: costs before the 'events:' line")
        fields = line.split()[positions:positions + len(events)]
        try:
            return [int(f) for f in fields] + [0] * (len(events) - len(fields))
        except ValueError:
            raise ProfileError(f"{path}:{number}: {what} is not a number: {line[:60]}")

    for number, line in enumerate(lines, 1):
        if not line or line[0] == "#":
            continue
        if line.startswith("positions:"):
            positions = max(1, len(line.split()) - 1)
            continue
        if line.startswith("events:"):
            events = line.split()[1:]
            continue
        if pending is not None:
            cost = costs(line, number, "a call's cost")
            count, total = calls.get((fn, callee), (0, [0] * len(events)))
            calls[(fn, callee)] = (count + pending, [a + b for a, b in zip(total, cost)])
            pending = None
            continue
        if line.startswith("fn="):
            fn = grouped_name(named(line[3:]))
        elif line.startswith("cfn="):
            callee = grouped_name(named(line[4:]))
        elif line.startswith("calls="):
            try:
                pending = int(line[6:].split()[0])
            except (ValueError, IndexError):
                raise ProfileError(f"{path}:{number}: 'calls=' without a count")
            if fn is None or callee is None:
                raise ProfileError(f"{path}:{number}: a call outside a function")
        elif line[0] in "0123456789+-*" and fn is not None:
            cost = costs(line, number, "a cost")
            selfcost[fn] = [a + b for a, b in zip(selfcost.get(fn, [0] * len(events)), cost)]
        # Other lines (ob=, fl=, fi=, fe=, cob=, cfi=, summary:, totals:, ...) name no cost.
    if events is None:
        raise ProfileError(f"{path}: not a callgrind profile (no 'events:' line)")
    return {"path": path, "events": events, "self": selfcost, "calls": calls}


def inclusive(profile, event):
    """{fn: inclusive cost of the event}: its own cost and that of the calls it makes to other
    functions (a call to itself, or to another function of the same short name, is already in its
    own)."""
    if event not in profile["events"]:
        raise ProfileError(f"{profile['path']}: no {event} event (events: {' '.join(profile['events'])}; the cache and branch events need --simulate)")
    k = profile["events"].index(event)
    out = {fn: cost[k] for fn, cost in profile["self"].items()}
    for (caller, callee), (_, cost) in profile["calls"].items():
        if caller != callee:
            out[caller] = out.get(caller, 0) + cost[k]
    return out


def reached_from(profile, root):
    seen, todo = {root}, [root]
    edges = {}
    for caller, callee in profile["calls"]:
        edges.setdefault(caller, set()).add(callee)
    while todo:
        for callee in edges.get(todo.pop(), ()):
            if callee not in seen:
                seen.add(callee)
                todo.append(callee)
    return seen


def run_calls(profile):
    return sum(count for (_, callee), (count, _) in profile["calls"].items() if callee == RUN)


def stage_costs(incl):
    def total(pattern):
        return sum(v for k, v in incl.items() if re.fullmatch(pattern, k))

    prep = total(r"velobench::clusterEvent|velobench::hitsFromTruth|velobench::backend_\w+::computePhi")
    find = total(r"velobench::backend_\w+::findTracks")
    seeding = total(r"velobench::backend_\w+::seedTriplets<>")
    fit = total(r"velobench::backend_\w+::fitTracks")
    run = incl.get(RUN, 0)
    # Where the compiler inlined the seeding into the traversal (the timed one, say), the two
    # stages are not told apart: None, and their sum as tracking.
    split = seeding > 0 or find == 0
    return {"preparation": prep, "seeding": seeding if split else None, "extending": find - seeding if split else None,
            "tracking": find, "merging": run - prep - find - fit, "fit": fit, "total": run}


def occupancy_of(results_path):
    """(hits per event, pileup mix, sample) of a velobench run results file."""
    try:
        data = results.load(results_path)
        occ = data["cells"][0]["occupancy"]
        hits = float(occ["hits_per_event"])
        mix = occ.get("pileup_mix", 1)
        sample = data.get("input", {}).get("file", "?")
    except results.ResultsError as e:
        raise ProfileError(str(e))
    except (ValueError, KeyError, IndexError, TypeError) as e:
        raise ProfileError(f"{results_path}: not a velobench run results file with occupancy ({e.__class__.__name__}: {e})")
    if not hits > 0:
        raise ProfileError(f"{results_path}: no hits per event")
    return hits, mix, sample


def point(profile, occupancy, event="Ir"):
    hits, mix, sample = occupancy
    calls = run_calls(profile)
    if calls == 0:
        raise ProfileError(f"{profile['path']}: {RUN} is never called (not a profile of velobench run?)")
    incl = inclusive(profile, event)
    reached = reached_from(profile, RUN)
    per_hit = lambda cost: cost / calls / hits
    return {"hits_per_event": hits, "pileup_mix": mix, "sample": sample, "events": calls,
            "stages": {s: None if v is None else per_hit(v) for s, v in stage_costs(incl).items()},
            "functions": {f: per_hit(v) for f, v in incl.items() if f in reached and f.startswith("velobench::") and f != RUN}}


def table(points, top, event="Ir"):
    lines = []
    head = "".join(f"{p['hits_per_event']:>10.0f}" for p in points)
    lines.append(f"{event + ' per event and hit at hits/event':44s}{head}   exponent")
    xs = [p["hits_per_event"] for p in points]

    def row(name, values):
        known = all(v is not None and v > 0 for v in values)
        slope = exponent(xs, [v * x for v, x in zip(values, xs)])[0] if len(points) > 1 and known else None
        cells = "".join(f"{'-':>10s}" if v is None else f"{v:10.1f}" if v >= 10 else f"{v:10.3f}" for v in values)
        return f"{name[:44]:44s}" + cells + (f"   {slope:.2f}" if slope is not None else "")

    for s in STAGES:
        lines.append(row(s, [p["stages"][s] for p in points]))
    lines.append("")
    names = set().union(*(p["functions"] for p in points))
    ranked = sorted(names, key=lambda f: -points[-1]["functions"].get(f, 0.0))[:top]
    for f in ranked:
        lines.append(row(f, [p["functions"].get(f, 0.0) for p in points]))
    return "\n".join(lines)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("points", nargs="+", metavar="PROFILE:RESULTS", help="a callgrind profile of velobench run and its results file")
    ap.add_argument("--top", type=int, default=30, help="functions listed, the most per hit at the last point first (default 30)")
    ap.add_argument("--events", default="Ir",
                    help="callgrind events, comma-separated (default Ir; with --cache-sim=yes --branch-sim=yes also D1mr, DLmr, Bcm, ...)")
    a = ap.parse_args(argv)
    tables = []
    try:
        inputs = []  # each profile and results file read once, for every event
        for spec in a.points:
            if ":" not in spec:
                raise ProfileError(f"{spec}: give PROFILE:RESULTS")
            prof, res = spec.rsplit(":", 1)
            inputs.append((parse(prof), occupancy_of(res)))
        for event in a.events.split(","):
            tables.append((event, [point(profile, occ, event) for profile, occ in inputs]))
    except ProfileError as e:
        print(f"velobench: {e}", file=sys.stderr)
        return 2
    for p in tables[0][1]:
        print(f"K={p['pileup_mix']} {p['sample']}: {p['hits_per_event']:.0f} hits/event, {p['events']} events reconstructed")
    for event, pts in tables:
        print()
        print(table(pts, a.top, event))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
