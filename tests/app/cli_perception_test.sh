#!/usr/bin/env bash
# Perception and reasoning as a user runs them: record, PCL perception against the oracle,
# recorded and real Kinect sequences, eval-perception, queries and the reasoner's errors, and
# eval-reasoning.
# Usage: $0 ANCHORLAB MAKE_TEST_MODELS PYTHON3 SOURCE_DIR
set -u
anchorlab=$1 make_models=$2 python=$3 source_dir=$4
# shellcheck source=cli_support.sh
. "$(dirname "${BASH_SOURCE[0]}")/cli_support.sh"

"$anchorlab" --help >"$work/help" 2>&1
"$anchorlab" run --scenario simple-occlusion --no-reasoning --report "$work/occlusion.json" >/dev/null 2>&1

# record: a scenario rendered into a PCD/PNG sequence directory; a foreign directory refused.
check "--help lists record" contains "$work/help" "record "
"$anchorlab" record --help >"$work/rec_help" 2>&1
check "record --help lists --out" contains "$work/rec_help" "--out"
"$anchorlab" record --scenario simple-occlusion --camera sd --frames 3 --out "$work/seq" >"$work/rec.out" 2>&1
check "record exits 0" [ $? -eq 0 ]
check "record prints frames and bytes" contains "$work/rec.out" "recorded 3 frames"
check "record prints bytes" contains "$work/rec.out" " bytes, "
check "record writes the frames" test -s "$work/seq/frame_000002.pcd" -a -s "$work/seq/frame_000002.png" -a -s "$work/seq/frame_000002_depth.png"
check "record writes camera.yaml" contains "$work/seq/camera.yaml" "format: anchorlab-pcd-sequence"
check "record writes the index" [ "$(wc -l <"$work/seq/frames.csv")" -eq 4 ]
check "record writes organized compressed PCDs" "$python" -c "
import sys; h=open('$work/seq/frame_000000.pcd','rb').read(400).decode('ascii','replace')
sys.exit(0 if 'FIELDS x y z rgba' in h and 'WIDTH 512' in h and 'HEIGHT 424' in h and 'DATA binary_compressed' in h else 1)"
"$anchorlab" record --scenario simple-occlusion --camera sd --duration 0.05 --out "$work/seq" >"$work/rec2.out" 2>&1
check "record over a recording replaces it" contains "$work/rec2.out" "recorded 2 frames"
check "record over a recording removes its old frames" [ ! -e "$work/seq/frame_000002.pcd" ]
mkdir -p "$work/foreign" && echo "mine" >"$work/foreign/notes.txt"
"$anchorlab" record --scenario simple-occlusion --frames 1 --out "$work/foreign" >"$work/out" 2>"$work/err"
check "record into a foreign directory: exit 1" [ $? -eq 1 ]
check "record into a foreign directory: message" contains "$work/err" "$work/foreign: not empty and not an anchorlab sequence"
check "record into a foreign directory: --force named" contains "$work/err" "(--force writes into it anyway)"
check "record into a foreign directory: one line" one_line "$work/err"
check "record into a foreign directory: nothing written" [ "$(ls "$work/foreign")" = "notes.txt" ]
"$anchorlab" record --scenario simple-occlusion --camera sd --frames 1 --out "$work/foreign" --force >/dev/null 2>&1
check "record --force writes into it" [ -s "$work/foreign/frame_000000.pcd" ]
check "record --force keeps the other files" contains "$work/foreign/notes.txt" "mine"
expect_record_error() {  # expect_record_error NAME CODE EXPECTED-TEXT ARGS...
  local name=$1 code=$2 text=$3; shift 3
  "$anchorlab" record "$@" >"$work/out" 2>"$work/err"
  check "record $name: exit $code" [ $? -eq "$code" ]
  check "record $name: message" contains "$work/err" "$text"
  check "record $name: one line" one_line "$work/err"
}
expect_record_error "without --out" 2 "--scenario and --out are required" --scenario simple-occlusion
expect_record_error "bad --frames" 1 "--frames: expected a whole number ≥ 1, got '0'" --scenario simple-occlusion --frames 0 --out "$work/r1"
expect_record_error "--frames and --duration" 1 "give --frames or --duration, not both" --scenario simple-occlusion --frames 2 --duration 1 --out "$work/r1"
expect_record_error "bad --camera" 1 "--camera: expected sd or qhd, got 'hd'" --scenario simple-occlusion --camera hd --out "$work/r1"
expect_record_error "unknown scenario" 1 "no-such-game" --scenario no-such-game --out "$work/r1"
check "record errors write nothing" [ ! -e "$work/r1" ]

