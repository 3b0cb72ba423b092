/* bench_batch.c — lock-step batches (issue 18): ns per RK4 step of one
 * simulation, scalar (vs_model_rk4_step) and across lanes
 * (vs_lanes_rk4_step, per simulation), for 2, 3 and 4 axles; and whole
 * simulations per core-second through vs_simulate_many on one worker for
 * batches of 1, 3, 4, 8 and 16 design points against the same jobs one at a
 * time (vs_simulate). Point follower, ISO 8608 class D road at 30 km/h,
 * dt = 1 ms. Thread CPU time, best of several; figures only, never a
 * pass/fail. Measure ratios: the machine may be shared.
 *
 *   bench_batch            the tables
 *   bench_batch line       one line (2 axles): the bare step (scalar, 4 and 8
 *                          lanes, CPU ns per simulation-step) and whole
 *                          simulations per core-second one at a time and in
 *                          batches of 4 and 8, for alternating old and new
 *                          binaries
 *   bench_batch sims N K   only K batches of N simulations (for perf record;
 *                          the best of the K) */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "batch.h"
#include "equilibrium.h"
#include "model_lanes.h"
#include "bench_road.h"
#include "../tests/c/vehicles.h"

static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static vs_vehicle design_point(int axles, int k)
{
    vs_vehicle v = test_vehicle(axles, 2.5e5 * (1 + 0.01 * k), 1.5e4, 1.2e6, 0.8, 0.1);
    v.cg_h = 1.1;
    return v;
}

enum { STEPS = 20000 };

/* CPU ns per simulation-step: n lanes of `axles` axles stepped together
 * (n = 0: the scalar step of one model). */
static double step_ns(const vs_route *road, int axles, int n)
{
    vs_model m[VS_LANES];
    const vs_model *mp[VS_LANES];
    double y1[2 * VS_MAX_DOF] = {0}, y[2 * VS_MAX_DOF][VS_LANES] = {{0}};
    vs_error err;
    int count = n ? n : 1;
    for (int l = 0; l < count; l++) {
        vs_vehicle v = design_point(axles, l);
        vs_equilibrium_result eq;
        if (vs_model_init(&m[l], &v, road, 30 / 3.6, VS_TYRE_POINT, &err) != VS_OK ||
            vs_equilibrium(&m[l], VS_EQ_EQUAL_SPRINGS_RESET, &eq, &err) != VS_OK) {
            fprintf(stderr, "%s\n", err.message);
            return -1;
        }
        mp[l] = &m[l];
        for (int j = 0; j < m[l].n_dof; j++)
            y1[j] = y[j][l] = eq.q[j];
    }
    vs_lanes lanes;
    if (n)
        vs_lanes_init(&lanes, mp, n);
    double best = 1e30;
    int bad[VS_LANES];
    for (int rep = 0; rep < 5; rep++) {
        double t0 = cpu_now();
        for (int k = 0; k < STEPS; k++) {
            if (n)
                vs_lanes_rk4_step(&lanes, k * 1e-3, 1e-3, y, NULL, bad);
            else
                vs_model_rk4_step(&m[0], k * 1e-3, 1e-3, y1);
        }
        double el = cpu_now() - t0;
        if (el < best)
            best = el;
    }
    return 1e9 * best / STEPS / count;
}

/* `size` (<= 16) jobs of 10 s on 2-axle design points 0..size-1. */
static void make_jobs(const vs_route *road, int size, vs_vehicle *v, vs_sim_job *jobs)
{
    for (int k = 0; k < size; k++) {
        v[k] = design_point(2, k);
        jobs[k].vehicle = &v[k];
        jobs[k].route = road;
        vs_sim_options_default(&jobs[k].options);
        jobs[k].options.t_end = 10;
    }
}

/* Simulations per CPU second: `size` jobs of 10 s through vs_simulate_many
 * on one worker (batched), or vs_simulate one after another; the best of
 * `reps` times. */
