#!/usr/bin/env bash
# Runs the anchorlab executable as a user would: help, version, headless runs on the built-in
# sequence and on files, and every kind of bad input (one clear line, exit code != 0, no report
# left behind, an existing report untouched).
# Usage: cli_test.sh ANCHORLAB MAKE_TEST_MODELS PYTHON3 SOURCE_DIR
set -u
anchorlab=$1 make_models=$2 python=$3 source_dir=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0 failed=0

check() {  # check NAME CONDITION-COMMAND...
  local name=$1; shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi
}
contains() { grep -qF -- "$2" "$1" || { echo "  '$1' lacks '$2':"; sed 's/^/    /' "$1"; return 1; }; }
one_line() { [ "$(wc -l <"$1")" -eq 1 ] || { echo "  '$1' is not one line:"; cat "$1"; return 1; }; }
validate() { "$python" "$source_dir/tests/app/validate_json.py" "$source_dir/resources/schemas/$1" "$2" >"$work/validate.out" 2>&1 || { cat "$work/validate.out"; return 1; }; }

# Help and version need no display.
env -u DISPLAY -u QT_QPA_PLATFORM "$anchorlab" --help >"$work/help" 2>&1
check "--help exits 0" [ $? -eq 0 ]
check "--help lists the run verb" contains "$work/help" "run "
check "--help lists --percepts" contains "$work/help" "--percepts"
"$anchorlab" --version >"$work/version" 2>&1
check "--version" contains "$work/version" "anchorlab 0."
"$anchorlab" run --help >"$work/run_help" 2>&1
check "run --help lists --report" contains "$work/run_help" "--report"

# config prints the whole configuration in force and checks it.
printf 'matching:\n  rule:\n    threshold: 0.7\n' >"$work/threshold.yaml"
"$anchorlab" config --config "$work/threshold.yaml" >"$work/config.out" 2>&1
check "config exits 0" [ $? -eq 0 ]
check "config shows the override" contains "$work/config.out" "threshold: 0.7"
check "config shows the defaults" contains "$work/config.out" "history_length: 30"
"$anchorlab" config --config "$work/config.out" >"$work/config2.out" 2>&1
check "config output is a valid config" cmp -s "$work/config.out" "$work/config2.out"
printf 'replay:\n  sped: 2\n' >"$work/sped.yaml"
"$anchorlab" config --config "$work/sped.yaml" >/dev/null 2>"$work/config.err"
check "config names an unknown key" contains "$work/config.err" "unknown key 'replay.sped'"

# Without a display the GUI says what to do instead of aborting.
env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM "$anchorlab" >"$work/nodisplay" 2>&1
check "no display: exit 2" [ $? -eq 2 ]
check "no display: points at run" contains "$work/nodisplay" "anchorlab run"

# The main window under Qt's offscreen platform plays the whole input and quits.
QT_QPA_PLATFORM=offscreen QT_QPA_OFFSCREEN_NO_GLX=1 timeout 120 "$anchorlab" --scenario simple-occlusion --speed 0 --exit-at-end >"$work/gui" 2>&1
check "offscreen window plays to the end and exits 0" [ $? -eq 0 ]

# --screenshot plays until --after seconds of stream time, saves the whole window and quits.
QT_QPA_PLATFORM=offscreen QT_QPA_OFFSCREEN_NO_GLX=1 timeout 300 "$anchorlab" --scenario shell-game --perception oracle --speed 0 --screenshot "$work/window.png" --after 3 --export-anchors "$work/anchors.json" >"$work/shot.out" 2>&1
check "--screenshot exits 0" [ $? -eq 0 ]
check "--export-anchors matches its schema" validate anchors.schema.json "$work/anchors.json"
check "--export-anchors: the block tracked at 3 s" grep -q '"state": "tracked"' "$work/anchors.json"
check "--screenshot says where" contains "$work/shot.out" "saved the window to $work/window.png"
check "--screenshot writes a PNG" sh -c "head -c 8 '$work/window.png' | od -An -c | grep -q 'P   N   G'"
QT_QPA_PLATFORM=offscreen QT_QPA_OFFSCREEN_NO_GLX=1 "$anchorlab" --after 3 >/dev/null 2>"$work/after.err"
check "--after without --screenshot: exit 2" [ $? -eq 2 ]
check "--after without --screenshot: says so" contains "$work/after.err" "--after"

