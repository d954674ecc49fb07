#!/usr/bin/env bash
# The showcase as a user first runs it: `anchorlab run` with no options plays the shell game
# with PCL perception, the shipped models and the reasoner; one anchor per object, no identity
# switch, and the block believed in its cup and re-acquired.
# Usage: $0 ANCHORLAB MAKE_TEST_MODELS PYTHON3 SOURCE_DIR
set -u
anchorlab=$1 python=$3 source_dir=$4
# shellcheck source=cli_support.sh
. "$(dirname "${BASH_SOURCE[0]}")/cli_support.sh"

# By default the simulator plays the shell game.
"$anchorlab" run --report "$work/default.json" >"$work/default.out" 2>&1
check "default run exits 0" [ $? -eq 0 ]
check "default run plays the shell game" contains "$work/default.out" "input: builtin:shell-game"
check "default matcher is the shipped SVM" contains "$work/default.out" "matcher: nu-SVM (nu 0.10, INTER kernel"
check "default matcher names its model" contains "$work/default.out" "builtin:models/matcher/default.yml"
check "default run reasons with the shipped model" contains "$work/default.out" "reasoner: DDC particle filter (300 particles, "
check "default run's reasoner steps on one thread per core" contains "$work/default.out" "particles, $(nproc) thread"
check "default run's reasoner has seed 1 and the shipped model" contains "$work/default.out" "seed 1, builtin:models/reasoning/shell-game.pl)"
check "default run: the block believed in its cup and re-acquired" contains "$work/default.out" "right; re-acquired as block-1"
# Three identical cups and a block, and nothing brought in: four anchors, no phantom cup.
check "default run: one anchor per object" contains "$work/default.out" "4 anchors (4 acquire,"
check "default run: no spurious acquisition" contains "$work/default.out" "0 spurious acquisitions"
check "default run: no identity switch" contains "$work/default.out" "truth: 4 objects, 0 identity switches"
# PCL segments two touching cups as one during the shuffle: the cup without a percept is kept,
# merged with the one that has the segment, and comes back under its own id.
check "default run: PCL merged two cups, and both kept their anchors" "$python" -c "
import json,sys; r=json.load(open('$work/default.json'))
merged=[(f['frame'],a['id'],a['merged_with']) for f in r['frames'] for a in f['anchors'] if 'merged_with' in a]
cups={a['id'] for f in r['frames'] for a in f['anchors'] if a['class']=='cup'}
sys.exit(0 if merged and all(m[1].startswith('cup-') and m[2].startswith('cup-') for m in merged) and cups=={'cup-1','cup-2','cup-3'} else 1)"

finish
