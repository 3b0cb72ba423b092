/* test_batch.c — vs_simulate_many (batch.h): the runs of a batch are
 * bit-identical to vs_simulate called job after job, on no pool and on
 * pools of 1..4 workers; a failing job gets its own error and does not
 * touch the others; a stop request ends the batch with "interrupted"; the
 * VEHSIM_WORKERS setting is read as the vehsim program reads it. */
#include "batch.h"
#include "check.h"
#include "interrupt.h"
#include "vehicles.h"

#include <stdlib.h>
#include <string.h>

#define N_JOBS 7

/* Seven different jobs over two vehicles and a step road: the variety a
 * study's scenarios and a gradient's points have. */
static void make_jobs(vs_vehicle v[2], vs_route *road, vs_sim_job jobs[N_JOBS])
{
    v[0] = test_vehicle(2, 2e5, 1e4, 1.2e6, 0.8, 0.1);
    v[1] = test_vehicle(3, 3e5, 1.5e4, 1.2e6, -0.6, 0.05);
    v[0].cg_h = v[1].cg_h = 1.1;
    for (int i = 0; i < N_JOBS; i++) {
        vs_sim_job *j = &jobs[i];
        j->vehicle = &v[i % 2];
        j->route = i % 3 ? road : NULL;
        vs_sim_options_default(&j->options);
        j->options.t_end = 1.5 + 0.25 * i;
        j->options.speed = (10 + 5 * i) / 3.6;
        j->options.q0[0] = 0.002 * i;
        j->options.tyre = i == 5 ? VS_TYRE_SECTOR : VS_TYRE_POINT;
    }
}

static int same_run(const vs_run *a, const vs_run *b)
{
    if (!a || !b || a->n_channels != b->n_channels || a->n_out != b->n_out ||
        a->steps != b->steps)
        return 0;
    for (int k = 0; k < a->n_channels; k++)
        if (memcmp(vs_run_channel(a, k), vs_run_channel(b, k), a->n_out * sizeof(double)) != 0)
            return 0;
    return 1;
}

/* The jobs over a step road (the jobs point into v: a fixture stays put). */
typedef struct {
    vs_vehicle v[2];
    vs_route *road;
    vs_sim_job jobs[N_JOBS];
} fixture;

static void fixture_init(fixture *f)
{
    double x[] = {0, 10, 10.2, 60}, y[] = {0, 0, 0.05, 0.05};
    vs_error err;
    f->road = NULL;
    CHECK(vs_route_new(x, y, 4, VS_ROUTE_NUDGE, "step", &f->road, &err) == VS_OK);
    make_jobs(f->v, f->road, f->jobs);
}

static void test_bit_identical_to_sequential(void)
{
    fixture f;
    fixture_init(&f);
    vs_sim_job *jobs = f.jobs;
    vs_run *seq[N_JOBS];
    vs_error err;
    for (int i = 0; i < N_JOBS; i++)
        CHECK(vs_simulate(jobs[i].vehicle, jobs[i].route, &jobs[i].options, &seq[i], &err) == VS_OK);
    for (int workers = 0; workers <= 4; workers++) { /* 0: no pool at all */
        vs_pool *pool = workers ? vs_pool_new(workers) : NULL;
        CHECK(workers == 0 || pool);
        vs_sim_result res[N_JOBS];
        CHECK(vs_simulate_many(jobs, N_JOBS, pool, res, &err) == VS_OK);
        int identical = 1;
        for (int i = 0; i < N_JOBS; i++)
            identical &= res[i].status == VS_OK && same_run(seq[i], res[i].run);
        CHECK(identical);
        vs_sim_results_free(res, N_JOBS);
        for (int i = 0; i < N_JOBS; i++)
            CHECK(res[i].run == NULL);
        vs_sim_results_free(res, N_JOBS); /* twice is harmless */
        vs_pool_free(pool);
    }
    for (int i = 0; i < N_JOBS; i++)
        vs_run_free(seq[i]);
    vs_route_free(f.road);
}

/* Job 3 refused (dt = -1): it has its own error, exactly the one
 * vs_simulate gives alone, and the other jobs their runs. */
