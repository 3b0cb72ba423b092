# checks.sh — the assertions of the shell tests (sourced; not a test itself).
# check "what" command...   counts a pass when the command succeeds, else prints FAIL
# contains TEXT PART, starts TEXT PREFIX, is GOT WANT, one_line TEXT
passed=0 failed=0
check() {
  local what=$1; shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $what" >&2; fi
}
contains() { [[ "$1" == *"$2"* ]] || { echo "  '$1' does not contain '$2'" >&2; return 1; }; }
starts() { [[ "$1" == "$2"* ]] || { echo "  '$1' does not start with '$2'" >&2; return 1; }; }
is() { [ "$1" = "$2" ] || { echo "  got  '$1'" >&2; echo "  want '$2'" >&2; return 1; }; }
one_line() { [ "$(printf '%s\n' "$1" | wc -l)" -eq 1 ] || { echo "  not one line: '$1'" >&2; return 1; }; }
