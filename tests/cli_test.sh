#!/usr/bin/env bash
# Command-line behaviour of velobench on the bundled data: exit codes, one-line errors naming
# the file, JSON keys, nothing half-written.
set -u
vb=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
check() {  # name, condition (command)
  if eval "$2"; then pass=$((pass + 1)); else echo "FAIL: $1"; fail=$((fail + 1)); fi
}
py=/usr/bin/python3

"$vb" info "$src/data/bsphiphi.vpev" --json --max-events 5 >"$tmp/info.json"
check "info exits 0" "[ $? -eq 0 ]"
check "info JSON keys" "$py -c 'import json,sys; j=json.load(open(\"$tmp/info.json\")); assert all(k in j for k in (\"events\",\"clusters\",\"super_pixels\",\"banks\",\"truth\",\"clusters_found\")); d=j[\"digitisation\"]; assert d[\"clusters_recovered_fraction\"]>=0.995; assert all(k in d[\"position_residual_um\"] for k in (\"rms\",\"p99\",\"max\")); assert d[\"position_residual_um\"][\"p99\"]<2.0; assert d[\"sensor_offsets_max_um\"]>0.5; assert all(k in d[\"position_residual_nominal_geometry_um\"] for k in (\"rms\",\"p99\",\"max\")); assert j[\"events\"]==5 and j[\"truth\"] is True'"

"$vb" validate --input "$src/data/bsphiphi.vpev" --tracker truth --max-events 20 --json "$tmp/truth.json" >/dev/null
check "validate truth exits 0" "[ $? -eq 0 ]"
check "truth tracker: 100% efficiency, no fakes" "$py -c 'import json; j=json.load(open(\"$tmp/truth.json\")); assert j[\"fakes\"]==0 and j[\"fake_rate\"]==0; assert all(j[\"categories\"][c][\"efficiency\"]==1.0 for c in (\"velo\",\"long\",\"from_b\",\"from_d\",\"strange\") if j[\"categories\"][c][\"reconstructible\"]>0)'"

"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 10 --json "$tmp/simd.json" --dump-tracks "$tmp/tracks.json" >/dev/null
check "validate simd exits 0" "[ $? -eq 0 ]"
check "validate JSON keys" "$py -c 'import json; j=json.load(open(\"$tmp/simd.json\")); c=j[\"categories\"][\"velo\"]; assert all(k in c for k in (\"reconstructible\",\"reconstructed\",\"efficiency\",\"clones\",\"clone_rate\",\"hit_efficiency\",\"first3_hit_efficiency\",\"last_hit_efficiency\")); assert \"categories_all\" in j and 0<=j[\"fake_rate\"]<=1'"
check "validate JSON parameters as results/README.md lists them" "$py -c 'import json; p=json.load(open(\"$tmp/simd.json\"))[\"parameters\"]; assert set(p)=={\"max_scatter_seeding\",\"max_scatter_extending\",\"max_scatter_3hits\",\"max_scatter_overlap\",\"max_scatter_overlap_seed\",\"max_skipped_planes\",\"seeding_rounds\",\"overlap_hits\",\"merge_segments\",\"merge_max_plane_gap\",\"merge_max_distance\",\"merge_max_slope_difference\",\"extend_ends\",\"overlap_seeds\",\"overlap_seed_window\",\"shared_hit_seeds\",\"shared_hit_seed_max_slope\",\"max_scatter_shared_hit_seed\",\"hits\"}, sorted(p)'"
"$vb" validate --input "$src/data/bsphiphi.vpev" --max-events 10 --explain --json "$tmp/explain.json" >/dev/null
check "validate --explain writes the losses" "$py -c 'import json; j=json.load(open(\"$tmp/explain.json\")); l=j[\"losses\"]; assert set(l)=={\"clones\",\"missed\",\"last_hit_lost\",\"fakes_by_hits\"} and l[\"missed\"][\"total\"]>=l[\"missed\"][\"no_seed\"]'"
check "dump-tracks has every event" "$py -c 'import json; j=json.load(open(\"$tmp/tracks.json\")); assert len(j[\"events\"])==10 and len(j[\"events\"][0][\"tracks\"])>0'"

"$vb" run --input "$src/data/minbias.vpev" --events 300 --json "$tmp/run.json" >/dev/null
check "run exits 0" "[ $? -eq 0 ]"
check "run JSON keys" "$py -c 'import json; j=json.load(open(\"$tmp/run.json\")); assert j[\"events_per_s\"]>0 and j[\"threads\"]==1 and j[\"candidates\"]==3 and j[\"events\"]==300 and j[\"tracks\"]>0; assert set(j[\"stage_seconds\"])=={\"preparation\",\"seeding\",\"extending\",\"merging\",\"fit\"}'"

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

echo "cli: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
