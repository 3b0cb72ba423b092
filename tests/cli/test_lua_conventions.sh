#!/usr/bin/env bash
# vehsim keeps lua5.4's command-line conventions: each option is run through
# both programs on the same input and the outputs compared (vehsim prints no
# "lua5.4: " before its messages and exits 2 on a bad option; everything else
# is the same). Then what the prompt adds: Tab completion (the Lua function,
# and readline driven through a pseudo-terminal by script(1)), help() and
# listings printed in full; and --lua-path.
# Usage: test_lua_conventions.sh PATH/TO/vehsim
set -u
VEHSIM=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
LUA=$(command -v lua5.4 || true)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/checks.sh"   # check (passed, failed)
cd "$tmp"
skipped=0
same() { [ "$1" = "$2" ] || { printf '  vehsim: %q\n  lua5.4: %q\n' "$1" "$2" >&2; return 1; }; }

# run both on the same arguments (and stdin from $input); compare stdout, the
# first line of stderr (without the program's name) and success/failure
input=/dev/null
both() { # both "what" args...
  local what=$1; shift
  if [ -z "$LUA" ]; then skipped=$((skipped + 1)); return; fi
  local vo ve vr lo le lr
  vo=$("$VEHSIM" "$@" <"$input" 2>"$tmp/v.err"); vr=$?
  lo=$("$LUA" "$@" <"$input" 2>"$tmp/l.err"); lr=$?
  ve=$(head -1 "$tmp/v.err" | sed 's/^vehsim: //'); le=$(head -1 "$tmp/l.err" | sed 's/^[^ ]*lua5.4: //')
  check "$what: stdout as lua5.4" same "$vo" "$lo"
  check "$what: error as lua5.4" same "$ve" "$le"
  check "$what: fails when lua5.4 fails ($vr, $lr)" [ $((vr != 0)) -eq $((lr != 0)) ]
}

# ---- arg, -e, ordering ----------------------------------------------------------
both "arg without a script" -e 'print(type(arg), arg[1], arg[2] ~= nil, #arg, arg[-1])'
both "-e in order" -e 'x = 1' -e 'x = x * 10' -e 'print(x)'
both "-e with its code attached" '-eprint(3 * 7)'
both "-e error" -e 'error("boom")'
both "-e syntax error" -e 'x = = 1'
printf 'print(...)\nprint(arg[0], arg[1], arg[2], #arg, arg[-1] ~= nil)\n' >"$tmp/args.lua"
both "script arguments" "$tmp/args.lua" a b
both "options after the script are the script's" "$tmp/args.lua" -e x -v
both "-- then the script" -- "$tmp/args.lua" x
both "-e, then the script" -e 'print "first"' "$tmp/args.lua" z

# ---- - (stdin) --------------------------------------------------------------------
printf 'print("from stdin", ...)\nprint(arg[0])\n' >"$tmp/stdin.lua"
input=$tmp/stdin.lua
both "- runs standard input" - p q
both "-- - is a file named -" -- -
input=/dev/null

# ---- -l -----------------------------------------------------------------------------
mkdir "$tmp/mods"   # outside the current folder: only LUA_PATH reaches them
printf 'return { answer = 42 }\n' >"$tmp/mods/mymod.lua"
printf 'return { version = 2 }\n' >"$tmp/mods/mod-v2.lua"
export LUA_PATH="$tmp/mods/?.lua;;"
both "-l mod" -l mymod -e 'print(mymod.answer)'
both "-lmod attached" -lmymod -e 'print(mymod.answer)'
both "-l g=mod" -l g=mymod -e 'print(g.answer, mymod)'
# lua 5.4.6 (lua.c's LUA_IGMARK): a '-' in the module name ends the global's name;
# Debian's 5.4.4 sets the global "mod-v2" instead
out=$("$VEHSIM" -l mod-v2 -e 'print(mod.version)'); check "-l mod-v2 sets mod (as lua 5.4.6)" [ "$out" = 2 ]
both "-l and -e in order" -e 'print(mymod)' -l mymod -e 'print(mymod.answer)'
both "-l missing module" -l no_such_module
both "-l string (a loaded library)" -l string -e 'print(string.rep("ab", 2))'
out=$("$VEHSIM" -l lfs -e 'print(type(lfs.dir))'); check "-l lfs (preloaded)" [ "$out" = "function" ]