# By default the simulator plays the shell game.
"$anchorlab" run >"$work/default.out" 2>&1
check "default run exits 0" [ $? -eq 0 ]
check "default run plays the shell game" contains "$work/default.out" "input: builtin:shell-game"
check "default matcher is the shipped SVM" contains "$work/default.out" "matcher: nu-SVM (nu 0.10, INTER kernel"
check "default matcher names its model" contains "$work/default.out" "builtin:models/matcher/default.yml"
check "default run reasons with the shipped model" contains "$work/default.out" "reasoner: DDC particle filter (300 particles, seed 1, builtin:models/reasoning/shell-game.pl)"
check "default run: the block believed in its cup and re-acquired" contains "$work/default.out" "right; re-acquired as block-1"

# The built-in percept sequence, headless, with a report that matches its schema.
"$anchorlab" run --percepts builtin:tabletop --matcher rule --report "$work/builtin.json" >"$work/builtin.out" 2>&1
check "builtin run exits 0" [ $? -eq 0 ]
check "builtin run prints the summary" contains "$work/builtin.out" "80 frames"
check "builtin run names the matcher" contains "$work/builtin.out" "matcher: rule-based fallback"
check "builtin report matches its schema" validate run-report.schema.json "$work/builtin.json"
check "builtin report: 4 objects, 4 anchors" "$python" -c "
import json,sys; r=json.load(open('$work/builtin.json'))
s=r['summary']; sys.exit(0 if (s['truth_objects'],s['anchors'],s['identity_switches'])==(4,4,0) else 1)"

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
# Every shipped scenario plays through (simple-occlusion and the default shell game ran above).
for name in moving-occluded unexpected-reveal apple-skin hard-cases; do
  "$anchorlab" run --scenario "$name" --particles 50 --report "$work/$name.json" >"$work/$name.out" 2>&1
  check "scenario $name runs" [ $? -eq 0 ]
  check "scenario $name report matches its schema" validate run-report.schema.json "$work/$name.json"
done
cp "$source_dir/resources/scenarios/simple-occlusion.json" "$work/mine.json"
"$anchorlab" run --scenario "$work/mine.json" --no-reasoning >"$work/mine.out" 2>&1
check "scenario file by path" contains "$work/mine.out" "input: $work/mine.json"

