/* lockstep.h — run a group of compatible simulation jobs in lock step
 * (model_lanes.h): one vs_sim_run per job through run.c's phases (set-up,
 * equilibrium, recording, checks, errors exactly as vs_simulate's), their
 * RK4 steps taken together across SIMD lanes. batch.c forms the groups. */
#ifndef VS_LOCKSTEP_H
#define VS_LOCKSTEP_H

#include "batch.h"
#include "model_lanes.h"

/* Can jobs a and b share lanes? The same route, the point-follower tyre,
 * options equal but for the initial perturbation (q0, qd0), and vehicles of
 * the same number of axles. */
int vs_lockstep_compatible(const vs_sim_job *a, const vs_sim_job *b);

/* Run jobs[idx[0..n-1]] (1 <= n <= VS_LANES, pairwise compatible) into
 * results[idx[..]]: each result as vs_simulate would give it alone, bit for
 * bit (status, error, run). */
void vs_lockstep_run(const vs_sim_job *jobs, const int *idx, int n, vs_sim_result *results);

#endif
