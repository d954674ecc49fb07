#!/usr/bin/env bash
# The tracking measures of `anchorlab run` and its MOTChallenge export, as a user would check
# them: the printed line says what the report says, the two MOT files have the documented shape,
# their ids line up with the report's anchors and objects, an independent count from the files
# gives the report's figures, and bad input leaves nothing behind.
# Usage: cli_tracking_test.sh ANCHORLAB PYTHON3 SOURCE_DIR
set -u
anchorlab=$1 python=$2 source_dir=$3
# shellcheck source=cli_support.sh
. "$(dirname "${BASH_SOURCE[0]}")/cli_support.sh"
py() { "$python" - "$@" >"$work/py.out" 2>&1 || { sed 's/^/  /' "$work/py.out"; return 1; }; }

"$anchorlab" run --help >"$work/help" 2>&1
check "run --help lists --mot" contains "$work/help" "--mot <FILE>"
check "run --help lists --mot-truth" contains "$work/help" "--mot-truth <FILE>"

# A short simulated run with the simulator's truth.
"$anchorlab" run --scenario simple-occlusion --no-reasoning --report "$work/run.json" \
  --mot "$work/hyp.txt" --mot-truth "$work/gt.txt" >"$work/run.out" 2>&1
check "run with --mot exits 0" [ $? -eq 0 ]
check "the report matches its schema" validate run-report.schema.json "$work/run.json"
check "the summary keeps its first line" contains "$work/run.out" " frames, "
check "the summary prints the tracking line" contains "$work/run.out" "tracking: MOTA "
check "says where the MOT files are" contains "$work/run.out" "mot: $work/hyp.txt (ids: $work/hyp.txt.ids.csv)"
check "says where the MOT truth is" contains "$work/run.out" "mot truth: $work/gt.txt (ids: $work/gt.txt.ids.csv)"

check "the printed figures are the report's" py "$work/run.out" "$work/run.json" <<'PY'
import json, re, sys
line = next(l for l in open(sys.argv[1]) if l.startswith("tracking: "))
t = json.load(open(sys.argv[2]))["summary"]["tracking"]
m = re.match(r"tracking: MOTA (-?[\d.]+), IDF1 ([\d.]+) \(IDP ([\d.]+), IDR ([\d.]+)\), (\d+) ID "
             r"switches, (\d+) fragmentations, (\d+) misses, (\d+) false positives of (\d+) "
             r"ground-truth detections; (\d+) mostly tracked, (\d+) mostly lost of (\d+) objects$",
             line.strip())
assert m, line
printed = [float(x) for x in m.groups()[:4]] + [int(x) for x in m.groups()[4:]]
want = [round(t[k], 3) for k in ("mota", "idf1", "idp", "idr")] + [t[k] for k in (
    "id_switches", "fragmentations", "misses", "false_positives", "ground_truth",
    "mostly_tracked", "mostly_lost", "truth_trajectories")]
assert printed == want, (printed, want)
assert abs(t["mota"] - (1 - (t["misses"] + t["false_positives"] + t["id_switches"]) / t["ground_truth"])) < 1e-12
assert t["matches"] + t["misses"] == t["ground_truth"], t
assert t["matches"] + t["false_positives"] == t["hypotheses"], t
PY

# The files' shape: 10 fields, frame and id positive integers, boxes integers (-1 or a real box),
# positions numbers; sidecars "id,anchor" / "id,object" numbering 1..n.
check "MOT files have the documented shape" py "$work/hyp.txt" "$work/gt.txt" "$work/run.json" <<'PY'
import csv, json, sys
frames = len(json.load(open(sys.argv[3]))["frames"])
for path, header in ((sys.argv[1], ["id", "anchor"]), (sys.argv[2], ["id", "object"])):
    rows = [l.rstrip("\n").split(",") for l in open(path)]
    assert rows, path + " is empty"
    ids = list(csv.reader(open(path + ".ids.csv")))
    assert ids[0] == header, ids[0]
    assert [int(r[0]) for r in ids[1:]] == list(range(1, len(ids))), path
    seen = set()
    for r in rows:
        assert len(r) == 10, r
        frame, tid, left, top, width, height = map(int, r[:6])
        assert 1 <= frame <= frames and 1 <= tid < len(ids), r
        assert (frame, tid) not in seen, ("id twice in a frame", r)
        seen.add((frame, tid))
        assert width > 0 and height > 0 and left >= 0 and top >= 0, ("no box in a simulated run", r)
        assert float(r[6]) == 1.0
        [float(x) for x in r[7:]]