# label and train: oracle labels from a scenario into a SQLite store, then the paper's 70/30
# evaluation of every kind with and without time, and a saved model that runs.
"$anchorlab" label --scenario simple-occlusion --out "$work/labels.sqlite" --csv "$work/labels.csv" >"$work/label.out" 2>&1
check "label exits 0" [ $? -eq 0 ]
check "label reports what it added" contains "$work/label.out" "added "
check "label exports CSV" contains "$work/labels.csv" "decision_id,annotator,session,frame_time_s,percept_id,anchor_id,s_class,s_color,s_position,s_size,s_time,k_s,label"
"$anchorlab" train --labels "$work/labels.sqlite" --kind all --json "$work/train.json" >"$work/train.out" 2>&1
check "train exits 0" [ $? -eq 0 ]
check "train prints columns A and B" contains "$work/train.out" "A: with time"
check "train prints every kind" contains "$work/train.out" "normal_bayes"
check "train writes JSON with 4 kinds" "$python" -c "
import json,sys; r=json.load(open('$work/train.json'))['results']
sys.exit(0 if len(r)==4 and all(0<=x['with_time']['f1']<=1 for x in r) else 1)"
"$anchorlab" train --labels "$work/labels.sqlite" --kind knn --folds 4 --json "$work/folds.json" >"$work/folds.out" 2>&1
check "train --folds exits 0" [ $? -eq 0 ]
check "train --folds prints the evaluation" contains "$work/folds.out" "4-fold cross-validation"
check "train --folds tests every pair once" "$python" -c "
import json,sys; d=json.load(open('$work/folds.json')); r=d['results'][0]
sys.exit(0 if d['folds']==4 and r['without_time']['test_samples']==d['pairs'] else 1)"
"$anchorlab" train --labels "$work/labels.sqlite" --kind knn --folds 1 >/dev/null 2>"$work/err"
check "train --folds 1: message" contains "$work/err" "--folds"
"$anchorlab" train --labels "$work/labels.sqlite" --kind knn --without-time --out "$work/knn.yml" >"$work/knn.out" 2>&1
check "train --out saves a model" [ -s "$work/knn.yml" ]
check "saved sidecar matches its schema" validate matcher-metadata.schema.json "$work/knn.yml.meta.json"
"$anchorlab" run --scenario simple-occlusion --no-reasoning --matcher "$work/knn.yml" >"$work/knn_run.out" 2>&1
check "the trained model runs" contains "$work/knn_run.out" "k-NN (k 3"
"$anchorlab" train --labels "$work/labels.sqlite" --kind all --out "$work/all.yml" >/dev/null 2>&1
check "train --kind all --out saves one model per kind" bash -c "for k in svm mlp knn normal_bayes; do [ -s '$work/all-'\$k.yml ] || exit 1; done"
printf 'not sqlite at all, just text' >"$work/junk.sqlite"
cp "$work/junk.sqlite" "$work/junk.copy"
"$anchorlab" train --labels "$work/junk.sqlite" >/dev/null 2>"$work/err"
check "corrupt label store: message" contains "$work/err" "$work/junk.sqlite"
check "corrupt label store: one line" one_line "$work/err"
"$anchorlab" label --scenario simple-occlusion --out "$work/junk.sqlite" >/dev/null 2>"$work/err"
check "corrupt label store: not overwritten" cmp -s "$work/junk.sqlite" "$work/junk.copy"

# labels: what a store holds, CSV round trip, merging, and the refusals.
"$anchorlab" labels "$work/labels.sqlite" >"$work/labels_info.out" 2>&1
check "labels exits 0" [ $? -eq 0 ]
check "labels counts decisions and the class balance" grep -qE "^$work/labels.sqlite: [0-9]+ decisions, [0-9]+ labels \([0-9]+ match, [0-9]+ no match\)" "$work/labels_info.out"
check "labels names the annotators" contains "$work/labels_info.out" "annotators: oracle"
decisions=$(sed -n 's/^.*: \([0-9]*\) decisions.*$/\1/p' "$work/labels_info.out" | head -1)
"$anchorlab" labels "$work/copy.sqlite" --import-csv "$work/labels.csv" --merge "$work/labels.sqlite" --export-csv "$work/copy.csv" >"$work/labels_copy.out" 2>&1
check "labels --import-csv --merge exits 0" [ $? -eq 0 ]
check "labels imported every decision" contains "$work/labels_copy.out" "imported $decisions decisions"
check "labels merged every decision" contains "$work/labels_copy.out" "merged $decisions decisions"
check "labels --export-csv writes both" contains "$work/labels_copy.out" "exported $((2 * decisions)) decisions"
"$anchorlab" labels "$work/copy.sqlite" --merge "$work/copy.sqlite" >/dev/null 2>"$work/err"
check "labels refuses to merge a store into itself" contains "$work/err" "into itself"
"$anchorlab" labels "$work/junk.sqlite" >/dev/null 2>"$work/err"
check "labels: a corrupt store is one line" one_line "$work/err"
check "labels: a corrupt store is left as it was" cmp -s "$work/junk.sqlite" "$work/junk.copy"
printf 'decision_id,annotator\n1,ada\n' >"$work/short.csv"
cp "$work/copy.sqlite" "$work/copy.before"
"$anchorlab" labels "$work/copy.sqlite" --import-csv "$work/short.csv" >/dev/null 2>"$work/err"
check "labels: a malformed CSV names the file" contains "$work/err" "$work/short.csv"
"$anchorlab" labels "$work/copy.sqlite" >"$work/labels_after.out" 2>&1
check "labels: a malformed CSV adds nothing" contains "$work/labels_after.out" "$((2 * decisions)) decisions"

