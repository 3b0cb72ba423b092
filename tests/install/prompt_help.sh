#!/usr/bin/env bash
# install.prompt_help: the installed vehsim's help() reads the installed reference
# (share/vehsim/docs/reference.md, beside the data), and `vehsim --lua-path`
# prints what a stock lua5.4 needs to require this install's vehsim.
. "$(dirname "$0")/common.sh"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cd "$out"   # nothing of the source tree within reach
check "the reference is installed with the data" [ -s "$DATA/docs/reference.md" ]
check "the theory pages are installed" [ -d "$DATA/docs/theory" ]
r=$("$P/bin/vehsim" -e 'help(vs.simulate)' 2>&1)
check "help(vs.simulate) in the install" contains "$r" "vs.simulate(v, rt, opts)"
r=$("$P/bin/vehsim" -e 'help()' 2>&1 | sed -n '1s/.*(\(.*\)):$/\1/p')
check "help() names the installed reference ($r)" [ "$(cd "$(dirname "$r")" && pwd -P)" = "$(cd "$DATA/docs" && pwd -P)" ]
paths=$("$P/bin/vehsim" --lua-path); rc=$?
check "--lua-path succeeds" [ $rc -eq 0 ]
check "--lua-path names the install's folders" contains "$paths" "$(cd "$LMOD" && pwd -P)/?.lua"
if [ -x "${VEHSIM_LUA:-}" ]; then
  r=$(eval "$paths"; LD_PRELOAD=${VEHSIM_TEST_PRELOAD:-} "$VEHSIM_LUA" -e 'local vs = require "vehsim"
    print(vs.version, vs.data_dir, vs.vehicle.named("demo4x4").name)' 2>&1)
  check "lua5.4 with --lua-path's lines requires the install's vehsim ($r)" \
    [ "$r" = "$(printf '%s\t%s\tDemo 4x4' "$("$P/bin/vehsim" -e 'io.write(vs.version)')" "$(cd "$DATA" && pwd -P)")" ]
fi
finish
