#!/usr/bin/env bash
# The long fuzzing campaign (issue 18, README "Fuzzing"): runs each target of a libFuzzer build
# until it has executed RUNS inputs or SECONDS have passed, whichever comes first, on a scratch
# copy of its corpus, and prints one line per target: runs, seconds, and either "clean" or the
# file of the input that failed. Kept inputs that found new coverage stay in the scratch
# directory; `-merge=1` folds them into tests/fuzz/corpus/ (README).
#
#   tests/fuzz/campaign.sh [--build DIR] [--runs N] [--seconds S] [--work DIR] [target...]
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$root/build-fuzz runs=1000000 seconds=1800 work=${TMPDIR:-/tmp}/anchorlab-fuzz
targets=()
while [ $# -gt 0 ]; do
  case $1 in
    --build) build=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --seconds) seconds=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    -*) echo "campaign.sh: unknown option $1" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
if [ ${#targets[@]} -eq 0 ]; then
  for corpus in "$root"/tests/fuzz/corpus/*/; do targets+=("$(basename "$corpus")"); done
fi
# SWI-Prolog keeps its runtime's allocations to the end (tests/sanitizer.supp).
export LSAN_OPTIONS="suppressions=$root/tests/sanitizer.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
status=0
printf '%-20s %12s %8s  %s\n' target runs seconds result
for target in "${targets[@]}"; do
  binary=$build/tests/fuzz/anchorlab_fuzz_$target
  if [ ! -x "$binary" ]; then
    echo "campaign.sh: $binary is not built (configure with -DANCHORLAB_FUZZ=ON)" >&2
    exit 2
  fi
  corpus=$work/$target/corpus artifacts=$work/$target/artifacts/
  mkdir -p "$corpus" "$artifacts"
  cp -n "$root"/tests/fuzz/corpus/"$target"/* "$corpus"/ 2>/dev/null
  if [ "$target" = ddc_model ]; then  # seeded from the shipped models (tests/fuzz/CMakeLists.txt)
    cp -n "$root"/models/reasoning/*.pl "$build"/tests/fuzz/ddc_model_seeds/*.pl "$corpus"/
  fi
  start=$(date +%s)
  "$binary" -runs="$runs" -max_total_time="$seconds" -rss_limit_mb=4096 -timeout=20 \
    -print_final_stats=1 -artifact_prefix="$artifacts" "$corpus" >"$work/$target/log" 2>&1
  rc=$?
  elapsed=$(($(date +%s) - start))
  done_runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/$target/log" | grep -o '[0-9]*$')
  if [ $rc -eq 0 ]; then
    result=clean
  else
    result="FOUND $(ls -t "$artifacts" | head -1 | sed "s|^|$artifacts|") (log $work/$target/log)"
    status=1
  fi
  printf '%-20s %12s %8s  %s\n' "$target" "${done_runs:-?}" "$elapsed" "$result"
done
exit $status
