#!/usr/bin/env bash
# bench/bench_mpi.sh — studies on several MPI ranks (issue 16): figures, never pass/fail.
#
#  1. a 64-point sweep (the demo 4x4, Belgian paving at 10 km/h, 8 x 8 dampers) as one
#     process (1 and 2 threads) and on 1, 2 and 4 ranks of 1 thread each; wall time,
#     speed-up against one process on one thread, and efficiency against the cores the
#     ranks can have (min(ranks, cores)): on a 2-core machine 4 ranks cannot beat 2
#  2. communication per point: the bytes rank 0 sent and received in the sweep, and the
#     round trip of a point and its answer (2 and 6 variables) between two ranks
#  3. a model of the Okapi case study (scripts/okapi_case_study.lua) on 16, 64 and 256
#     ranks, from one simulation of each of its scenarios measured here
# Usage: bench/bench_mpi.sh [PATH/TO/vehsim]   (BENCH_MPI_OKAPI=0 skips the Okapi runs)
# Other processes on the machine change every wall time: the figures of one run are
# taken in the same minutes; compare ratios, not seconds, between runs.
set -u
cd "$(dirname "$0")/.."
VEHSIM=${1:-build/vehsim}
LIB=bench/lib/mpi_bench.lua
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cores=$(nproc 2>/dev/null || echo 2)
if ! "$VEHSIM" -e 'os.exit(vs.mpi.available and 0 or 1)' || ! command -v mpirun >/dev/null; then
  echo "bench_mpi: vehsim is built without MPI (or mpirun is missing): nothing to measure"
  exit 0
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mpi() { mpirun --oversubscribe --bind-to none -n "$@"; }

sweep() { # sweep COMMAND... -> "seconds points bytes_out bytes_in points_sent cpu_seconds points_by_rank"
  rm -rf "$tmp/sweep"
  local TIMEFORMAT='%U %S' # CPU time of every process of the run (mpirun's ranks are its children)
  { time "$@" "$LIB" sweep "$tmp/sweep" >"$tmp/sweep.out" 2>/dev/null; } 2>"$tmp/cpu"
  awk -v cpu="$(awk '{ print $1 + $2 }' "$tmp/cpu")" '/^sweep/ { print $2, $3, $4, $5, $6, cpu, $7 }' "$tmp/sweep.out"
}

echo "== 64-point sweep, demo 4x4 on Belgian paving 10 km/h ($cores cores; $(uptime | sed 's/.*load/load/'))"
printf "%-34s %8s %9s %11s %8s  %s\n" "configuration" "wall s" "speed-up" "efficiency" "CPU s" "points by rank"
read -r t1 n _ _ _ c1 by <<<"$(VEHSIM_WORKERS=1 sweep "$VEHSIM")"
row() { # row LABEL SECONDS USABLE_CORES CPU_SECONDS POINTS_BY_RANK
  awk -v l="$1" -v t="$2" -v t1="$t1" -v c="$3" -v cpu="$4" -v by="$5" \
    'BEGIN { printf "%-34s %8.2f %9.2f %10.0f%% %8.2f  %s\n", l, t, t1 / t, 100 * t1 / t / c, cpu, by }'
}
row "1 process, 1 thread" "$t1" 1 "$c1" "$by"
read -r t _ _ _ _ c by <<<"$(VEHSIM_WORKERS=2 sweep "$VEHSIM")"
row "1 process, 2 threads" "$t" 2 "$c" "$by"
for ranks in 1 2 4; do
  read -r t _ bo bi np c by <<<"$(VEHSIM_WORKERS=1 sweep mpi "$ranks" "$VEHSIM")"
  row "$ranks rank(s) x 1 thread" "$t" $((ranks < cores ? ranks : cores)) "$c" "$by"
  [ "$ranks" -eq 4 ] && sent=$bo received=$bi handed=$np
done
for ranks in 2 3; do
  read -r t _ _ _ _ c by <<<"$(VEHSIM_MPI_ROOT_WORKS=0 VEHSIM_WORKERS=1 sweep mpi "$ranks" "$VEHSIM")"
  row "$ranks ranks, rank 0 a pure driver" "$t" $((ranks - 1 < cores ? ranks - 1 : cores)) "$c" "$by"
