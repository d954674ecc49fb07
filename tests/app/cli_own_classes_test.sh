#!/usr/bin/env bash
# A user's own classes from the command line: class labels in a label store (as the window's
# "Set class" stores them) train the feature classifier with train-classifier --labels; the
# store's summary counts them; bad stores give one line.
# Usage: $0 ANCHORLAB PYTHON3 SOURCE_DIR
set -u
anchorlab=$1 python=$2 source_dir=$3
# shellcheck source=cli_support.sh
. "$(dirname "${BASH_SOURCE[0]}")/cli_support.sh"

store=$work/labels.sqlite
"$anchorlab" labels "$store" >"$work/empty.out" 2>&1
check "labels creates the store" [ $? -eq 0 ]
check "an empty store has no class labels" contains "$work/empty.out" "class labels: 0 (none)"

# Three kinds of object, 12 patches each, drawn as RGBA PNGs (alpha = mask) the way the window
# cuts them from a frame: red round tomatoes, white flat plates, brown tall mugs.
"$python" - "$store" <<'PY'
import random, sqlite3, struct, sys, zlib

def png(width, height, pixel):
    rows = b"".join(b"\0" + b"".join(bytes(pixel(x, y)) for x in range(width))
                    for y in range(height))
    chunk = lambda kind, data: (struct.pack(">I", len(data)) + kind + data +
                                struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))

rng = random.Random(7)
def jitter(colour):
    return [max(0, min(255, c + rng.randint(-15, 15))) for c in colour]

def disc(size, colour):
    r = size / 2.0
    return png(size, size, lambda x, y: jitter(colour) + [255 if (x - r + .5) ** 2 + (y - r + .5) ** 2 <= r * r else 0])

def box(width, height, colour):
    return png(width, height, lambda x, y: jitter(colour) + [255])

kinds = {
    "tomato": lambda: (disc(rng.randint(18, 26), (40, 40, 210)), (0.07, 0.07, 0.065)),
    "plate": lambda: (box(rng.randint(44, 56), rng.randint(8, 12), (235, 235, 235)), (0.22, 0.22, 0.02)),
    "mug": lambda: (box(rng.randint(16, 20), rng.randint(22, 28), (40, 70, 120)), (0.08, 0.08, 0.10)),
}
db = sqlite3.connect(sys.argv[1])
for label, make in kinds.items():
    for i in range(12):
        patch, size = make()
        size = [s * rng.uniform(0.9, 1.1) for s in size]
        db.execute("INSERT INTO class_labels (annotator, session, frame_time_s, percept_id, label, "
                   "size_x_m, size_y_m, size_z_m, patch_png, created) VALUES "
                   "('ada', 'kitchen', ?, ?, ?, ?, ?, ?, ?, '2026-12-17T00:00:00Z')",
                   (i * 0.5, "p%d" % i, label, size[0], size[1], size[2], patch))
db.commit()
PY
check "the class labels went in" [ $? -eq 0 ]
"$anchorlab" labels "$store" >"$work/summary.out" 2>&1
check "labels counts the class labels" contains "$work/summary.out" "class labels: 36 (mug 12, plate 12, tomato 12)"

"$anchorlab" train-classifier --labels "$store" --trees 20 --out "$work/own.yml" --json "$work/own.json" >"$work/train.out" 2>&1
check "train-classifier --labels exits 0" [ $? -eq 0 ]
check "train-classifier reads the store" contains "$work/train.out" "36 segments (class labels)"
check "train-classifier trains the user's three classes" contains "$work/train.out" "36 segments, 3 labels (mug 12, plate 12, tomato 12)"
check "the held-out accuracy is high on separable objects" "$python" -c "
import json, sys; d = json.load(open('$work/own.json')); sys.exit(0 if d['labels'] == ['mug', 'plate', 'tomato'] and d['accuracy'] >= 0.9 else 1)"
check "the model's sidecar validates" validate classifier-metadata.schema.json "$work/own.yml.meta.json"
check "the sidecar names the store" contains "$work/own.yml.meta.json" "labels.sqlite (class labels)"
"$anchorlab" train-classifier --labels "$store" --evaluate "$work/own.yml" >"$work/eval.out" 2>&1
check "the saved model evaluates on the store" contains "$work/eval.out" "on 36 segments: accuracy"

# Anchoring with it: every anchor is named with the user's classes (or object, unknown).
"$anchorlab" run --scenario simple-occlusion --no-reasoning --classifier "feature:$work/own.yml" --report "$work/own-run.json" >"$work/own-run.out" 2>"$work/own-run.err"
check "a run with the user's classifier exits 0" [ $? -eq 0 ]
check "it warns of nothing" [ ! -s "$work/own-run.err" ]
check "its anchors carry the user's classes" "$python" -c "
import json, sys; d = json.load(open('$work/own-run.json'))
classes = {a['class'] for a in d['frames'][-1]['anchors']}
print(sorted(classes)); sys.exit(0 if classes and classes <= {'mug', 'plate', 'tomato', 'object'} else 1)"

# Bad stores: one line each, nothing written.
"$anchorlab" labels "$work/none.sqlite" >/dev/null 2>&1
"$anchorlab" train-classifier --labels "$work/none.sqlite" --out "$work/none.yml" >"$work/none.out" 2>"$work/none.err"
check "a store without class labels fails" [ $? -eq 1 ]
check "it says so in one line" one_line "$work/none.err"
check "it names the store" contains "$work/none.err" "none.sqlite: holds no class labels"
check "no model is written" [ ! -e "$work/none.yml" ]
"$anchorlab" train-classifier --labels "$work/missing.sqlite" >"$work/missing.out" 2>"$work/missing.err"
check "a missing store fails" [ $? -eq 1 ]
check "a missing store is named, not created" contains "$work/missing.err" "missing.sqlite: no such label store"
check "the missing store stays missing" [ ! -e "$work/missing.sqlite" ]
"$python" -c "
import sqlite3; db = sqlite3.connect('$store'); db.execute(\"UPDATE class_labels SET patch_png = x'89504e47' WHERE id = 5\"); db.commit()"
"$anchorlab" train-classifier --labels "$store" --out "$work/broken.yml" >"$work/broken.out" 2>"$work/broken.err"
check "a damaged patch fails" [ $? -eq 1 ]
check "a damaged patch is one line" one_line "$work/broken.err"
check "it names the store and the label" contains "$work/broken.err" "labels.sqlite: class label 5 (p4 at 2.00 s)"
check "no model is written from a damaged store" [ ! -e "$work/broken.yml" ]
finish
