#!/usr/bin/env bash
# Ctrl-C and SIGTERM during long C calls (issue 13, points 5 and 10): a
# simulation of t_end = 2e4 s (8 s of work), a batch of six on the worker pool,
# a vehicle file stuck in the sandbox. Each must stop within 2 s of the signal
# with an "interrupted" error (the script catches it and prints it), not run to
# its end. VEHSIM_WORKERS out of range is refused with the value.
# Usage: test_hostile_signals.sh PATH/TO/vehsim
set -u
VEHSIM=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/checks.sh"   # check (passed, failed)

cat >"$tmp/one.lua" <<'LUA'
local v = vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua")
print "STARTED"
io.stdout:flush()
local ok, err = pcall(vs.simulate, v, nil, { speed = 0, t_end = 2e4, output_dt = 1 })
print("RESULT", ok, err)
LUA
cat >"$tmp/batch.lua" <<'LUA'
local v = vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua")
vs.workers(2)
local jobs = {}
for i = 1, 6 do jobs[i] = { vehicle = v, options = { speed = 0, t_end = 2e4, output_dt = 1 } } end
print "STARTED"
io.stdout:flush()
local ok, err = pcall(vs.simulate_many, jobs)
print("RESULT", ok, err)
LUA
printf 'local s = 0\nwhile true do s = s + 1 end\n' >"$tmp/stuck.lua"
cat >"$tmp/sandbox.lua" <<LUA
vs.sandbox.limits.instructions = 1e15 -- only the signal can stop it
vs.sandbox.limits.seconds = 1e5
print "STARTED"
io.stdout:flush()
local ok, err = pcall(vs.vehicle.load, "$tmp/stuck.lua")
print("RESULT", ok, err)
LUA

for case in one batch sandbox; do
  for sig in INT TERM; do
    out="$tmp/$case.$sig.out"
    "$VEHSIM" "$tmp/$case.lua" >"$out" 2>&1 &
    pid=$!
    for _ in $(seq 1 500); do grep -q STARTED "$out" && break; sleep 0.01; done
    sleep 0.3
    t0=$(date +%s.%N)
    kill -"$sig" "$pid"
    wait "$pid"
    t1=$(date +%s.%N)
    took=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }')
    echo "  $case, SIG$sig: stopped $took s after the signal"
    check "$case/$sig: stopped within 2 s ($took s)" awk -v t="$took" 'BEGIN { exit !(t < 2) }'
    check "$case/$sig: the error ends in \": interrupted\"" grep -q "RESULT.*false.*: interrupted$" "$out"
  done
done

for bad in 99999999999 -3 4x 1025; do
  VEHSIM_WORKERS=$bad "$VEHSIM" -e 'print(vs.workers())' >"$tmp/w.out" 2>&1
  check "VEHSIM_WORKERS=$bad refused with the value" grep -q "VEHSIM_WORKERS = '$bad': give 1..1024" "$tmp/w.out"
done
VEHSIM_WORKERS=3 "$VEHSIM" -e 'print(vs.workers())' >"$tmp/w.out" 2>&1
check "VEHSIM_WORKERS=3 taken" grep -qx 3 "$tmp/w.out"

echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
