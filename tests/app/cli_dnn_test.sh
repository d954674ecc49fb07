#!/usr/bin/env bash
# The README's worked example of --classifier dnn:MODEL[,LABELS], end to end: the test writes a
# real tiny Darknet network (a 1 × 1 convolution that tells red, blue and green apart), runs the
# exact command of the example on simple-occlusion, and checks that the anchors take the
# network's classes and the reasoner answers with them; then the fallback rules: labels outside
# known_labels answered by the feature classifier (one warning per label), a truncated weights
# file one warning line naming it and the feature classifier instead, or exit 1 without fallback.
# Usage: cli_dnn_test.sh ANCHORLAB PYTHON3 SOURCE_DIR
set -u
anchorlab=$1 python=$2 source_dir=$3
# shellcheck source=cli_support.sh
. "$(dirname "${BASH_SOURCE[0]}")/cli_support.sh"
py() { "$python" - "$@" >"$work/py.out" 2>&1 || { sed 's/^/  /' "$work/py.out"; return 1; }; }

# The model, as the README shows it: an 8 × 8 × 3 input, one 1 × 1 convolution with three
# filters, global average pooling and a softmax.
model=$work/model
mkdir -p "$model"
cat >"$model/tiny.cfg" <<'CFG'
[net]
width=8
height=8
channels=3

[convolutional]
filters=3
size=1
stride=1
pad=0
activation=linear

[avgpool]

[softmax]
CFG
# Darknet weights: int32 major, minor, revision (0.2.0, so a uint64 'seen' follows), then per
# layer the biases and the weights as float32, filter by filter, channel by channel (B, G, R).
# With inputs scaled to [0, 1]: 4R − 2G − 2B, 4B − 2R − 2G, 4G − 2R − 2B.
"$python" - "$model/tiny.weights" <<'PY'
import struct, sys
with open(sys.argv[1], "wb") as out:
    out.write(struct.pack("<iiiQ", 0, 2, 0, 0))
    out.write(struct.pack("<3f", 0, 0, 0))
    out.write(struct.pack("<9f", -2, -2, 4, 4, -2, -2, -2, 4, -2))
PY
printf 'red-thing\nblue-thing\ngreen-thing\n' >"$model/tiny.labels"
cat >"$work/dnn.yaml" <<'YAML'
perception:
  classifier:
    known_labels: red-thing, blue-thing, green-thing
    dnn:
      input_width: 8
      input_height: 8
      scale: 0.00392156862745098
YAML
check "the weights file is 68 bytes (24 of header, 3 biases, 9 weights)" [ "$(wc -c <"$model/tiny.weights")" -eq 68 ]
check "the README shows these files as written here" py "$source_dir/README.md" "$model/tiny.cfg" "$model/tiny.labels" "$work/dnn.yaml" <<'PY'
import sys
readme = open(sys.argv[1], encoding="utf-8").read()
for path in sys.argv[2:]:
    assert "\n" + open(path).read() + "```" in readme, path + " is not in the README"
PY

# The example: the network names the red cup, the blue ball and the green block.
"$anchorlab" run --scenario simple-occlusion --config "$work/dnn.yaml" \
  --classifier "dnn:$model/tiny.weights" --query 'occluded_by(blue-thing-1, O)' --query-at 3.5 \
  --report "$work/dnn.json" >"$work/dnn.out" 2>"$work/dnn.err"
check "dnn run exits 0" [ $? -eq 0 ]
check "dnn run: no warning (the network answered every segment)" [ ! -s "$work/dnn.err" ]
check "dnn run: the query answered with the network's classes" contains "$work/dnn.out" "occluded_by(blue-thing-1,red-thing-1)    1.000"
check "dnn run: the usual summary" contains "$work/dnn.out" "241 frames, 648 percepts, 3 anchors (3 acquire, 645 re-acquire)"
check "dnn report matches its schema" validate run-report.schema.json "$work/dnn.json"
check "dnn report: each object's anchor is named after the network's class" py "$work/dnn.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
want = {"cup": "red-thing-1", "ball": "blue-thing-1", "block": "green-thing-1"}
got = r["summary"]["tracking"]["track_of_truth"]
assert got == want, got
anchors = {(a["id"], a["class"]) for f in r["frames"] for a in f["anchors"]}
assert anchors == {(v, v[:-2]) for v in want.values()}, anchors
percepts = [p for f in r["frames"] for p in f["percepts"]]
assert len(percepts) == 648 and all(want[p["truth_id"]] == p["anchor"] for p in percepts)
assert r["summary"]["identity_switches"] == 0
PY
check "dnn report: the query's answer" py "$work/dnn.json" <<'PY'
import json, sys
q = json.load(open(sys.argv[1]))["queries"][0]
a = q["answers"][0]
assert a["instance"] == "occluded_by(blue-thing-1,red-thing-1)" and a["probability"] > 0.99, q
PY

