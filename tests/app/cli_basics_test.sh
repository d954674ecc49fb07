#!/usr/bin/env bash
# The anchorlab executable as a user runs it: help, version, config, the window offscreen, the
# built-in percept sequence, matcher models, and every kind of bad input (one clear line, exit
# code != 0, no report left behind, an existing report untouched).
# Usage: $0 ANCHORLAB MAKE_TEST_MODELS PYTHON3 SOURCE_DIR
set -u
anchorlab=$1 make_models=$2 python=$3 source_dir=$4
# shellcheck source=cli_support.sh
. "$(dirname "${BASH_SOURCE[0]}")/cli_support.sh"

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
QT_QPA_PLATFORM=offscreen QT_QPA_OFFSCREEN_NO_GLX=1 timeout 300 "$anchorlab" --scenario simple-occlusion --particles 50 --speed 0 --exit-at-end >"$work/gui" 2>&1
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

# The built-in percept sequence, headless, with a report that matches its schema.
"$anchorlab" run --percepts builtin:tabletop --matcher rule --report "$work/builtin.json" >"$work/builtin.out" 2>&1
check "builtin run exits 0" [ $? -eq 0 ]
check "builtin run prints the summary" contains "$work/builtin.out" "80 frames"
check "builtin run names the matcher" contains "$work/builtin.out" "matcher: rule-based fallback"
check "builtin report matches its schema" validate run-report.schema.json "$work/builtin.json"
check "builtin report: 4 objects, 4 anchors" "$python" -c "
import json,sys; r=json.load(open('$work/builtin.json'))
s=r['summary']; sys.exit(0 if (s['truth_objects'],s['anchors'],s['identity_switches'])==(4,4,0) else 1)"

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


finish
