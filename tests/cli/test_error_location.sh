#!/usr/bin/env bash
# Errors name the user's line also outside a script: the -e chunk, the prompt,
# an installed vehsim, and a stock lua5.4 loading the modules from the source
# tree (absolute and relative package.path). Each message is one line,
# "where:line: message", never a file of lua/vehsim.
# Usage: test_error_location.sh PATH/TO/vehsim
set -u
VEHSIM=$1
VEHSIM_SOURCE_DIR=${VEHSIM_SOURCE_DIR:-$(cd "$(dirname "$0")/../.." && pwd)}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/checks.sh"   # check, contains, starts, is, one_line
no_module() { [[ "$1" != *vehsim/*.lua:* ]] || { echo "  names a vehsim module: '$1'" >&2; return 1; }; }

# ---- -e chunks: "(command line):LINE:" ---------------------------------------------
err=$("$VEHSIM" -e 'vs.simulate(1)' 2>&1 >/dev/null); rc=$?
check "-e error status" [ $rc -eq 1 ]
check "-e: C argument error at the chunk's line" \
  is "$err" "(command line):1: bad argument #1 to 'simulate' (vehsim.vehicle expected, got number)"
check "-e: one line" one_line "$err"

err=$("$VEHSIM" -e 'local x = 1
local r = vs.route{ x = {0, 1, 2}, y = {0, 0, 0} }
x = vs.route.named "no_such_road"' 2>&1 >/dev/null)
check "-e: Lua-layer error at line 3 of the chunk" starts "$err" "(command line):3: no route 'no_such_road' ("
check "-e: one line" one_line "$err"

err=$("$VEHSIM" -e 'local v = vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua")
local run = vs.simulate(v, nil, { t_end = 0.1 })

print(run:vdv4h "driver")' 2>&1 >/dev/null)
check "-e: run method (comfort.lua) at line 4" starts "$err" "(command line):4: run:vdv4h: unknown target 'driver' ("
check "-e: no module position" no_module "$err"

err=$(VEHSIM_TRACEBACK=1 "$VEHSIM" -e 'vs.route.named "nope"' 2>&1 >/dev/null)
check "-e, VEHSIM_TRACEBACK=1: an error value's line, then the traceback" \
  starts "$err" "(command line):1: no route 'nope' ("
contains_tb() { [[ "$1" == *"stack traceback:"* ]]; }
check "-e, VEHSIM_TRACEBACK=1: the traceback is there" contains_tb "$err"

err=$("$VEHSIM" -e 'print(pcall(vs.simulate, 1))' 2>/dev/null)
check "-e: pcall gives the message at the pcall's line" \
  is "$err" "false	(command line):1: bad argument #1 to 'simulate' (vehsim.vehicle expected, got number)"

# ---- the prompt (stdin) ------------------------------------------------------------------
out=$(printf 'x = 1\nvs.simulate(x)\nvs.optimise(3)\nprint("still here")\n' | "$VEHSIM" -i 2>"$tmp/prompt.err")
check "prompt goes on" contains "$out" "still here"
check "prompt: C argument error at stdin:1" \
  is "$(sed -n 1p "$tmp/prompt.err")" "stdin:1: bad argument #1 to 'simulate' (vehsim.vehicle expected, got number)"
check "prompt: Lua-layer error at stdin:1" \
  is "$(sed -n 2p "$tmp/prompt.err")" "stdin:1: optimise: expected a table { vehicle =, scenarios =, variables =, ... }"
check "prompt: two errors, two lines" [ "$(wc -l <"$tmp/prompt.err")" -eq 2 ]

# ---- a script: the executable prints one line --------------------------------------------
cat > "$tmp/study.lua" <<'LUA'
local v = vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua")
local bump = vs.route.half_round{ lead_in = 2, radius = 0.1, run_out = 5 }
local function objective(runs)
  local vdv = runs[1]:vdv4h "driver"
  return vdv
end
vs.optimise{ vehicle = v, output = arg[1], progress = false, objective = objective,
             scenarios = { { route = bump, speed = 20, options = { t_end = 0.3 } } },
             variables = { { links = { 24 }, min = 0.2, max = 4 } } }
LUA
"$VEHSIM" "$tmp/study.lua" "$tmp/out" 2>"$tmp/study.err" >/dev/null; rc=$?
err=$(grep -v ': note: ' "$tmp/study.err")   # (its t_end = 0.3 s is noted: the road is longer)
check "script error status" [ $rc -eq 1 ]
check "script: an error in the objective names the objective's line" \
  starts "$err" "$tmp/study.lua:4: run:vdv4h: unknown target 'driver' ("
check "script: one line" one_line "$err"

# ---- an installed vehsim: its modules under share/vehsim/lua are recognised -----------------
build_dir=$(dirname "$VEHSIM")
if cmake --install "$build_dir" --prefix "$tmp/prefix" >/dev/null 2>&1; then
  err=$(cd / && "$tmp/prefix/bin/vehsim" -e 'vs.simulate(1)' 2>&1 >/dev/null)
  check "installed: C argument error at the chunk's line" \
    is "$err" "(command line):1: bad argument #1 to 'simulate' (vehsim.vehicle expected, got number)"
  err=$(cd / && "$tmp/prefix/bin/vehsim" -e 'vs.route.named "nope"' 2>&1 >/dev/null)
  check "installed: Lua-layer error at the chunk's line" starts "$err" "(command line):1: no route 'nope' ("
else
  failed=$((failed + 1)); echo "FAIL: cmake --install" >&2
fi

# ---- a stock lua5.4 with the source tree's modules ---------------------------------------------
LUA=$(command -v lua5.4 || true)
cmod=$build_dir/lua-cmod
if [ -n "$LUA" ] && [ -f "$cmod/vehsim.so" ] && ! ldd "$VEHSIM" | grep -q libasan; then
  src=$VEHSIM_SOURCE_DIR/lua
  err=$("$LUA" -e "package.path = '$src/?.lua;$src/?/init.lua;' .. package.path
                   package.cpath = '$cmod/?.so;' .. package.cpath" \
               -e 'local vs = require "vehsim"
print(select(2, pcall(function() vs.simulate(1) end)))
print(select(2, pcall(function() vs.route.named "nope" end)))' 2>&1)
  check "lua5.4: C argument error at the chunk's line" \
    is "$(sed -n 1p <<<"$err")" "(command line):2: bad argument #1 to 'simulate' (vehsim.vehicle expected, got number)"
  check "lua5.4: Lua-layer error at the chunk's line" starts "$(sed -n 2p <<<"$err")" "(command line):3: no route 'nope' ("
  # an uncaught error value: lua5.4 prints it through its __tostring, the same one line
  err=$("$LUA" -e "package.path = '$src/?.lua;$src/?/init.lua;' .. package.path
                   package.cpath = '$cmod/?.so;' .. package.cpath" \
               -e 'local vs = require "vehsim"
vs.route.named "nope"' 2>&1); rc=$?
  check "lua5.4: an uncaught error value exits 1" [ $rc -eq 1 ]
  check "lua5.4: printed as its one line" contains "$err" ": (command line):2: no route 'nope' ("
  check "lua5.4: one line" one_line "$err"
  # a relative package.path: the chunk names are "@vehsim/NAME.lua"
  err=$(cd "$src" && "$LUA" -e "package.path = '?.lua;?/init.lua'; package.cpath = '$cmod/?.so;' .. package.cpath" \
                             -e 'local vs = require "vehsim"
print(select(2, pcall(vs.simulate, 1)))' 2>&1)
  check "lua5.4, relative path: error at the chunk's line" \
    is "$err" "(command line):2: bad argument #1 to 'simulate' (vehsim.vehicle expected, got number)"
else
  echo "(no lua5.4 or no vehsim.so, or a sanitized build: the stock-Lua cases are skipped)"
fi

echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
