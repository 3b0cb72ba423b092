/* test_tyre_map.c — the sector tyre's contact map against the exact
 * evaluation, and the sector tyre's smoothness in whole simulations:
 *  - level road: the map is the point follower to rounding (deflection,
 *    rate, φ = 0), beside and far from an obstacle;
 *  - rig sweeps over the 200 mm half-round, the 8 in OpenCRG bump and a
 *    50 mm step at three centre heights, the centre moving at 5.5 m/s and
 *    sinking at 0.3 m/s: the map's vertical force within 0.5 % of the peak
 *    of the exact one for a tyre of 1.2 MN/m and 3.6 kN·s/m, φ within 0.5°
 *    where the force is above 5 % of its peak; the deflection rate on its
 *    own within 10 % of its peak (the map rounds, over one 5 mm cell, the
 *    square-root rise and fall of the rate as the tyre meets and leaves an
 *    obstacle);
 *  - whole simulations (2-axle vehicle, 20 km/h, tyre damping 2 × 1 800
 *    N·s/m, output every 1 ms step): over each obstacle no wheel-force
 *    change larger than 1 % of the peak per millimetre of travel beyond what
 *    the point follower shows on a smooth (long-wave) road, for the map and
 *    the exact evaluation alike, while the tyre stays on the ground (a wheel
 *    that lands after the bump meets the ground's damping force at once,
 *    the same with either tyre model); and the map's run within 0.5 % of the
 *    peak of the exact run away from those landings;
 *  - several threads sharing one route's map get the serial results; a
 *    stretch built ahead of time gives what lazy building gives.
 * Independent references: the point follower's closed form, and the exact
 * evaluation (tested on its own in test_tyre.c). */
#include "check.h"
#include "crg.h"
#include "pool.h"
#include "road_gen.h"
#include "test_roads.h"
#include "run.h"
#include "tyre_map.h"
#include "vehicles.h"

#include <stdlib.h>

#ifndef VS_SHARED_DIR
#define VS_SHARED_DIR "."
#endif
#define PI 3.14159265358979323846


static vs_route *crg_bump(void)
{
    vs_crg *crg;
    vs_error err;
    vs_profile p;
    if (vs_crg_load(VS_SHARED_DIR "/data/roads/halfround_8in.crg", &crg, &err) != VS_OK) {
        fprintf(stderr, "%s\n", err.message);
        return NULL;
    }
    vs_status s = vs_crg_section(crg, 0, &p, &err);
    vs_crg_free(crg);
    return route_of(s, &p);
}

static void test_level_identity(void)
{
    const double r = 0.5;
    vs_profile p;
    vs_route *road = route_of(vs_road_half_round(20, 0.2, 5, 0.001, &p, NULL), &p);
    vs_tyre_map *map = vs_tyre_map_new(road, r, 40, VS_TYRE_MAP_DX, VS_TYRE_MAP_DS, NULL);
    CHECK(map != NULL);
    if (!map)
        return;
    double worst_d = 0, worst_rate = 0, worst_phi = 0;
    int airborne_ok = 1;
    vs_route_cursor c1 = {0}, c2 = {0};
    for (double x = 1.0; x < 19.4; x += 0.0137)
        for (double d = -0.01; d < 0.19; d += 0.0071) {
            vs_tyre_contact a, b;
            vs_tyre_point(road, &c1, r, x, r - d, 7.0, -0.4, &a);
            vs_tyre_map_contact(map, &c2, x, r - d, 7.0, -0.4, &b);
            if (a.airborne || b.airborne) {
                airborne_ok &= a.airborne == b.airborne;
                continue;
            }
            worst_d = fmax(worst_d, fabs(a.deflection - b.deflection));
            worst_rate = fmax(worst_rate, fabs(a.rate - b.rate));
            worst_phi = fmax(worst_phi, fabs(b.phi));
        }
    printf("level road through the map: deflection %.2g m, rate %.2g m/s, phi %.2g rad from "
           "the point follower\n", worst_d, worst_rate, worst_phi);
    CHECK(airborne_ok);
    CHECK_NEAR(worst_d, 0, 1e-12);
    CHECK_NEAR(worst_rate, 0, 1e-11);
    CHECK_NEAR(worst_phi, 0, 1e-9);
    vs_tyre_map_free(map);
    vs_route_free(road);
}

/* Rig sweeps at three centre heights over [x0, x1] (ground at 0 there):
 * the map against the exact evaluation. */