static double sims_per_second(const vs_route *road, int size, int batched, int reps)
{
    vs_vehicle v[16];
    vs_sim_job jobs[16];
    vs_sim_result res[16];
    make_jobs(road, size, v, jobs);
    vs_pool *pool = vs_pool_new(1);
    double best = 1e30;
    vs_error err;
    for (int rep = 0; rep < reps; rep++) {
        double t0 = cpu_now();
        if (batched) {
            vs_simulate_many(jobs, size, pool, res, &err);
        } else {
            for (int k = 0; k < size; k++)
                res[k].status = vs_simulate(jobs[k].vehicle, road, &jobs[k].options, &res[k].run,
                                            &res[k].err);
        }
        double el = cpu_now() - t0;
        vs_sim_results_free(res, size);
        if (el < best)
            best = el;
    }
    vs_pool_free(pool);
    return size / best;
}

int main(int argc, char **argv)
{
    vs_route *road = bench_road();
    if (!road)
        return 1;
    if (argc >= 2 && strcmp(argv[1], "sims") == 0) {
        int size = argc > 2 ? atoi(argv[2]) : 8, times = argc > 3 ? atoi(argv[3]) : 50;
        if (size >= 1 && size <= 16 && times >= 1)
            printf("%d x %d simulations: best %.1f per core-second\n", times, size,
                   sims_per_second(road, size, 1, times));
        vs_route_free(road);
        return size >= 1 && size <= 16 && times >= 1 ? 0 : 2;
    }
    if (argc >= 2 && strcmp(argv[1], "line") == 0) {
        double one = sims_per_second(road, 4, 0, 3);
        printf("step ns: scalar %.1f, 4 lanes %.1f, 8 lanes %.1f; sims/core-s: one %.1f, "
               "batch 4 %.1f, batch 8 %.1f\n",
               step_ns(road, 2, 0), step_ns(road, 2, 4), step_ns(road, 2, 8), one,
               sims_per_second(road, 4, 1, 3), sims_per_second(road, 8, 1, 3));
        vs_route_free(road);
        return 0;
    }
    printf("lock-step lanes with %s; CPU ns per simulation-step (RK4, 4 evaluations)\n",
           vs_lanes_isa());
    printf("%-6s %10s %12s %12s %10s %10s\n", "axles", "scalar", "4 lanes", "8 lanes",
           "x (4)", "x (8)");
    for (int axles = 2; axles <= 4; axles++) {
        double s = step_ns(road, axles, 0), l4 = step_ns(road, axles, 4),
               l8 = step_ns(road, axles, 8);
        printf("%-6d %10.1f %12.1f %12.1f %10.2f %10.2f\n", axles, s, l4, l8, s / l4, s / l8);
    }
    printf("\nper instruction set (2 axles): CPU ns per simulation-step\n");
    const char *isas[] = {"avx512", "avx2", "default"};
    for (int k = 0; k < 3; k++)
        if (vs_lanes_use_isa(isas[k]))
            printf("%-8s 4 lanes %6.1f   8 lanes %6.1f\n", isas[k], step_ns(road, 2, 4),
                   step_ns(road, 2, 8));
    for (int k = 0; k < 3 && !vs_lanes_use_isa(isas[k]); k++)
        ; /* back to the best the processor has */
    printf("\nsimulations (2 axles, 10 s) per core-second, vs_simulate_many on 1 worker "
           "against vs_simulate one at a time\n");
    printf("%-6s %12s %12s %8s\n", "batch", "one-by-one", "batched", "x");
    const int sizes[] = {1, 3, 4, 8, 16};
    for (int i = 0; i < 5; i++) {
        double one = sims_per_second(road, sizes[i], 0, 3),
               many = sims_per_second(road, sizes[i], 1, 3);
        printf("%-6d %12.1f %12.1f %8.2f\n", sizes[i], one, many, many / one);
    }
    vs_route_free(road);
    return 0;
}