# export and --bag: a scenario written as kinect2_bridge would publish it plays back exactly as
# the direct run does; bags that are not bags, or lack the topics, are one line.
"$anchorlab" export --scenario simple-occlusion --frames 45 --bag "$work/so.bag" >"$work/export.out" 2>&1
check "export exits 0" [ $? -eq 0 ]
check "export says what it wrote" contains "$work/export.out" "wrote 45 frames of builtin:simple-occlusion"
"$anchorlab" run --bag "$work/so.bag" --no-reasoning --report "$work/bag.json" >"$work/bag.out" 2>&1
check "run --bag exits 0" [ $? -eq 0 ]
check "bag report matches its schema" validate run-report.schema.json "$work/bag.json"
"$anchorlab" run --scenario simple-occlusion --no-reasoning --report "$work/direct.json" >/dev/null 2>&1
check "the bag gives the direct run's anchors, frame for frame" "$python" -c "
import json, sys
bag = json.load(open('$work/bag.json')); direct = json.load(open('$work/direct.json'))
assert bag['input']['kind'] == 'bag', bag['input']
b = bag['frames']; d = direct['frames'][:len(b)]
assert len(b) == 45, len(b)
decided = lambda f: [(p['anchor'], p['action']) for p in f['percepts']]
placed = lambda f: [(a['id'], [round(v, 6) for v in a['position']]) for a in f['anchors']]
sys.exit(0 if all(decided(x) == decided(y) and placed(x) == placed(y) for x, y in zip(b, d)) else 1)"
rm -f "$work/so.bag"
printf 'not a bag' >"$work/junk.bag"
"$anchorlab" run --bag "$work/junk.bag" --report "$work/junk_bag.json" >/dev/null 2>"$work/err"
check "junk bag: exit 1" [ $? -eq 1 ]
check "junk bag: one line naming it" sh -c "grep -qF '$work/junk.bag' '$work/err' && [ \$(wc -l <'$work/err') -eq 1 ]"
check "junk bag: no report" [ ! -e "$work/junk_bag.json" ]
"$anchorlab" export --scenario simple-occlusion --frames 1 --kinect2-base /other --bag "$work/other.bag" >/dev/null 2>&1
"$anchorlab" run --bag "$work/other.bag" >/dev/null 2>"$work/err"
check "bag without the topics: says what it holds" contains "$work/err" "it holds /other/qhd/camera_info"
"$anchorlab" run --bag "$work/other.bag" --resolution 4k >/dev/null 2>"$work/err"
check "bag with a bad resolution: says so" contains "$work/err" "expected sd, qhd or hd"

