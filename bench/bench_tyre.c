/* bench_tyre.c — cost of the sector tyre against the point follower: µs per
 * RK4 step of a whole simulation (four model evaluations a step) for 2- and
 * 3-axle test vehicles at 30 km/h, dt = 1 ms, on level road, over the 200 mm
 * half-round and an ISO 8608 class D road, with the
 * point follower, the sector model from its contact map and the exact
 * sector evaluation; the maps' build time and memory; ns per single contact
 * evaluation. Prints figures; never fails on time. (The thesis saw the
 * sector model take about 2x the point follower's time.) The Okapi 6x6 on the
 * shipped routes: bench/bench_tyre_okapi.lua. */
#include <math.h>
#include <stdio.h>
#include <time.h>

#include "road_gen.h"
#include "run.h"
#include "tyre.h"
#include "tyre_map.h"
#include "../tests/c/vehicles.h"


static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* one run: seconds per RK4 step, or -1 */
static double run_once(const vs_vehicle *v, const vs_route *road, vs_tyre_model tyre, double t_end)
{
    vs_sim_options o;
    vs_sim_options_default(&o);
    o.speed = 30 / 3.6;
    o.t_end = t_end;
    o.tyre = tyre;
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
    return el;
}

/* µs per RK4 step of point follower, sector (map, already built) and exact
 * sector, measured in turns (best of 3 each) so that the three see the same
 * load on a shared machine; the exact runs are shorter (t_exact). */
static int per_step(const vs_vehicle *v, const vs_route *road, double t_end, double t_exact,
                    double out[3])
{
    out[0] = out[1] = out[2] = 1e30;
    const vs_tyre_model models[3] = {VS_TYRE_POINT, VS_TYRE_SECTOR, VS_TYRE_SECTOR_EXACT};
    for (int rep = 0; rep < 3; rep++)
        for (int k = 0; k < 3; k++) {
            double el = run_once(v, road, models[k], k == 2 ? t_exact : t_end);
            if (el < 0)
                return -1;
            if (el < out[k])
                out[k] = el;
        }
    for (int k = 0; k < 3; k++)
        out[k] *= 1e6;
    return 0;
}

