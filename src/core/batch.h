/* batch.h — many simulations at once: vs_simulate_many over the worker pool.
 *
 * A job is what one vs_simulate call takes (vehicle, route, options); its
 * result is the run, or the job's own error (a diverged or refused job does
 * not stop the others). The jobs share nothing mutable — every job reads its
 * vehicle and route and writes only its own result slot — so the runs are
 * bit-identical to vs_simulate called job after job, whatever the pool's
 * number of workers or their scheduling. The Lua binding
 * (core.run.simulate_many), the studies' scenarios and the n + 1 points of a
 * finite-difference gradient all come through here. Jobs that differ only in
 * the vehicle's parameters and initial perturbation (same route, options,
 * number of axles; point-follower tyre) are integrated in lock step, up to
 * VS_LANES at a time across SIMD lanes (lockstep.h), with the same bits.
 *
 *   vs_pool *pool = vs_pool_new(0);                 (one thread per processor)
 *   vs_sim_job jobs[2] = {{v, road, o}, {v, road, o2}};
 *   vs_sim_result res[2];
 *   vs_simulate_many(jobs, 2, pool, res, &err);     (per-job errors in res[i])
 *   ... res[i].run ...;  vs_sim_results_free(res, 2);  vs_pool_free(pool);
 */
#ifndef VS_BATCH_H
#define VS_BATCH_H

#include "error.h"
#include "pool.h"
#include "run.h"

typedef struct vs_sim_job {
    const vs_vehicle *vehicle; /* read only, may be shared between jobs          */
    const vs_route *route;     /* NULL: a level road; read only, may be shared   */
    vs_sim_options options;    /* vs_sim_options_default, then what differs      */
} vs_sim_job;

typedef struct vs_sim_result {
    vs_status status; /* the job's vs_simulate status                          */
    vs_error err;     /* its error when status != VS_OK                         */
    vs_run *run;      /* the run (status VS_OK), the run up to the last finite
                         state (VS_ERR_DIVERGED), else NULL; the caller frees it */
} vs_sim_result;

/* Simulate the n jobs on pool (NULL: one after another on the calling
 * thread) into results[0..n-1] (all filled, whatever happens). Returns
 * VS_OK when every job succeeded; else the status of the first job that
 * failed, with err naming it ("job 3: simulation diverged at ..."). A
 * stop request (vs_interrupt_request) ends every job still running with
 * VS_ERR_INTERRUPTED. One vs_simulate_many per pool at a time. */
vs_status vs_simulate_many(const vs_sim_job *jobs, int n, vs_pool *pool, vs_sim_result *results,
                           vs_error *err);

/* Free the n results' runs (safe on results already freed). */
void vs_sim_results_free(vs_sim_result *results, int n);

#endif