# --ros: live kinect2_bridge topics from a real roscore on a free loopback port, with
# `rosbag play` of an exported bag as the camera; the run ends after --ros-timeout quiet seconds.
# The player waits until every topic it plays has a subscriber (a fixed delay lost frames on a
# loaded machine) and stays after its last message (-k; on exit it drops clouds not yet sent)
# until stop_player.
play_bag() {  # play_bag BAG [--topics T...]: in the background, as $player_pid
  rosbag play -q -k --wait-for-subscribers -r 0.25 "$@" >/dev/null 2>&1 &
  player_pid=$!
}
stop_player() { kill -INT "$player_pid" 2>/dev/null; wait "$player_pid" 2>/dev/null; }
port=$("$python" -c "import socket; s=socket.socket(); s.bind(('127.0.0.1', 0)); print(s.getsockname()[1])")
export ROS_MASTER_URI="http://127.0.0.1:$port" ROS_IP=127.0.0.1 ROS_HOME="$work/ros" ROS_LOG_DIR="$work/ros"
"$anchorlab" export --scenario simple-occlusion --frames 6 --bag "$work/live.bag" >/dev/null 2>&1
setsid roscore -p "$port" >"$work/roscore.log" 2>&1 &
roscore_pid=$!
"$anchorlab" run --ros --ros-timeout 15 --no-reasoning --report "$work/live.json" >"$work/live.out" 2>&1 &
run_pid=$!
play_bag "$work/live.bag" --topics /kinect2/qhd/points /kinect2/qhd/image_color_rect \
  /kinect2/qhd/image_depth_rect /kinect2/qhd/camera_info
wait "$run_pid"
check "run --ros exits 0" [ $? -eq 0 ]
stop_player
check "run --ros report matches its schema" validate run-report.schema.json "$work/live.json"
check "run --ros anchored the live frames" "$python" -c "
import json, sys; r = json.load(open('$work/live.json'))
sys.exit(0 if r['input']['kind'] == 'ros' and len(r['frames']) >= 2 and r['summary']['anchors'] >= 2 else 1)"
# The window on live topics: it starts its own `anchorlab ros` node and monitors it; the
# screenshot and the exported anchors are of a live frame, and the node goes with the window.
QT_QPA_PLATFORM=offscreen timeout 120 "$anchorlab" --ros --no-reasoning --screenshot "$work/live.png" \
  --after 0.1 --export-anchors "$work/live-anchors.json" >"$work/window-ros.out" 2>&1 &
window_pid=$!
# The window itself is timeout's child; its node's namespace carries the window's PID.
window_app=
for _ in $(seq 50); do
  window_app=$(pgrep -P "$window_pid" -x anchorlab) && break
  sleep 0.2
done
play_bag "$work/live.bag" --topics /kinect2/qhd/points /kinect2/qhd/image_color_rect \
  /kinect2/qhd/image_depth_rect /kinect2/qhd/camera_info
wait "$window_pid"
check "the window on --ros exits 0 after its screenshot" [ $? -eq 0 ]
stop_player
check "the window on --ros saved a PNG" [ -s "$work/live.png" ]
check "the window on --ros exported the live anchors" validate anchors.schema.json "$work/live-anchors.json"
# [/] keeps pgrep -f from matching the shell that runs it (its command line holds the pattern).
check "the window's node went with it" sh -c "[ -n '$window_app' ] && ! pgrep -f '[/]anchorlab_window_$window_app' >/dev/null"

