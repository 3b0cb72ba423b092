#!/usr/bin/env bash
# install.c_example: examples/simulate_vdv.c built with pkg-config against the
# test install loads the demo vehicle file, drives it over a measured road
# (OpenCRG) and prints the four VDV(4h); and a core-only program links the
# static library through `pkg-config --static vehsim`.
. "$(dirname "$0")/common.sh"
command -v pkg-config >/dev/null || { echo "SKIP: no pkg-config"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export PKG_CONFIG_PATH=$LIBDIR/pkgconfig
CC=${VEHSIM_CC:-cc}
# shellcheck disable=SC2086   # flags are word lists
flags=${VEHSIM_TEST_CFLAGS:-}

check "pkg-config knows vehsim $(pkg-config --modversion vehsim 2>&1)" pkg-config --exists vehsim vehsim-lua
check "vehsim.pc Cflags point into the install" contains "$(pkg-config --cflags vehsim)" "-I$P/include"
check "vehsim.pc Libs" contains "$(pkg-config --libs vehsim)" "-lvehsim"
check "the umbrella header vehsim/vehsim.h is installed" [ -f "$P/include/vehsim/vehsim.h" ]
for h in optim_eval.h optim_vec.h optim_lfopc.h optim_dynq.h optim_nlopt.h; do
  check "the internal header $h is not installed" [ ! -e "$P/include/vehsim/$h" ]
done
# every header the umbrella includes is installed (it compiles below)
for h in $(sed -n 's/^#include "\(.*\)"$/\1/p' "$SRC/src/core/vehsim.h"); do
  [ -f "$P/include/vehsim/$h" ] || check "vehsim.h's $h is installed" false
done

# shellcheck disable=SC2046
log=$("$CC" -std=c11 -Wall -Wextra -Werror $flags "$SRC/examples/simulate_vdv.c" \
      $(pkg-config --cflags --libs vehsim-lua) -Wl,-rpath,"$LIBDIR" -o "$tmp/simulate_vdv" 2>&1)
check "the example compiles with pkg-config vehsim-lua" [ $? -eq 0 ]
[ -z "$log" ] || echo "$log" >&2

out=$("$tmp/simulate_vdv" "$DATA/vehicles/demo4x4.lua" "$DATA/data/roads/belgian_block.crg" 30 2>&1); rc=$?
echo "$out"
check "the example exits 0" [ $rc -eq 0 ]
check "the example names the vehicle" contains "$out" "Demo 4x4 over"
cg=$(sed -n 's/^VDV(4h) CG vertical  *cg\.az *(Wb) *\([0-9.]*\) m\/s^1.75$/\1/p' <<<"$out")
check "VDV(4h) of the CG is plausible ($cg m/s^1.75)" in_range "$cg" 2 50
mean=$(sed -n 's/^mean of the four VDV(4h) = \([0-9.]*\)$/\1/p' <<<"$out")
check "the mean VDV(4h) is plausible ($mean)" in_range "$mean" 2 50
check "four VDV lines" [ "$(grep -c '^VDV(4h) ' <<<"$out")" -eq 4 ]

# several speeds: one batch on the worker pool (vs_simulate_many); its 30 km/h
# run is the single run above, bit for bit, so its lines are the same text
many=$("$tmp/simulate_vdv" "$DATA/vehicles/demo4x4.lua" "$DATA/data/roads/belgian_block.crg" 20 30 45 2>&1); rc=$?
check "three speeds in one batch: exits 0" [ $rc -eq 0 ]
check "three speeds: twelve VDV lines" [ "$(grep -c '^VDV(4h) ' <<<"$many")" -eq 12 ]
check "three speeds: three means" [ "$(grep -c '^mean of the four' <<<"$many")" -eq 3 ]
block30=$(awk '/ at 30 km\/h: /{p=1} p&&/^$/{exit} p' <<<"$many")
check "the batch's 30 km/h run prints what the single run does" [ "$block30" = "$out" ]
check "the three speeds' means differ" [ "$(grep '^mean of the four' <<<"$many" | sort -u | wc -l)" -eq 3 ]
one=$(VEHSIM_WORKERS=1 "$tmp/simulate_vdv" "$DATA/vehicles/demo4x4.lua" "$DATA/data/roads/belgian_block.crg" 20 30 45 2>&1)
check "the same batch on one worker (VEHSIM_WORKERS=1) prints the same" [ "$one" = "$many" ]
err=$(VEHSIM_WORKERS=lots "$tmp/simulate_vdv" "$DATA/vehicles/demo4x4.lua" "$DATA/data/roads/belgian_block.crg" 2>&1); rc=$?
check "VEHSIM_WORKERS=lots: status 1" [ $rc -eq 1 ]
check "VEHSIM_WORKERS=lots: refused with the value ($err)" contains "$err" "VEHSIM_WORKERS = 'lots'"
err=$("$tmp/simulate_vdv" "$DATA/vehicles/demo4x4.lua" "$DATA/data/roads/belgian_block.crg" 30 fast 2>&1); rc=$?
check "a speed that is not a number: status 2 ($err)" [ $rc -eq 2 ]

err=$("$tmp/simulate_vdv" "$tmp/missing.lua" "$DATA/data/roads/belgian_block.crg" 2>&1); rc=$?
check "a missing vehicle file: status 1" [ $rc -eq 1 ]
check "a missing vehicle file: says so" contains "$err" "cannot open vehicle file '$tmp/missing.lua'"
printf 'return {\n  name = "x",\n  body = { mass = -1 },\n}\n' > "$tmp/bad.lua"
err=$("$tmp/simulate_vdv" "$tmp/bad.lua" "$DATA/data/roads/belgian_block.crg" 2>&1); rc=$?
check "a bad vehicle file: status 1" [ $rc -eq 1 ]
check "a bad vehicle file: the message names it ($err)" contains "$err" "$tmp/bad.lua"
printf 'return os.exit(3)\n' > "$tmp/sandbox.lua"
err=$("$tmp/simulate_vdv" "$tmp/sandbox.lua" "$DATA/data/roads/belgian_block.crg" 2>&1); rc=$?
check "a vehicle file runs in the sandbox ($err)" [ $rc -eq 1 ]

# the core alone, static, through the umbrella header: no Lua anywhere
cat > "$tmp/core_only.c" <<'C'
#include <stdio.h>
#include <vehsim/vehsim.h>
int main(void)
{
    vs_error err = {0};
    vs_profile p = {0};
    vs_route *r = NULL;
    if (vs_road_half_round(5.0, 0.1, 5.0, 0.01, &p, &err) != VS_OK ||
        vs_route_from_profile(&p, VS_ROUTE_NUDGE, "half-round", &r, &err) != VS_OK) {
        fprintf(stderr, "%s\n", err.message);
        return 1;
    }
    printf("%.2f\n", vs_route_end(r));
    vs_route_free(r);
    vs_profile_free(&p);
    return 0;
}
C
# shellcheck disable=SC2046
log=$("$CC" -std=c11 -Wall -Wextra -Werror $flags "$tmp/core_only.c" $(pkg-config --cflags vehsim) \
      "$LIBDIR/libvehsim.a" $(pkg-config --static --libs-only-L --libs-only-l vehsim | sed 's/-lvehsim\b//') \
      -o "$tmp/core_only" 2>&1)
check "a core-only program links libvehsim.a" [ $? -eq 0 ]
[ -z "$log" ] || echo "$log" >&2
check "it needs no libvehsim.so" bash -c "! readelf -d '$tmp/core_only' | grep -q 'libvehsim'"
r=$("$tmp/core_only" 2>&1)
check "and runs ($r)" in_range "$r" 10 11
finish