static void test_per_job_errors(void)
{
    fixture f;
    fixture_init(&f);
    vs_sim_job *jobs = f.jobs;
    jobs[2].options.dt = -1;
    vs_run *ok4 = NULL;
    vs_error err;
    CHECK(vs_simulate(jobs[3].vehicle, jobs[3].route, &jobs[3].options, &ok4, &err) == VS_OK);
    vs_sim_job alone = jobs[2];
    vs_run *none = NULL;
    vs_error alone_err;
    vs_status alone_status = vs_simulate(alone.vehicle, alone.route, &alone.options, &none, &alone_err);
    CHECK(alone_status != VS_OK && none == NULL);
    vs_pool *pool = vs_pool_new(3);
    vs_sim_result res[N_JOBS];
    err.message[0] = '\0';
    vs_status s = vs_simulate_many(jobs, N_JOBS, pool, res, &err);
    CHECK(s == alone_status);
    CHECK(res[2].status == alone_status && res[2].run == NULL);
    CHECK(strcmp(res[2].err.message, alone_err.message) == 0);
    char want[VS_ERROR_MSG_MAX + 16];
    snprintf(want, sizeof want, "job 3: %s", alone_err.message);
    CHECK(strncmp(err.message, want, VS_ERROR_MSG_MAX - 1) == 0);
    int others = 1;
    for (int i = 0; i < N_JOBS; i++)
        if (i != 2)
            others &= res[i].status == VS_OK && res[i].run != NULL;
    CHECK(others);
    CHECK(same_run(ok4, res[3].run));
    vs_sim_results_free(res, N_JOBS);
    vs_run_free(ok4);
    /* no jobs: nothing to do, VS_OK; a negative count is refused */
    CHECK(vs_simulate_many(NULL, 0, pool, NULL, &err) == VS_OK);
    CHECK(vs_simulate_many(jobs, -1, pool, res, &err) == VS_ERR_INPUT);
    vs_pool_free(pool);
    vs_route_free(f.road);
}

static void test_interrupted(void)
{
    fixture f;
    fixture_init(&f);
    vs_sim_job *jobs = f.jobs;
    vs_pool *pool = vs_pool_new(2);
    vs_sim_result res[N_JOBS];
    vs_error err;
    vs_interrupt_request();
    CHECK(vs_simulate_many(jobs, N_JOBS, pool, res, &err) == VS_ERR_INTERRUPTED);
    vs_interrupt_clear();
    int all = 1;
    for (int i = 0; i < N_JOBS; i++)
        all &= res[i].status == VS_ERR_INTERRUPTED && res[i].run == NULL;
    CHECK(all);
    CHECK(strstr(err.message, "interrupted") != NULL);
    vs_sim_results_free(res, N_JOBS);
    vs_pool_free(pool);
    vs_route_free(f.road);
}

/* VEHSIM_WORKERS as the vehsim program reads it, for C programs too */
static void test_workers_setting(void)
{
    int n = -1;
    vs_error err;
    CHECK(vs_pool_workers_parse("VEHSIM_WORKERS", NULL, &n, &err) == VS_OK && n == 0);
    CHECK(vs_pool_workers_parse("VEHSIM_WORKERS", "", &n, &err) == VS_OK && n == 0);
    CHECK(vs_pool_workers_parse("VEHSIM_WORKERS", "3", &n, &err) == VS_OK && n == 3);
    CHECK(vs_pool_workers_parse("VEHSIM_WORKERS", "1024", &n, &err) == VS_OK && n == 1024);
    const char *bad[] = {"1025", "-1", "2x", " ", "x", "99999999999999999999"};
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
        CHECK(vs_pool_workers_parse("VEHSIM_WORKERS", bad[i], &n, &err) == VS_ERR_INPUT);
        char want[96];
        snprintf(want, sizeof want, "VEHSIM_WORKERS = '%s': give 1..1024", bad[i]);
        CHECK(strstr(err.message, want) == err.message);
    }
}

int main(void)
{
    test_workers_setting();
    test_bit_identical_to_sequential();
    test_per_job_errors();
    test_interrupted();
    return check_summary("test_batch");
}