PY

# The ids line up: each percept of the report is one hypothesis line under its anchor's number,
# and each percept's object has a truth line under its object's number in the same frame.
check "MOT ids line up with the report" py "$work/hyp.txt" "$work/gt.txt" "$work/run.json" <<'PY'
import csv, json, sys
report = json.load(open(sys.argv[3]))
number_of_anchor = {a: int(i) for i, a in list(csv.reader(open(sys.argv[1] + ".ids.csv")))[1:]}
number_of_object = {o: int(i) for i, o in list(csv.reader(open(sys.argv[2] + ".ids.csv")))[1:]}
assert list(number_of_object) == report["input"]["truth_ids"], number_of_object
hyp = sorted((int(l.split(",")[0]), int(l.split(",")[1])) for l in open(sys.argv[1]))
gt = {(int(l.split(",")[0]), int(l.split(",")[1])) for l in open(sys.argv[2])}
want = sorted((f["frame"] + 1, number_of_anchor[p["anchor"]]) for f in report["frames"] for p in f["percepts"])
assert hyp == want, "hypothesis lines are not the report's percepts"
for f in report["frames"]:
    for p in f["percepts"]:
        if p["truth_id"] is not None:
            assert (f["frame"] + 1, number_of_object[p["truth_id"]]) in gt, (f["frame"], p)
PY

# An independent count from the files and the report's percepts: the ground truth is the truth
# file's lines; an object with a labelled percept in a frame is matched (anchors have one percept
# a frame); IDTP is the best one-to-one object-anchor pairing, by enumeration.
check "counts from the MOT files give the report's figures" py "$work/hyp.txt" "$work/gt.txt" "$work/run.json" <<'PY'
import itertools, json, sys
from collections import Counter
report = json.load(open(sys.argv[3]))
t = report["summary"]["tracking"]
gt_lines = sum(1 for _ in open(sys.argv[2]))
hyp_lines = sum(1 for _ in open(sys.argv[1]))
matched = {(f["frame"], p["truth_id"]) for f in report["frames"] for p in f["percepts"] if p["truth_id"]}
common = Counter((p["truth_id"], p["anchor"]) for f in report["frames"] for p in f["percepts"] if p["truth_id"])
objects = sorted({o for o, _ in common}); anchors = sorted({a for _, a in common})
small, large = (objects, anchors) if len(objects) <= len(anchors) else (anchors, objects)
assert len(large) <= 9, "too many for enumeration"
best = 0
for chosen in itertools.permutations(large, len(small)):
    pairs = zip(small, chosen) if small is objects else zip(chosen, small)
    best = max(best, sum(common[p] for p in pairs))
got = dict(ground_truth=gt_lines, hypotheses=hyp_lines, matches=len(matched),
           misses=gt_lines - len(matched), false_positives=hyp_lines - len(matched), idtp=best)
for k, v in got.items():
    assert t[k] == v, (k, t[k], v)
assert abs(t["idf1"] - 2 * best / (gt_lines + hyp_lines)) < 1e-12
PY
cp "$work/run.json" "$work/run_first.json"
"$anchorlab" run --scenario simple-occlusion --no-reasoning --report "$work/plain.json" >"$work/plain.out" 2>&1
check "the export changes no figure" py "$work/run_first.json" "$work/plain.json" <<'PY'
import json, sys
a, b = (json.load(open(p))["summary"] for p in sys.argv[1:3])
assert a == b, (a, b)
PY

# Recorded percepts with truth_id: tracking measured from the labelled percepts alone; the truth
# file has ids but no geometry (-1s).
"$anchorlab" run --percepts builtin:tabletop --matcher rule --mot "$work/tab.txt" --mot-truth "$work/tabgt.txt" --report "$work/tab.json" >"$work/tab.out" 2>&1
check "recorded run exits 0" [ $? -eq 0 ]
check "recorded run prints the tracking line" contains "$work/tab.out" "tracking: MOTA 1.000, IDF1 1.000"
check "recorded hypotheses have no boxes" py "$work/tab.txt" <<'PY'
import sys
assert all(l.split(",")[2:6] == ["-1"] * 4 for l in open(sys.argv[1]))
PY
check "recorded truth has no geometry" py "$work/tabgt.txt" <<'PY'
import sys
assert all(l.rstrip().split(",")[2:] == ["-1"] * 4 + ["1", "-1.0000", "-1.0000", "-1.0000"] for l in open(sys.argv[1]))
PY

