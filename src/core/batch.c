/* batch.c — vs_simulate_many: independent simulations on the worker pool
 * (see batch.h). */
#include "batch.h"

#include <stddef.h>

typedef struct {
    const vs_sim_job *jobs;
    vs_sim_result *results;
} batch;

static void run_job(void *ctx, int i)
{
    const batch *b = ctx;
    const vs_sim_job *job = &b->jobs[i];
    vs_sim_result *res = &b->results[i];
    res->status = vs_simulate(job->vehicle, job->route, &job->options, &res->run, &res->err);
}

vs_status vs_simulate_many(const vs_sim_job *jobs, int n, vs_pool *pool, vs_sim_result *results,
                           vs_error *err)
{
    if (n < 0 || (n > 0 && (!jobs || !results)))
        return vs_error_set(err, VS_ERR_INPUT, "simulate_many: %d jobs (need jobs and results)", n);
    for (int i = 0; i < n; i++) {
        results[i].status = VS_OK;
        results[i].err.status = VS_OK;
        results[i].err.message[0] = '\0';
        results[i].run = NULL;
    }
    batch b = {jobs, results};
    if (pool) {
        vs_pool_run(pool, n, run_job, &b);
    } else {
        for (int i = 0; i < n; i++)
            run_job(&b, i);
    }
    for (int i = 0; i < n; i++)
        if (results[i].status != VS_OK) {
            if (err) {
                *err = results[i].err;
                vs_error_prefix(err, "job %d: ", i + 1);
            }
            return results[i].status;
        }
    return VS_OK;
}

void vs_sim_results_free(vs_sim_result *results, int n)
{
    for (int i = 0; i < n; i++) {
        vs_run_free(results[i].run);
        results[i].run = NULL;
    }
}
