/* test_pool.c — the worker pool runs every job exactly once, on several
 * threads, batch after batch, and simulations run through it give results
 * bit-identical to sequential ones whatever the number of workers. */
#include "check.h"
#include "pool.h"
#include "run.h"
#include "vehicles.h"

#include <stdlib.h>

typedef struct {
    int count[1000];
} counts;

static void count_job(void *ctx, int i)
{
    counts *c = ctx;
    c->count[i]++; /* each index belongs to one job: no race */
}

static void test_every_job_once(void)
{
    for (int workers = 1; workers <= 4; workers++) {
        vs_pool *p = vs_pool_new(workers);
        CHECK(p && vs_pool_workers(p) == workers);
        for (int batch = 0; batch < 20; batch++) {
            counts c = {{0}};
            int n = 1 + batch * 37 % 1000;
            vs_pool_run(p, n, count_job, &c);
            int ok = 1;
            for (int i = 0; i < 1000; i++)
                ok &= c.count[i] == (i < n ? 1 : 0);
            CHECK(ok);
        }
        vs_pool_free(p);
    }
}

typedef struct {
    vs_vehicle v[8];
    vs_run *runs[8];
} sims;

static void sim_job(void *ctx, int i)
{
    sims *s = ctx;
    vs_sim_options o;
    vs_sim_options_default(&o);
    o.t_end = 3;
    o.speed = 0;
    o.q0[0] = 0.01 * (i + 1);
    vs_error err;
    vs_simulate(&s->v[i], NULL, &o, &s->runs[i], &err);
}

static void test_simulations_bit_identical(void)
{
    sims seq, par;
    for (int i = 0; i < 8; i++) {
        seq.v[i] = par.v[i] = test_vehicle(2 + i % 3, 2e5 + 1e4 * i, 1e4, 1.2e6, 0.8, 0.1);
        seq.v[i].cg_h = par.v[i].cg_h = 1.1;
    }
    vs_pool *one = vs_pool_new(1), *many = vs_pool_new(4);
    vs_pool_run(one, 8, sim_job, &seq);
    vs_pool_run(many, 8, sim_job, &par);
    int identical = 1;
    for (int i = 0; i < 8; i++) {
        CHECK(seq.runs[i] && par.runs[i]);
        if (!seq.runs[i] || !par.runs[i])
            continue;
        identical &= seq.runs[i]->n_out == par.runs[i]->n_out;
        for (int c = 0; c < seq.runs[i]->n_channels && identical; c++)
            identical &= memcmp(vs_run_channel(seq.runs[i], c), vs_run_channel(par.runs[i], c),
                                seq.runs[i]->n_out * sizeof(double)) == 0;
        vs_run_free(seq.runs[i]);
        vs_run_free(par.runs[i]);
    }
    CHECK(identical);
    vs_pool_free(one);
    vs_pool_free(many);
}

int main(void)
{
    CHECK(vs_pool_cpu_count() >= 1);
    test_every_job_once();
    test_simulations_bit_identical();
    return check_summary("test_pool");
}
