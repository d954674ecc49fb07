#!/usr/bin/env bash
# The label / labels / train / boundary verbs as a user runs them: decision kinds, sampling and
# balancing, the label store's migration from schema 1, CSV with and without the kind column,
# held-out training with the mean > 0.6 baseline, and decision-boundary pictures.
# Usage: cli_labels_test.sh ANCHORLAB PYTHON3 SOURCE_DIR
set -u
anchorlab=$1 python=$2 source_dir=$3
# shellcheck source=cli_support.sh
. "$(dirname "${BASH_SOURCE[0]}")/cli_support.sh"
is_png() { head -c 8 "$1" | od -An -c | grep -q 'P   N   G'; }

"$anchorlab" label --help >"$work/help" 2>&1
for option in --perception --routine-stride --balance --shell-games --first-variant --no-reasoning; do
  check "label --help lists $option" contains "$work/help" "$option"
done

# Oracle masks without the reasoner: quick, and every kind of the scenario counted.
"$anchorlab" label --scenario simple-occlusion --perception oracle --no-reasoning --matcher rule \
  --out "$work/oracle.sqlite" --csv "$work/oracle.csv" >"$work/oracle.out" 2>&1
check "label --perception oracle exits 0" [ $? -eq 0 ]
check "label names the perception in the session" contains "$work/oracle.out" "seed 1 oracle"
check "label prints what it added by kind" contains "$work/oracle.out" "added by kind: "
check "label labels the ball's reappearance" grep -qE "(reappearance|moved-while-hidden) [1-9]" "$work/oracle.out"
check "label --csv writes the kind column" contains "$work/oracle.csv" ",k_s,label,kind"
"$anchorlab" labels "$work/oracle.sqlite" >"$work/labels.out" 2>&1
check "labels exits 0" [ $? -eq 0 ]
for kind in merge-split moved-while-hidden reappearance twins partial-occlusion light-change routine; do
  check "labels lists kind $kind" grep -qE "^$kind +[0-9]+ +[0-9]+ +[0-9]+ +[0-9]+$" "$work/labels.out"
done
check "labels: every decision has a kind" bash -c "! grep -q '^unknown' '$work/labels.out'"
# Balanced: in every kind at most as many no-match labels as matches.
check "label balances the classes per kind" "$python" -c "
import sys
for line in open('$work/labels.out'):
    f = line.split()
    if len(f) == 5 and f[1].isdigit() and int(f[4]) > int(f[3]): sys.exit('unbalanced: ' + line)
"
# --balance 0 keeps every negative: more labels than balanced.
"$anchorlab" label --scenario simple-occlusion --perception oracle --no-reasoning --matcher rule \
  --balance 0 --routine-stride 5 --out "$work/all.sqlite" >/dev/null 2>&1
check "label --balance 0 --routine-stride 5 keeps more" "$python" -c "
import sqlite3
n = lambda p: sqlite3.connect(p).execute('select count(*) from labels').fetchone()[0]
assert n('$work/all.sqlite') > n('$work/oracle.sqlite'), (n('$work/all.sqlite'), n('$work/oracle.sqlite'))
"

# The default: PCL perception with the reasoner, as a run sees the scenario.
"$anchorlab" label --scenario simple-occlusion --matcher rule --first-variant 5 \
  --out "$work/pcl.sqlite" >"$work/pcl.out" 2>&1
check "label (PCL, reasoner) exits 0" [ $? -eq 0 ]
check "label (PCL) names pcl in the session" contains "$work/pcl.out" " pcl "
check "label --first-variant 5 plays variant 5" contains "$work/pcl.out" "simple-occlusion#5"

