/* bench_sim.c — cost of a simulation: ns per RK4 step (four model
 * evaluations) and simulated seconds per wall-clock second, for 2, 3 and 4
 * axles with the point-follower tyre on an ISO 8608 class D road at 30 km/h,
 * dt = 1 ms, output every 10 ms. Prints figures; never fails on time. */
#include <stdio.h>
#include <time.h>

#include "pool.h"
#include "road_gen.h"
#include "run.h"
#include "../tests/c/vehicles.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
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
    vs_iso8608 p = {.length = 2200, .dx = 0.05, .n_min = 0.01, .n_max = 4, .fade = 5,
                    .lead_in = 10, .run_out = 20, .seed = 2200};
    vs_error err;
    vs_iso8608_class_gd("D", &p.gd_n0, &err);
    vs_profile prof;
    vs_route *road;
    if (vs_road_iso8608(&p, &prof, &err) != VS_OK ||
        vs_route_from_profile(&prof, VS_ROUTE_REFUSE, "bench road", &road, &err) != VS_OK) {
        fprintf(stderr, "%s\n", err.message);
        return 1;
    }
    vs_profile_free(&prof);
    printf("%-7s %12s %14s %16s\n", "axles", "ns/step", "ns/eval", "sim s / wall s");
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
        printf("%-7d %12.1f %14.1f %16.0f\n", n, 1e9 * best / steps, 1e9 * best / steps / 4,
               o.t_end / best);
    }
    printf("(wall time includes equilibrium and recording 100 outputs/s; best of 3)\n");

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
        printf("%d worker%s: %d simulations of 25 s in %.3f s = %.0f simulations/minute "
               "(speed-up %.2f)\n", workers, workers > 1 ? "s" : "", JOBS, el, 60 * JOBS / el,
               single / el);
        if (workers == cores)
            break;
    }
    vs_route_free(road);
    return 0;
}
