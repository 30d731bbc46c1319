#!/usr/bin/env bash
# The harness from the command line, on this machine and the bundled events: topology and plans
# (this machine, its hwloc XML, the paper's machines as synthetic topologies), probe, a pinned
# run of one and two processes, a matrix killed with SIGKILL mid-way and resumed to the same
# cells (its temporary folder removed by the next matrix), every results file checked against the JSON Schema, the Google Benchmark JSON, and the
# refusals (a plan the machine cannot hold, a resume with other options, another schema version);
# the faults: SIGINT and SIGTERM at several moments of a matrix, a worker that throws, a process of
# a group killed, each with its exit status, the finished repetitions kept and nothing left over.
set -u
vb=$1
src=$2
source "$(dirname "$0")/check.sh"
valid() { "$src/scripts/validate-results" "$@" >/dev/null; }
ncpu=$(nproc)
# Every command's temporary folders go to one place, which must end up empty: nothing of this
# test is left in the machine's /tmp.
export TMPDIR="$tmp/tmpdir"
mkdir -p "$TMPDIR"

# Topology and plans.
"$vb" topology --json --plan --bind core -t 1 >"$tmp/topo.json"
check "topology --json" "$py -c 'import json; j=json.load(open(\"$tmp/topo.json\")); t=j[\"topology\"]; assert t[\"hardware_threads\"]==$ncpu and len(t[\"pus\"])==$ncpu and j[\"placement\"][\"plan\"][0][\"arenas\"][0][\"workers\"]==[[t[\"pus\"][0][\"os\"]]]'"
"$vb" topology --synthetic "pack:2 [numa] l3:1 core:16 pu:2(indexes=2*32:1*2)" --plan --bind numa -p 2 -t 32 >"$tmp/xeon.txt"
check "Xeon 6130 plan: one process per NUMA node" "grep -q 'process 0: PU 0-15,32-47' $tmp/xeon.txt && grep -q 'process 1: PU 16-31,48-63' $tmp/xeon.txt"
"$vb" topology --synthetic "pack:1 [numa] die:8 l3:2 core:4 pu:2(indexes=2*64:1*2)" --plan --bind die -p 8 -t 8 >"$tmp/epyc.txt"
check "EPYC 7702: 8 dies, 16 L3 and a process per die" "grep -q '8 dies, 16 L3 domains, 64 cores, 128 hardware threads' $tmp/epyc.txt && grep -q 'process 7: PU 56-63,120-127' $tmp/epyc.txt"
if command -v lstopo-no-graphics >/dev/null; then
  lstopo-no-graphics --of xml >"$tmp/this.xml"
  "$vb" topology --topology-xml "$tmp/this.xml" --json >"$tmp/xml.json"
  check "an hwloc XML of this machine gives its PUs" "$py -c 'import json; assert json.load(open(\"$tmp/xml.json\"))[\"topology\"][\"hardware_threads\"]==$ncpu'"
fi
echo '<topology>' >"$tmp/bad.xml"
"$vb" topology --topology-xml "$tmp/bad.xml" 2>"$tmp/err" >/dev/null
check "a bad XML: exit 2, one line naming it" "[ $? -eq 2 ] && [ \$(wc -l <$tmp/err) -eq 1 ] && grep -q bad.xml $tmp/err"
"$vb" topology --synthetic "pack:2 [numa] l3:1 core:16 pu:2" --plan --bind numa -p 3 2>"$tmp/err" >/dev/null
check "a plan the machine cannot hold: exit 2, saying what it has" "[ $? -eq 2 ] && grep -q '2 NUMA nodes' $tmp/err"
"$vb" run --threads $((ncpu + 1)) --events 50 2>"$tmp/err" >/dev/null
check "run refuses more threads than PUs" "[ $? -eq 2 ] && grep -q 'hardware threads' $tmp/err"

# Probe.
"$vb" probe --json --seconds 0.001 >"$tmp/probe.json"
check "probe: every class measured, every counter with a source" "$py -c 'import json; j=json.load(open(\"$tmp/probe.json\")); assert 0.5<j[\"frequencies\"][\"median_ghz\"][\"scalar\"]<7; assert all(c[\"source\"] in (\"papi\",\"perf_event\",\"unavailable\") and c[\"detail\"] for c in j[\"counters\"]); assert \"tbbbind\" in j[\"tbb\"]'"

