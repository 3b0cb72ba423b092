/* batch.c — vs_simulate_many: independent simulations on the worker pool
 * (see batch.h). Jobs that differ only in the vehicle's parameters (and the
 * initial perturbation) are grouped and run in lock step across SIMD lanes
 * (lockstep.h), with results bit-identical to vs_simulate's; the others run
 * one at a time. The pool spreads the tasks — a group or a single job —
 * over its workers. */
#include "batch.h"
#include "lockstep.h"

#include <stddef.h>
#include <stdlib.h>

/* A task: jobs order[first .. first + count - 1], in lock step when count > 1. */
typedef struct {
    int first, count;
} task;

typedef struct {
    const vs_sim_job *jobs;
    vs_sim_result *results;
    const int *order;
    const task *tasks;
} batch;

static void run_task(void *ctx, int i)
{
    const batch *b = ctx;
    const task *t = &b->tasks[i];
    if (t->count > 1) {
        vs_lockstep_run(b->jobs, b->order + t->first, t->count, b->results);
        return;
    }
    int j = b->order[t->first];
    const vs_sim_job *job = &b->jobs[j];
    vs_sim_result *res = &b->results[j];
    res->status = vs_simulate(job->vehicle, job->route, &job->options, &res->run, &res->err);
}

/* How many lock-step tasks for a group of g jobs on `workers` threads: as few
 * as fit the lanes (VS_LANES each), more while every task keeps at least 4
 * jobs and a worker would otherwise idle. */
static int group_tasks(int g, int workers)
{
    int k = (g + VS_LANES - 1) / VS_LANES;
    while (k < workers && g / (k + 1) >= 4)
        k++;
    return k;
}

/* Group the jobs (order: the job indices group by group, in job order within
 * each) and cut the groups into tasks. Returns the number of tasks. */
static int plan(const vs_sim_job *jobs, int n, int workers, int *order, task *tasks)
{
    char *taken = calloc((size_t)n, 1);
    int n_order = 0, n_tasks = 0;
    for (int i = 0; i < n; i++) {
        if (taken && taken[i])
            continue;
        int first = n_order;
        order[n_order++] = i;
        if (taken && jobs[i].vehicle && jobs[i].options.tyre == VS_TYRE_POINT)
            for (int j = i + 1; j < n; j++)
                if (!taken[j] && vs_lockstep_compatible(&jobs[i], &jobs[j])) {
                    taken[j] = 1;
                    order[n_order++] = j;
                }
        int g = n_order - first, k = group_tasks(g, workers);
        for (int t = 0, at = first; t < k; t++) { /* sizes differ by at most one */
            int size = g / k + (t < g % k);
            tasks[n_tasks++] = (task){at, size};
            at += size;
        }
    }
    free(taken); /* without it (out of memory) every job is its own task */
    return n_tasks;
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
    int *order = malloc((size_t)(n > 0 ? n : 1) * sizeof *order);
    task *tasks = malloc((size_t)(n > 0 ? n : 1) * sizeof *tasks);
    if (!order || !tasks) {
        free(order);
        free(tasks);
        return vs_error_set(err, VS_ERR_MEMORY, "simulate_many: out of memory for %d jobs", n);
    }
    int n_tasks = plan(jobs, n, pool ? vs_pool_workers(pool) : 1, order, tasks);
    batch b = {jobs, results, order, tasks};
    if (pool) {
        vs_pool_run(pool, n_tasks, run_task, &b);
    } else {
        for (int i = 0; i < n_tasks; i++)
            run_task(&b, i);
    }
    free(order);
    free(tasks);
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