static void check_map(const vs_route *road, double x0, double x1, const char *name)
{
    const double r = 0.5, depths[3] = {0.02, 0.04, 0.07}, vx = 5.5, vy = -0.3;
    vs_tyre_map *map = vs_tyre_map_new(road, r, 40, VS_TYRE_MAP_DX, VS_TYRE_MAP_DS, NULL);
    CHECK(map != NULL);
    if (!map)
        return;
    for (int k = 0; k < 3; k++) {
        const int n = (int)((x1 - x0) / 0.0007);
        double *fe = malloc((size_t)n * sizeof *fe), *fm = malloc((size_t)n * sizeof *fm);
        double *pe = malloc((size_t)n * sizeof *pe), *pm = malloc((size_t)n * sizeof *pm);
        double *re = malloc((size_t)n * sizeof *re), *rm = malloc((size_t)n * sizeof *rm);
        const double k_t = 1.2e6, c_t = 3600; /* the simulations' tyres, two per axle */
        double peak = 0, peak_rate = 0, worst_fd = 0;
        vs_route_cursor c1 = {0}, c2 = {0};
        for (int i = 0; i < n; i++) {
            double x = x0 + i * 0.0007, wy = r - depths[k];
            vs_tyre_contact a, b;
            vs_tyre_sector(road, &c1, r, 40, x, wy, vx, vy, &a);
            vs_tyre_map_contact(map, &c2, x, wy, vx, vy, &b);
            fe[i] = -a.deflection * a.cos_phi;
            fm[i] = -b.deflection * b.cos_phi;
            pe[i] = a.phi;
            pm[i] = b.phi;
            re[i] = a.rate;
            rm[i] = b.rate;
            double fda = (k_t * a.deflection + c_t * a.rate) * a.cos_phi;
            double fdb = (k_t * b.deflection + c_t * b.rate) * b.cos_phi;
            worst_fd = fmax(worst_fd, fabs(fda - fdb));
            peak = fmax(peak, fe[i]);
            peak_rate = fmax(peak_rate, fabs(re[i]));
        }
        double worst_f = 0, worst_phi = 0, worst_rate = 0;
        for (int i = 0; i < n; i++) {
            worst_f = fmax(worst_f, fabs(fm[i] - fe[i]));
            worst_rate = fmax(worst_rate, fabs(rm[i] - re[i]));
            if (fe[i] > 0.05 * peak)
                worst_phi = fmax(worst_phi, fabs(pm[i] - pe[i]));
        }
        printf("map vs exact, %s, centre %.0f mm low: force %.3f %% of the peak (%.3f %% with "
               "damping), phi %.3f deg, rate %.2f %% of the peak rate\n", name, 1e3 * depths[k],
               100 * worst_f / peak, 100 * worst_fd / (k_t * peak), worst_phi * 180 / PI,
               100 * worst_rate / peak_rate);
        CHECK(worst_f <= 0.005 * peak);
        CHECK(worst_fd <= 0.005 * k_t * peak);
        CHECK(worst_phi <= 0.5 * PI / 180);
        CHECK(worst_rate <= 0.10 * peak_rate);
        free(fe), free(fm), free(pe), free(pm), free(re), free(rm);
    }
    vs_tyre_map_stats st;
    vs_tyre_map_stats_get(map, &st);
    printf("  map: %zu blocks, %zu envelope columns, %.0f kB, built in %.2f s\n", st.blocks,
           st.columns, st.bytes / 1024.0, st.build_seconds);
    vs_tyre_map_free(map);
}

/* A 2-axle vehicle with two tyres per axle, each 0.6 MN/m and 1 800 N·s/m. */
static vs_vehicle damped_vehicle(void)
{
    vs_vehicle v = test_vehicle(2, 2.5e5, 1.5e4, 0.6e6, 0.8, 0.1);
    v.cg_h = 1.1;
    for (int i = 0; i < 2; i++) {
        v.axle[i].tyre.count = 2;
        v.axle[i].tyre.initial = -0.035;
        vs_charac_linear(&v.axle[i].tyre.damping, 1800, 3.0, NULL);
    }
    return v;
}

typedef struct {
    double per_mm;  /* largest force change per mm of travel on the ground, % of the peak */
    double landing; /* the same at a landing (the step from airborne)          */
    double peak;    /* N */
    vs_run *run;
} smoothness;

