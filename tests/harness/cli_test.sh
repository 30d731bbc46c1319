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
check "validate JSON parameters: every row of velobench parameters, the hits and the preset" "$py -c 'import json; p=json.load(open(\"$tmp/simd.json\"))[\"parameters\"]; rows=json.load(open(\"$tmp/parameters.json\")); assert len(rows)>=18; assert set(p)=={r[\"key\"] for r in rows}|{\"hits\",\"preset\",\"tracker\"}, sorted(p); assert p[\"preset\"]==\"default\" and p[\"tracker\"]==\"simd\"'"
"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 3 --preset paper --max-scatter-3hits 0.015 --json "$tmp/paper.json" >/dev/null
check "--preset paper, an option over it" "$py -c 'import json; p=json.load(open(\"$tmp/paper.json\"))[\"parameters\"]; assert p[\"preset\"]==\"paper\" and p[\"seeding_rounds\"]==1 and not p[\"merge_segments\"] and abs(p[\"max_scatter_seeding\"]-0.1)<1e-6 and abs(p[\"max_scatter_3hits\"]-0.015)<1e-6'"
sed -n '/<!-- parameters:begin -->/,/<!-- parameters:end -->/p' "$src/README.md" | sed '1d;$d' >"$tmp/readme-table.md"
"$vb" parameters --markdown >"$tmp/table.md"
check "README's parameter table is velobench parameters --markdown" "diff -u $tmp/table.md $tmp/readme-table.md"
VELOBENCH_BACKEND=avx9000 "$vb" run --events 10 2>"$tmp/err" >/dev/null
rc=$?
check "unknown VELOBENCH_BACKEND refused with exit 2, naming the valid values" "[ $rc -eq 2 ] && [ \$(wc -l <$tmp/err) -eq 1 ] && grep -q 'avx9000' $tmp/err && grep -q 'scalar, sse, avx2, avx512, avx256, avx128' $tmp/err"
"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 2 --scan-candidates 3,5 2>"$tmp/err" >/dev/null
check "an N that is not compiled in is refused" "[ $? -eq 2 ] && grep -q 'N = 5 is not compiled in' $tmp/err"
"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 10 --explain --json "$tmp/explain.json" >/dev/null
check "validate --explain writes the losses" "$py -c 'import json; j=json.load(open(\"$tmp/explain.json\")); l=j[\"losses\"]; assert set(l)=={\"clones\",\"missed\",\"last_hit_lost\",\"fakes_by_hits\"} and l[\"missed\"][\"total\"]>=l[\"missed\"][\"no_seed\"]'"
check "dump-tracks has every event" "$py -c 'import json; j=json.load(open(\"$tmp/tracks.json\")); assert len(j[\"events\"])==10 and len(j[\"events\"][0][\"tracks\"])>0'"

"$vb" run --input "$src/data/minbias.vpev" --events 300 --json "$tmp/run.json" >/dev/null
check "run exits 0" "[ $? -eq 0 ]"
check "run JSON keys" "$py -c 'import json; j=json.load(open(\"$tmp/run.json\")); c=j[\"cells\"][0]; r=c[\"repetitions\"][0]; assert j[\"kind\"]==\"run\" and r[\"events_per_s\"]>0 and c[\"config\"][\"threads\"]==1 and c[\"config\"][\"candidates\"]==3 and r[\"events\"]==300 and c[\"tracks\"]>0; assert set(r[\"stage_seconds\"])=={\"preparation\",\"seeding\",\"extending\",\"merging\",\"fit\"}'"

"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 10 --tracker sbp-fast --json "$tmp/sbp.json" >/dev/null
check "validate --tracker sbp-fast: the configuration's values recorded" "$py -c 'import json; j=json.load(open(\"$tmp/sbp.json\")); p=j[\"parameters\"]; assert j[\"tracker\"]==\"sbp-fast\" and p[\"tracker\"]==\"sbp-fast\" and abs(p[\"sbp_phi_window\"]-3)<1e-6 and p[\"sbp_max_r2_beam\"]>0 and j[\"tracks\"]>0'"
"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 10 --tracker sbp-best --sbp-phi-window 10 --json "$tmp/sbp.json" >/dev/null
check "validate --tracker sbp-best with an option over it" "$py -c 'import json; p=json.load(open(\"$tmp/sbp.json\"))[\"parameters\"]; assert abs(p[\"sbp_phi_window\"]-10)<1e-6 and p[\"sbp_max_r2_beam\"]==0'"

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

finish cli
