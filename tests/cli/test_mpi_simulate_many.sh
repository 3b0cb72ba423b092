#!/usr/bin/env bash
# vs.simulate_many on several MPI ranks (issue 16; registered only when
# vehsim is built with MPI). tests/cli/mpi_simulate_many.lua runs as one
# process and under `mpirun --oversubscribe -n 3`; every rank writes what it
# holds after vs.simulate_many — every value of every channel of every run
# in hex, the summaries, equilibria, and the errors of failed jobs — and each
# rank's file must be the one process's, byte for byte: 8 jobs (a lock-step
# group, the sector tyre, a diverging job, the Belgian paving); simulate_many
# inside a sweep's objective (stays on its rank) and after it; a malformed
# job refused alike on every rank; simulate_many on rank 0 alone refused
# rather than a hang.
# Usage: test_mpi_simulate_many.sh PATH/TO/vehsim
set -u
VEHSIM=$1
src=${VEHSIM_SOURCE_DIR:-$(dirname "$0")/../..}
script="$src/tests/cli/mpi_simulate_many.lua"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/checks.sh"   # check (passed, failed)
. "$(dirname "$0")/mpi_env.sh"    # mpi N ... (root, leaks, one thread a rank)

for what in jobs study bad; do
  "$VEHSIM" "$script" $what "$tmp/$what.one" >/dev/null 2>&1
  check "$what, one process" [ -s "$tmp/$what.one.rank0" ]
  VEHSIM_TEST_TIMING=1 mpi 3 "$VEHSIM" "$script" $what "$tmp/$what.three" >"$tmp/$what.out" 2>&1
  check "$what, 3 ranks: ran" [ $? -eq 0 ]
  for r in 0 1 2; do
    check "$what, rank $r holds the one process's results" cmp "$tmp/$what.one.rank0" "$tmp/$what.three.rank$r"
  done
done
one=$(cat "$tmp/jobs.one.rank0")
# shared out, not simulated on every rank: 8 jobs in 4 groups of 2 (2 per
# rank), three to ranks 1 and 2 as they finish, one on rank 0; each rank got
# the whole answer
check "jobs: the groups went to the other ranks" contains "$(cat "$tmp/jobs.out")" "3 pieces out"
check "jobs: 8 results" is "$(grep -c '^job ' <<<"$one")" 8
check "jobs: the diverging job's error, by its index" contains "$one" "job 7: error divergence: simulation stopped at t = "
check "jobs: the Belgian paving run" contains "$one" "job 8: run: Demo 4x4, 30 km/h"
check "study: the sweep's file" cmp "$tmp/study.one.sweep/sweep.csv" "$tmp/study.three.sweep/sweep.csv"
check "bad: refused with the script's line" contains "$(cat "$tmp/bad.one.rank0")" \
  "mpi_simulate_many.lua:85: simulate: unknown option 'sped'"

err=$(timeout 120 bash -c "$(declare -f mpi); mpi 3 '$VEHSIM' '$script' root_only '$tmp/root'" 2>&1 >/dev/null)
check "rank 0 alone: refused" [ $? -ne 0 ]
check "... naming a rank that ended its script" contains "$err" "simulate_many: rank "
check "... without this study" contains "$err" "ended its script without this study"

echo "passed $passed, failed $failed"
[ "$failed" -eq 0 ]
