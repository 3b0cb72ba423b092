/* bench_sim.c — cost of a simulation: ns per RK4 step (four model
 * evaluations) and simulated seconds per wall-clock second, for 2, 3 and 4
 * axles with the point-follower tyre on an ISO 8608 class D road at 30 km/h,
 * dt = 1 ms, output every 10 ms; and simulations per core-second of a batch.
 * The bare step is timed in the thread's CPU time (less disturbed by other
 * programs on a shared machine than wall time). Prints figures; never fails
 * on time. */
#include <stdio.h>
#include <time.h>

#include "equilibrium.h"
#include "pool.h"
#include "bench_road.h"
#include "run.h"
#include "../tests/c/vehicles.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* CPU ns of one bare RK4 step (vs_model_rk4_step, no recording) of v on road
 * from equilibrium: the best of 5 runs of 100 000 steps (100 s, 830 m). */
static double bare_step_ns(const vs_vehicle *v, const vs_route *road)
{
    vs_model m;
    vs_equilibrium_result eq;
    vs_error err;
    if (vs_model_init(&m, v, road, 30 / 3.6, VS_TYRE_POINT, &err) != VS_OK ||
        vs_equilibrium(&m, VS_EQ_EQUAL_SPRINGS_RESET, &eq, &err) != VS_OK) {
        fprintf(stderr, "%s\n", err.message);
        return -1;
    }
    enum { STEPS = 100000 };
    double best = 1e30;
    for (int rep = 0; rep < 5; rep++) {
        double y[2 * VS_MAX_DOF] = {0};
        for (int j = 0; j < m.n_dof; j++)
            y[j] = eq.q[j];
        double t0 = cpu_now();
        for (int k = 0; k < STEPS; k++)
            if (vs_model_rk4_step(&m, k * 1e-3, 1e-3, y)) {
                fprintf(stderr, "bench: the bare run stopped at step %d\n", k);
                return -1;
            }
        double el = cpu_now() - t0;
        if (el < best)
            best = el;
    }
    return 1e9 * best / STEPS;
}

typedef struct {
    const vs_route *road;
    vs_vehicle v[24];
    vs_run *runs[24];
} batch;

static void batch_job(void *ctx, int i)
{
    batch *b = ctx;
    vs_sim_options o;
    vs_sim_options_default(&o);
    o.t_end = 25;
    vs_error err;
    vs_simulate(&b->v[i], b->road, &o, &b->runs[i], &err);
}

int main(void)
{
    vs_route *road = bench_road();
    if (!road)
        return 1;
    vs_error err;
    printf("%-7s %12s %14s %16s %18s\n", "axles", "ns/step", "ns/eval", "sim s / wall s",
           "bare CPU ns/step");
    for (int n = 2; n <= 4; n++) {
        vs_vehicle v = test_vehicle(n, 2.5e5, 1.5e4, 1.2e6, 0.8, 0.1);
        v.cg_h = 1.1;
        vs_sim_options o;
        vs_sim_options_default(&o);
        o.t_end = 200; /* 200 000 steps, 1.7 km */
        double best = 1e30;
        size_t steps = 0;
        for (int rep = 0; rep < 3; rep++) {
            vs_run *run;
            double t0 = now();
            if (vs_simulate(&v, road, &o, &run, &err) != VS_OK) {
                fprintf(stderr, "%s\n", err.message);
                return 1;
            }
            double el = now() - t0;
            steps = run->steps;
            vs_run_free(run);
            if (el < best) best = el;
        }
        printf("%-7d %12.1f %14.1f %16.0f %18.1f\n", n, 1e9 * best / steps, 1e9 * best / steps / 4,
               o.t_end / best, bare_step_ns(&v, road));
    }
    printf("(ns/step: wall time of vs_simulate, with equilibrium and recording 100 outputs/s, "
           "best of 3; bare: the RK4 step alone, thread CPU time, best of 5)\n");

    /* throughput: 24 runs of 25 s (2 axles) on 1 worker and on all cores */
    enum { JOBS = 24 };
    batch b = {.road = road};
    for (int i = 0; i < JOBS; i++) {
        b.v[i] = test_vehicle(2, 2.3e5 + 2e3 * i, 1.5e4, 1.2e6, 0.8, 0.1);
        b.v[i].cg_h = 1.1;
    }
    int cores = vs_pool_cpu_count();
    double single = 0;
    for (int workers = 1;; workers = workers * 2 < cores ? workers * 2 : cores) {
        vs_pool *pool = vs_pool_new(workers);
        double t0 = now();
        vs_pool_run(pool, JOBS, batch_job, &b);
        double el = now() - t0;
        vs_pool_free(pool);
        for (int i = 0; i < JOBS; i++)
            vs_run_free(b.runs[i]);
        if (workers == 1)
            single = el;
        printf("%d worker%s: %d simulations of 25 s in %.3f s = %.0f simulations/minute, "
               "%.1f simulations per core-second (speed-up %.2f)\n", workers,
               workers > 1 ? "s" : "", JOBS, el, 60 * JOBS / el, JOBS / (el * workers),
               single / el);
        if (workers == cores)
            break;
    }
    vs_route_free(road);
    return 0;
}