# A pinned run, repetitions, the Google Benchmark JSON.
"$vb" run --events 300 -r 2 --json "$tmp/run.json" --gbench-json "$tmp/run-gb.json" >/dev/null
check "run: results file valid" "valid $tmp/run.json"
check "run: binding verified, frequencies and counters recorded" "$py -c 'import json; c=json.load(open(\"$tmp/run.json\"))[\"cells\"][0]; r=c[\"repetitions\"]; assert len(r)==2 and all(x[\"binding_verified\"] for x in r); f=r[0][\"frequency\"]; assert f[\"before\"][\"median_ghz\"][\"scalar\"]>0 and f[\"after\"][\"median_ghz\"][\"scalar\"]>0; m=json.load(open(\"$tmp/run.json\"))[\"machine\"]; avail=[x[\"name\"] for x in m[\"counters\"] if x[\"source\"]!=\"unavailable\"]; assert set(avail)<=set(r[0][\"counters\"]); assert c[\"summary\"][\"repetitions\"]==2'"
check "run: Google Benchmark JSON" "$py -c 'import json; b=json.load(open(\"$tmp/run-gb.json\"))[\"benchmarks\"]; assert [x[\"run_type\"] for x in b]==[\"iteration\"]*2+[\"aggregate\"]*4; assert all(x[\"time_unit\"]==\"ns\" and x[\"real_time\"]>0 for x in b)'"
if [ "$ncpu" -ge 2 ]; then
  "$vb" run --events 300 --processes 2 --bind core --json "$tmp/p2.json" >/dev/null
  check "two processes behind a barrier: each process's own figures and the sum" "valid $tmp/p2.json && $py -c 'import json; r=json.load(open(\"$tmp/p2.json\"))[\"cells\"][0][\"repetitions\"][0]; p=r[\"processes\"]; assert len(p)==2 and all(x[\"events\"]==300 and x[\"binding_verified\"] for x in p); assert r[\"events_per_s\"]>0 and r[\"events\"]==600; assert p[0][\"tracks\"]==p[1][\"tracks\"]>0 and r[\"tracks\"]==2*p[0][\"tracks\"]'"
  check "two processes on different PUs" "$py -c 'import json; p=json.load(open(\"$tmp/p2.json\"))[\"cells\"][0][\"repetitions\"][0][\"processes\"]; assert p[0][\"workers\"][0][\"bound\"]!=p[1][\"workers\"][0][\"bound\"]'"
fi
"$vb" run --events 200 --gec off --source direct --no-instrumentation --no-probe --json "$tmp/direct.json" >/dev/null
check "direct source, uninstrumented" "valid $tmp/direct.json && $py -c 'import json; r=json.load(open(\"$tmp/direct.json\"))[\"cells\"][0][\"repetitions\"][0]; assert \"stage_seconds\" not in r and \"counters\" not in r'"
# 200 events over the 100 bundled ones (GEC off): two passes, each with the physics pass's tracks.
check "the timed events' tracks are twice the one pass's" "$py -c 'import json; j=json.load(open(\"$tmp/direct.json\")); c=j[\"cells\"][0]; assert j[\"input\"][\"events_after_gec\"]==100 and c[\"repetitions\"][0][\"tracks\"]==2*c[\"tracks\"]>0'"

