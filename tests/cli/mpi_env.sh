# mpi_env.sh — the setting of the MPI shell tests (sourced; not a test itself):
# mpi N CMD... runs CMD on N ranks.
# CI runs as root, where Open MPI refuses to start without these.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# Open MPI's own allocations are still held at exit (MPI_Finalize frees
# little of them): under LeakSanitizer (./run test --sanitize) every rank
# would report them. Leaks of vehsim itself are checked by the rest of the
# suite, which runs without mpirun and never starts MPI.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
# 3 ranks on a 2-core machine: --oversubscribe; 1 thread each, so that the
# ranks do not crowd each other's simulations
export VEHSIM_WORKERS=1
mpi() { mpirun --oversubscribe --bind-to none -n "$@"; }