# Perception: PCL's organized segmentation is the default; the oracle stays for evaluation.
check "scenario report: perception organized" "$python" -c "
import json,sys; r=json.load(open('$work/occlusion.json'))
sys.exit(0 if r['input']['perception']=='organized' else 1)"
"$anchorlab" run --scenario simple-occlusion --no-reasoning --perception oracle --report "$work/oracle.json" >/dev/null 2>&1
check "oracle run: perception oracle" "$python" -c "
import json,sys; r=json.load(open('$work/oracle.json'))
sys.exit(0 if r['input']['perception']=='oracle' and r['summary']['truth_objects']==3 else 1)"
check "oracle report matches its schema" validate run-report.schema.json "$work/oracle.json"
# A recorded sequence plays through perception; a corrupt frame is skipped with a warning.
"$anchorlab" record --scenario simple-occlusion --camera sd --frames 3 --out "$work/seqp" >/dev/null 2>&1
head -c 2000 "$work/seqp/frame_000001.pcd" >"$work/cut.pcd" && mv "$work/cut.pcd" "$work/seqp/frame_000001.pcd"
"$anchorlab" run --sequence "$work/seqp" --report "$work/seq.json" >"$work/seq.out" 2>"$work/seq.err"
check "sequence run exits 0" [ $? -eq 0 ]
check "sequence run: the cut frame is named" contains "$work/seq.err" "frame_000001.pcd"
check "sequence run: one warning line" one_line "$work/seq.err"
check "sequence report matches its schema" validate run-report.schema.json "$work/seq.json"
check "sequence report: 2 frames, kind sequence, 3 objects seen" "$python" -c "
import json,sys; r=json.load(open('$work/seq.json'))
ok = r['input']['kind']=='sequence' and len(r['frames'])==2 and r['summary']['anchors']>=3
sys.exit(0 if ok else 1)"
# A directory of plain organized PCDs, as PCL's own test data: the real Kinect frame.
mkdir -p "$work/real" && cp "$source_dir/tests/data/pcl/milk_cartoon_all_small_clorox.pcd" "$work/real/"
"$anchorlab" run --sequence "$work/real" --report "$work/real.json" >"$work/real.out" 2>&1
check "real Kinect frame plays" [ $? -eq 0 ]
check "real Kinect frame: the three standing objects become anchors, nothing else" "$python" -c "
import json,sys; r=json.load(open('$work/real.json'))
sys.exit(0 if r['summary']['anchors']==3 else 1)"
check "real Kinect frame report matches its schema" validate run-report.schema.json "$work/real.json"
check "real Kinect frame: the floor is the workspace's support, in the report" "$python" -c "
import json,sys; w=json.load(open('$work/real.json'))['workspace']
sys.exit(0 if w and len(w['base'])>=3 and abs(w['camera_height_m']-0.46)<0.03 else 1)"
check "real Kinect frame: the summary names the workspace" contains "$work/real.out" "workspace: support plane 0.46 m below the camera"
# A farther bound from the configuration, and the search switched off (the frame as before).
printf 'perception:\n  segmentation:\n    support: {mode: never}\n' >"$work/never.yaml"
"$anchorlab" run --sequence "$work/real" --config "$work/never.yaml" --report "$work/never.json" >"$work/never.out" 2>&1
check "support mode never: the chair wheels behind are anchored again" "$python" -c "
import json,sys; r=json.load(open('$work/never.json'))
sys.exit(0 if r['summary']['anchors']>3 and r['workspace'] is None else 1)"
# eval-perception: quality against the truth, both pipelines, JSON figures.
"$anchorlab" eval-perception --scenario simple-occlusion --every 40 --json "$work/eval.json" >"$work/eval.out" 2>&1
check "eval-perception exits 0" [ $? -eq 0 ]
check "eval-perception prints the table" contains "$work/eval.out" "simple-occlusion"
check "eval-perception JSON matches its schema" validate eval-perception.schema.json "$work/eval.json"
check "eval-perception: every visible object found" "$python" -c "
import json,sys; t=json.load(open('$work/eval.json'))['total']
sys.exit(0 if t['expected']>0 and t['found_fraction']>=0.95 and t['merged']==0 else 1)"
"$anchorlab" eval-perception --scenario simple-occlusion --every 80 --segmenter naive >"$work/evaln.out" 2>&1
check "eval-perception --segmenter naive" contains "$work/evaln.out" "voxel-ransac-kdtree"
"$anchorlab" eval-perception --segmenter magic >"$work/out" 2>"$work/err"
check "eval-perception bad segmenter: exit 1" [ $? -eq 1 ]
check "eval-perception bad segmenter: message" contains "$work/err" "--segmenter: expected organized or naive"
"$anchorlab" eval-perception --every 0 >"$work/out" 2>"$work/err"
check "eval-perception bad --every: message" contains "$work/err" "--every: expected a whole number"