# record --ros: the live topics (and /tf_static) to a bag that plays back with the frames
# recorded; Ctrl+C stops it and keeps what it wrote; a bag that cannot be written is one line
# naming it.
"$anchorlab" record --ros --frames 6 --ros-timeout 30 --out "$work/recorded.bag" >"$work/record_ros.out" 2>"$work/record_ros.err" &
record_pid=$!
play_bag "$work/live.bag"
wait "$record_pid"
check "record --ros exits 0" [ $? -eq 0 ]
stop_player
check "record --ros says what it recorded" contains "$work/record_ros.out" "recorded 6 frames, 25 messages to $work/recorded.bag: "
"$anchorlab" run --bag "$work/recorded.bag" --no-reasoning --report "$work/recorded.json" >/dev/null 2>&1
check "run --bag of the recorded bag: its 6 frames" "$python" -c "
import json, sys; r = json.load(open('$work/recorded.json'))
sys.exit(0 if r['input']['kind'] == 'bag' and len(r['frames']) == 6 else 1)"
"$anchorlab" record --ros --ros-timeout 30 --out "$work/interrupted.bag" >"$work/interrupted.out" 2>"$work/interrupted.err" &
record_pid=$!
play_bag "$work/live.bag"
for _ in $(seq 100); do grep -q "^anchorlab record: recording$" "$work/interrupted.err" && break; sleep 0.2; done
sleep 3
kill -INT "$record_pid"
wait "$record_pid"
check "record --ros stops on Ctrl+C with exit 0" [ $? -eq 0 ]
stop_player
check "record --ros on Ctrl+C says it stopped" contains "$work/interrupted.out" "ended: stopped"
check "record --ros on Ctrl+C leaves no .active file" [ ! -e "$work/interrupted.bag.active" ]
recorded=$(sed -n 's/^recorded \([0-9]*\) frames.*/\1/p' "$work/interrupted.out")
"$anchorlab" run --bag "$work/interrupted.bag" --no-reasoning --report "$work/interrupted.json" >/dev/null 2>&1
check "run --bag of the interrupted recording: the frames it recorded" "$python" -c "
import json, sys; r = json.load(open('$work/interrupted.json'))
sys.exit(0 if len(r['frames']) == int('${recorded:-0}') >= 1 else 1)"
"$anchorlab" record --ros --out "$work/no-such-dir/out.bag" >/dev/null 2>"$work/err"
check "record --ros to an unwritable bag: exit 1" [ $? -eq 1 ]
check "record --ros to an unwritable bag: one line naming it" sh -c "grep -qF '$work/no-such-dir/out.bag' '$work/err' && [ \$(wc -l <'$work/err') -eq 1 ]"
kill -INT -- -"$roscore_pid" 2>/dev/null; wait "$roscore_pid" 2>/dev/null
rm -f "$work/recorded.bag" "$work/interrupted.bag"
unset ROS_MASTER_URI ROS_IP ROS_HOME ROS_LOG_DIR
rm -f "$work/live.bag"

# A percept file given by path, and a plain OpenCV SVM as the matcher.
"$make_models" "$work" || failed=$((failed + 1))
"$anchorlab" run --percepts "$source_dir/resources/sequences/tabletop.jsonl" \
  --matcher "$work/plain_svm.xml" --report "$work/svm.json" >"$work/svm.out" 2>&1
check "run with a plain OpenCV SVM exits 0" [ $? -eq 0 ]
check "report names the SVM" contains "$work/svm.json" "nu-SVM"
check "SVM report matches its schema" validate run-report.schema.json "$work/svm.json"
check "sidecar matches its schema" validate matcher-metadata.schema.json "$work/mlp_without_time.yml.meta.json"
"$anchorlab" run --percepts builtin:tabletop --matcher "$work/mlp_without_time.yml" >"$work/mlp.out" 2>&1
check "run with a 4-feature MLP" contains "$work/mlp.out" "MLP (4-10-15-2"