# Without ground truth: no tracking line, no tracking in the report, and --mot-truth refused.
"$python" -c "
import json, sys
out = open('$work/unlabelled.jsonl', 'w')
for line in open('$source_dir/resources/sequences/tabletop.jsonl'):
    if line.startswith('#') or not line.strip():
        continue
    frame = json.loads(line)
    for p in frame['percepts']:
        p.pop('truth_id', None)
    out.write(json.dumps(frame) + '\n')
"
"$anchorlab" run --percepts "$work/unlabelled.jsonl" --matcher rule --report "$work/unl.json" --mot "$work/unl.txt" >"$work/unl.out" 2>&1
check "unlabelled run exits 0" [ $? -eq 0 ]
check "unlabelled run: no tracking line" lacks "$work/unl.out" "tracking:"
check "unlabelled report: no tracking" py "$work/unl.json" <<'PY'
import json, sys
assert "tracking" not in json.load(open(sys.argv[1]))["summary"]
PY
check "unlabelled run still exports hypotheses" [ -s "$work/unl.txt" ]
echo "keep" >"$work/keep.txt"
"$anchorlab" run --percepts "$work/unlabelled.jsonl" --matcher rule --mot "$work/none.txt" --mot-truth "$work/keep.txt" >/dev/null 2>"$work/nogt.err"
check "--mot-truth without truth: exit != 0" [ $? -ne 0 ]
check "--mot-truth without truth: one line" one_line "$work/nogt.err"
check "--mot-truth without truth: says so" contains "$work/nogt.err" "--mot-truth: $work/unlabelled.jsonl has no ground truth"
check "--mot-truth without truth: old file untouched" contains "$work/keep.txt" "keep"
check "--mot-truth without truth: no --mot file" [ ! -e "$work/none.txt" ]
"$anchorlab" run --scenario simple-occlusion --no-reasoning --mot "$work/no/such/dir/h.txt" >/dev/null 2>"$work/nodir.err"
check "unwritable --mot: exit != 0" [ $? -ne 0 ]
check "unwritable --mot: names the file" contains "$work/nodir.err" "$work/no/such/dir/h.txt"
check "unwritable --mot: no sidecar" [ ! -e "$work/no/such/dir/h.txt.ids.csv" ]


# eval-tracking: a shipped scenario and generated game 1 (3 cups, 17 s), true masks without the
# reasoner to keep it short; two processes give the figures one process gives.
"$anchorlab" eval-tracking --scenario simple-occlusion --games 1 --perception oracle --no-reasoning \
  --jobs 2 --json "$work/evalt2.json" >"$work/evalt2.out" 2>"$work/evalt2.err"
check "eval-tracking --jobs 2 exits 0" [ $? -eq 0 ]
check "eval-tracking JSON matches its schema" validate eval-tracking.schema.json "$work/evalt2.json"
check "eval-tracking prints the scenario table" contains "$work/evalt2.out" "| simple-occlusion | 241 |"
check "eval-tracking prints the game's row" contains "$work/evalt2.out" "| 1 | 3 |"
check "eval-tracking prints the pooled games" contains "$work/evalt2.out" "shell games: right holder believed and re-acquired in"
"$anchorlab" eval-tracking --scenario simple-occlusion --games 1 --perception oracle --no-reasoning \
  --jobs 1 --json "$work/evalt1.json" >"$work/evalt1.out" 2>&1
check "eval-tracking --jobs 1 exits 0" [ $? -eq 0 ]
check "eval-tracking: the same figures in one process and in two" py "$work/evalt1.json" "$work/evalt2.json" <<'PY'
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
strip = lambda r: {k: v for k, v in r.items() if k != 'seconds'}
assert [strip(r) for r in a['results']] == [strip(r) for r in b['results']], 'results differ'
assert a['totals'] == b['totals'], 'totals differ'
assert (a['jobs'], b['jobs']) == (1, 2), (a['jobs'], b['jobs'])
t = a['totals']['games']
assert t['inputs'] == 1 and t['frames'] == a['results'][1]['frames'], t
PY
"$anchorlab" eval-tracking --games -1 >/dev/null 2>"$work/err"
check "eval-tracking --games -1: exit 1" [ $? -eq 1 ]
check "eval-tracking --games -1: one line naming it" sh -c "grep -qF -- '--games: expected a whole number' '$work/err' && [ \$(wc -l <'$work/err') -eq 1 ]"

finish
