#!/usr/bin/python3
"""Bad input, from the command line: each case damages one input the way a user or a detector
might, runs velobench on it and checks what the issue of robustness asks of every refusal: exit 2,
one line on standard error that starts with "velobench: ", names the file or option, and says the
reason (the fragment each case expects, written from what the fault is, not copied from the
output); nothing left behind in the output folder. Cases that are read on purpose (a note, exit 0)
say so.

The README's bad-input table is this list, with the message each case printed:
    bad_input_test.py VELOBENCH SOURCE_DIR             run the cases, compare the README's table
    bad_input_test.py VELOBENCH SOURCE_DIR --update    run them and rewrite the README's table
"""
import json
import os
import pathlib
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

BEGIN, END = "<!-- bad-input:begin -->", "<!-- bad-input:end -->"


class Cases:
    def __init__(self, vb, src, tmp):
        self.vb, self.src, self.tmp = vb, pathlib.Path(src), pathlib.Path(tmp)
        self.rows, self.failures = [], []
        self.out = self.tmp / "out"
        self.out.mkdir()

    def file(self, name, data):
        path = self.tmp / name
        path.write_bytes(data)
        return str(path)

    def case(self, what, args, expect_exit, fragment, names, env=None, writes=None):
        """Runs velobench ARGS; `names` must appear in the message (the file or the option).
        `writes`: the output a case that is read on purpose leaves (removed after the check)."""
        before = set(os.listdir(self.out)) | set(os.listdir(self.tmp))
        run_env = dict(os.environ)
        run_env.update(env or {})
        p = subprocess.run([self.vb] + args, capture_output=True, text=True, env=run_env, timeout=300)
        lines = [l for l in p.stderr.splitlines() if l.strip()]
        problems = []
        if p.returncode != expect_exit:
            problems.append(f"exit {p.returncode}, expected {expect_exit}")
        message = next((l for l in lines if fragment in l), None)
        if expect_exit == 2:
            if len(lines) != 1:
                problems.append(f"{len(lines)} lines on stderr, expected one")
            elif not lines[0].startswith("velobench: "):
                problems.append("the line does not start with 'velobench: '")
        if message is None:
            problems.append(f"no line says {fragment!r}")
        elif names not in message:
            problems.append(f"the line does not name {names!r}")
        left = (set(os.listdir(self.out)) | set(os.listdir(self.tmp))) - before
        if writes:
            if writes not in left:
                problems.append(f"{writes} was not written")
            left.discard(writes)
            (self.out / writes).unlink(missing_ok=True)
        if left:
            problems.append(f"left behind: {sorted(left)}")
        if problems:
            self.failures.append(f"{what}: " + "; ".join(problems) + f"\n    stderr: {p.stderr.strip()}")
            print(f"FAIL  {what}: {'; '.join(problems)}")
        else:
            print(f"ok    {what}")
        shown = (message or "").replace(str(self.out) + "/", "").replace(str(self.tmp) + "/", "").replace(str(self.src) + "/", "")
        # What differs from machine to machine or run to run, so that the table is the same on all.
        shown = re.sub(r"\.tmp\.[0-9]+", ".tmp.PID", shown)
        shown = re.sub(r"; the machine \(this machine\) has .*", "; the machine (this machine) has ... (its packages, NUMA nodes, dies, L3 domains, cores, hardware threads)", shown)
        behaviour = f"exit {p.returncode}" + ("" if expect_exit == 2 else " (read, with a note)")
        self.rows.append(f"| {what} | {behaviour} | `{shown.replace('|', '/')}` |")


def mdf_events(data):
    pos = 0
    while pos + 20 <= len(data):
        size = struct.unpack_from("<I", data, pos)[0]
        yield pos, size
        pos += size