# Reasoning: queries answered with probabilities, the reasoner's options, model errors at load
# (file and line, exit 1) and at run time (a warning, anchoring goes on alone).
"$anchorlab" run --scenario simple-occlusion --particles 50 --query 'occluded_by(ball-1, O)' \
  --query-at 3.5 --report "$work/query.json" >"$work/query.out" 2>&1
check "run --query exits 0" [ $? -eq 0 ]
check "run --query prints the answer" contains "$work/query.out" "occluded_by(ball-1,cup-1)"
check "run --query names the reasoner" contains "$work/query.out" "reasoner: DDC particle filter (50 particles"
check "query report matches its schema" validate run-report.schema.json "$work/query.json"
check "query report: the answer with probability 1 at 3.5 s" "$python" -c "
import json,sys; q=json.load(open('$work/query.json'))['queries'][0]
a=q['answers'][0]; sys.exit(0 if abs(q['time']-3.5)<0.04 and a['instance']=='occluded_by(ball-1,cup-1)' and a['probability']>0.99 else 1)"
check "tracked ball: belief with covariance and relation" "$python" -c "
import json,sys; r=json.load(open('$work/query.json'))
b=[a['belief'] for f in r['frames'] for a in f['anchors'] if a['id']=='ball-1' and a['state']=='tracked']
sys.exit(0 if b and b[0]['particles']==50 and len(b[0]['covariance'])==3 and b[0]['relations'][0]['object']=='cup-1' else 1)"
"$anchorlab" run --scenario simple-occlusion --no-reasoning --report "$work/alone.json" >"$work/alone.out" 2>&1
check "run --no-reasoning: reasoner none" contains "$work/alone.out" "reasoner: none"
check "run --no-reasoning: nothing tracked" "$python" -c "
import json,sys; r=json.load(open('$work/alone.json'))
sys.exit(0 if r['reasoner']=='none' and r['summary']['tracks']==0 else 1)"
printf 'pos(A):t+1 ~ val(P) <- observation(pos(A)) ~= P.\npos(A):t+1 ~ gaussian(P <- q.\n' >"$work/bad.pl"
"$anchorlab" run --scenario simple-occlusion --reasoning-model "$work/bad.pl" --report "$work/bad.json" >"$work/out" 2>"$work/err"
check "broken model: exit 1" [ $? -eq 1 ]
check "broken model: one line" one_line "$work/err"
check "broken model: file and line" contains "$work/err" "$work/bad.pl:2:"
check "broken model: no report" [ ! -e "$work/bad.json" ]
printf 'pos(A):t+1 ~ val(P) <- observation(pos(A)) ~= P.\nhidden(A):t+1 <- observation(unseen(A)) ~= true, X is foo + 1, X > 0.\n' >"$work/raises.pl"
"$anchorlab" run --scenario simple-occlusion --reasoning-model "$work/raises.pl" --report "$work/raises.json" >"$work/out" 2>"$work/err"
check "model error at run time: exit 0" [ $? -eq 0 ]
check "model error at run time: warning" contains "$work/err" "anchorlab: warning: reasoning disabled at"
check "model error at run time: report says disabled" "$python" -c "
import json,sys; r=json.load(open('$work/raises.json')); sys.exit(0 if r['reasoner'].startswith('disabled: ') and r['summary']['frames']==241 else 1)"
for bad in "--particles 0" "--no-reasoning --particles 10" "--no-reasoning --query p(X)" "--query-at 2" \
    "--threads two" "--threads -1" "--no-reasoning --threads 2"; do
  # shellcheck disable=SC2086
  "$anchorlab" run --scenario simple-occlusion $bad >"$work/out" 2>"$work/err"
  check "run $bad: exit 1" [ $? -eq 1 ]
  check "run $bad: one line" one_line "$work/err"
done
"$anchorlab" run --scenario simple-occlusion --particles 20 --query 'under((' --report "$work/badq.json" >"$work/out" 2>"$work/err"
check "bad --query: exit 1" [ $? -eq 1 ]
check "bad --query: report kept" [ -e "$work/badq.json" ]
check "bad --query: named" contains "$work/err" "--query 'under(('"
"$anchorlab" eval-reasoning --scenario none --games 1 --perception oracle --particles 30 \
  --json "$work/evalr.json" >"$work/evalr.out" 2>"$work/evalr.err"
check "eval-reasoning exits 0" [ $? -eq 0 ]
check "eval-reasoning prints the shell-game table" contains "$work/evalr.out" "| 1 | 1 | 3 |"
check "eval-reasoning JSON matches its schema" validate eval-reasoning.schema.json "$work/evalr.json"
check "eval-reasoning: the game answered right" "$python" -c "
import json,sys; g=json.load(open('$work/evalr.json'))['shell_games']; sys.exit(0 if g['right_and_reacquired']==1 and g['reacquired_without_reasoning']==0 else 1)"


finish