# Bad input: one line naming the file and what is wrong, exit != 0, nothing written.
expect_error() {  # expect_error NAME EXPECTED-TEXT ARGS...
  local name=$1 text=$2; shift 2
  echo '{"old": true}' >"$work/existing.json"
  "$anchorlab" run "$@" --report "$work/new.json" >"$work/out" 2>"$work/err"
  local code=$?
  check "$name: exit code != 0" [ $code -ne 0 ]
  check "$name: message" contains "$work/err" "$text"
  check "$name: one line" one_line "$work/err"
  check "$name: no report written" [ ! -e "$work/new.json" ]
  "$anchorlab" run "$@" --report "$work/existing.json" >/dev/null 2>&1
  check "$name: existing report untouched" contains "$work/existing.json" '{"old": true}'
}
head -3 "$source_dir/resources/sequences/tabletop.jsonl" >"$work/bad.jsonl"
echo '{"time":9,"percepts":[{"id":"p0","position":[0,0,0],"size":[0.1,"wide",0.1],"class":"cup","color_hsv":[0,1,1]}]}' >>"$work/bad.jsonl"
expect_error "malformed percept line" "$work/bad.jsonl:4: percepts[0].size[1]: expected a number" --percepts "$work/bad.jsonl"
printf '{"time":0,"percepts":[\n' >"$work/broken.jsonl"
expect_error "broken JSON" "$work/broken.jsonl:1: invalid JSON" --percepts "$work/broken.jsonl"
expect_error "missing percept file" "$work/none.jsonl: cannot open" --percepts "$work/none.jsonl"
expect_error "wrong feature count" "takes 7 features" --percepts builtin:tabletop --matcher "$work/svm_7_features.yml"
head -c 300 "$work/plain_svm.xml" >"$work/cut.xml"
expect_error "truncated model" "$work/cut.xml" --percepts builtin:tabletop --matcher "$work/cut.xml"
expect_error "unknown scenario" "no-such-game" --scenario no-such-game
printf '{"name": "x", "duration": 1, "fps": 0, "objects": [], "timeline": []}' >"$work/fps.json"
expect_error "bad scenario field" "$work/fps.json: /fps:" --scenario "$work/fps.json"
expect_error "bad seed" "--seed: expected a whole number" --scenario shell-game --seed minus-one
expect_error "two inputs" "give one of --percepts, --scenario, --sequence, --bag and --ros" --scenario shell-game --percepts "$work/bad.jsonl"
expect_error "bad --perception" "--perception: expected pcl or oracle, got 'magic'" --scenario simple-occlusion --perception magic
expect_error "oracle without truth" "--perception oracle needs a scenario" --percepts builtin:tabletop --perception oracle
expect_error "bad --classifier" "--classifier" --scenario simple-occlusion --classifier "magic:thing"
expect_error "missing sequence" "$work/no-such-dir" --sequence "$work/no-such-dir"
printf 'matching:\n  rule:\n    thresold: 0.5\n' >"$work/typo.yaml"
expect_error "unknown config key" "unknown key 'matching.rule.thresold'" --percepts builtin:tabletop --config "$work/typo.yaml"
printf 'anchoring:\n  history_length: [3]\n' >"$work/type.yaml"
expect_error "wrong config type" "anchoring.history_length: expected a value, got a list" --percepts builtin:tabletop --config "$work/type.yaml"
"$anchorlab" run --no-such-option >"$work/out" 2>"$work/err"
check "unknown option: exit 2" [ $? -eq 2 ]
check "unknown option: named" contains "$work/err" "no-such-option"

# train-classifier: the feature classifier from simulated segments and from a segment directory.
check "--help lists train-classifier" contains "$work/help" "train-classifier"
"$anchorlab" train-classifier --help >"$work/tc_help" 2>&1
check "train-classifier --help lists --segments" contains "$work/tc_help" "--segments"
"$anchorlab" train-classifier --scenario simple-occlusion --out "$work/cls.yml" --json "$work/cls.json" \
  --export-segments "$work/segs" >"$work/tc.out" 2>&1
