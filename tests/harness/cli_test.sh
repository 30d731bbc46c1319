#!/usr/bin/env bash
# Command-line behaviour of velobench on the bundled data: exit codes, one-line errors naming
# the file, JSON keys, nothing half-written.
set -u
vb=$1
src=$2
source "$(dirname "$0")/check.sh"

"$vb" info "$src/data/bsphiphi.vpev" --json --max-events 5 >"$tmp/info.json"
check "info exits 0" "[ $? -eq 0 ]"
check "info JSON keys" "$py -c 'import json,sys; j=json.load(open(\"$tmp/info.json\")); assert all(k in j for k in (\"events\",\"clusters\",\"super_pixels\",\"banks\",\"truth\",\"clusters_found\")); d=j[\"digitisation\"]; assert d[\"clusters_recovered_fraction\"]>=0.995; assert all(k in d[\"position_residual_um\"] for k in (\"rms\",\"p99\",\"max\")); assert d[\"position_residual_um\"][\"p99\"]<2.0; assert d[\"sensor_offsets_max_um\"]>0.5; assert all(k in d[\"position_residual_nominal_geometry_um\"] for k in (\"rms\",\"p99\",\"max\")); assert j[\"events\"]==5 and j[\"truth\"] is True'"

"$vb" validate --input "$src/data/bsphiphi.vpev" --tracker truth --max-events 20 --json "$tmp/truth.json" >/dev/null
check "validate truth exits 0" "[ $? -eq 0 ]"
check "truth tracker: 100% efficiency, no fakes" "$py -c 'import json; j=json.load(open(\"$tmp/truth.json\")); assert j[\"fakes\"]==0 and j[\"fake_rate\"]==0; assert all(j[\"categories\"][c][\"efficiency\"]==1.0 for c in (\"velo\",\"long\",\"from_b\",\"from_d\",\"strange\") if j[\"categories\"][c][\"reconstructible\"]>0)'"

"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 10 --json "$tmp/simd.json" --dump-tracks "$tmp/tracks.json" >/dev/null
check "validate simd exits 0" "[ $? -eq 0 ]"
check "validate JSON keys" "$py -c 'import json; j=json.load(open(\"$tmp/simd.json\")); c=j[\"categories\"][\"velo\"]; assert all(k in c for k in (\"reconstructible\",\"reconstructed\",\"efficiency\",\"clones\",\"clone_rate\",\"hit_efficiency\",\"first3_hit_efficiency\",\"last_hit_efficiency\")); assert \"categories_all\" in j and 0<=j[\"fake_rate\"]<=1'"
"$vb" parameters --json >"$tmp/parameters.json"
check "validate JSON parameters: every row of velobench parameters, the hits, the preset, the tracker, the search and the time resolution" "$py -c 'import json; p=json.load(open(\"$tmp/simd.json\"))[\"parameters\"]; rows=json.load(open(\"$tmp/parameters.json\")); assert len(rows)>=18; assert set(p)=={r[\"key\"] for r in rows}|{\"hits\",\"preset\",\"tracker\",\"pileup_mix\",\"search\",\"time_resolution\",\"time_resolution_seed\"}, sorted(p); assert p[\"preset\"]==\"default\" and p[\"tracker\"]==\"simd\" and p[\"search\"]==\"window\"'"
"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 2 --preset paper --json "$tmp/paper.json" >/dev/null
"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 2 --preset paper --search window --json "$tmp/paper-window.json" >/dev/null
check "the search: the preset's (paper: all), or --search over it" "$py -c 'import json; s=lambda f: json.load(open(f))[\"parameters\"][\"search\"]; assert s(\"$tmp/paper.json\")==\"all\" and s(\"$tmp/paper-window.json\")==\"window\"'"
"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 3 --preset paper --max-scatter-3hits 0.015 --json "$tmp/paper.json" >/dev/null
check "--preset paper, an option over it" "$py -c 'import json; p=json.load(open(\"$tmp/paper.json\"))[\"parameters\"]; assert p[\"preset\"]==\"paper\" and p[\"seeding_rounds\"]==1 and not p[\"merge_segments\"] and abs(p[\"max_scatter_seeding\"]-0.1)<1e-6 and abs(p[\"max_scatter_3hits\"]-0.015)<1e-6'"
sed -n '/<!-- parameters:begin -->/,/<!-- parameters:end -->/p' "$src/README.md" | sed '1d;$d' >"$tmp/readme-table.md"
"$vb" parameters --markdown >"$tmp/table.md"
check "README's parameter table is velobench parameters --markdown" "diff -u $tmp/table.md $tmp/readme-table.md"
VELOBENCH_BACKEND=avx9000 "$vb" run --events 10 2>"$tmp/err" >/dev/null
rc=$?
check "unknown VELOBENCH_BACKEND refused with exit 2, naming the valid values" "[ $rc -eq 2 ] && [ \$(wc -l <$tmp/err) -eq 1 ] && grep -q 'avx9000' $tmp/err && grep -q 'scalar, sse, avx2, avx512, avx256, avx128' $tmp/err"
"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 2 --scan-candidates 3,5 2>"$tmp/err" >"$tmp/out"
check "an N that is not compiled in is refused before the scan starts" "[ $? -eq 2 ] && grep -q 'N = 5 is not compiled in' $tmp/err && [ ! -s $tmp/out ]"
"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 10 --explain --json "$tmp/explain.json" >/dev/null
check "validate --explain writes the losses" "$py -c 'import json; j=json.load(open(\"$tmp/explain.json\")); l=j[\"losses\"]; assert set(l)=={\"clones\",\"missed\",\"last_hit_lost\",\"fakes_by_hits\"} and l[\"missed\"][\"total\"]>=l[\"missed\"][\"no_seed\"]'"
check "dump-tracks has every event" "$py -c 'import json; j=json.load(open(\"$tmp/tracks.json\")); assert len(j[\"events\"])==10 and len(j[\"events\"][0][\"tracks\"])>0'"

