# Shared by the tests/app/cli_*_test.sh scripts, which run the anchorlab executable as a user
# would. Sourced after setting: anchorlab (the binary), python (python3), source_dir (the
# repository). Gives a scratch folder $work (removed on exit), check NAME CONDITION... and
# the conditions below, and finish, which prints "N passed, N failed" and sets the exit code.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0 failed=0

check() {  # check NAME CONDITION-COMMAND...
  local name=$1; shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi
}
contains() { grep -qF -- "$2" "$1" || { echo "  '$1' lacks '$2':"; sed 's/^/    /' "$1"; return 1; }; }
lacks() { ! grep -qF -- "$2" "$1" || { echo "  '$1' has '$2'"; return 1; }; }
one_line() { [ "$(wc -l <"$1")" -eq 1 ] || { echo "  '$1' is not one line:"; cat "$1"; return 1; }; }
validate() { "$python" "$source_dir/tests/app/validate_json.py" "$source_dir/resources/schemas/$1" "$2" >"$work/validate.out" 2>&1 || { cat "$work/validate.out"; return 1; }; }
finish() { echo "$passed passed, $failed failed"; [ "$failed" -eq 0 ]; }