check "train-classifier exits 0" [ $? -eq 0 ]
check "train-classifier prints the held-out accuracy" contains "$work/tc.out" "held-out accuracy"
check "train-classifier prints the confusion matrix" contains "$work/tc.out" "confusion (rows: true label"
check "train-classifier saves a model" [ -s "$work/cls.yml" ]
check "classifier sidecar matches its schema" validate classifier-metadata.schema.json "$work/cls.yml.meta.json"
check "train-classifier JSON: 3 labels, accuracy >= 0.95" "$python" -c "
import json,sys; r=json.load(open('$work/cls.json'))
sys.exit(0 if r['labels']==['ball','block','cup'] and r['accuracy']>=0.95 and r['train']+r['test']==r['segments'] else 1)"
check "train-classifier exports a segment directory" contains "$work/segs/segments.csv" "file,label,size_x_m,size_y_m,size_z_m"
"$anchorlab" train-classifier --segments "$work/segs" --seed 3 --trees 10 --out "$work/cls2.yml" >"$work/tc2.out" 2>&1
check "train-classifier from a segment directory" contains "$work/tc2.out" "random forest of 10 trees"
expect_tc_error() {  # expect_tc_error NAME EXPECTED-TEXT ARGS...
  local name=$1 text=$2; shift 2
  rm -f "$work/tc_new.yml"
  "$anchorlab" train-classifier "$@" --out "$work/tc_new.yml" >"$work/out" 2>"$work/err"
  local code=$?
  check "train-classifier $name: exit code != 0" [ $code -ne 0 ]
  check "train-classifier $name: message" contains "$work/err" "$text"
  check "train-classifier $name: one line" one_line "$work/err"
  check "train-classifier $name: no model written" [ ! -e "$work/tc_new.yml" ]
}
expect_tc_error "no input" "give --scenario and / or --segments"
expect_tc_error "bad variants" "--variants: expected a whole number" --scenario simple-occlusion --variants 0
expect_tc_error "bad seed" "--seed: expected a whole number" --scenario simple-occlusion --seed minus
expect_tc_error "unknown scenario" "no-such-game" --scenario no-such-game
expect_tc_error "missing segment directory" "$work/nodir: no such segment directory" --segments "$work/nodir"
mkdir -p "$work/badsegs"
cp "$work/segs/$(sed -n 2p "$work/segs/segments.csv" | cut -d, -f1)" "$work/badsegs/a.png"
printf 'file,label,size_x_m,size_y_m,size_z_m\na.png,cup,0.1,0.1,0.1\na.png,ball,0.1,wide,0.1\n' >"$work/badsegs/segments.csv"
expect_tc_error "corrupt segments.csv" "$work/badsegs/segments.csv:3: size_y_m" --segments "$work/badsegs"
printf 'file,label,size_x_m,size_y_m,size_z_m\na.png,cup,0.1,0.1,0.1\nb.png,ball,0.1,0.1,0.1\n' >"$work/badsegs/segments.csv"
expect_tc_error "missing segment image" "$work/badsegs/b.png: no such image" --segments "$work/badsegs"
printf 'not a png' >"$work/badsegs/b.png"
expect_tc_error "corrupt segment image" "$work/badsegs/b.png" --segments "$work/badsegs"
printf 'file,label,size_x_m,size_y_m,size_z_m\na.png,cup,0.1,0.1,0.1\n' >"$work/badsegs/segments.csv"
expect_tc_error "one label only" "at least two labels" --segments "$work/badsegs"
"$anchorlab" train-classifier --segments "$work/segs" --evaluate default >"$work/tc_eval.out" 2>&1
check "train-classifier --evaluate the shipped model" contains "$work/tc_eval.out" "builtin:models/classifier/default.yml"
check "the shipped model on simulated segments" grep -qE "accuracy (0\.9[5-9]|1\.0)" "$work/tc_eval.out"
head -c 2000 "$work/cls.yml" >"$work/cut_cls.yml"
cp "$work/cls.yml.meta.json" "$work/cut_cls.yml.meta.json"
expect_tc_error "truncated model to evaluate" "$work/cut_cls.yml" --segments "$work/segs" --evaluate "$work/cut_cls.yml"
expect_tc_error "--evaluate with --out" "give --evaluate or --out, not both" --segments "$work/segs" --evaluate default
"$anchorlab" train-classifier --no-such-option >"$work/out" 2>"$work/err"
check "train-classifier unknown option: exit 2" [ $? -eq 2 ]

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
check "real Kinect frame: the three standing objects become anchors" "$python" -c "
import json,sys; r=json.load(open('$work/real.json'))
sys.exit(0 if r['summary']['anchors']>=3 else 1)"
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
for bad in "--particles 0" "--no-reasoning --particles 10" "--no-reasoning --query p(X)" "--query-at 2"; do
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

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
