#!/usr/bin/python3
"""analysis/instructions.py on hand-made callgrind profiles: instructions per event and hit by
stage (from the calls of Reconstruction::run, not the caller's count), the exponent between two
occupancies, instantiations in one row, what the reconstruction does not reach left out, the
seeding inlined, and bad input (also scripts/instructions-per-hit's arguments)."""
import json
import os
import subprocess
import sys
import tempfile

src = sys.argv[1]
tool = os.path.join(src, "analysis", "instructions.py")
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402


def run(*args):
    return subprocess.run([sys.executable, tool, *args], capture_output=True, text=True)


def profile(scale, seeding_symbol=True):
    """Reconstruction::run called 1 + 3 times; per event: preparation 200, findTracks 500 of
    which seeding 300, fit 100, its own 100 (all times `scale`); a setup function outside it."""
    s = scale
    seed = (f"cfn=(5) void velobench::backend_avx2::seedTriplets<3, false, true>(velobench::PlaneHits&, int)\n"
            f"calls=20 12\n0 {1200 * s}\n") if seeding_symbol else ""
    seed_fn = f"fn=(5)\n0 {1200 * s}\n" if seeding_symbol else ""
    find_self = 800 * s if seeding_symbol else 2000 * s
    return f"""# callgrind format
version: 1
creator: hand-made
positions: line
events: Ir
summary: 1

ob=(1) /bin/velobench
fl=(1) harness/Main.cpp
fn=(1) main
0 10
cfn=(2) velobench::Reconstruction::run(velobench::Event const&, velobench::StageTicks*)
calls=1 5
0 {1000 * s}
cfn=(2)
calls=3 6
0 {3000 * s}
cfn=(7) velobench::overlayEvents(std::vector<velobench::Event> const&, int)
calls=1 7
0 99999
fl=(2) reco/Pipeline.cpp
fn=(2)
+3 {300 * s}
* {100 * s}
cfn=(3) velobench::clusterEvent(velobench::RawBanks const&)
calls=3 40
0 {600 * s}
cfn=(3)
calls=1 40
0 {200 * s}
cfn=(4) velobench::backend_avx2::findTracks(int, velobench::EventHits const&)
calls=4 41
0 {2000 * s}
cfn=(6) velobench::backend_avx2::fitTracks(velobench::EventHits const&) const
calls=4 42
0 {400 * s}
fn=(3)
0 {800 * s}
fn=(4)
0 {find_self}
{seed}{seed_fn}fn=(6)
0 {400 * s}
fn=(7)
0 99999
"""


def results(hits):
    return {"schema": "velobench-results", "schema_version": 1, "cells": [{"occupancy": {"hits_per_event": hits, "pileup_mix": 1}}], "input": {"file": "x.vpev"}}


def row(out, name):
    for line in out.splitlines():
        if line.startswith(name + " ") or line == name:
            return line.split()
    return None