static smoothness simulate(const vs_route *road, vs_tyre_model tyre, double t_end)
{
    vs_vehicle v = damped_vehicle();
    vs_sim_options o;
    vs_sim_options_default(&o);
    o.speed = 20 / 3.6;
    o.t_end = t_end;
    o.output_dt = o.dt;
    o.tyre = tyre;
    smoothness out = {0, 0, 0, NULL};
    vs_error err;
    if (vs_simulate(&v, road, &o, &out.run, &err) != VS_OK) {
        fprintf(stderr, "%s\n", err.message);
        CHECK(0);
        return out;
    }
    const double mm = 1e3 * o.speed * o.output_dt; /* travel per output step */
    for (int w = 1; w <= 2; w++) {
        char name[32];
        snprintf(name, sizeof name, "wheel%d.force", w);
        const double *f = vs_run_channel(out.run, vs_run_channel_index(out.run, name));
        double peak = 0, step = 0, landing = 0;
        for (size_t k = 0; k < out.run->n_out; k++)
            peak = fmax(peak, fabs(f[k]));
        for (size_t k = 1; k < out.run->n_out; k++) {
            double change = fabs(f[k] - f[k - 1]) / mm;
            if (f[k - 1] == 0 || f[k] == 0)
                landing = fmax(landing, change);
            else
                step = fmax(step, change);
        }
        out.peak = fmax(out.peak, peak);
        out.per_mm = fmax(out.per_mm, 100 * step / peak);
        out.landing = fmax(out.landing, 100 * landing / peak);
    }
    return out;
}

/* largest difference of the wheel forces of two runs, % of the peak, away
 * from landings (5 ms either side of a sample where either is airborne) */
static double run_difference(const smoothness *a, const smoothness *b)
{
    double worst = 0;
    for (int w = 1; w <= 2; w++) {
        char name[32];
        snprintf(name, sizeof name, "wheel%d.force", w);
        const double *fa = vs_run_channel(a->run, vs_run_channel_index(a->run, name));
        const double *fb = vs_run_channel(b->run, vs_run_channel_index(b->run, name));
        size_t n = a->run->n_out < b->run->n_out ? a->run->n_out : b->run->n_out;
        for (size_t k = 5; k + 5 < n; k++) {
            int near_landing = 0;
            for (size_t q = k - 5; q <= k + 5; q++)
                near_landing |= fa[q] == 0 || fb[q] == 0;
            if (!near_landing)
                worst = fmax(worst, fabs(fa[k] - fb[k]));
        }
    }
    return 100 * worst / a->peak;
}

static void test_simulation_smoothness(void)
{
    vs_profile p;
    vs_route *smooth = route_of(vs_road_sine(5, 0.01, 20.0, 2, 5, &p, NULL), &p);
    smoothness base = simulate(smooth, VS_TYRE_POINT, 8);
    printf("point follower on a smooth road (20 m waves, 10 mm): largest force change "
           "%.3f %% of the peak per mm\n", base.per_mm);
    vs_run_free(base.run);
    vs_route_free(smooth);

    struct {
        const char *name;
        vs_route *road;
    } cases[3] = {{"200 mm half-round", route_of(vs_road_half_round(5, 0.2, 10, 0.001, &p, NULL), &p)},
                  {"8 in OpenCRG bump", crg_bump()},
                  {"50 mm step", route_of(vs_road_step(5, 0.05, 0.005, 10, &p, NULL), &p)}};
    for (int c = 0; c < 3; c++) {
        CHECK(cases[c].road != NULL);
        if (!cases[c].road)
            continue;
        double t_end = (vs_route_end(cases[c].road) - 3) / (20 / 3.6);
        smoothness pt = simulate(cases[c].road, VS_TYRE_POINT, t_end);
        smoothness sm = simulate(cases[c].road, VS_TYRE_SECTOR, t_end);
        smoothness ex = simulate(cases[c].road, VS_TYRE_SECTOR_EXACT, t_end);
        double diff = run_difference(&ex, &sm);
        printf("%s, 20 km/h, tyre damping on: largest force change per mm on the ground, %% of "
               "the peak: point %.2f, sector %.3f (map), %.3f (exact); at landings %.2f, %.2f, "
               "%.2f; map - exact %.3f %% of the peak\n", cases[c].name, pt.per_mm, sm.per_mm,
               ex.per_mm, pt.landing, sm.landing, ex.landing, diff);
        CHECK(sm.per_mm <= 1.0 + base.per_mm);
        CHECK(ex.per_mm <= 1.0 + base.per_mm);
        CHECK(diff <= 0.5);
        vs_run_free(pt.run);
        vs_run_free(sm.run);
        vs_run_free(ex.run);
        vs_route_free(cases[c].road);
    }
}

