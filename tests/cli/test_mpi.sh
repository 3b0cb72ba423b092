#!/usr/bin/env bash
# Studies on several MPI ranks (issue 16; registered only when vehsim is
# built with MPI). Each study of tests/cli/mpi_study.lua runs as one process
# and under `mpirun --oversubscribe -n 3`, and the files must be the same
# bytes: sweep.csv; history.csv, lfopc.out, lfopc.grf; a multistart's
# start_k/history.csv; and the printed answer. Then the faults: a Lua error
# on rank 2 stops the study on rank 0 naming the rank and the user's
# file:line; rank 1 killed (SIGKILL) mid-study leaves a checkpoint that
# resumes to the same bytes as one process and as 2 ranks.
# Usage: test_mpi.sh PATH/TO/vehsim
set -u
VEHSIM=$1
src=${VEHSIM_SOURCE_DIR:-$(dirname "$0")/../..}
study="$src/tests/cli/mpi_study.lua"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/checks.sh"   # check (passed, failed)
. "$(dirname "$0")/mpi_env.sh"    # mpi N ... (root, leaks, one thread a rank)

same() { cmp "$1" "$2" >&2; }

# ---- a sweep -------------------------------------------------------------------------------
out1=$("$VEHSIM" "$study" sweep "$tmp/sweep1" 2>"$tmp/err1")
check "sweep, one process" [ -s "$tmp/sweep1/sweep.csv" ]
out3=$(mpi 3 "$VEHSIM" "$study" sweep "$tmp/sweep3" 2>"$tmp/err3")
check "sweep on 3 ranks: exit 0" [ $? -eq 0 ]
check "sweep on 3 ranks: sweep.csv byte for byte" same "$tmp/sweep1/sweep.csv" "$tmp/sweep3/sweep.csv"
check "sweep on 3 ranks: the printed answer" is "$(head -1 <<<"$out3")" "$(head -1 <<<"$out1")"
check "only rank 0 prints" is "$(tail -n +2 <<<"$out3")" "rank 0 of 3 done"
check "only rank 0 writes to stderr" is "$(grep '^stderr of rank' "$tmp/err3")" "stderr of rank 0"
manifest=$(cat "$tmp/sweep3/manifest.lua")
check "the manifest records the ranks" contains "$manifest" "ranks = 3"
check "the manifest records host names" contains "$manifest" "hosts = {"
check "the manifest records threads per rank" contains "$manifest" "threads = {"
check "one process: ranks = 1" contains "$(cat "$tmp/sweep1/manifest.lua")" "ranks = 1"

# ---- an optimisation -----------------------------------------------------------------------
opt1=$("$VEHSIM" "$study" optimise "$tmp/opt1" 2>/dev/null)
check "optimisation, one process" [ -s "$tmp/opt1/history.csv" ]
opt3=$(mpi 3 "$VEHSIM" "$study" optimise "$tmp/opt3" 2>/dev/null)
for f in history.csv lfopc.out lfopc.grf compare_1.csv; do
  check "optimisation on 3 ranks: $f byte for byte" same "$tmp/opt1/$f" "$tmp/opt3/$f"
done
check "optimisation on 3 ranks: the printed optimum" is "$(head -2 <<<"$opt3")" "$(head -2 <<<"$opt1")"

# ---- a multistart --------------------------------------------------------------------------
ms1=$("$VEHSIM" "$study" multistart "$tmp/ms1" 2>/dev/null)
ms3=$(mpi 3 "$VEHSIM" "$study" multistart "$tmp/ms3" 2>/dev/null)
for s in 1 2; do
  check "multistart on 3 ranks: start_$s/history.csv" same "$tmp/ms1/start_$s/history.csv" "$tmp/ms3/start_$s/history.csv"
done
check "multistart on 3 ranks: the optima" is "$(grep optimum <<<"$ms3")" "$(grep optimum <<<"$ms1")"