# --min-time: the events from the time per event of the faster of two passes (100 bundled events take a few tens
# of ms here, so 0.5 s is several passes), --events the least; a group's processes run the
# parent's count; the matrix passes it on, so its faster cell runs more events.
"$vb" run --gec off --no-probe --no-physics --min-time 0.5 --json "$tmp/mt.json" >/dev/null
"$vb" run --gec off --no-probe --no-physics --min-time 0.001 --json "$tmp/mt0.json" >/dev/null
"$vb" run --gec off --no-probe --no-physics --min-time 0.001 --events 500 --json "$tmp/mt500.json" >/dev/null
check "run --min-time: several passes for 0.5 s, one pass or --events for nothing" "$py -c 'import json
def ev(f): c=json.load(open(f))[\"cells\"][0]; assert c[\"repetitions\"][0][\"events\"]==c[\"config\"][\"events_per_process\"]; return c[\"config\"][\"events_per_process\"]
assert ev(\"$tmp/mt.json\")>300 and ev(\"$tmp/mt0.json\")==100 and ev(\"$tmp/mt500.json\")==500'"
if [ "$ncpu" -ge 2 ]; then
  "$vb" run --gec off --no-probe --no-physics --min-time 0.3 --processes 2 --json "$tmp/mtp.json" >/dev/null
  check "run --min-time with two processes: each runs the parent's count" "valid $tmp/mtp.json && $py -c 'import json; c=json.load(open(\"$tmp/mtp.json\"))[\"cells\"][0]; n=c[\"config\"][\"events_per_process\"]; assert n>100 and [p[\"events\"] for p in c[\"repetitions\"][0][\"processes\"]]==[n,n]'"
fi
"$vb" matrix --backends sse --threads 1 -r 1 --gec off --pileup-mix 1,2 --min-time 0.3 --out "$tmp/mtm.json" >/dev/null 2>&1
check "matrix --min-time: the K = 1 cell runs more events than the K = 2 one" "valid $tmp/mtm.json && $py -c 'import json; c={x[\"config\"][\"pileup_mix\"]: x[\"repetitions\"][0][\"events\"] for x in json.load(open(\"$tmp/mtm.json\"))[\"cells\"]}; assert c[1]>c[2]>=100, c'"

# A matrix, killed with SIGKILL after some repetitions, resumed to the same cells.
m="$tmp/matrix.json"
args=(matrix --backends scalar,avx2,avx512 --threads 1,2 --candidates 1,3 --processes 1 -r 2 --events 150 --seed 7 --out "$m")
"$vb" "${args[@]}" --dry-run >"$tmp/dry.txt"
check "dry run: cells and an estimate, nothing written" "grep -q 'repetition runs to do, estimated' $tmp/dry.txt && [ ! -e $m ]"
"$vb" "${args[@]}" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 600); do  # until 3 repetitions are in the file
  n=$($py -c "import json; print(sum(len(c.get('repetitions',[])) for c in json.load(open('$m'))['cells']))" 2>/dev/null || echo 0)
  [ "$n" -ge 3 ] && break
  sleep 0.1
done
kill -9 $pid
wait $pid 2>/dev/null
check "killed matrix: file valid, some repetitions kept" "valid $m && $py -c 'import json; j=json.load(open(\"$m\")); n=sum(len(c[\"repetitions\"]) for c in j[\"cells\"]); assert 3<=n<24, n'"
# SIGKILL leaves the matrix no chance to remove its folder; the folder names its owner, and the
# next matrix removes it.
killed=$(ls -d "$TMPDIR"/velobench-matrix-* 2>/dev/null)
check "killed matrix: its temporary folder is left, naming the killed process" "[ \$(echo \"$killed\" | wc -w) -eq 1 ] && [ \"\$(cut -d' ' -f1 $killed/owner)\" = $pid ]"
"$vb" "${args[@]}" --resume --threads 1 2>"$tmp/err" >/dev/null
check "resume with other options refused, naming them" "[ $? -eq 2 ] && grep -q -- '--threads' $tmp/err"
"$vb" "${args[@]}" --resume >"$tmp/summary.txt" 2>/dev/null
check "the resumed matrix removed the killed one's folder" "[ ! -e \"$killed\" ]"
# A backend this CPU lacks (AVX-512 on a Zen 3, say) is a skipped cell naming what is missing.
check "resumed matrix: every cell has both rounds once, or is skipped for what the CPU lacks" "valid $m && $py -c 'import json; j=json.load(open(\"$m\")); c=j[\"cells\"]; s=j[\"machine\"][\"backends_supported\"]; assert len(c)==12 and s[\"scalar\"] and all(x[\"status\"]==\"ok\" and sorted(r[\"round\"] for r in x[\"repetitions\"])==[0,1] if s[x[\"config\"][\"backend\"]] else x[\"status\"]==\"skipped\" and not x[\"repetitions\"] and x[\"reason\"].startswith(\"this CPU lacks \") for x in c)'"
check "matrix: ratios to scalar within each round" "$py -c 'import json; c=[x for x in json.load(open(\"$m\"))[\"cells\"] if x[\"config\"][\"backend\"]==\"avx2\"][0]; s=c[\"summary\"][\"speedup_vs_scalar\"]; assert len(s[\"per_round\"])==2 and s[\"median\"]>1'"
check "matrix summary table printed" "grep -q 'avx512/t2/N3/p1/buffered' $tmp/summary.txt"
$py - "$m" "$tmp/v99.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1])); j["schema_version"] = 99; json.dump(j, open(sys.argv[2], "w"))
PY
"$vb" "${args[@]/$m/$tmp/v99.json}" --resume 2>"$tmp/err" >/dev/null
check "another schema version refused by velobench" "[ $? -eq 2 ] && grep -q 'schema version 99' $tmp/err"
"$src/scripts/validate-results" "$tmp/v99.json" 2>"$tmp/err" >/dev/null
check "and by the Python reader" "[ $? -eq 2 ] && grep -q 'schema version 99' $tmp/err"

# A matrix of the three trackers: the Search by Pair cells once each, on scalar.
"$vb" matrix --trackers simd,sbp-fast,sbp-best --backends avx2 --threads 1 --candidates 1,3 -r 1 --events 150 --out "$tmp/trackers.json" >/dev/null 2>&1
check "trackers in one matrix" "valid $tmp/trackers.json && $py -c 'import json; ids=sorted(c[\"id\"] for c in json.load(open(\"$tmp/trackers.json\"))[\"cells\"]); assert ids==[\"avx2/t1/N1/p1/buffered/window\",\"avx2/t1/N3/p1/buffered/window\",\"sbp-best/scalar/t1/N1/p1/buffered\",\"sbp-fast/scalar/t1/N1/p1/buffered\"], ids'"

# Occupancy as a variable: a matrix over --pileup-mix records the hits per event of each cell,
# about K times the sample's (fewer where two events hit one pixel), and the analysis fits a curve.
"$vb" matrix --backends avx2 --threads 1 --pileup-mix 1,2,4 -r 1 --events 150 --gec off --out "$tmp/mix.json" >/dev/null 2>&1
check "matrix --pileup-mix: cells per K, hits per event about K times" "valid $tmp/mix.json && $py -c 'import json; c={x[\"config\"][\"pileup_mix\"]: x for x in json.load(open(\"$tmp/mix.json\"))[\"cells\"]}; assert sorted(c)==[1,2,4] and c[2][\"id\"].endswith(\"/mix2/window\"); h={k: v[\"occupancy\"][\"hits_per_event\"] for k, v in c.items()}; assert 1.8 < h[2]/h[1] <= 2.0 and 3.5 < h[4]/h[1] <= 4.0, h'"
check "the occupancy curve: an exponent per stage" "$py $src/analysis/occupancy.py $tmp/mix.json | grep -q 'exponents: preparation'"
# Another sample in the same matrix (--extra-inputs): its cells at pile-up 1, in the same rounds,
# run on its own events (the hits per event a run of that file alone gives), their speed-ups
# paired with its own scalar cells; the curve joins it, fitted round by round too.
x="$tmp/extra.json"
"$vb" matrix --backends scalar,avx2 --threads 1 --pileup-mix 1,2 --extra-inputs "$src/data/bsphiphi.vpev" -r 2 --events 60 --gec off --seed 3 --out "$x" >/dev/null 2>&1
"$vb" run --input "$src/data/bsphiphi.vpev" --backend avx2 --events 60 --gec off --no-probe --json "$tmp/bs-run.json" >/dev/null 2>&1
check "matrix --extra-inputs: the sample's cells, run on its events" "valid $x && $py -c '
import json; j=json.load(open(\"$x\")); c={x[\"id\"]: x for x in j[\"cells\"]}; p=\"avx2/t1/N3/p1/buffered\"
assert sorted(c)==sorted(b+\"/t1/N3/p1/buffered/\"+s for b in (\"scalar\",\"avx2\") for s in (\"window\",\"mix2/window\",\"window/in:bsphiphi\")), sorted(c)
bs=c[p+\"/window/in:bsphiphi\"]; mb=c[p+\"/window\"]
assert j[\"input\"][\"file\"].endswith(\"minbias.vpev\") and bs[\"config\"][\"input\"].endswith(\"bsphiphi.vpev\") and bs[\"input\"][\"file\"]==bs[\"config\"][\"input\"] and \"input\" not in mb[\"config\"]
alone=json.load(open(\"$tmp/bs-run.json\"))[\"cells\"][0][\"occupancy\"][\"hits_per_event\"]
assert bs[\"occupancy\"][\"hits_per_event\"]==alone!=mb[\"occupancy\"][\"hits_per_event\"], (alone, bs[\"occupancy\"])
sc={r[\"round\"]: r[\"events_per_s\"] for r in c[\"scalar/t1/N3/p1/buffered/window/in:bsphiphi\"][\"repetitions\"]}
per=bs[\"summary\"][\"speedup_vs_scalar\"][\"per_round\"]
mine={r[\"round\"]: r[\"events_per_s\"] for r in bs[\"repetitions\"]}
assert len(per)==2 and all(abs(x[\"ratio\"]-mine[x[\"round\"]]/sc[x[\"round\"]])<1e-9*x[\"ratio\"] for x in per), per
'"
check "the curve over the mixes and the sample: a per-round fit" "$py $src/analysis/occupancy.py $x | grep -q 'K=1 .* bsphiphi.vpev' && $py $src/analysis/occupancy.py $x | grep -q 'per round (2 rounds'"
check "report --compare: the sample's cells compared by their ids" "\"$vb\" report --compare $x $x | grep -q '^avx2/t1/N3/p1/buffered/window/in:bsphiphi .* 1.00 '"
"$vb" matrix --backends scalar,avx2 --threads 1 --pileup-mix 1,2 --extra-inputs "$src/data/minbias.vpev" -r 2 --events 60 --gec off --seed 3 --out "$x" --resume >/dev/null 2>"$tmp/extra.err"
rc=$?
check "matrix --resume with other --extra-inputs: refused, exit 2" "[ $rc -eq 2 ] && grep -q 'resume refused.*extra_inputs' $tmp/extra.err"

# The SIMD tracker's variants as matrix dimensions: each cell's run tracks with its own search and
# time window (its config is what the run reports), and the report sets them side by side.
"$vb" matrix --backends avx2 --threads 1 --searches all,window --time-windows 0,0.25 -r 1 --events 20 --gec off --out "$tmp/variants.json" >/dev/null 2>&1
check "matrix --searches, --time-windows: a cell per variant, run with it" "valid $tmp/variants.json && $py -c 'import json; c={x[\"id\"]: x[\"config\"] for x in json.load(open(\"$tmp/variants.json\"))[\"cells\"]}; p=\"avx2/t1/N3/p1/buffered\"; assert sorted(c)==[p+\"/tw0\", p+\"/tw0.25\", p+\"/window/tw0\", p+\"/window/tw0.25\"], c; assert c[p+\"/window/tw0\"][\"search\"]==\"window\" and c[p+\"/tw0\"][\"search\"]==\"all\"; assert c[p+\"/tw0\"][\"time_window\"]==0 and abs(c[p+\"/window/tw0.25\"][\"time_window\"]-0.25)<1e-6'"
"$py" "$src/analysis/report.py" "$tmp/variants.json" -o "$tmp/variants-report" >/dev/null
check "the report's variants section" "grep -q 'Searches and time windows' $tmp/variants-report/index.html && grep -q 'search window, time window 0.25 ns' $tmp/variants-report/index.html"

# SIGTERM: the finished repetitions stay, the matrix says how to resume, exit 128 + 15.
t="$tmp/term.json"
"$vb" matrix --backends scalar --threads 1 -r 3 --events 400 --out "$t" >/dev/null 2>"$tmp/term.err" &
pid=$!
for _ in $(seq 1 600); do
  n=$($py -c "import json; print(sum(len(c.get('repetitions',[])) for c in json.load(open('$t'))['cells']))" 2>/dev/null || echo 0)
  [ "$n" -ge 1 ] && break
  sleep 0.1
done
kill -TERM $pid
wait $pid
rc=$?
check "SIGTERM: exit 143, resume message, file valid" "[ $rc -eq 143 ] && grep -q -- '--resume' $tmp/term.err && valid $t"

# SIGINT at three moments: before the first repetition is written, during the second, and after
# the last started. Each time: exit 128 + 2, every repetition in the file whole (none half-kept),
# and a resume completes the matrix with each round once.
for delay in 0.2 1.5 3.0; do
  t="$tmp/int-$delay.json"
  "$vb" matrix --backends scalar,avx2 --threads 1 -r 2 --events 300 --out "$t" >/dev/null 2>"$tmp/int.err" &
  pid=$!
  sleep "$delay"
  kill -INT $pid
  wait $pid
  rc=$?
  check "SIGINT after ${delay} s: exit 130 (or done), file valid, repetitions whole" "{ [ $rc -eq 130 ] && grep -q -- '--resume' $tmp/int.err || [ $rc -eq 0 ]; } && valid $t && $py -c 'import json; j=json.load(open(\"$t\")); assert all(\"events_per_s\" in r and r[\"events_per_s\"]>0 for c in j[\"cells\"] for r in c[\"repetitions\"])'"
  "$vb" matrix --backends scalar,avx2 --threads 1 -r 2 --events 300 --out "$t" --resume >/dev/null 2>&1
  check "resumed after SIGINT at ${delay} s: every cell has rounds 0 and 1 once" "$py -c 'import json; c=json.load(open(\"$t\"))[\"cells\"]; assert len(c)==2 and all(x[\"status\"]==\"ok\" and sorted(r[\"round\"] for r in x[\"repetitions\"])==[0,1] for x in c)'"
done

# A worker that throws (fault injection: as a bug would): exit 3 naming the worker, no results
# file; in a matrix, its cells fail with the reason, the matrix finishes, keeps them, exits 4.
VELOBENCH_FAULT_AT_EVENT=120 "$vb" run --threads 2 --events 600 --no-probe --no-physics --json "$tmp/fault.json" >/dev/null 2>"$tmp/err"
rc=$?
check "worker throws: exit 3, internal error naming the worker, no file" "[ $rc -eq 3 ] && grep -q 'internal error: worker [01] (CPUs' $tmp/err && grep -q 'injected fault at event 120' $tmp/err && [ ! -e $tmp/fault.json ]"
VELOBENCH_FAULT_AT_EVENT=120 "$vb" matrix --backends scalar --threads 1,2 -r 1 --events 300 --out "$tmp/fault-m.json" >"$tmp/out" 2>"$tmp/err"
rc=$?
check "matrix with a throwing worker: exit 4, cells failed with the reason, file valid" "[ $rc -eq 4 ] && grep -q '2 of 2 cells failed' $tmp/err && valid $tmp/fault-m.json && $py -c 'import json; c=json.load(open(\"$tmp/fault-m.json\"))[\"cells\"]; assert all(x[\"status\"]==\"failed\" and \"exited 3\" in x[\"reason\"] and \"injected fault\" in x[\"reason\"] for x in c)'"

# A process of a two-process run killed while it runs: exit 4 naming it and the signal, no file.
"$vb" run --processes 2 --events 40000 --no-probe --no-physics --json "$tmp/procs.json" >/dev/null 2>"$tmp/err" &
pid=$!
for _ in $(seq 1 100); do [ "$(pgrep -P $pid | wc -l)" -ge 2 ] && break; sleep 0.1; done
sleep 1
kill -KILL "$(pgrep -P $pid | tail -1)"
wait $pid
rc=$?
check "a process of the group killed: exit 4, which and by what, no file" "[ $rc -eq 4 ] && grep -q 'process 1 of 2 was killed by signal 9' $tmp/err && [ ! -e $tmp/procs.json ]"


# The kernels under the harness, into a results file.
if [ -x "$(dirname "$vb")/velobench-kernels" ]; then
  "$vb" kernels --filter 'atan2/scalar$' -r 1 --min-time 0.01 --out "$tmp/kernels.json" --gbench-json "$tmp/kernels-gb.json" >/dev/null
  check "kernels: results file valid, pinned, harness counters and frequency per benchmark" "valid $tmp/kernels.json && $py -c 'import json; k=json.load(open(\"$tmp/kernels.json\"))[\"kernels\"]; b=k[\"benchmarks\"][0]; assert b[\"name\"]==\"atan2/scalar\" and b[\"freq_scalar_ghz\"]>0 and b[\"freq_scalar_before_ghz\"]>0 and len(k[\"bound_cpus\"])>=1'"
  check "kernels: Google Benchmark JSON" "$py -c 'import json; b=json.load(open(\"$tmp/kernels-gb.json\"))[\"benchmarks\"]; assert b[0][\"name\"]==\"atan2/scalar\" and b[0][\"time_unit\"]'"
  # Google Benchmark exits 0 for a filter that matches nothing or is no regular expression.
  for filter in 'no-such-kernel' '['; do
    "$vb" kernels --filter "$filter" -r 1 --min-time 0.01 --out "$tmp/kernels-none.json" 2>"$tmp/err" >/dev/null
    rc=$?
    check "kernels --filter '$filter': exit 2, one line naming --filter and why, no file" \
      "[ $rc -eq 2 ] && [ \$(wc -l <$tmp/err) -eq 1 ] && grep -q -- '--filter' $tmp/err && grep -qE 'Failed to match|Could not compile' $tmp/err && [ ! -e $tmp/kernels-none.json ]"
  done
fi

check "signals, failed cells, killed processes and the kernels leave no temporary folder" "[ -z \"\$(ls -A $TMPDIR)\" ]"
finish harness