/* Several threads filling one route's shared map at once give exactly the
 * serial result. */
typedef struct {
    const vs_route *road;
    double f[8];
} thread_job;

static void job(void *ctx, int i)
{
    thread_job *j = ctx;
    vs_tyre_map *map = vs_tyre_map_get(j->road, 0.5, 40, NULL);
    vs_route_cursor cur = {0};
    double worst = 0;
    for (double x = 9.0 + 0.001 * i; x < 11.5; x += 0.0031) {
        vs_tyre_contact c;
        vs_tyre_map_contact(map, &cur, x, 0.46, 5, 0, &c);
        worst += c.deflection;
    }
    j->f[i] = worst;
}

static void test_threads(void)
{
    vs_profile p;
    vs_route *serial = route_of(vs_road_half_round(10, 0.2, 5, 0.001, &p, NULL), &p);
    vs_route *shared = route_of(vs_road_half_round(10, 0.2, 5, 0.001, &p, NULL), &p);
    thread_job a = {serial, {0}}, b = {shared, {0}};
    for (int i = 0; i < 8; i++)
        job(&a, i);
    vs_pool *pool = vs_pool_new(4);
    CHECK(pool != NULL);
    if (pool) {
        vs_pool_run(pool, 8, job, &b);
        vs_pool_free(pool);
    }
    int same = 1;
    for (int i = 0; i < 8; i++)
        same &= a.f[i] == b.f[i];
    CHECK(same);
    CHECK(vs_tyre_map_get(shared, 0.5, 40, NULL) == vs_tyre_map_get(shared, 0.5, 40, NULL));
    CHECK(vs_tyre_map_get(shared, 0.5, 40, NULL) != vs_tyre_map_get(shared, 0.6, 40, NULL));
    vs_route_free(serial);
    vs_route_free(shared);
}

/* Building a stretch ahead of time gives the same contact as building it
 * lazily, and builds nothing twice. */
static void test_prebuild(void)
{
    vs_profile p;
    vs_route *road = route_of(vs_road_half_round(10, 0.2, 5, 0.001, &p, NULL), &p);
    vs_tyre_map *lazy = vs_tyre_map_new(road, 0.5, 40, VS_TYRE_MAP_DX, VS_TYRE_MAP_DS, NULL);
    vs_tyre_map *pre = vs_tyre_map_new(road, 0.5, 40, VS_TYRE_MAP_DX, VS_TYRE_MAP_DS, NULL);
    CHECK(lazy && pre);
    if (!lazy || !pre)
        return;
    CHECK(vs_tyre_map_build(pre, 9.0, 11.5, 0.0, 0.3, NULL) == VS_OK); /* t beyond 0.4·r: clamped */
    vs_tyre_map_stats before, after;
    vs_tyre_map_stats_get(pre, &before);
    int same = 1;
    for (double x = 9.0; x < 11.5; x += 0.0029) {
        vs_tyre_contact a, b;
        vs_tyre_map_contact(lazy, NULL, x, 0.45, 5, -0.1, &a);
        vs_tyre_map_contact(pre, NULL, x, 0.45, 5, -0.1, &b);
        same &= a.deflection == b.deflection && a.rate == b.rate && a.phi == b.phi;
    }
    vs_tyre_map_stats_get(pre, &after);
    printf("prebuilt stretch: %zu blocks, %zu envelope columns\n", before.blocks, before.columns);
    CHECK(before.blocks > 0);
    CHECK(after.blocks == before.blocks); /* everything needed was there */
    CHECK(same);
    vs_tyre_map_free(lazy);
    vs_tyre_map_free(pre);
    vs_route_free(road);
}

int main(void)
{
    test_level_identity();
    test_prebuild();
    vs_profile p;
    vs_route *hr = route_of(vs_road_half_round(5, 0.2, 5, 0.001, &p, NULL), &p);
    check_map(hr, 4.2, 6.2, "200 mm half-round");
    vs_route_free(hr);
    vs_route *crg = crg_bump();
    CHECK(crg != NULL);
    if (crg)
        check_map(crg, 49.2, 51.2, "8 in OpenCRG bump");
    vs_route_free(crg);
    vs_route *step = route_of(vs_road_step(5, 0.05, 0.005, 5, &p, NULL), &p);
    check_map(step, 4.2, 5.8, "50 mm step");
    vs_route_free(step);
    test_simulation_smoothness();
    test_threads();
    return check_summary("test_tyre_map");
}