# ---- -E, LUA_INIT --------------------------------------------------------------------
both "-E ignores LUA_PATH" -E -l mymod -e 'print(mymod)'
export LUA_INIT='print("init", type(arg))'
both "LUA_INIT runs first" -e 'print "code"'
both "-E ignores LUA_INIT" -E -e 'print "code"'
export LUA_INIT_5_4='print "init 5.4"'
both "LUA_INIT_5_4 before LUA_INIT" -e 'print "code"'
unset LUA_INIT_5_4
printf 'print("init file", ...)\ninit_value = 7\n' >"$tmp/init.lua"
export LUA_INIT="@$tmp/init.lua"
both "LUA_INIT=@file" -e 'print(init_value)'
export LUA_INIT="@$tmp/no_such_init.lua"
both "LUA_INIT=@missing file" -e 'print "not reached"'
export LUA_INIT='error("init fails")'
both "LUA_INIT error stops" -e 'print "not reached"'
unset LUA_INIT LUA_PATH
out=$(LUA_INIT='x = vs.version' "$VEHSIM" -e 'print(x == vs.version)'); check "LUA_INIT sees vs" [ "$out" = true ]

# ---- -W, -v, bad options ----------------------------------------------------------------
both "-W turns warnings on" -W -e 'warn("careful")' -e 'print "after"'
both "warnings off without -W" -e 'warn("careful")' -e 'print "after"'
both "-W in order" -e 'warn "not shown"' -W -e 'warn "shown"'
for bad in -x -Ex -Wx -vx -ix --x; do
  both "bad option $bad" "$bad" -e 'print 1'
  "$VEHSIM" "$bad" </dev/null >/dev/null 2>&1; check "bad option $bad exits 2" [ $? -eq 2 ]
done
both "-e without its code" -e
both "-e followed by an option" -e -v
both "-l without its module" -l
out=$("$VEHSIM" -v -e 'print "code"'); check "-v then -e" [ "$out" = "$(printf 'vehsim %s\ncode' "$("$VEHSIM" -v | cut -d' ' -f2-)")" ]
out=$("$VEHSIM" -v </dev/null); check "-v alone prints the version only" [ "$(wc -l <<<"$out")" -eq 1 ]
out=$(printf 'print "typed"\n' | "$VEHSIM" -i 2>&1); check "-i prints the version, then the prompt" \
  [ "$(head -1 <<<"$out" | cut -d' ' -f1)" = vehsim ] && check "-i reads the line" contains "$out" "typed"
out=$(printf 'print(#arg)\n' | "$VEHSIM" -i -e 'x=1' 2>&1); check "arg at the prompt" contains "$out" "3"

# ---- Tab completion: the function --------------------------------------------------------
complete() { "$VEHSIM" -e 'run = vs.simulate(vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua"),
  vs.route.named "ditch_bump", { speed = 10, t_end = 0.05 })
  v = vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua"); s = "text"; t = { alpha = 1, beta = {} }' \
  -e "print(table.concat(require('vehsim.prompt').complete('$1'), ' '))"; }
check "globals" [ "$(complete 'pri')" = "print" ]
check "keywords and globals" [ "$(complete 'fun')" = "function" ]
check "vs.* names" [ "$(complete 'vs.simul')" = "vs.simulate vs.simulate_many" ]
check "nested vs.* names" [ "$(complete 'vs.route.na')" = "vs.route.named" ]
check "table fields" [ "$(complete 't.')" = "t.alpha t.beta" ]
check "run methods through the metatable" [ "$(complete 'run:channe')" = "run:channel run:channels" ]
check "run methods added in Lua (comfort.lua)" contains "$(complete 'run:vdv')" "run:vdv4h"
check "vehicle methods (metatable methods)" contains "$(complete 'v:')" "v:wheel_positions"
check "string methods through the string metatable" [ "$(complete 's:upp')" = "s:upper" ]
check "':' lists functions only" [ "$(complete 't:')" = "" ]
check "unknown chain: nothing" [ "$(complete 'nosuch.x')" = "" ]
check "private names are not offered" [ "$(complete '__vehsim')" = "" ]

# ---- Tab completion: readline in a pseudo-terminal ------------------------------------------
if command -v script >/dev/null; then
  out=$(printf 'x = vs.simulate_m\t\nprint("same:", x == vs.simulate_many)\nos.exit(0)\n' |
        HOME=$tmp timeout 20 script -qec "$VEHSIM" /dev/null 2>&1 | tr -d '\r')
  check "Tab completes at the prompt (readline)" contains "$out" "same:	true"
  out=$(printf 'y = vs.route.na\t "ditch_bump"\nprint("route:", y:length() > 0)\nos.exit(0)\n' |
        HOME=$tmp timeout 20 script -qec "$VEHSIM" /dev/null 2>&1 | tr -d '\r')
  check "Tab completes a nested name at the prompt" contains "$out" "route:	true"