/* ns per contact evaluation with the centre swept over [x0, x1] at height y */
static double ns_per_contact(const vs_route *road, vs_tyre_map *map, int model, double x0,
                             double x1, double y)
{
    const int n = 20000;
    volatile double sink = 0;
    double best = 1e30;
    for (int rep = 0; rep < 3; rep++) {
        vs_route_cursor cur = {0};
        vs_tyre_contact c;
        double t0 = now();
        for (int i = 0; i < n; i++) {
            double x = x0 + (x1 - x0) * i / (n - 1);
            if (model == 2)
                vs_tyre_sector(road, &cur, 0.5, VS_TYRE_SPOKES, x, y, 8.3, 0, &c);
            else if (model == 1)
                vs_tyre_map_contact(map, &cur, x, y, 8.3, 0, &c);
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
        vs_route_from_profile(&p, VS_ROUTE_REFUSE, "level", &level, &err) != VS_OK)
        goto fail;
    vs_profile_free(&p);
    if (vs_road_half_round(10, 0.2, 30, 0.001, &p, &err) != VS_OK ||
        vs_route_from_profile(&p, VS_ROUTE_REFUSE, "half-round", &bump, &err) != VS_OK)
        goto fail;
    vs_profile_free(&p);
    vs_iso8608 g = {.length = 400, .dx = 0.05, .n_min = 0.01, .n_max = 4, .fade = 5,
                    .lead_in = 10, .run_out = 20, .seed = 2200};
    if (vs_iso8608_class_gd("D", &g.gd_n0, &err) != VS_OK || vs_road_iso8608(&g, &p, &err) != VS_OK ||
        vs_route_from_profile(&p, VS_ROUTE_REFUSE, "ISO 8608 D", &iso, &err) != VS_OK)
        goto fail;
    vs_profile_free(&p);

    struct {
        const char *name;
        const vs_route *road;
        double t_end, t_exact;
    } cases[] = {{"level road", level, 40, 4},
                 {"200 mm half-round", bump, 6, 6},
                 {"ISO 8608 class D", iso, 40, 4}};
    const int n_cases = (int)(sizeof cases / sizeof cases[0]);

    /* the maps: built by a first sector run of each road (2 axles), timed */
    printf("contact maps (r = 0.5 m, 40 spokes, grid %.0f mm x %.1f mm), built by the first "
           "sector run:\n", 1e3 * VS_TYRE_MAP_DX, 1e3 * VS_TYRE_MAP_DS);
    printf("%-20s %10s %10s %12s %10s %14s\n", "road", "blocks", "nodes", "build s", "kB",
           "kB per 100 m");
    for (int r = 0; r < 3; r++) {
        vs_vehicle v = test_vehicle(r == 2 ? 3 : 2, 2.5e5, 1.5e4, 1.2e6, 0.8, 0.1);
        v.cg_h = 1.1;
        for (int i = 0; i < n_cases; i++) {
            if (r < 2 && run_once(&v, cases[i].road, VS_TYRE_SECTOR, cases[i].t_end) < 0)
                return 1;
            if (r != 1)
                continue;
            vs_tyre_map_stats st;
            vs_tyre_map_stats_get(vs_tyre_map_get(cases[i].road, 0.5, VS_TYRE_SPOKES, NULL), &st);
            double travelled = fmin(30 / 3.6 * cases[i].t_end + 2.0,
                                    vs_route_end(cases[i].road) - vs_route_start(cases[i].road));
            printf("%-20s %10zu %10zu %12.3f %10.0f %14.0f\n", cases[i].name, st.blocks, st.nodes,
                   st.build_seconds, st.bytes / 1024.0, st.bytes / 1024.0 / (travelled / 100));
        }
    }

    printf("\nµs per RK4 step of a whole run (four model evaluations), 30 km/h, dt = 1 ms, test "
           "vehicles; best of 3,\nthe three models measured in turns (the machine is shared); "
           "map already built\n");
    printf("%-20s %6s %10s %12s %12s %10s %10s\n", "road", "axles", "point", "sector map",
           "sector exact", "map/point", "exact/pt");
    for (int axles = 2; axles <= 3; axles++) {
        vs_vehicle v = test_vehicle(axles, 2.5e5, 1.5e4, 1.2e6, 0.8, 0.1);
        v.cg_h = 1.1;
        for (int i = 0; i < n_cases; i++) {
            double us[3];
            if (per_step(&v, cases[i].road, cases[i].t_end, cases[i].t_exact, us) < 0) {
                printf("%-20s %6d (not measured: the run failed, see above)\n", cases[i].name, axles);
                continue;
            }
            printf("%-20s %6d %10.3f %12.3f %12.2f %10.2f %10.1f\n", cases[i].name, axles, us[0],
                   us[1], us[2], us[1] / us[0], us[2] / us[0]);
        }
    }

    printf("\none contact evaluation, r = 0.5 m, 40 spokes, 40 mm deflection\n");
    printf("%-20s %12s %12s %12s\n", "road", "point ns", "map ns", "exact ns");
    struct {
        const char *name;
        const vs_route *road;
        double x0, x1;
    } contact[] = {{"level road", level, 5, 395}, {"200 mm half-round", bump, 9, 11.4},
                   {"ISO 8608 class D", iso, 15, 395}};
    for (size_t i = 0; i < sizeof contact / sizeof contact[0]; i++) {
        vs_tyre_map *map = vs_tyre_map_get(contact[i].road, 0.5, VS_TYRE_SPOKES, NULL);
        ns_per_contact(contact[i].road, map, 1, contact[i].x0, contact[i].x1, 0.46); /* build */
        double a = ns_per_contact(contact[i].road, NULL, 0, contact[i].x0, contact[i].x1, 0.46);
        double b = ns_per_contact(contact[i].road, map, 1, contact[i].x0, contact[i].x1, 0.46);
        double c = ns_per_contact(contact[i].road, NULL, 2, contact[i].x0, contact[i].x1, 0.46);
        printf("%-20s %12.1f %12.1f %12.1f\n", contact[i].name, a, b, c);
    }
    vs_route_free(level);
    vs_route_free(bump);
    vs_route_free(iso);
    return 0;
fail:
    fprintf(stderr, "bench_tyre: %s\n", err.message);
    return 1;
}
