/* bench_tyre.c — cost of the sector tyre model (docs/theory/sector-tyre.md) against the
 * point follower: ns per RK4 step of a whole simulation (four model
 * evaluations a step, two axles) for a 2-axle test vehicle at 30 km/h,
 * dt = 1 ms, on level road, over the 200 mm half-round bump and on an ISO 8608
 * class D road; and ns per single contact evaluation. Prints figures; never
 * fails on time. (The thesis saw the sector model take about 2x the time.) */
#include <stdio.h>
#include <time.h>

#include "road_gen.h"
#include "run.h"
#include "tyre.h"
#include "../tests/c/vehicles.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* best-of-3 ns per RK4 step of a run of t_end seconds */
static double ns_per_step(const vs_vehicle *v, const vs_route *road, vs_tyre_model tyre,
                          double t_end)
{
    vs_sim_options o;
    vs_sim_options_default(&o);
    o.speed = 30 / 3.6;
    o.t_end = t_end;
    o.tyre = tyre;
    double best = 1e30;
    for (int rep = 0; rep < 3; rep++) {
        vs_run *run = NULL;
        vs_error err;
        double t0 = now();
        vs_status s = vs_simulate(v, road, &o, &run, &err);
        double el = now() - t0;
        if (s != VS_OK) {
            fprintf(stderr, "bench_tyre: %s\n", err.message);
            vs_run_free(run);
            return -1;
        }
        el /= (double)run->steps;
        vs_run_free(run);
        if (el < best)
            best = el;
    }
    return 1e9 * best;
}

/* ns per contact evaluation with the centre swept over [x0, x1] at height y */
static double ns_per_contact(const vs_route *road, int sector, double x0, double x1, double y)
{
    const int n = 200000;
    volatile double sink = 0;
    double best = 1e30;
    for (int rep = 0; rep < 3; rep++) {
        vs_route_cursor cur = {0};
        vs_tyre_contact c;
        double t0 = now();
        for (int i = 0; i < n; i++) {
            double x = x0 + (x1 - x0) * i / (n - 1);
            if (sector)
                vs_tyre_sector(road, &cur, 0.5, VS_TYRE_SPOKES, x, y, 8.3, 0, &c);
            else
                vs_tyre_point(road, &cur, 0.5, x, y, 8.3, 0, &c);
            sink += c.deflection;
        }
        double el = (now() - t0) / n;
        if (el < best)
            best = el;
    }
    (void)sink;
    return 1e9 * best;
}

int main(void)
{
    vs_error err;
    vs_profile p;
    vs_route *level = NULL, *bump = NULL, *iso = NULL;
    if (vs_road_level(400, 0.05, &p, &err) != VS_OK ||
        vs_route_from_profile(&level, &p, VS_ROUTE_REFUSE, "level", &err) != VS_OK)
        goto fail;
    vs_profile_free(&p);
    if (vs_road_half_round(10, 0.2, 30, 0.001, &p, &err) != VS_OK ||
        vs_route_from_profile(&bump, &p, VS_ROUTE_REFUSE, "half-round", &err) != VS_OK)
        goto fail;
    vs_profile_free(&p);
    vs_iso8608 g = {.length = 400, .dx = 0.05, .n_min = 0.01, .n_max = 4, .fade = 5,
                    .lead_in = 10, .run_out = 20, .seed = 2200};
    if (vs_iso8608_class_gd("D", &g.gd_n0, &err) != VS_OK || vs_road_iso8608(&g, &p, &err) != VS_OK ||
        vs_route_from_profile(&iso, &p, VS_ROUTE_REFUSE, "ISO 8608 D", &err) != VS_OK)
        goto fail;
    vs_profile_free(&p);

    vs_vehicle v = test_vehicle(2, 2.5e5, 1.5e4, 1.2e6, 0.8, 0.1);
    v.cg_h = 1.1;
    struct {
        const char *name;
        const vs_route *road;
        double t_end;
    } cases[] = {{"level road", level, 40}, {"200 mm half-round", bump, 6}, {"ISO 8608 class D", iso, 40}};
    printf("2-axle test vehicle, 30 km/h, dt = 1 ms (best of 3; includes equilibrium and output)\n");
    printf("%-20s %16s %16s %8s\n", "road", "point ns/step", "sector ns/step", "ratio");
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        double a = ns_per_step(&v, cases[i].road, VS_TYRE_POINT, cases[i].t_end);
        double b = ns_per_step(&v, cases[i].road, VS_TYRE_SECTOR, cases[i].t_end);
        if (a < 0 || b < 0)
            return 1;
        printf("%-20s %16.1f %16.1f %8.2f\n", cases[i].name, a, b, b / a);
    }
    printf("\none contact evaluation, r = 0.5 m, 40 spokes, 40 mm deflection\n");
    printf("%-20s %16s %16s %8s\n", "road", "point ns", "sector ns", "ratio");
    struct {
        const char *name;
        const vs_route *road;
        double x0, x1;
    } contact[] = {{"level road", level, 5, 395}, {"200 mm half-round", bump, 9, 11.4},
                   {"ISO 8608 class D", iso, 15, 395}};
    for (size_t i = 0; i < sizeof contact / sizeof contact[0]; i++) {
        double a = ns_per_contact(contact[i].road, 0, contact[i].x0, contact[i].x1, 0.46);
        double b = ns_per_contact(contact[i].road, 1, contact[i].x0, contact[i].x1, 0.46);
        printf("%-20s %16.1f %16.1f %8.2f\n", contact[i].name, a, b, b / a);
    }
    vs_route_free(level);
    vs_route_free(bump);
    vs_route_free(iso);
    return 0;
fail:
    fprintf(stderr, "bench_tyre: %s\n", err.message);
    return 1;
}
