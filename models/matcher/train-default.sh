#!/usr/bin/env bash
# Retrains the shipped matcher, models/matcher/default.yml, from labels of the moments that
# decide identity (anchorlab label: PCL perception and the reasoner, as a run sees the scenes;
# every reappearance, merge / split, twin, partial occlusion and light change labelled, routine
# decisions every 10th frame, classes balanced per kind), then the paper's ν-SVM with the time
# feature (anchorlab train), scored on a held-out store of variants and shell-game seeds the
# training never saw, beside the untrained "mean of the similarities > 0.6" baseline.
#
#   training: the shipped simple-occlusion (variant 0) and shell game 1 (variant 1 of the shell
#             game with 3 swaps)
#   held out:  variant 100 of simple-occlusion and shell game 105 (variant 105 of the shell game
#             with 3 swaps): seeds never looked at while choosing knobs
#
# The reasoner runs with 100 particles (the runs use 300) to keep labelling short. Run from a
# build made by packaging/setup.sh; rebuild afterwards so the binary compiles the new model in.
# The three labellers run at the same time. Deterministic: same build, same labels, same model.
# Writes its boundary picture to resources/screenshots/matcher-boundary.png.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
cd "$root"  # relative paths, so the sidecar names no machine's folders
build=${ANCHORLAB_BUILD_DIR:-build}
anchorlab="$build/app/anchorlab"
fresh() { for f in "$@"; do rm -f "$f" "$f-wal" "$f-shm"; done; }
occlusion="$build/default-labels-occlusion.sqlite"
shell="$build/default-labels-shell.sqlite"
held="$build/default-heldout.sqlite"
fresh "$occlusion" "$shell" "$held"
start=$(date +%s)
# The rule-based fallback ranks the candidates, so the labels do not depend on an earlier model.
label() { "$anchorlab" label --matcher rule --particles 100 "$@"; }
# `wait PID` fails (and so the script) when that labeller failed.
label --scenario simple-occlusion --out "$occlusion" >"$occlusion.log" &
a=$!
label --scenario none --shell-games 1 --out "$shell" >"$shell.log" &
b=$!
label --scenario simple-occlusion --first-variant 100 --shell-games 1 --first-game 105 \
  --out "$held" >"$held.log" &
c=$!
wait "$a"
wait "$b"
wait "$c"
echo "labelled in $(($(date +%s) - start)) s"
for store in "$occlusion" "$shell" "$held"; do
  "$anchorlab" labels "$store"
done
"$anchorlab" train --labels "$occlusion" --labels "$shell" --test-labels "$held" --kind svm \
  --out models/matcher/default.yml --json models/matcher/default-training.json \
  --boundary resources/screenshots/matcher-boundary.png
echo "done in $(($(date +%s) - start)) s"
