#!/usr/bin/env bash
# Headless runs as a user makes them: a simulated scenario's report and its seeds, and every
# shipped scenario (the default run is cli_default_test.sh).
# Usage: $0 ANCHORLAB MAKE_TEST_MODELS PYTHON3 SOURCE_DIR
set -u
anchorlab=$1 make_models=$2 python=$3 source_dir=$4
# shellcheck source=cli_support.sh
. "$(dirname "${BASH_SOURCE[0]}")/cli_support.sh"

# A simulated scenario, rendered and segmented by ground truth, with a report that matches its
# schema; the same seed gives the same report, another seed another one.
"$anchorlab" run --scenario simple-occlusion --particles 50 --report "$work/occlusion.json" >"$work/occlusion.out" 2>&1
check "scenario run exits 0" [ $? -eq 0 ]
check "scenario run names its input" contains "$work/occlusion.out" "input: builtin:simple-occlusion"
check "scenario report matches its schema" validate run-report.schema.json "$work/occlusion.json"
check "scenario report: kind scenario, 3 objects" "$python" -c "
import json,sys; r=json.load(open('$work/occlusion.json'))
sys.exit(0 if r['input']['kind']=='scenario' and r['summary']['truth_objects']==3 else 1)"
"$anchorlab" run --scenario simple-occlusion --particles 50 --report "$work/occlusion2.json" >/dev/null 2>&1
check "same seed, same report" cmp -s "$work/occlusion.json" "$work/occlusion2.json"
"$anchorlab" run --scenario simple-occlusion --particles 50 --seed 99 --report "$work/occlusion3.json" >/dev/null 2>&1
check "another seed, another report" bash -c "! cmp -s '$work/occlusion.json' '$work/occlusion3.json'"
# Every shipped scenario plays through (simple-occlusion ran above, the shell game in
# cli_default_test.sh).
for name in moving-occluded unexpected-reveal apple-skin hard-cases; do
  "$anchorlab" run --scenario "$name" --particles 50 --report "$work/$name.json" >"$work/$name.out" 2>&1
  check "scenario $name runs" [ $? -eq 0 ]
  check "scenario $name report matches its schema" validate run-report.schema.json "$work/$name.json"
done
cp "$source_dir/resources/scenarios/simple-occlusion.json" "$work/mine.json"
"$anchorlab" run --scenario "$work/mine.json" --no-reasoning >"$work/mine.out" 2>&1
check "scenario file by path" contains "$work/mine.out" "input: $work/mine.json"

finish
