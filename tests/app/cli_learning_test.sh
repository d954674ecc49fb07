#!/usr/bin/env bash
# Labels and training as a user runs them: anchorlab label, train, labels (CSV, merging,
# refusals) and train-classifier.
# Usage: $0 ANCHORLAB MAKE_TEST_MODELS PYTHON3 SOURCE_DIR
set -u
anchorlab=$1 make_models=$2 python=$3 source_dir=$4
# shellcheck source=cli_support.sh
. "$(dirname "${BASH_SOURCE[0]}")/cli_support.sh"

"$anchorlab" --help >"$work/help" 2>&1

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
expect_tc_error "no input" "give --scenario, --segments and / or --labels"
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


finish
