#!/usr/bin/env bash
# Retrains the shipped feature classifier, models/classifier/default.yml: labelled segments of
# every shipped scenario in 3 variants each (every object at least 30 % and 100 pixels visible
# in every 5th frame), a random forest of 60 trees on a stratified 70/30 split with seed 1
# (anchorlab train-classifier). Run from a build made by packaging/setup.sh; rebuild afterwards
# so the binary compiles the new model in. Deterministic: same segments, same model.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
cd "$root"  # relative paths, so the sidecar names no machine's folders
build=${ANCHORLAB_BUILD_DIR:-build}
"$build/app/anchorlab" train-classifier --scenario all --variants 3 --seed 1 --trees 60 --masks pcl \
  --out models/classifier/default.yml --json models/classifier/default-training.json
