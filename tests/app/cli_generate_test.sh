#!/usr/bin/env bash
# Runs `anchorlab generate shell-game` as a user would: the file it writes matches the scenario
# schema, is the same for the same seed, takes the options it is given, and plays with
# `anchorlab run`; bad options are one line naming the option, exit code 2, nothing written.
# Usage: cli_generate_test.sh ANCHORLAB PYTHON3 SOURCE_DIR
set -u
anchorlab=$1 python=$2 source_dir=$3
# shellcheck source=cli_support.sh
. "$(dirname "${BASH_SOURCE[0]}")/cli_support.sh"
field() {  # field FILE PYTHON-EXPRESSION-OF-d EXPECTED
  local got
  got=$("$python" -c "import json,sys; d=json.load(open(sys.argv[1])); print($2)" "$1")
  [ "$got" = "$3" ] || { echo "  $2 of '$1' is '$got', expected '$3'"; return 1; }
}

"$anchorlab" generate --help >"$work/help" 2>&1
check "generate --help exits 0" [ $? -eq 0 ]
check "generate --help lists --seed" contains "$work/help" "--seed"
check "generate --help lists --colour" contains "$work/help" "--colour"
"$anchorlab" --help >"$work/main_help" 2>&1
check "--help lists the generate verb" contains "$work/main_help" "generate "

# A game from its seed alone: a valid scenario, the same for the same seed, printed or written.
"$anchorlab" generate shell-game --seed 11 --out "$work/g11.json" >"$work/g11.out" 2>&1
check "generate exits 0" [ $? -eq 0 ]
check "generate says what it wrote" contains "$work/g11.out" "wrote $work/g11.json: A generated shell game"
check "the game matches the scenario schema" validate scenario.schema.json "$work/g11.json"
check "the game has the seed" field "$work/g11.json" "d['seed']" 11
"$anchorlab" generate shell-game --seed 11 >"$work/g11.stdout" 2>"$work/g11.err"
check "without --out it prints the same document" cmp -s "$work/g11.json" "$work/g11.stdout"
"$anchorlab" generate shell-game --seed 12 --out "$work/g12.json" >/dev/null 2>&1
check "another seed, another game" bash -c "! cmp -s '$work/g11.json' '$work/g12.json'"
for seed in 0 1 2 3 4 5 6 7; do
  "$anchorlab" generate shell-game --seed $seed --out "$work/s$seed.json" >/dev/null 2>&1
  check "game $seed matches the schema" validate scenario.schema.json "$work/s$seed.json"
done

# Options fix their field.
"$anchorlab" generate shell-game --seed 11 --cups 6 --swaps 10 --speed 2 --colour blue \
  --layout arc --pairs neighbours --hidden ball --out "$work/six.json" >/dev/null 2>&1
check "generate with every option exits 0" [ $? -eq 0 ]
check "six cups and a ball" field "$work/six.json" "len(d['objects'])" 7
check "--hidden ball" field "$work/six.json" "d['objects'][-1]['class']" ball
check "--swaps 10" field "$work/six.json" "[a for a in d['timeline'] if a['action']=='shuffle'][0]['swaps']" 10
check "--speed 2 halves the swap" field "$work/six.json" "[a for a in d['timeline'] if a['action']=='shuffle'][0]['swap_duration']" 0.6
check "--pairs neighbours" field "$work/six.json" "[a for a in d['timeline'] if a['action']=='shuffle'][0]['pairs']" neighbours
check "--colour blue" field "$work/six.json" "d['objects'][0]['color']" "[0.08, 0.2, 0.75]"
check "every cup lifted" field "$work/six.json" "sum(a['action']=='lift' for a in d['timeline'])" 6
check "the six-cup game matches the schema" validate scenario.schema.json "$work/six.json"
"$anchorlab" generate shell-game --seed 11 --cups 6 --out "$work/g11six.json" >/dev/null 2>&1
check "--cups leaves the drawn swaps" field "$work/g11six.json" "[a for a in d['timeline'] if a['action']=='shuffle'][0]['swaps']" \
  "$("$python" -c "import json; d=json.load(open('$work/g11.json')); print([a for a in d['timeline'] if a['action']=='shuffle'][0]['swaps'])")"

# The file plays: a short game with the oracle's masks, headless.
"$anchorlab" generate shell-game --seed 3 --cups 3 --swaps 3 --speed 2 --out "$work/short.json" >/dev/null 2>&1
"$anchorlab" run --scenario "$work/short.json" --no-reasoning --perception oracle --report "$work/short_report.json" >"$work/short.out" 2>&1
check "run plays the generated game" [ $? -eq 0 ]
check "run names the file" contains "$work/short.out" "input: $work/short.json"
check "run's report matches its schema" validate run-report.schema.json "$work/short_report.json"
check "the run saw the cups and the object" "$python" -c "
import json,sys; r=json.load(open('$work/short_report.json'))
sys.exit(0 if r['summary']['truth_objects']==4 else 1)"

# Bad options: one line naming the option, exit code 2, nothing written, an old file kept.
expect_refused() {  # expect_refused NAME TEXT ARGS...
  local name=$1 text=$2; shift 2
  rm -f "$work/bad.json"
  "$anchorlab" generate "$@" --out "$work/bad.json" >"$work/bad.out" 2>"$work/bad.err"
  check "$name: exit 2" [ $? -eq 2 ]
  check "$name: one line" one_line "$work/bad.err"
  check "$name: names it" contains "$work/bad.err" "$text"
  check "$name: nothing written" [ ! -e "$work/bad.json" ]
}
expect_refused "no seed" "--seed: missing" shell-game
expect_refused "negative seed" "--seed: expected a whole number" shell-game --seed -1
expect_refused "too many cups" "--cups: expected a whole number from 3 to 6, got '9'" shell-game --seed 1 --cups 9
expect_refused "two cups" "--cups:" shell-game --seed 1 --cups 2
expect_refused "no swaps" "--swaps: expected a whole number from 1 to 20, got '0'" shell-game --seed 1 --swaps 0
expect_refused "too fast" "--speed: expected a factor from 0.5 to 2, got '3'" shell-game --seed 1 --speed 3
expect_refused "speed not a number" "--speed:" shell-game --seed 1 --speed fast
expect_refused "unknown colour" "--colour: unknown colour 'mauve'" shell-game --seed 1 --colour mauve
expect_refused "unknown layout" "--layout: expected row or arc, got 'circle'" shell-game --seed 1 --layout circle
expect_refused "unknown pairs" "--pairs: expected any or neighbours" shell-game --seed 1 --pairs far
expect_refused "unknown hidden" "--hidden: expected block or ball" shell-game --seed 1 --hidden apple
expect_refused "unknown kind" "unknown kind 'maze'" maze --seed 1
expect_refused "no kind" "say what to generate" --seed 1
expect_refused "unknown option" "Unknown option 'cup'" shell-game --seed 1 --cup 4
cp "$work/g11.json" "$work/keep.json"
"$anchorlab" generate shell-game --seed 5 --cups 8 --out "$work/keep.json" >/dev/null 2>&1
check "a refused game leaves the old file" cmp -s "$work/g11.json" "$work/keep.json"
"$anchorlab" generate shell-game --seed 5 --out "$work/missing/dir/g.json" >/dev/null 2>"$work/nodir.err"
check "unwritable --out: exit 1" [ $? -eq 1 ]
check "unwritable --out: one line" one_line "$work/nodir.err"
check "unwritable --out: names the file" contains "$work/nodir.err" "$work/missing/dir/g.json"

finish
