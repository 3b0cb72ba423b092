#!/usr/bin/env bash
# Interrupting a study, and what its output directory promises.
#  * Ctrl-C (SIGINT): vehsim stops after the simulations in flight, exits with
#    status 130, says how to resume, leaves its checkpoint, the manifest says
#    "interrupted" and lfopc.out holds the steps so far.
#  * Killed again and again at random moments (SIGINT and SIGKILL), each run
#    resuming the last: the end is the uninterrupted run's history.csv,
#    lfopc.grf, lfopc.out and result, bit for bit.
#  * Two studies into one directory: the second is refused while the first runs.
#  * A write failure (a file-size limit: EFBIG) stops the study naming the file;
#    resumed without the limit it ends as the uninterrupted run.
# Usage: test_interrupt.sh PATH/TO/vehsim   (VEHSIM_KILL_SEED=n repeats a random run)
set -u
VEHSIM=$1
src=${VEHSIM_SOURCE_DIR:-$(dirname "$0")/../..}
study="$src/tests/lua/studies/small_study.lua"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/checks.sh"   # check (passed, failed)
same_files() { # same_files DIR: the outputs equal the uninterrupted run's
  cmp -s "$tmp/whole/history.csv" "$1/history.csv" && cmp -s "$tmp/whole/lfopc.grf" "$1/lfopc.grf" &&
    cmp -s "$tmp/whole/lfopc.out" "$1/lfopc.out"
}
wait_rows() { # wait_rows DIR N: until history.csv has more than N lines (at most 4 s)
  for _ in $(seq 1 400); do
    [ -f "$1/history.csv" ] && [ "$(wc -l <"$1/history.csv")" -gt "$2" ] && return 0
    sleep 0.01
  done
  return 1
}

start=$(date +%s%N)
reference=$("$VEHSIM" "$study" "$tmp/whole" 2>&1 | grep '^RESULT') || true
took_ms=$((($(date +%s%N) - start) / 1000000))
check "the uninterrupted study ran" [ -n "$reference" ]

# ---- Ctrl-C -------------------------------------------------------------------------------
"$VEHSIM" "$study" "$tmp/cut" "" 1 >"$tmp/out" 2>"$tmp/err" &
pid=$!
wait_rows "$tmp/cut" 30
kill -INT $pid
wait $pid
rc=$?
check "an interrupted study exits with status 130 (got $rc)" [ $rc -eq 130 ]
check "it says how to resume" grep -q "resume = true" "$tmp/err"
check "the manifest says interrupted" grep -q 'status = "interrupted"' "$tmp/cut/manifest.lua"
check "lfopc.out holds the steps so far" grep -q "STOPPED (interrupted)" "$tmp/cut/lfopc.out"
kept=$(($(wc -l <"$tmp/cut/history.csv") - 1))
check "evaluations were kept ($kept)" [ "$kept" -gt 0 ]
resumed=$("$VEHSIM" "$study" "$tmp/cut" resume 2>&1 | grep '^RESULT')
check "resumed to the same result ($resumed vs $reference)" [ "${resumed% *}" = "${reference% *}" ]
sims=${resumed##* }
total=${reference##* }
check "the resumed run simulated only what was missing ($sims of $total)" [ "$sims" -lt "$total" ]
check "resumed to the same history.csv, lfopc.grf and lfopc.out" same_files "$tmp/cut"

# ---- killed at random moments, resumed each time ------------------------------------------------
# Two chains, each in a fresh directory: start (resuming), kill at a random
# moment with SIGINT or SIGKILL in turn, until a run ends by itself; then the
# chain's files must equal the uninterrupted run's.
seed=${VEHSIM_KILL_SEED:-$$}
RANDOM=$seed
kills=0 chains_same=0
for chain in 1 2; do
  dir="$tmp/kills$chain"
  for round in $(seq 1 12); do
    signal=INT
    [ $(((round + chain) % 2)) -eq 0 ] && signal=KILL
    "$VEHSIM" "$study" "$dir" resume >/dev/null 2>>"$tmp/kills.err" &
    pid=$!
    # a moment within 2-37 % of a whole run's duration (resumed runs replay quickly)
    sleep "$(awk -v r=$RANDOM -v t=$took_ms 'BEGIN { printf "%.3f", (0.02 + 0.35 * r / 32767) * t / 1000 }')"
    kill -$signal $pid 2>/dev/null
    wait $pid 2>/dev/null
    rc=$?
    case $rc in
      0) break ;;                        # it finished before the signal
      130 | 137) kills=$((kills + 1)) ;; # SIGINT (vehsim's own status) or SIGKILL
      *) echo "FAIL: chain $chain round $round: status $rc" >&2; failed=$((failed + 1)); break ;;
    esac
  done
  final=$("$VEHSIM" "$study" "$dir" resume 2>>"$tmp/kills.err" | grep '^RESULT')
  if [ "${final% *}" = "${reference% *}" ] && same_files "$dir"; then chains_same=$((chains_same + 1)); fi
done
echo "random kills: $kills (seed $seed), $chains_same of 2 chains ended identical to the uninterrupted run"
check "killed $kills times (seed $seed): every chain ends with the same result and files" [ $chains_same -eq 2 ]
check "the kills landed ($kills)" [ $kills -ge 2 ]

# ---- one directory, two studies ----------------------------------------------------------------
"$VEHSIM" "$study" "$tmp/busy" "" 1 >/dev/null 2>&1 &
pid=$!
wait_rows "$tmp/busy" 1
"$VEHSIM" "$study" "$tmp/busy" resume >/dev/null 2>"$tmp/busy.err"
rc=$?
check "a second study into a busy directory fails (status $rc)" [ $rc -eq 1 ]
check "it names the directory and the holder" grep -q "output directory '$tmp/busy' is in use by another study (process $pid)" "$tmp/busy.err"
wait $pid
check "the first study finished undisturbed" same_files "$tmp/busy"

# ---- a write failure: a file-size limit of 16 kB --------------------------------------------------
(trap '' XFSZ; ulimit -f 16; exec "$VEHSIM" "$study" "$tmp/fsz") >/dev/null 2>"$tmp/fsz.err"
rc=$?
check "a write failure stops the study (status $rc)" [ $rc -eq 1 ]
check "it names the file and the reason" grep -Eq "cannot write '$tmp/fsz/(history.csv|lfopc.grf)': File too large" "$tmp/fsz.err"
check "the manifest says failed" grep -q 'status = "failed"' "$tmp/fsz/manifest.lua"
after=$("$VEHSIM" "$study" "$tmp/fsz" resume 2>&1 | grep '^RESULT')
check "resumed with room to the same result" [ "${after% *}" = "${reference% *}" ]
check "and the same files" same_files "$tmp/fsz"

echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