else
  skipped=$((skipped + 2))
fi

# ---- help() ------------------------------------------------------------------------------
out=$("$VEHSIM" -e 'help(vs.simulate)')
check "help(vs.simulate) prints its entry" contains "$out" "vs.simulate(v, rt, opts)"
check "help names the reference section" contains "$out" "(docs/reference.md, Equilibrium and simulation)"
check "help by name" [ "$("$VEHSIM" -e 'help "vs.simulate"')" = "$out" ]
out=$("$VEHSIM" -e 'help "run:channels"'); check "help of a method by name" contains "$out" "list of channel names"
out=$("$VEHSIM" -e 'run = vs.simulate(vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua"),
  vs.route.named "ditch_bump", { speed = 10, t_end = 0.05 }); help(run.vdv4h)')
check "help of a method by value" contains "$out" "run:vdv4h"
out=$("$VEHSIM" -e 'help(vs.route.crg)'); check "help of a multi-line entry" contains "$out" "OpenCRG"
out=$("$VEHSIM" -e 'help(vs.optimise)'); check "help of an entry whose name spans lines" contains "$out" "vs.optimise{"
out=$("$VEHSIM" -e 'help "rt:finish"'); check "help of a row naming two methods" contains "$out" "first and last x"
out=$("$VEHSIM" -e 'help "Routes"'); check "help of a section" contains "$out" "vs.route.iso8608"
out=$("$VEHSIM" -e 'help()'); check "help() lists the sections" contains "$out" "Sections: Namespace"
err=$("$VEHSIM" -e 'help "vs.no_such"' 2>&1); rc=$?
check "help of an undocumented name fails" [ $rc -eq 1 ] && check "and says so" contains "$err" "is not documented"
err=$("$VEHSIM" -e 'help(print)' 2>&1); check "help of Lua's own names points to the manual" contains "$err" "lua.org/manual/5.4"
# every documented name has an entry (the lookup is built from the headings and entries)
out=$("$VEHSIM" -e 'local n, missing = 0, {}
  for span in io.open(vs.data_dir .. "/docs/reference.md"):read("a"):gmatch "\n%*%*`(vs%.[%a_][%w_%.]*)" do
    n = n + 1
    if not pcall(help, (span:gsub("%.$", ""))) then missing[#missing + 1] = span end
  end
  print(n, table.concat(missing, " "))' | tail -1)
check "every bold reference entry is found by help ($out)" [ "$(cut -f2 <<<"$out")" = "" ]

# ---- listings in full -----------------------------------------------------------------------
out=$(printf 'run:channels()\n' | "$VEHSIM" -e 'run = vs.simulate(vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua"),
  vs.route.named "ditch_bump", { speed = 10, t_end = 0.05 })' -i 2>&1)
check "run:channels() prints every channel" contains "$out" '"axle2.bumpstop_force"'
check "nothing is cut short" bash -c '! grep -q "more)" <<<"$1"' _ "$out"
out=$("$VEHSIM" -e 'local t = {}; for i = 1, 500 do t[i] = i end; vs.show(t)')
check "a long array prints every entry" [ "$(tr -c '0-9\n' ' ' <<<"$out" | tr ' ' '\n' | grep -c .)" -eq 500 ]

# ---- --lua-path ---------------------------------------------------------------------------
if [ -n "$LUA" ]; then
  paths=$("$VEHSIM" --lua-path); rc=$?
  check "--lua-path succeeds" [ $rc -eq 0 ]
  check "--lua-path prints two export lines" [ "$(grep -c "^export LUA_C\?PATH='" <<<"$paths")" -eq 2 ]
  # a sanitized build's vehsim.so needs the sanitizer runtimes loaded first into
  # the uninstrumented lua5.4 (the same ones vehsim links)
  preload=$(ldd "$VEHSIM" | awk '/lib(a|ub)san\.so/ { print $3 }' | paste -sd: -)
  out=$(eval "$paths"; LD_PRELOAD=$preload "$LUA" -e 'local vs = require "vehsim"
    print(vs.version, vs.route.named("ditch_bump"):length() > 0)' 2>&1)
  check "lua5.4 requires vehsim with them ($out)" [ "$out" = "$("$VEHSIM" -e 'io.write(vs.version)')	true" ]
fi

echo "$passed passed, $failed failed, $skipped skipped"
[ $failed -eq 0 ]