# ---- a Lua error on rank 2 -----------------------------------------------------------------
mpi 3 "$VEHSIM" "$study" fail "$tmp/fail" >/dev/null 2>"$tmp/err"
check "a Lua error on a rank: non-zero exit" [ $? -ne 0 ]
line=$(grep -n 'error("objective failed on purpose")' "$study" | cut -d: -f1)
err=$(grep "objective failed" "$tmp/err")
check "rank 0 names the rank and the user's file:line" contains "$err" "rank 2 ("
check "... and the user's file:line" contains "$err" "mpi_study.lua:$line: objective failed on purpose"
check "said once (the other ranks are silent)" is "$(grep -c "objective failed" "$tmp/err")" "1"
check "the manifest says failed" contains "$(cat "$tmp/fail/manifest.lua")" 'status = "failed"'

# ---- a study run on rank 0 only: refused, not a hang ---------------------------------------
timeout 60 bash -c "$(declare -f mpi); mpi 3 '$VEHSIM' '$study' root_only '$tmp/root'" >/dev/null 2>"$tmp/err"
rc=$?
check "a study on rank 0 alone: stops (no hang)" [ $rc -ne 0 ] && [ $rc -ne 124 ]
check "... saying a rank ended without the study" contains "$(cat "$tmp/err")" "ended its script without this study"

# ---- rank 1 killed mid-study, resumed with 1 process and with 2 ranks ----------------------
# each point made 0.3 s slower (VEHSIM_TEST_SLOW: read at run time, not part
# of the study's identity), so that the kill comes mid-study
VEHSIM_TEST_SLOW=0.3 mpirun --oversubscribe --bind-to none -n 3 "$VEHSIM" "$study" optimise "$tmp/kill" \
  >/dev/null 2>"$tmp/err" &
launcher=$!
for _ in $(seq 1 600); do
  [ -f "$tmp/kill/history.csv" ] && [ "$(wc -l <"$tmp/kill/history.csv")" -gt 5 ] && break
  sleep 0.05
done
victim=
for p in $(pgrep -P $launcher); do # rank 1 among the children of this mpirun
  tr '\0' '\n' <"/proc/$p/environ" 2>/dev/null | grep -qx 'OMPI_COMM_WORLD_RANK=1' && victim=$p
done
check "rank 1 found mid-study" [ -n "$victim" ]
[ -n "$victim" ] && kill -KILL "$victim"
wait $launcher
check "killed rank: the job ends non-zero" [ $? -ne 0 ]
err=$(cat "$tmp/err")
# Open MPI 4.1 ends the whole job when a rank dies: mpirun names the rank
# and rank 0 (SIGTERM from mpirun) leaves its checkpoint "interrupted"
check "mpirun names the killed rank" contains "$err" "process rank 1"
check "rank 0 says how to resume" contains "$err" "resume = true"
rows=$(($(wc -l <"$tmp/kill/history.csv") - 1))
total=$(($(wc -l <"$tmp/opt1/history.csv") - 1))
check "killed mid-study ($rows of $total rows)" [ "$rows" -gt 0 ] && [ "$rows" -lt "$total" ]
check "the manifest says interrupted" contains "$(cat "$tmp/kill/manifest.lua")" 'status = "interrupted"'
cp -r "$tmp/kill" "$tmp/kill2"
res1=$("$VEHSIM" "$study" optimise "$tmp/kill" resume 2>/dev/null)
check "resumed as one process (no mpirun)" [ $? -eq 0 ]
res2=$(mpi 2 "$VEHSIM" "$study" optimise "$tmp/kill2" resume 2>/dev/null)
check "resumed on 2 ranks" [ $? -eq 0 ]
for f in history.csv lfopc.out lfopc.grf; do
  check "resumed, one process: $f as the uninterrupted run" same "$tmp/opt1/$f" "$tmp/kill/$f"
  check "resumed, 2 ranks: $f as the uninterrupted run" same "$tmp/opt1/$f" "$tmp/kill2/$f"
done
check "resumed: the same optimum X and F" is "$(sed -n 2p <<<"$res1")$(sed -n 2p <<<"$res2")" \
  "$(sed -n 2p <<<"$opt1")$(sed -n 2p <<<"$opt1")"

# ---- one process: vs.mpi ---------------------------------------------------------------------
check "without mpirun: rank 0 of 1" is "$("$VEHSIM" -e 'print(vs.mpi.rank, vs.mpi.size, vs.mpi.available)')" \
  "$(printf '0\t1\ttrue')"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