# The fallback rules, on the scenario's objects standing still for half a second (16 frames).
"$python" - "$source_dir/resources/scenarios/simple-occlusion.json" "$work/short.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s["duration"] = 0.5
s["timeline"] = []
s.pop("$schema", None)
json.dump(s, open(sys.argv[2], "w"))
PY
classes_are() {  # classes_are REPORT CLASS... : the anchors' classes, sorted
  py "$@" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
got = sorted({a["class"] for f in r["frames"] for a in f["anchors"]})
assert got == sorted(sys.argv[2:]), got
PY
}
# Without known_labels the system knows only the shipped classifier's labels: every answer of
# the network is unknown and the feature classifier answers, one warning per label. An
# explicit labels file (",LABELS") elsewhere is read in place of the one beside the model.
printf 'perception:\n  classifier:\n    dnn: {input_width: 8, input_height: 8, scale: 0.00392156862745098}\n' >"$work/bare.yaml"
mkdir -p "$work/names" && cp "$model/tiny.labels" "$work/names/colours.txt"
"$anchorlab" run --scenario "$work/short.json" --no-reasoning --config "$work/bare.yaml" \
  --classifier "dnn:$model/tiny.weights,$work/names/colours.txt" --report "$work/bare.json" \
  >"$work/bare.out" 2>"$work/bare.err"
check "no known_labels: exit 0" [ $? -eq 0 ]
check "no known_labels: one warning per label" [ "$(wc -l <"$work/bare.err")" -eq 3 ]
for label in red-thing blue-thing green-thing; do
  check "no known_labels: '$label' unknown" contains "$work/bare.err" "anchorlab: warning: DNN $model/tiny.weights (3 labels, 8×8 input) answered '$label', a label anchorlab does not know; using feature random forest"
done
check "no known_labels: the feature classifier's classes" classes_are "$work/bare.json" block ball cup

# A truncated weights file: one warning line naming it, and the feature classifier runs.
head -c 40 "$model/tiny.weights" >"$model/cut.weights" && cp "$model/tiny.cfg" "$model/cut.cfg"
"$anchorlab" run --scenario "$work/short.json" --no-reasoning --config "$work/dnn.yaml" \
  --classifier "dnn:$model/cut.weights,$model/tiny.labels" --report "$work/cut.json" \
  >"$work/cut.out" 2>"$work/cut.err"
check "truncated weights: exit 0" [ $? -eq 0 ]
check "truncated weights: one line" one_line "$work/cut.err"
check "truncated weights: the file and the sizes named" contains "$work/cut.err" "anchorlab: warning: $model/cut.weights: truncated Darknet weights: 40 bytes, the .cfg's layers need 68; using feature random forest (60 trees, 6 labels, or unknown) builtin:models/classifier/default.yml instead"
check "truncated weights: the feature classifier's classes" classes_are "$work/cut.json" block ball cup
# With fallback: false the same file is an error: exit 1, one line, no report.
sed 's/^  classifier:$/&\n    fallback: false/' "$work/dnn.yaml" >"$work/strict.yaml"
check "strict.yaml sets fallback: false" contains "$work/strict.yaml" "    fallback: false"
"$anchorlab" run --scenario "$work/short.json" --no-reasoning --config "$work/strict.yaml" \
  --classifier "dnn:$model/cut.weights,$model/tiny.labels" --report "$work/strict.json" \
  >"$work/strict.out" 2>"$work/strict.err"
check "truncated weights, fallback false: exit 1" [ $? -eq 1 ]
check "truncated weights, fallback false: one line" one_line "$work/strict.err"
check "truncated weights, fallback false: named" contains "$work/strict.err" "anchorlab run: $model/cut.weights: truncated Darknet weights: 40 bytes, the .cfg's layers need 68"
check "truncated weights, fallback false: no report" [ ! -e "$work/strict.json" ]
# And the full weights file with fallback false: the network alone, the same classes.
"$anchorlab" run --scenario "$work/short.json" --no-reasoning --config "$work/strict.yaml" \
  --classifier "dnn:$model/tiny.weights" --report "$work/alone.json" >"$work/alone.out" 2>"$work/alone.err"
check "fallback false: exit 0" [ $? -eq 0 ]
check "fallback false: no warning" [ ! -s "$work/alone.err" ]
check "fallback false: the network's classes" classes_are "$work/alone.json" red-thing blue-thing green-thing

finish