# A schema-1 store made with Python's sqlite3 is migrated in place, its rows kept as unknown.
"$python" - "$work/old.sqlite" <<'PY'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
db.executescript("""
CREATE TABLE meta (key TEXT PRIMARY KEY NOT NULL, value TEXT NOT NULL);
CREATE TABLE decisions (id INTEGER PRIMARY KEY AUTOINCREMENT, annotator TEXT NOT NULL,
  session TEXT NOT NULL, frame_time_s REAL NOT NULL, percept_id TEXT NOT NULL,
  k_s REAL NOT NULL, created TEXT NOT NULL);
CREATE TABLE labels (decision_id INTEGER NOT NULL REFERENCES decisions (id) ON DELETE CASCADE,
  position INTEGER NOT NULL, anchor_id TEXT NOT NULL, s_class REAL NOT NULL, s_color REAL NOT NULL,
  s_position REAL NOT NULL, s_size REAL NOT NULL, s_time REAL NOT NULL,
  label INTEGER NOT NULL CHECK (label IN (0, 1)), PRIMARY KEY (decision_id, position));
CREATE UNIQUE INDEX labels_one_match ON labels (decision_id) WHERE label = 1;
INSERT INTO meta VALUES ('schema_version', '1'), ('application', 'anchorlab-labels');
INSERT INTO decisions VALUES (1, 'Ada', 's', 0.5, 'p0', 10, '2026-01-01T00:00:00.000Z');
INSERT INTO labels VALUES (1, 0, 'cup-1', 0.9, 0.8, 0.7, 0.6, 0.5, 1), (1, 1, 'cup-2', 0.4, 0.3, 0.2, 0.1, 0.5, 0);
""")
db.commit()
PY
"$anchorlab" labels "$work/old.sqlite" >"$work/old.out" 2>&1
check "labels opens a schema-1 store" [ $? -eq 0 ]
check "migrated rows are of kind unknown" grep -qE "^unknown +1 +2 +1 +1$" "$work/old.out"
check "migration sets schema 2" "$python" -c "
import sqlite3; db = sqlite3.connect('$work/old.sqlite')
assert db.execute(\"select value from meta where key='schema_version'\").fetchone()[0] == '3'
assert db.execute('select kind from decisions').fetchone()[0] == 'unknown'
"
# A newer schema is refused with one line and left as it was.
cp "$work/old.sqlite" "$work/newer.sqlite"
"$python" -c "import sqlite3; db = sqlite3.connect('$work/newer.sqlite'); db.execute(\"update meta set value='4' where key='schema_version'\"); db.commit()"
cp "$work/newer.sqlite" "$work/newer.copy"
"$anchorlab" labels "$work/newer.sqlite" >/dev/null 2>"$work/err"
check "newer schema: exit 1" [ $? -eq 1 ]
check "newer schema: one line naming it" one_line "$work/err"
check "newer schema: says newer" contains "$work/err" "schema 4 is newer"
check "newer schema: untouched" cmp -s "$work/newer.sqlite" "$work/newer.copy"

# CSV of older builds (no kind column) still imports; kinds survive a round trip.
cut -d, -f1-13 "$work/oracle.csv" >"$work/old.csv"
"$anchorlab" labels "$work/from-old.sqlite" --import-csv "$work/old.csv" >"$work/from-old.out" 2>&1
check "old CSV imports" [ $? -eq 0 ]
check "old CSV rows are unknown" grep -qE "^unknown +[1-9]" "$work/from-old.out"
"$anchorlab" labels "$work/round.sqlite" --import-csv "$work/oracle.csv" --export-csv "$work/round.csv" >/dev/null 2>&1
check "CSV round trip keeps the kinds" "$python" -c "
import csv
a = [(r['kind'], r['label']) for r in csv.DictReader(open('$work/oracle.csv'))]
b = [(r['kind'], r['label']) for r in csv.DictReader(open('$work/round.csv'))]
assert a == b and a, (len(a), len(b))
"

# Train on one store, test on another (held out), with the untrained baseline beside it.
"$anchorlab" train --labels "$work/oracle.sqlite" --test-labels "$work/pcl.sqlite" --kind svm \
  --out "$work/svm.yml" --boundary "$work/svm.png" --json "$work/train.json" >"$work/train.out" 2>&1
check "train --test-labels exits 0" [ $? -eq 0 ]
check "train says it tests on the held-out store" contains "$work/train.out" "held-out pairs from $work/pcl.sqlite"
check "train prints the baseline row" grep -qE "^mean > 0.6 +\| +[01]\.[0-9]{4} +[01]\.[0-9]{4} \|" "$work/train.out"
check "train --json matches its schema" validate train-results.schema.json "$work/train.json"
check "train --json has the baseline on the test pairs" "$python" -c "
import json; d = json.load(open('$work/train.json'))
b = d['baseline']['with_time']; assert b['test_samples'] == d['test'], d
assert 0 <= b['accuracy'] <= 1 and 0 <= b['f1'] <= 1
"
check "train --boundary writes a PNG" is_png "$work/svm.png"
check "the sidecar matches its schema" validate matcher-metadata.schema.json "$work/svm.yml.meta.json"
"$anchorlab" train --labels "$work/oracle.sqlite" --kind all --boundary "$work/x.png" --out "$work/x.yml" >/dev/null 2>"$work/err"
check "train --boundary with all kinds: exit 1" [ $? -eq 1 ]
check "train --boundary with all kinds: one line" one_line "$work/err"
check "train --boundary with all kinds: nothing written" [ ! -e "$work/x.png" ] && [ ! -e "$work/x-svm.yml" ]
"$anchorlab" train --labels "$work/oracle.sqlite" --test-labels "$work/pcl.sqlite" --folds 3 >/dev/null 2>"$work/err"
check "train --test-labels --folds: refused" contains "$work/err" "choose one"

# boundary: a picture of any matcher.
"$anchorlab" boundary --matcher default --out "$work/default.png" >"$work/boundary.out" 2>&1
check "boundary exits 0" [ $? -eq 0 ]
check "boundary writes a PNG" is_png "$work/default.png"
"$anchorlab" boundary --matcher "$work/svm.yml" --fixed 0.9 --out "$work/svm2.png" >/dev/null 2>&1
check "boundary of a model file" is_png "$work/svm2.png"
"$anchorlab" boundary --matcher default --fixed 1.5 --out "$work/bad.png" >/dev/null 2>"$work/err"
check "boundary --fixed 1.5: exit 1, one line" bash -c "[ -s '$work/err' ] && [ \$(wc -l <'$work/err') -eq 1 ] && [ ! -e '$work/bad.png' ]"
"$anchorlab" boundary --matcher default --out "$work/no/such/dir/b.png" >/dev/null 2>"$work/err"
check "boundary to a missing folder: one line naming it" contains "$work/err" "$work/no/such/dir/b.png"

# Bad options: one line, exit 1, no store made.
for args in "--balance -1" "--routine-stride 0" "--perception magic" "--first-variant x"; do
  # shellcheck disable=SC2086
  "$anchorlab" label --scenario simple-occlusion $args --out "$work/bad.sqlite" >/dev/null 2>"$work/err"
  check "label $args: exit 1" [ $? -eq 1 ]
  check "label $args: one line" one_line "$work/err"
  check "label $args: no store" [ ! -e "$work/bad.sqlite" ]
done

finish
