#!/usr/bin/env bash
# Ctrl-C while vs.optimise draws its plots stops the script (it used to be
# swallowed: "plots not written: interrupted", then the comparison ran and
# the script exited 0). A gnuplot wrapper marks when the plots begin and
# sleeps, so the signal arrives inside the plot phase.
# Usage: test_interrupt_plots.sh PATH/TO/vehsim
set -u
VEHSIM=$1
src=${VEHSIM_SOURCE_DIR:-$(dirname "$0")/../..}
study="$src/tests/lua/studies/small_study.lua"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/checks.sh"   # check (passed, failed)

real=$(command -v gnuplot)
cat >"$tmp/slow_gnuplot" <<SH
#!/bin/sh
touch "$tmp/plotting"
sleep 1
exec "$real" "\$@"
SH
chmod +x "$tmp/slow_gnuplot"

VEHSIM_GNUPLOT="$tmp/slow_gnuplot" "$VEHSIM" "$study" "$tmp/out" >"$tmp/stdout" 2>"$tmp/stderr" &
pid=$!
for _ in $(seq 1 2400); do [ -f "$tmp/plotting" ] && break; sleep 0.05; done
check "the study reached its plots" [ -f "$tmp/plotting" ]
kill -INT $pid
wait $pid
rc=$?
check "an interrupt during the plots exits non-zero (rc $rc)" [ $rc -ne 0 ]
check "it says interrupted" grep -q "interrupted" "$tmp/stderr"
check "the interrupt is not reported as a failed plot" bash -c "! grep -q 'plots not written' '$tmp/stderr'"
check "the script did not go on" bash -c "! grep -q '^RESULT' '$tmp/stdout'"
check "the comparison did not run" bash -c "! ls '$tmp/out'/compare_* >/dev/null 2>&1"
[ $failed -eq 0 ] || sed 's/^/  stderr: /' "$tmp/stderr" >&2

echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
