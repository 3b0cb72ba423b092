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

/* The fewest jobs a lock-step task is cut down to so that an idle worker gets
 * work: a group of 7 on 2 workers runs as 4 + 3 lanes in about 1.9 units of
 * wall time instead of 3.1 for 7 lanes of an 8-lane step (bench_batch: 3 lanes give 1.7x the
 * simulations per core-second, 4 give 2.1x, 8 give 2.5x), while a group of 4
 * cut into 2 + 2 would gain little wall time for much more CPU. */
#define MIN_CUT 3

/* Phase 1: the groups (order: the job indices group by group, in job order
 * within each; group g is order[first[g] .. first[g] + size[g] - 1]).
 * Returns the number of groups. */
static int group_jobs(const vs_sim_job *jobs, int n, int *order, int *first, int *size)
{
    char *taken = calloc((size_t)n, 1);
    int n_order = 0, n_groups = 0;
    for (int i = 0; i < n; i++) {
        if (taken && taken[i])
            continue;
        first[n_groups] = n_order;
        order[n_order++] = i;
        if (taken && jobs[i].vehicle && jobs[i].options.tyre == VS_TYRE_POINT)
            for (int j = i + 1; j < n; j++)
                if (!taken[j] && vs_lockstep_compatible(&jobs[i], &jobs[j])) {
                    taken[j] = 1;
                    order[n_order++] = j;
                }
        size[n_groups] = n_order - first[n_groups];
        n_groups++;
    }
    free(taken); /* without it (out of memory) every job is its own group */
    return n_groups;
}

/* Phase 2: how many tasks each group is cut into (cuts[g]): as few as fit
 * the lanes (VS_LANES each); then, while the whole batch has fewer tasks than
 * workers, one more cut of the group with the largest tasks, as long as each
 * keeps MIN_CUT jobs. The cut depends on the batch alone (never on timing),
 * and lock-step lanes give vs_simulate's bits whatever the cut. */
static int cut_groups(const int *size, int n_groups, int workers, int *cuts)
{
    int n_tasks = 0;
    for (int g = 0; g < n_groups; g++) {
        cuts[g] = (size[g] + VS_LANES - 1) / VS_LANES;
        n_tasks += cuts[g];
    }
    while (n_tasks < workers) {
        int best = -1;
        for (int g = 0; g < n_groups; g++)
            if (size[g] / (cuts[g] + 1) >= MIN_CUT &&
                (best < 0 || size[g] * cuts[best] > size[best] * cuts[g]))
                best = g;
        if (best < 0)
            break;
        cuts[best]++;
        n_tasks++;
    }
    return n_tasks;
}

/* The tasks of a batch: its groups, cut. Returns the number of tasks
 * (at most n: every task holds a job). */
static int plan(const vs_sim_job *jobs, int n, int workers, int *order, task *tasks)
{
    int *first = malloc((size_t)(n > 0 ? n : 1) * 3 * sizeof *first);
    if (!first) { /* every job its own task, in job order */
        for (int i = 0; i < n; i++) {
            order[i] = i;
            tasks[i] = (task){i, 1};
        }
        return n;
    }
    int *size = first + n, *cuts = size + n;
    int n_groups = group_jobs(jobs, n, order, first, size);
    cut_groups(size, n_groups, workers, cuts);
    int n_tasks = 0;
    for (int g = 0; g < n_groups; g++)
        for (int t = 0, at = first[g]; t < cuts[g]; t++) { /* sizes differ by at most one */
            int count = size[g] / cuts[g] + (t < size[g] % cuts[g]);
            tasks[n_tasks++] = (task){at, count};
            at += count;
        }
    free(first);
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