"$vb" run --input "$src/data/minbias.vpev" --events 300 --json "$tmp/run.json" >"$tmp/run.txt"
check "run exits 0" "[ $? -eq 0 ]"
check "run prints each stage's time per event, the results file's stage seconds over its events" "$py -c '
import json
line = [l for l in open(\"$tmp/run.txt\") if l.startswith(\"stage time per event\")]
assert len(line) == 1, line
printed = dict(item.split() for item in line[0].split(\": \", 1)[1].split(\", \"))
r = json.load(open(\"$tmp/run.json\"))[\"cells\"][0][\"repetitions\"][-1]
assert set(printed) == set(r[\"stage_seconds\"]), printed
for stage, us in printed.items():
    assert abs(float(us) - 1e6 * r[\"stage_seconds\"][stage] / r[\"events\"]) < 0.051, (stage, us)
'"
# What the run counted and what it lacks, on the console: every counter of the results file on
# the counters line, under the source the file gives it.
check "run prints each counter under its source" "$py -c '
import json, re
line = [l for l in open(\"$tmp/run.txt\") if l.startswith(\"counters: \")]
assert len(line) == 1, line
groups = dict(g.split(\": \") for g in line[0][len(\"counters: \"):].split(\" (\")[0].strip().split(\"; \"))
for c in json.load(open(\"$tmp/run.json\"))[\"machine\"][\"counters\"]:
    assert c[\"name\"] in groups[c[\"source\"]].split(\", \"), (c, groups)
'"
check "run JSON keys" "$py -c 'import json; j=json.load(open(\"$tmp/run.json\")); c=j[\"cells\"][0]; r=c[\"repetitions\"][0]; assert j[\"kind\"]==\"run\" and r[\"events_per_s\"]>0 and c[\"config\"][\"threads\"]==1 and c[\"config\"][\"candidates\"]==3 and r[\"events\"]==300 and c[\"tracks\"]>0; assert set(r[\"stage_seconds\"])=={\"preparation\",\"seeding\",\"extending\",\"merging\",\"fit\"}'"

"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 10 --tracker sbp-fast --json "$tmp/sbp.json" >/dev/null
check "validate --tracker sbp-fast: the configuration's values recorded" "$py -c 'import json; j=json.load(open(\"$tmp/sbp.json\")); p=j[\"parameters\"]; assert j[\"tracker\"]==\"sbp-fast\" and p[\"tracker\"]==\"sbp-fast\" and abs(p[\"sbp_phi_window\"]-3)<1e-6 and p[\"sbp_max_r2_beam\"]>0 and j[\"tracks\"]>0'"
"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 10 --tracker sbp-best --sbp-phi-window 10 --json "$tmp/sbp.json" >/dev/null
check "validate --tracker sbp-best with an option over it" "$py -c 'import json; p=json.load(open(\"$tmp/sbp.json\"))[\"parameters\"]; assert abs(p[\"sbp_phi_window\"]-10)<1e-6 and p[\"sbp_max_r2_beam\"]==0'"

# Pile-up mixing: the truth tracker finds every particle of the mix, and there are twice as many.
"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 10 --gec off --tracker truth --json "$tmp/mix1.json" >/dev/null
"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 10 --gec off --tracker truth --pileup-mix 2 --json "$tmp/mix2.json" >/dev/null
check "validate --pileup-mix 2: twice the reconstructible particles, all found by the truth tracker" "$py -c 'import json; a=json.load(open(\"$tmp/mix1.json\")); b=json.load(open(\"$tmp/mix2.json\")); assert b[\"pileup_mix\"]==2; assert b[\"categories\"][\"velo\"][\"reconstructible\"]==2*a[\"categories\"][\"velo\"][\"reconstructible\"]; assert b[\"categories\"][\"velo\"][\"efficiency\"]==1.0 and b[\"fakes\"]==0'"
# --truth-min-hits 4 lists only the particles of 4 hits on 4 modules, as the Upgrade 2 sample does:
# the truth tracker's tracks of the others are fakes against that list and every one of them a
# real particle against the whole; the SIMD tracks against the whole list are the plain run's.
"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 10 --gec off --tracker truth --truth-min-hits 4 --json "$tmp/listed-truth.json" >/dev/null
check "validate --truth-min-hits 4, truth tracker: fewer particles listed, every fake of theirs real" "$py -c 'import json; a=json.load(open(\"$tmp/mix1.json\")); b=json.load(open(\"$tmp/listed-truth.json\")); assert b[\"truth_min_hits\"]==4 and b[\"particles_left_out\"]>0; assert b[\"categories_all\"][\"velo\"][\"reconstructible\"]<a[\"categories_all\"][\"velo\"][\"reconstructible\"]; assert b[\"fakes_of_unlisted_clusters\"]>0 and b[\"fakes_of_unlisted_clusters_matching_a_particle\"]==b[\"fakes_of_unlisted_clusters\"]; assert b[\"fakes_whole_truth\"]==0 and b[\"tracks\"]==a[\"tracks\"]'"
"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 10 --gec off --json "$tmp/whole.json" >/dev/null
"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 10 --gec off --truth-min-hits 4 --json "$tmp/listed.json" >/dev/null
check "validate --truth-min-hits 4: the fakes against the whole truth are the plain run's" "$py -c 'import json; a=json.load(open(\"$tmp/whole.json\")); b=json.load(open(\"$tmp/listed.json\")); assert \"fakes_whole_truth\" not in a and a[\"truth_min_hits\"]==0; assert b[\"tracks\"]==a[\"tracks\"] and b[\"fakes_whole_truth\"]==a[\"fakes\"] and b[\"fakes\"]>a[\"fakes\"]'"
"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 10 --gec off --scan-candidates 1,3 >"$tmp/scan-whole.txt"
"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 10 --gec off --scan-candidates 1,3 --truth-min-hits 4 >"$tmp/scan-listed.txt"
check "validate --scan-candidates --truth-min-hits 4: its whole-truth column is the plain scan's fakes" "[ \"\$(awk '\$1 ~ /^[13]\$/ {print \$1, \$7}' $tmp/scan-whole.txt)\" = \"\$(awk '\$1 ~ /^[13]\$/ {print \$1, \$8}' $tmp/scan-listed.txt)\" ] && [ \$(grep -c '^ *[13] ' $tmp/scan-listed.txt) -eq 2 ]"
"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 10 --gec off --truth-min-hits 5 --whole-truth-min-hits 4 --json "$tmp/listed54.json" >/dev/null
check "validate --truth-min-hits 5 --whole-truth-min-hits 4: the fakes against the 4-hit list are a --truth-min-hits 4 run's" "$py -c 'import json; a=json.load(open(\"$tmp/listed.json\")); b=json.load(open(\"$tmp/listed54.json\")); assert b[\"whole_truth_min_hits\"]==4 and b[\"tracks\"]==a[\"tracks\"] and b[\"fakes_whole_truth\"]==a[\"fakes\"] and b[\"fakes\"]>a[\"fakes\"]'"

"$vb" import --format mdf -o "$tmp/mdf.vpev" "$src/data/minbias_2018_10events.mdf" >/dev/null
check "import mdf" "[ $? -eq 0 ] && [ -s $tmp/mdf.vpev ]"

# Bad input: one line on stderr naming the file, exit 2, no output file left behind.
head -c 1000 "$src/data/minbias_2018_10events.mdf" >"$tmp/cut.mdf"
"$vb" import --format mdf -o "$tmp/out.vpev" "$tmp/cut.mdf" 2>"$tmp/err" >/dev/null
rc=$?
check "truncated MDF exits 2" "[ $rc -eq 2 ]"
check "truncated MDF: one line naming the file" "[ \$(wc -l <$tmp/err) -eq 1 ] && grep -q cut.mdf $tmp/err"
check "no half-written output" "[ ! -e $tmp/out.vpev ] && [ -z \"\$(ls $tmp | grep tmp)\" ]"
"$vb" validate --input "$src/data/bsphiphi.vpev" --backend nonsense 2>"$tmp/err" >/dev/null
check "bad option exits 2" "[ $? -eq 2 ] && [ \$(wc -l <$tmp/err) -eq 1 ]"
echo '{"x": [1,' >"$tmp/bad.json"
"$vb" info "$tmp/bad.json" 2>"$tmp/err" >/dev/null
check "malformed JSON exits 2 naming the file" "[ $? -eq 2 ] && grep -q bad.json $tmp/err"

# Outputs: "-" is standard output (what the command says for people goes to stderr), a symlink
# is written through (the link stays), a device is written directly, several outputs are all or
# nothing, an output that is an input is refused.
"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 3 --json - 2>"$tmp/err" >"$tmp/stdout.json"
check "--json -: JSON on stdout, the summary on stderr" "$py -c 'import json; j=json.load(open(\"$tmp/stdout.json\")); assert j[\"events\"]==3' && grep -q 'fake rate' $tmp/err"
echo old >"$tmp/target.json"
ln -s "$tmp/target.json" "$tmp/link.json"
"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 2 --json "$tmp/link.json" >/dev/null
check "a symlink output is written through" "[ -L $tmp/link.json ] && $py -c 'import json; assert json.load(open(\"$tmp/target.json\"))[\"events\"]==2'"
"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 2 --json /dev/null >/dev/null
check "a device output is written, not replaced" "[ \$? -eq 0 ] && [ -c /dev/null ]"
rm -f "$tmp/first.json"
"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 2 --json "$tmp/first.json" --dump-tracks "$tmp/no/such/folder/t.json" 2>"$tmp/err" >/dev/null
check "two outputs, the second impossible: exit 2, neither written" "[ \$? -eq 2 ] && [ ! -e $tmp/first.json ] && [ -z \"\$(ls $tmp | grep '\\.tmp\\.')\" ]"
cp "$src/data/minbias.vpev" "$tmp/self.vpev"
"$vb" import --format mdf -o "$tmp/self.vpev" "$tmp/self.vpev" 2>"$tmp/err" >/dev/null
check "import onto its own input refused, the input intact" "[ \$? -eq 2 ] && grep -q 'is also an input' $tmp/err && cmp -s $tmp/self.vpev $src/data/minbias.vpev"
"$vb" matrix --out - --backends scalar 2>"$tmp/err" >/dev/null
check "matrix --out - refused (it resumes from its file)" "[ \$? -eq 2 ] && [ \$(wc -l <$tmp/err) -eq 1 ]"

# MDF: a flipped payload bit is caught by the event's checksum; an empty file is refused.
$py -c "b=bytearray(open('$src/data/minbias_2018_10events.mdf','rb').read()); b[5000]^=0x10; open('$tmp/flip.mdf','wb').write(b)"
"$vb" import --format mdf -o "$tmp/flip.vpev" "$tmp/flip.mdf" 2>"$tmp/err" >/dev/null
check "MDF checksum mismatch refused, no output" "[ \$? -eq 2 ] && grep -q 'checksum mismatch' $tmp/err && [ ! -e $tmp/flip.vpev ]"
: >"$tmp/empty.mdf"
"$vb" import --format mdf -o "$tmp/empty.vpev" "$tmp/empty.mdf" 2>"$tmp/err" >/dev/null
check "empty MDF refused" "[ \$? -eq 2 ] && grep -q 'no MDF event' $tmp/err && [ ! -e $tmp/empty.vpev ]"

# Inputs that are not what their name says.
mkdir -p "$tmp/folder.vpev"
"$vb" info "$tmp/folder.vpev" 2>"$tmp/err" >/dev/null
check "a folder named .vpev: said so" "[ \$? -eq 2 ] && grep -q 'is a folder, not a .vpev file' $tmp/err"
mkfifo "$tmp/pipe.vpev"
"$vb" info "$tmp/pipe.vpev" 2>"$tmp/err" >/dev/null
check "a FIFO: not a regular file" "[ \$? -eq 2 ] && grep -q 'not a regular file' $tmp/err"
$py - "$src/data/minbias_2018_10events.mdf" "$tmp/novp.mdf" <<'PY'
import struct, sys
# Every bank's type byte changed from VP (63) to 0, checksums cleared (0: unverified).
b = bytearray(open(sys.argv[1], 'rb').read())
pos = 0
while pos < len(b):
    size = struct.unpack_from('<I', b, pos)[0]
    b[pos + 12:pos + 16] = bytes(4)
    q = pos + 20 + (b[pos + 17] & 0x0F) * 4
    while q < pos + size:
        bsize = struct.unpack_from('<H', b, q + 2)[0]
        if b[q + 4] == 63: b[q + 4] = 0
        q += (bsize + 3) // 4 * 4
    pos += size
open(sys.argv[2], 'wb').write(b)
PY
"$vb" import --format mdf -o "$tmp/novp.vpev" "$tmp/novp.mdf" 2>"$tmp/err" >/dev/null
check "an MDF without VELO banks refused" "[ \$? -eq 2 ] && grep -q 'has a VELO (type 63) raw bank' $tmp/err && [ ! -e $tmp/novp.vpev ]"

# Outputs that cannot be written are refused before the work (a benchmark may run for an hour).
for bad in "run --json $tmp/no-such-folder/run.json" "run --json $tmp/same.json --gbench-json $tmp/same.json" \
           "validate --input $src/data/bsphiphi.vpev --dump-tracks $tmp" "kernels --out $tmp/no-such-folder/k.json"; do
  "$vb" $bad 2>"$tmp/err" >"$tmp/out"
  rc=$?
  check "refused before it runs, exit 2, one line: velobench $bad" "[ $rc -eq 2 ] && [ \$(wc -l <$tmp/err) -eq 1 ] && [ ! -s $tmp/out ] && [ ! -e $tmp/same.json ]"
done

# Options out of range: one line naming the option, exit 2.
for bad in "run --events -1" "run --events 1e12" "validate --input $src/data/bsphiphi.vpev --max-events -1" "run --gec-max-sps -5" \
           "validate --input $src/data/bsphiphi.vpev --max-scatter-seeding -0.1" "validate --input $src/data/bsphiphi.vpev --max-scatter-seeding nan" \
           "validate --input $src/data/bsphiphi.vpev --seeding-rounds 0" "validate --input $src/data/bsphiphi.vpev --scan-candidates 1,3 --json $tmp/x.json" \
           "validate --input $src/data/bsphiphi.vpev --tracker truth --explain" "validate --input $src/data/bsphiphi.vpev --truth-min-hits 53" "validate --input $src/data/bsphiphi.vpev --truth-min-hits 4 --whole-truth-min-hits 4" \
           "run --min-time nan" "run --cv-threshold -1" "run --frequency-threshold nan" "matrix --min-time inf --dry-run -o $tmp/m.json" \
           "matrix --cv-threshold nan --dry-run -o $tmp/m.json" "kernels --min-time 0 -o $tmp/k.json" "probe --seconds nan" \
           "matrix --threads 1,0 --dry-run -o $tmp/m.json" "matrix --processes 0 --dry-run -o $tmp/m.json"; do
  "$vb" $bad 2>"$tmp/err" >/dev/null
  rc=$?
  check "refused with exit 2 and one line: velobench $bad" "[ $rc -eq 2 ] && [ \$(wc -l <$tmp/err) -eq 1 ]"
done

# 4D: a real Upgrade 2 event cut to every 20th particle (tests/events/data), with its hit times.
u2="$src/tests/events/data/upgrade2-event0-every20th-particle.json"
"$vb" validate --input "$u2" --scan-time-window 0,0.1 >"$tmp/scan.txt"
check "validate --scan-time-window: a row per window" "[ \$? -eq 0 ] && [ \$(grep -cE '^ +0\.(000|100) ' $tmp/scan.txt) -eq 2 ]"
"$vb" import --format velopix-json -o "$tmp/u2.vpev" "$u2" >/dev/null
check "import of timed events writes .vpev version 4" "$py -c 'b=open(\"$tmp/u2.vpev\",\"rb\").read(); assert b[8]==4'"
"$vb" validate --input "$tmp/u2.vpev" --json "$tmp/u2.json" >/dev/null
check "validate on timed events: efficiency against time, the window recorded" "$py -c 'import json; j=json.load(open(\"$tmp/u2.json\")); t=j[\"efficiency_vs_time\"]; assert sum(t[\"reconstructible\"])==j[\"categories\"][\"velo\"][\"reconstructible\"]>0; assert j[\"parameters\"][\"time_window\"]>0 and j[\"categories\"][\"velo\"][\"efficiency\"]>0.9; assert 0<=j[\"fake_rate_listed\"]<=j[\"fake_rate\"]+1e-12'"
"$vb" validate --input "$tmp/u2.vpev" --time-resolution 0.05 --json "$tmp/u2-res.json" >/dev/null
"$vb" validate --input "$tmp/u2.vpev" --time-resolution 0.05 --time-window 0.1 --json "$tmp/u2-res-w.json" >/dev/null
check "--time-resolution recorded; the window widened by it in quadrature unless given" "$py -c 'import json, math; a=json.load(open(\"$tmp/u2-res.json\"))[\"parameters\"]; b=json.load(open(\"$tmp/u2-res-w.json\"))[\"parameters\"]; assert abs(a[\"time_resolution\"]-0.05)<1e-6 and abs(a[\"time_window\"]-math.hypot(0.1, 3*math.sqrt(2)*0.05))<1e-5, a; assert abs(b[\"time_window\"]-0.1)<1e-6'"
"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 5 --json "$tmp/untimed.json" >/dev/null
check "validate on events without times: no efficiency against time" "$py -c 'import json; assert \"efficiency_vs_time\" not in json.load(open(\"$tmp/untimed.json\"))'"

finish cli
