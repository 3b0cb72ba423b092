#!/usr/bin/env bash
# The vehsim executable as a user meets it: options, scripts and their
# arguments, one-line errors with file:line and a non-zero status, the prompt
# fed through a pipe, and an installed copy finding its own Lua modules.
# Usage: test_cli.sh PATH/TO/vehsim
set -u
VEHSIM=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/checks.sh"   # check, contains

out=$("$VEHSIM" --version); check "--version" contains "$out" "vehsim 0."
out=$("$VEHSIM" --help); check "--help" contains "$out" "usage: vehsim"
out=$("$VEHSIM" -e 'print(1 + 1)'); check "-e runs code" [ "$out" = "2" ]
out=$("$VEHSIM" -e 'print(vs == require "vehsim", type(require("lfs").dir))')
check "vs preloaded, lfs available" [ "$out" = "true	function" ]

cat > "$tmp/args.lua" <<'LUA'
local a, b = ...
print(arg[0]:match("args.lua$") ~= nil, arg[1], arg[2], a, b, #arg)
LUA
out=$("$VEHSIM" "$tmp/args.lua" one two); check "script arguments" [ "$out" = "true	one	two	one	two	2" ]

printf 'local x = 1\n\nerror("boom")\n' > "$tmp/fail.lua"
err=$("$VEHSIM" "$tmp/fail.lua" 2>&1 >/dev/null); rc=$?
check "error exit status" [ $rc -eq 1 ]
check "error is file:line: message" [ "$err" = "$tmp/fail.lua:3: boom" ]

printf 'local ok = 1\nlocal r = vs.route{ x = {0, 1}, y = {0, 0} }\n' > "$tmp/cerr.lua"
err=$("$VEHSIM" "$tmp/cerr.lua" 2>&1 >/dev/null); rc=$?
check "engine error status" [ $rc -eq 1 ]
check "engine error names the user's line" contains "$err" "cerr.lua:2: route: 2 points"
check "engine error is one line" [ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ]

printf 'x = = 1\n' > "$tmp/syntax.lua"
err=$("$VEHSIM" "$tmp/syntax.lua" 2>&1 >/dev/null); rc=$?
check "syntax error status" [ $rc -eq 1 ]
check "syntax error names file:line" contains "$err" "syntax.lua:1:"

"$VEHSIM" --bogus >/dev/null 2>&1; rc=$?
check "unknown option status 2" [ $rc -eq 2 ]
err=$("$VEHSIM" "$tmp/missing.lua" 2>&1); rc=$?
check "missing script" [ $rc -eq 1 ]
check "missing script message" contains "$err" "missing.lua"

# the prompt through a pipe: expressions print, statements continue over
# lines, errors are reported and the session goes on
out=$(printf 'x = 1 +\n  41\nx\nerror("oops")\nfor i = 1, 2 do\n  io.write(i, ";")\nend\n{ a = 1 }\n=x * 2\n' |
      "$VEHSIM" -i 2>"$tmp/prompt.err")
check "prompt continues an incomplete statement" contains "$out" "42"
check "prompt keeps going after an error" contains "$out" "1;2;"
check "prompt prints tables" contains "$out" "{ a = 1 }"
check "prompt '=expr'" contains "$out" "84"
check "prompt reports the error" contains "$(cat "$tmp/prompt.err")" "stdin:1: oops"

# an installed copy finds its modules under its own prefix, from anywhere
build_dir=$(dirname "$VEHSIM")
if cmake --install "$build_dir" --prefix "$tmp/prefix" >/dev/null 2>&1; then
  out=$(cd / && "$tmp/prefix/bin/vehsim" -e 'print(package.searchpath("vehsim", package.path))')
  check "installed vehsim loads its own modules" contains "$out" "$tmp/prefix/"
  out=$(cd / && "$tmp/prefix/bin/vehsim" -e 'print(vs.route{x={0,1,2},y={0,1,0}}:height(0.5))')
  check "installed vehsim works" [ "$out" = "0.6875" ]
else
  failed=$((failed + 1)); echo "FAIL: cmake --install" >&2
fi

echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