done
echo "(efficiency = speed-up / min(ranks, cores); $n simulations, one a point; CPU s = user + system"
echo " time of every process, start-up included: what the ranks cost beyond the simulations, whatever the load)"
startup_cpu() { # CPU seconds of the same runs without the sweep
  local TIMEFORMAT='%U %S'
  { time "$@" "$LIB" startup >/dev/null 2>&1; } 2>&1 | awk '{ print $1 + $2 }'
}
s1=$(startup_cpu "$VEHSIM")
s4=$(startup_cpu mpi 4 "$VEHSIM")
read -r _ _ _ _ _ c4 <<<"$(VEHSIM_WORKERS=1 sweep mpi 4 "$VEHSIM")"
awk -v c1="$c1" -v s1="$s1" -v c4="$c4" -v s4="$s4" -v n="$n" 'BEGIN {
  printf "CPU beyond start-up: 1 process %.2f s, 4 ranks %.2f s (start-up %.2f and %.2f s): %.1f ms more per point\n",
         c1 - s1, c4 - s4, s1, s4, 1000 * ((c4 - s4) - (c1 - s1)) / n }'

echo "== communication per point"
awk -v o="$sent" -v i="$received" -v h="$handed" -v n="$n" \
  'BEGIN { printf "sweep on 4 ranks: %d of %d points sent out (rank 0 evaluated the rest), %.0f B per point out, %.0f B back\n", h, n, o / h, i / h }'
pings=$(mpi 2 "$VEHSIM" "$LIB" pingpong 2000)
sed 's/^pingpong //' <<<"$pings"
rtt=$(awk '/Okapi/ { for (i = 1; i <= NF; i++) if ($i == "trip") print $(i + 1) }' <<<"$pings")

[ "${BENCH_MPI_OKAPI:-1}" = "0" ] && exit 0
echo "== model: the Okapi case study (7 scenario studies + the combined one, 6 variables)"
"$VEHSIM" "$LIB" okapi >"$tmp/okapi" || exit 0
# LFOPC evaluates each step's n + 1 = 7 points (the step and its 6 finite-difference
# neighbours) in one batch; the steps are sequential. belgian30 took 231 simulations =
# 33 steps (docs/tutorials/ch5-okapi.md); every study is taken to take as many.
# A point is its scenarios on one rank: 1 simulation (scenario studies) or 7
# (the combined study, on the rank's threads). Time per batch on R ranks of T
# threads: ceil(7 / R) rounds of one point, a point ceil(m / T) simulations deep.
awk -v rtt="${rtt:-500}" '
  /^okapi/ { name[++k] = $2; t[k] = $3; sum += $3; if ($3 > max) max = $3 }
  END {
    steps = 33; pts = 7
    printf "one simulation, 1 thread:"; for (i = 1; i <= k; i++) printf " %s %.2f s", name[i], t[i]; printf "\n"
    one = 0; for (i = 1; i <= k; i++) one += steps * pts * t[i]
    one += steps * pts * sum
    printf "one core: %.0f min (%d simulations)\n", one / 60, steps * pts * (k + k)
    for (c = 1; c <= 3; c++) {
      R = c == 1 ? 16 : c == 2 ? 64 : 256
      for (T = 1; T <= 7; T += 6) {
        rounds = int((pts + R - 1) / R)
        w = 0
        for (i = 1; i <= k; i++) w += steps * rounds * (t[i] + rtt * 1e-6)
        # combined: each point = 7 scenarios on T threads: the slowest lane
        depth = int((k + T - 1) / T)
        w += steps * rounds * (depth == 1 ? max : sum / T) + steps * rounds * rtt * 1e-6
        printf "%3d ranks x %d thread(s): %6.1f min, speed-up %5.1f, efficiency %5.1f%% of %d cores\n",
               R, T, w / 60, one / w, 100 * one / w / (R * T), R * T
      }
    }
    print "(at most 7 points are ever in flight: beyond 7 ranks a single optimisation gains nothing;"
    print " the scenario studies are independent: run them as separate jobs to use more ranks)"
  }' "$tmp/okapi"
