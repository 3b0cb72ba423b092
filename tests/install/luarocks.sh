#!/usr/bin/env bash
# install.luarocks: the rockspec builds: `luarocks make` of a copy of the source
# into a temporary tree (Debian's lua-filesystem stands in for the luafilesystem
# rock: --deps-mode none), then lua5.4 with `luarocks path` requires vehsim and
# simulates, and the tree's vehsim program finds its own rock (not the source).
. "$(dirname "$0")/common.sh"
command -v luarocks >/dev/null || { echo "SKIP: no luarocks (apt-get install luarocks)"; exit 77; }
[ -x "${VEHSIM_LUA:-}" ] || { echo "SKIP: no lua5.4"; exit 77; }
if [ "${VEHSIM_SANITIZE:-OFF}" = ON ]; then
  echo "SKIP: the rock is a plain Release build; the default build's suite tests it"; exit 77
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# a copy without build folders: luarocks builds in the folder it is run in
mkdir "$tmp/src"
tar -C "$SRC" --exclude='./build*' --exclude='./.git' --exclude='./out' -cf - . | tar -C "$tmp/src" -xf -
spec=$(cd "$tmp/src" && ls vehsim-*.rockspec)
check "one rockspec in the source ($spec)" [ "$(wc -w <<<"$spec")" -eq 1 ]
rocks() { luarocks --lua-version 5.4 --tree "$tmp/tree" "$@"; }
log=$(cd "$tmp/src" && rocks make --deps-mode none "$spec" 2>&1); rc=$?
check "luarocks make exits 0" [ $rc -eq 0 ]
[ $rc -eq 0 ] || tail -30 <<<"$log" >&2
check "the rock is MIT" contains "$log" "(license: MIT)"
check "luarocks lists the rock" contains "$(rocks list --porcelain 2>&1)" "vehsim	0.1.0-1"

cd "$tmp"   # neither the source nor its copy on the path
r=$(eval "$(rocks path)"; "$VEHSIM_LUA" -e 'local vs = require "vehsim"
  local run = vs.simulate(vs.vehicle.named "demo4x4", vs.route.named "ditch_bump", { speed = 30, t_end = 3 })
  print(vs.version, vs.data_dir, run:rms "cg.az" > 0)' 2>&1)
check "lua5.4 requires the rock and simulates ($r)" [ "$(cut -f1,3 <<<"$r")" = "0.1.0	true" ]
check "the rock's data is in the tree" contains "$(cut -f2 <<<"$r")" "$tmp/tree/"
r=$("$tmp/tree/bin/vehsim" -e 'print(vs.data_dir, package.searchpath("vehsim", package.path))' 2>&1)
check "the tree's vehsim uses its rock, not the source ($r)" [ "$(grep -c "$tmp/tree/" <<<"$r")" -eq 1 ] &&
  check "both paths in the tree" [ "$(tr '\t' '\n' <<<"$r" | grep -c "^$tmp/tree/")" -eq 2 ]
r=$("$tmp/tree/bin/vehsim" -e 'help "vs.vehicle.named"' 2>&1)
check "help() in the rock" contains "$r" "demo4x4"
paths=$("$tmp/tree/bin/vehsim" --lua-path)
check "--lua-path of the tree's vehsim is the tree's" contains "$paths" "$tmp/tree/share/lua/5.4/?.lua"
r=$(eval "$paths"; "$VEHSIM_LUA" -e 'print(require("vehsim").version)' 2>&1)
check "lua5.4 with those lines ($r)" [ "$r" = "0.1.0" ]
finish