with tempfile.TemporaryDirectory() as d:
    def write(name, text):
        p = os.path.join(d, name)
        open(p, "w").write(text)
        return p

    p1, r1 = write("a.callgrind", profile(1)), write("a.json", json.dumps(results(10.0)))
    # Four times the hits, eight times the instructions per event: an exponent of 1.5.
    p2, r2 = write("b.callgrind", profile(8)), write("b.json", json.dumps(results(40.0)))
    r = run(f"{p1}:{r1}", f"{p2}:{r2}")
    check("exits 0", r.returncode == 0)
    check("counts the calls of Reconstruction::run (4), not the caller's lines", "4 events reconstructed" in r.stdout)
    # Per event and hit at 10 hits: total (100 + 800 + 2000 + 400) / 4 / 10.
    expected = {"preparation": "20.0", "seeding": "30.0", "extending": "20.0", "tracking": "50.0", "merging": "10.0", "fit": "10.0", "total": "90.0"}
    for stage, value in expected.items():
        cols = row(r.stdout, stage)
        check(f"{stage} {value} per hit at 10 hits, twice that at 40, exponent 1.50",
              cols is not None and cols[1] == value and abs(float(cols[2]) - 2 * float(value)) < 1e-6 and cols[3] == "1.50")
    check("instantiations share a row (seedTriplets<>)", row(r.stdout, "velobench::backend_avx2::seedTriplets<>") is not None)
    check("a function the reconstruction does not reach is left out", "overlayEvents" not in r.stdout)
    check("main is not listed either", row(r.stdout, "main") is None)

    # A second event (as with --cache-sim=yes): its own table, from its own column; a missing one
    # named. Bcm is a tenth of Ir on every line here, absent (0) where a line stops short.
    two = profile(1).replace("events: Ir", "events: Ir Bcm")
    two = "\n".join(l + f" {int(l.split()[1]) // 10}" if l[:1] in "0+*" and len(l.split()) == 2 and l.split()[1].isdigit() else l for l in two.splitlines())
    p4 = write("d.callgrind", two)
    r = run(f"{p4}:{r1}", "--events", "Ir,Bcm")
    tables = r.stdout.split("per event and hit at hits/event")
    check("--events Ir,Bcm: two tables, Bcm a tenth of Ir", r.returncode == 0 and len(tables) == 3 and row(tables[2], "total") is not None
          and row(tables[2], "total")[1] == "9.000" and row(tables[1], "total")[1] == "90.0")
    # Two positions per cost line (--dump-instr=yes): the cost is the third field.
    both = profile(1).replace("positions: line", "positions: instr line")
    both = "\n".join("0x10 " + l if l[:1] in "0+*" and len(l.split()) == 2 else l for l in both.splitlines())
    r = run(f"{write('i.callgrind', both)}:{r1}")
    check("positions 'instr line': the same per-hit costs", r.returncode == 0 and row(r.stdout, "total") is not None and row(r.stdout, "total")[1] == "90.0")
    r = run(f"{p1}:{r1}", "--events", "D1mr")
    check("an event the profile lacks: exit 2, one line naming it", r.returncode == 2 and "no D1mr event" in r.stderr and len(r.stderr.strip().splitlines()) == 1)

    p3 = write("c.callgrind", profile(1, seeding_symbol=False))
    r = run(f"{p3}:{r1}")
    cols = row(r.stdout, "seeding")
    check("seeding inlined: '-' for it and for extending, tracking still given",
          r.returncode == 0 and cols is not None and cols[1] == "-" and row(r.stdout, "extending")[1] == "-" and row(r.stdout, "tracking")[1] == "50.0")

    bad = [
        ("a missing profile", [f"{os.path.join(d, 'none')}:{r1}"], "cannot read"),
        ("not a callgrind file", [f"{r1}:{r1}"], "not a callgrind profile"),
        ("no PROFILE:RESULTS", [p1], "give PROFILE:RESULTS"),
        ("a results file without occupancy", [f"{p1}:{write('e.json', json.dumps({'schema': 'velobench-results', 'schema_version': 1, 'cells': [{}]}))}"], "not a velobench run results file"),
        ("a profile that never calls Reconstruction::run", [f"{write('n.callgrind', '# callgrind format' + chr(10) + 'events: Ir' + chr(10) + 'fn=(1) main' + chr(10) + '0 5' + chr(10))}:{r1}"], "never called"),
        ("a name used before it is defined", [f"{write('u.callgrind', '# callgrind format' + chr(10) + 'events: Ir' + chr(10) + 'fn=(9)' + chr(10) + '0 5' + chr(10))}:{r1}"], "used before it is defined"),
    ]
    for name, args, words in bad:
        r = run(*args)
        check(f"{name}: exit 2, one line naming the problem", r.returncode == 2 and words in r.stderr and len(r.stderr.strip().splitlines()) == 1 and "Traceback" not in r.stderr)

# The driver refuses bad arguments before it looks for valgrind (which CI does not install).
script = os.path.join(src, "scripts", "instructions-per-hit")
for name, args, words in [("an unknown option", ["--bogus"], "unknown option --bogus"),
                          ("overlays that are not a list", ["--pileup-mix", "1,x"], "not a comma-separated list"),
                          ("a sample that is not there", ["/nonexistent.vpev"], "/nonexistent.vpev: no such file"),
                          ("an option without its value", ["--backend"], "--backend needs a value")]:
    r = subprocess.run(["bash", script, *args], capture_output=True, text=True)
    check(f"scripts/instructions-per-hit, {name}: exit 2, one line", r.returncode == 2 and words in r.stderr and len(r.stderr.strip().splitlines()) == 1)

finish()