def run(vb, src, tmp):
    c = Cases(vb, src, tmp)
    data = pathlib.Path(src) / "data"
    out = str(c.out / "out.vpev")
    mdf = (data / "minbias_2018_10events.mdf").read_bytes()
    (p0, s0), (p1, s1) = list(mdf_events(mdf))[:2]
    imp = lambda fmt, path: ["import", "--format", fmt, "-o", out, path]

    # MDF
    c.case("MDF cut short", imp("mdf", c.file("cut.mdf", mdf[:1000])), 2, "runs past the end of the file", "cut.mdf")
    flipped = bytearray(mdf[:s0 + s1])
    flipped[p1 + 5000] ^= 0x04
    c.case("MDF with one flipped bit", imp("mdf", c.file("flip.mdf", bytes(flipped))), 2, "checksum mismatch", "flip.mdf")
    nosum = bytearray(mdf[:s0])
    struct.pack_into("<I", nosum, 12, 0)
    body = 20 + (nosum[17] & 0x0F) * 4
    nosum[body] ^= 0xFF  # the first bank's magic, unprotected without a checksum
    c.case("MDF bank with a bad magic word", imp("mdf", c.file("magic.mdf", bytes(nosum))), 2, "bad raw bank magic word", "magic.mdf")
    c.case("MDF file of 0 bytes", imp("mdf", c.file("empty.mdf", b"")), 2, "holds no MDF event", "empty.mdf")
    novp = bytearray(mdf[:s0])
    struct.pack_into("<I", novp, 12, 0)
    pos = body
    while pos + 8 <= len(novp):
        size, btype = struct.unpack_from("<HB", novp, pos + 2)
        if btype == 63:
            novp[pos + 4] = 62
        pos += (size + 3) // 4 * 4
    c.case("MDF without VELO banks", ["info", c.file("novp.mdf", bytes(novp))], 2, "has a VELO (type 63) raw bank", "novp.mdf")
    compressed = bytearray(mdf[:s0])
    compressed[16] = 1
    c.case("MDF with compressed events", imp("mdf", c.file("zip.mdf", bytes(compressed))), 2, "compressed MDF events are not supported", "zip.mdf")

    # .vpev
    vpev = (data / "minbias.vpev").read_bytes()
    c.case(".vpev cut short", ["info", c.file("cut.vpev", vpev[: len(vpev) // 2])], 2, "truncated or corrupted", "cut.vpev")
    payload = bytearray(vpev)
    payload[len(vpev) // 3] ^= 0x01
    c.case(".vpev with one flipped bit in an event", ["info", c.file("flip.vpev", bytes(payload))], 2, "checksum mismatch", "flip.vpev")
    subprocess.run([vb, "import", "--format", "mdf", "-o", str(c.tmp / "v3.vpev"), str(data / "minbias_2018_10events.mdf")],
                   check=True, capture_output=True)
    v3 = bytearray((c.tmp / "v3.vpev").read_bytes())
    (c.tmp / "v3.vpev").unlink()
    v3[12] ^= 0x01  # the sensor-offsets flag
    c.case(".vpev with a flipped header bit", ["info", c.file("header.vpev", bytes(v3))], 2, "header checksum mismatch", "header.vpev")
    c.case("not a .vpev file", ["info", c.file("text.vpev", b"hello, this is not an event file at all\n")], 2, "bad magic", "text.vpev")
    newer = bytearray(vpev)
    newer[8] = 9
    c.case(".vpev of a newer version", ["info", c.file("newer.vpev", bytes(newer))], 2, "unsupported .vpev version 9", "newer.vpev")
    (c.tmp / "folder.vpev").mkdir()
    c.case("a folder named .vpev", ["info", str(c.tmp / "folder.vpev")], 2, "is a folder, not a .vpev file", "folder.vpev")
    os.mkfifo(c.tmp / "fifo.vpev")
    c.case("a FIFO", ["info", str(c.tmp / "fifo.vpev")], 2, "is not a regular file", "fifo.vpev")
    c.case("no such file", ["run", "--input", str(c.tmp / "missing.vpev")], 2, "does not exist", "missing.vpev")

    # velopix JSON
    prefix = [0] + [1] * 52
    columns = ["key", "pid", "p", "pt", "eta", "phi", "isLong", "isDown", "hasVelo", "hasUT", "hasScifi", "fromBeautyDecay",
               "fromCharmDecay", "fromStrangeDecay", "charge", "hits"]
    row = [7, 211, 1000.0, 100.0, 3.0, 0.1, 1, 0, 1, 1, 1, 0, 0, 0, 1.0, [0]]

    def event(x=1.0, pid=211, description=columns, mc=True):
        r = list(row)
        r[1] = pid
        j = {"module_prefix_sum": prefix, "x": [x], "y": [2.0], "z": [-287.5]}
        if mc:
            j["montecarlo"] = {"description": description, "particles": [r]} if description is not None else {"particles": [r]}
        return json.dumps(j).replace('"X"', "")

    c.case("JSON cut short", imp("velopix-json", c.file("cut.json", event().encode()[:60])), 2, "malformed JSON", "cut.json")
    c.case("JSON number beyond double range", imp("velopix-json", c.file("huge.json", event().replace("[1.0]", "[1e400]").encode())), 2,
           "unreadable JSON", "huge.json")
    c.case("JSON coordinate beyond float range", imp("velopix-json", c.file("big.json", event(x=1e39).encode())), 2, "not a finite number", "big.json")
    c.case("JSON pid of -2^31", imp("velopix-json", c.file("pid.json", event(pid=-2147483648).encode())), 2, "pid", "pid.json")
    c.case("JSON without montecarlo.description", imp("velopix-json", c.file("nodesc.json", event(description=None).encode())), 2,
           "montecarlo.description is missing", "nodesc.json")
    swapped = list(columns)
    swapped[2], swapped[3] = swapped[3], swapped[2]
    c.case("JSON particle columns in another order", imp("velopix-json", c.file("order.json", event(description=swapped).encode())), 2,
           "is neither the 16 Upgrade 1 columns", "order.json")
    c.case("JSON cluster outside every sensor", imp("velopix-json", c.file("outside.json", event(x=200.0).encode())), 0,
           "lie outside every sensor of their module", "outside.json", writes="out.vpev")
    (c.tmp / "events").mkdir()
    c.case("a folder without .json events", imp("velopix-json", str(c.tmp / "events")), 2, "no .json event files", "events")

    # Geometry
    geometry = bytearray((data / "velo_geometry.bin").read_bytes())
    pos = 0
    for _ in range(3):
        n = struct.unpack_from("<Q", geometry, pos)[0]
        pos += 8 + 4 * n
    pos += 16 + 7 * 12 * 4
    struct.pack_into("<9f", geometry, pos, *([float("nan")] + [0.0] * 3 + [1.0] + [0.0] * 3 + [1.0]))
    c.case("geometry with a NaN rotation", ["--geometry", c.file("nan-geometry.bin", bytes(geometry)), "info", str(data / "minbias.vpev")], 2,
           "not a finite rotation", "nan-geometry.bin")
    c.case("geometry cut short", ["--geometry", c.file("cut-geometry.bin", bytes(geometry[:100])), "info", str(data / "minbias.vpev")], 2,
           "cut-geometry.bin", "cut-geometry.bin")

    # Options
    run_ = ["run", "--input", str(data / "minbias.vpev"), "--no-probe", "--no-physics"]
    c.case("--events -1", run_ + ["--events", "-1"], 2, "--events", "--events")
    c.case("--max-events -1", ["validate", "--max-events", "-1"], 2, "--max-events", "--max-events")
    c.case("--gec-max-sps -1", run_ + ["--gec-max-sps", "-1"], 2, "--gec-max-sps", "--gec-max-sps")
    c.case("--seeding-rounds 0", run_ + ["--seeding-rounds", "0"], 2, "must be at least 1", "--seeding-rounds")
    c.case("--max-scatter-seeding nan", run_ + ["--max-scatter-seeding", "nan"], 2, "finite number", "--max-scatter-seeding")
    c.case("-N 5 (not compiled in)", run_ + ["-N", "5"], 2, "5 not in", "--candidates")
    c.case("--backend nonsense", run_ + ["--backend", "nonsense"], 2, "--backend", "nonsense")
    c.case("VELOBENCH_BACKEND=avx9000", run_ + ["--events", "10"], 2, "not a backend", "avx9000", env={"VELOBENCH_BACKEND": "avx9000"})
    c.case("VELOBENCH_BACKEND=avx9000 with --backend avx2", run_ + ["--events", "10", "--backend", "avx2"], 2, "not a backend", "avx9000",
           env={"VELOBENCH_BACKEND": "avx9000"})
    c.case("a flag given a value beyond 64 bits", run_ + ["--no-physics=99999999999999999999"], 2, "out of range or malformed", "command line")
    c.case("--time-resolution on events without times", ["validate", "--input", str(data / "bsphiphi.vpev"), "--max-events", "3", "--time-resolution", "0.05"], 2,
           "its events have no hit times", "bsphiphi.vpev")
    c.case("--time-resolution with --hits mc", ["validate", "--input", str(data / "bsphiphi.vpev"), "--max-events", "3", "--hits", "mc", "--time-resolution", "0.05"], 2,
           "give --hits raw", "--time-resolution")
    c.case("--simulate-times on events with times of their own",
           ["validate", "--input", str(data.parent / "tests" / "events" / "data" / "upgrade2-event0-every20th-particle.json"), "--simulate-times", "collision"], 2,
           "has hit times of its own", "upgrade2-event0-every20th-particle.json")
    c.case("--simulate-times not a model", ["validate", "--input", str(data / "bsphiphi.vpev"), "--simulate-times", "vertex"], 2,
           "vertex not in {particle,collision,crossing}", "--simulate-times")
    c.case("--pileup-mix beyond the events", ["validate", "--input", str(data / "bsphiphi.vpev"), "--max-events", "3", "--pileup-mix", "4"], 2,
           "needs at least 4 events", "--pileup-mix")
    c.case("--scan-time-window on events without times", ["validate", "--input", str(data / "bsphiphi.vpev"), "--max-events", "2",
                                                          "--scan-time-window", "0,0.1"], 2, "have no hit times", "--scan-time-window")
    c.case("--scan-time-window of a negative window", ["validate", "--input", str(data / "bsphiphi.vpev"), "--scan-time-window", "0.1,-1"],
           2, "is not a window", "--scan-time-window")
    c.case("--threads 0", run_ + ["--threads", "0"], 2, "--threads", "--threads")
    c.case("--min-time nan", run_ + ["--min-time", "nan"], 2, "a finite number", "--min-time")
    c.case("matrix --threads 0", ["matrix", "--dry-run", "--threads", "1,0"], 2, "0 is not between 1 and 4096", "--threads")
    c.case("more threads than the machine has", run_ + ["--bind", "core", "--threads", "4096"], 2, "exceed its hardware threads", "--bind")

    # Outputs
    shutil.copy(data / "minbias.vpev", c.tmp / "self.vpev")
    c.case("import onto its own input", ["import", "--format", "mdf", "-o", str(c.tmp / "self.vpev"), str(c.tmp / "self.vpev")], 2,
           "is also an input", "self.vpev")
    c.case("output in a missing folder", ["validate", "--input", str(data / "bsphiphi.vpev"), "--max-events", "2", "--json",
                                          str(c.out / "no" / "such" / "v.json")], 2,
           "no/such/v.json", "v.json")
    c.case("one file for --json and --gbench-json", run_ + ["--events", "10", "--json", str(c.out / "r.json"), "--gbench-json",
                                                          str(c.out / "." / "r.json")], 2, "--gbench-json names the file --json writes", "r.json")
    c.case("matrix --out -", ["matrix", "--out", "-", "--backends", "scalar"], 2, "give a file, not -", "--out")
    c.case("$TMPDIR not a folder (the matrix's runs write there)", ["matrix", "--backends", "scalar", "--threads", "1", "-r", "1", "--events", "10",
                                                                  "--out", str(c.out / "m.json")], 2,
           "not a folder to write temporary files in", "no-such-folder", env={"TMPDIR": str(c.tmp / "no-such-folder")})
    c.case("matrix --searches not a search", ["matrix", "--dry-run", "--searches", "all,nearest"], 2, "'nearest' is not all or window", "--searches")
    c.case("matrix --time-windows negative", ["matrix", "--dry-run", "--time-windows", "0,-0.1"], 2, "'-0.1' ns is not a window", "--time-windows")
    c.case("matrix --extra-inputs missing", ["matrix", "--dry-run", "--extra-inputs", str(c.tmp / "nope.vpev")], 2, "nope.vpev': no such file or folder",
           "--extra-inputs")
    c.case("matrix --extra-inputs of one name", ["matrix", "--dry-run", "--extra-inputs", f"{data / 'minbias.vpev'},{c.file('minbias.mdf', b'')}"], 2,
           "both name their cells /in:minbias", "--extra-inputs")

    # Results files
    c.case("results file that is not JSON", ["report", c.file("bad-results.json", b"{ not json"), "--out", str(c.out / "r.html")], 2,
           "bad-results.json", "bad-results.json")
    run_file = {"schema": "velobench-results", "schema_version": 1, "kind": "run", "cells": []}
    c.case("matrix --resume from a run's file", ["matrix", "--backends", "scalar", "--threads", "1", "--resume", "--out",
                                                  c.file("run-results.json", json.dumps(run_file).encode())], 2, "not a matrix", "run-results.json")
    matrix_file = {"schema": "velobench-results", "schema_version": 1, "kind": "matrix",
                   "matrix": {"options": {}, "seed": 1, "binary_checksum": "x", "input_checksum": "y"},
                   "cells": [{"id": "a", "status": "ok", "repetitions": [{"round": "zero"}]}]}
    c.case("matrix --resume from a damaged file", ["matrix", "--backends", "scalar", "--threads", "1", "--resume", "--out",
                                                    c.file("damaged.json", json.dumps(matrix_file).encode())], 2,
           "cells[0].repetitions[0].round", "damaged.json")
    empty_run = c.file("empty-run.json", json.dumps(run_file).encode())
    c.case("report --out naming a file", ["report", empty_run, "--out", c.file("a-file", b"x")], 2, "is a file, not a folder", "a-file")
    c.case("report --out under a file", ["report", empty_run, "--out", str(c.tmp / "a-file" / "report")], 2, "Not a directory", "a-file/report")
    newer_results = dict(run_file, schema_version=2)
    c.case("results of a newer schema", ["matrix", "--backends", "scalar", "--resume", "--out", c.file("v2.json", json.dumps(newer_results).encode())],
           2, "results schema version 2", "v2.json")
    return c


def table(rows):
    return "\n".join(["| Input | Behaviour | What velobench says |", "|---|---|---|"] + rows) + "\n"


def main():
    vb, src = sys.argv[1], pathlib.Path(sys.argv[2])
    update = "--update" in sys.argv[3:]
    with tempfile.TemporaryDirectory(prefix="velobench-bad-input-") as tmp:
        c = run(vb, src, tmp)
    generated = table(c.rows)
    readme = (src / "README.md").read_text()
    if BEGIN not in readme or END not in readme:
        print(f"README.md has no {BEGIN} ... {END} block")
        return 1
    head, rest = readme.split(BEGIN, 1)
    current, tail = rest.split(END, 1)
    if update:
        (src / "README.md").write_text(head + BEGIN + "\n" + generated + END + tail)
        print(f"README.md: bad-input table of {len(c.rows)} cases written")
    elif current.strip() != generated.strip():
        c.failures.append("README.md's bad-input table is not what these cases print: run scripts/bad-input-table")
        print(c.failures[-1])
    for f in c.failures:
        print("FAILED:", f)
    print(f"{len(c.rows) - sum(1 for f in c.failures if not f.startswith('README'))} of {len(c.rows)} bad-input cases pass")
    return 1 if c.failures else 0


if __name__ == "__main__":
    sys.exit(main())
