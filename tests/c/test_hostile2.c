/* test_hostile2.c — hostile inputs, second round (issue 13), C half: the core
 * refuses what is physically impossible or too big before it starts, and a
 * stop request ends long work (one run, a batch on the pool) at once.
 *
 * Rows: negative slopes in each of the five kinds of component and in each of
 * the six pieces; speeds; memory caps; the stop request before, during and
 * across a batch; the pool's thread limit. The Lua half is
 * tests/lua/test_hostile_limits.lua, the signals test tests/cli/test_hostile_signals.sh. */
#define _POSIX_C_SOURCE 200809L
#include "check.h"
#include "crg.h"
#include "interrupt.h"
#include "pool.h"
#include "run.h"
#include "vehicles.h"

#include <pthread.h>
#include <stdio.h>
#include <time.h>

static int rows = 0;

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ---- negative slopes: every component, every piece ---------------------------- */

static vs_charac *component(vs_vehicle *v, int axle, int kind)
{
    vs_axle *a = &v->axle[axle];
    switch (kind) {
    case 0: return &a->spring.ch;
    case 1: return &a->damper.ch;
    case 2: return &a->bumpstop.ch;
    case 3: return &a->tyre.stiffness;
    default: return &a->tyre.damping;
    }
}

static void test_negative_slopes(void)
{
    static const char *const names[] = {"spring", "damper", "bumpstop", "tyre.stiffness",
                                        "tyre.damping"};
    static const double values[] = {-1e-9, -1.0, -3e5};
    for (int kind = 0; kind < 5; kind++)
        for (int piece = 0; piece < 6; piece++) {
            vs_vehicle v = test_vehicle(3, 2e5, 1e4, 1e6, 0.8, 0.0);
            int axle = (kind + piece) % 3;
            vs_charac *ch = component(&v, axle, kind);
            if (vs_charac_is_zero(ch))
                vs_charac_linear(ch, 1e4, 0.3, NULL);
            double value = values[(kind + piece) % 3];
            ch->c[piece] = value;
            vs_error e = {0};
            vs_status s = vs_vehicle_validate(&v, &e);
            CHECK(s == VS_ERR_INPUT);
            char want[96];
            snprintf(want, sizeof want, "axle%d.%s.c%d = %g is negative", axle + 1, names[kind],
                     piece + 1, value);
            CHECK_CONTAINS(e.message, want);
            CHECK_CONTAINS(e.message, kind == 1 || kind == 4 ? "feeds energy" : "no stable");
            rows++;
        }
    /* zero slopes are passive and allowed (an absent damper is all zeros) */
    vs_vehicle v = test_vehicle(2, 2e5, 0.0, 1e6, 0.8, 0.0);
    v.axle[0].spring.ch.c[0] = 0;
    vs_error e = {0};
    CHECK(vs_vehicle_validate(&v, &e) == VS_OK);
    /* vs_vehicle_set (the optimiser's and v:set's path) refuses it too */
    vs_vehicle w = test_vehicle(2, 2e5, 1e4, 1e6, 0.8, 0.0);
    vs_param p;
    CHECK(vs_vehicle_param_find(&w, "axle2.damper.c3", &p, &e) == VS_OK);
    CHECK(vs_vehicle_param_set(&w, &p, -1e4, &e) == VS_ERR_INPUT);
    CHECK_CONTAINS(e.message, "axle2.damper.c3 = -10000 is negative");
    CHECK(w.axle[1].damper.ch.c[2] > 0); /* unchanged */
    rows += 2;
}

/* ---- speeds and sizes --------------------------------------------------------------- */

static vs_status sim(const vs_vehicle *v, const vs_route *road, vs_sim_options *o, vs_error *e)
{
    vs_run *run = NULL;
    vs_status s = vs_simulate(v, road, o, &run, e);
    vs_run_free(run);
    return s;
}

static void test_speed_and_memory(void)
{
    vs_vehicle v = test_vehicle(2, 2e5, 1e4, 1e6, 0.8, 0.0);
    const double x[] = {0, 50, 100}, y[] = {0, 0.01, 0};
    vs_route *road = NULL;
    vs_error e = {0};
    CHECK(vs_route_new(x, y, 3, VS_ROUTE_REFUSE, "road", &road, &e) == VS_OK);
    vs_sim_options o;
    const double speeds[] = {0.0, -1e-12, -8.3, -1e300};
    for (int i = 0; i < 4; i++) {
        vs_sim_options_default(&o);
        o.t_end = 0.1;
        o.speed = speeds[i];
        CHECK(sim(&v, road, &o, &e) == VS_ERR_INPUT);
        CHECK_CONTAINS(e.message, "must be > 0: the vehicle drives forward");
        rows++;
    }
    /* no road: speed 0 is a free-vibration run, a negative speed still refused */
    vs_sim_options_default(&o);
    o.speed = 0;
    o.t_end = 0.1;
    CHECK(sim(&v, NULL, &o, &e) == VS_OK);
    o.speed = -1;
    CHECK(sim(&v, NULL, &o, &e) == VS_ERR_INPUT);
    rows += 2;

    /* memory: the demand is stated before anything is allocated */
    struct { double t_end, output_dt, cap; vs_status want; const char *frag; } cases[] = {
        {1e5, 0.01, 0, VS_ERR_INPUT, "over the cap of 1024 MB"},
        {1e6, 0.1, 0, VS_ERR_INPUT, "10000001 output instants × 33 channels need 2518 MB"},
        {100, 0.01, 0.05, VS_ERR_INPUT, "over the cap of 0 MB"},
        {100, 0.01, -1, VS_ERR_INPUT, "max_memory_mb = -1"},
        {10, 0.01, 1, VS_OK, NULL},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        vs_sim_options_default(&o);
        o.speed = 0;
        o.t_end = cases[i].t_end;
        o.output_dt = cases[i].output_dt;
        o.max_memory_mb = cases[i].cap;
        double t0 = now();
        vs_status s = sim(&v, NULL, &o, &e);
        CHECK(s == cases[i].want);
        if (cases[i].frag)
            CHECK_CONTAINS(e.message, cases[i].frag);
        if (s != VS_OK)
            CHECK(now() - t0 < 0.5); /* refused up front, not after a run */
        rows++;
    }
    vs_route_free(road);
}

/* ---- the stop request ---------------------------------------------------------------- */

typedef struct {
    vs_vehicle v;
    vs_status status[6];
    double t_stopped[6];
} batch;

static void long_job(void *ctx, int i)
{
    batch *b = ctx;
    vs_sim_options o;
    vs_sim_options_default(&o);
    o.speed = 0;
    o.t_end = 2e4; /* minutes of work each, were it not stopped */
    o.output_dt = 1;
    vs_error e;
    vs_run *run = NULL;
    b->status[i] = vs_simulate(&b->v, NULL, &o, &run, &e);
    CHECK(run == NULL);
    vs_run_free(run);
}

static void *request_later(void *arg)
{
    (void)arg;
    struct timespec ts = {0, 200 * 1000 * 1000};
    nanosleep(&ts, NULL);
    vs_interrupt_request();
    return NULL;
}

static void test_interrupt(void)
{
    vs_vehicle v = test_vehicle(2, 2e5, 1e4, 1e6, 0.8, 0.0);
    vs_sim_options o;
    vs_sim_options_default(&o);
    o.speed = 0;
    o.t_end = 1;
    vs_error e = {0};
    /* pending before the start: nothing runs */
    vs_interrupt_request();
    CHECK(vs_interrupt_pending());
    CHECK(sim(&v, NULL, &o, &e) == VS_ERR_INTERRUPTED);
    CHECK_CONTAINS(e.message, "simulation not started: interrupted");
    CHECK(vs_interrupt_pending()); /* the core reports, the caller clears */
    vs_interrupt_clear();
    CHECK(sim(&v, NULL, &o, &e) == VS_OK);
    CHECK(strcmp(vs_status_name(VS_ERR_INTERRUPTED), "interrupted") == 0);
    rows += 2;

    /* during a batch of 6 on 3 workers: a watcher thread asks after 0.2 s;
     * every job, running or not yet started, stops within 1024 steps (of 2e7)
     * instead of running for minutes */
    vs_pool *pool = vs_pool_new(3);
    CHECK(pool != NULL);
    if (!pool)
        return;
    batch b = {.v = v};
    pthread_t watcher;
    double t0 = now();
    CHECK(pthread_create(&watcher, NULL, request_later, NULL) == 0);
    vs_pool_run(pool, 6, long_job, &b);
    double took = now() - t0;
    pthread_join(watcher, NULL);
    for (int i = 0; i < 6; i++)
        CHECK(b.status[i] == VS_ERR_INTERRUPTED);
    CHECK(took < 2.0);
    printf("  a batch of 6 runs of 2e4 s on 3 workers stopped %.3f s after the start "
           "(request at 0.2 s)\n", took);
    vs_interrupt_clear();
    vs_pool_free(pool);
    rows += 6;

    /* the pool's limit: more threads than VS_POOL_MAX_WORKERS is refused */
    CHECK(vs_pool_new(VS_POOL_MAX_WORKERS + 1) == NULL);
    CHECK(vs_pool_new(2000000000) == NULL);
    rows += 2;
}

/* ---- truncated text OpenCRG files -------------------------------------------------- */

#define HEAD "$ROAD_CRG\nREFERENCE_LINE_INCREMENT = 1.0\nLONG_SECTION_V_INCREMENT = 1.0\n"
#define LRFI "$KD_DEFINITION\n#:LRFI\nD:long section 1,m\nD:long section 2,m\n$$$$\n"
#define KRFI "$KD_DEFINITION\n#:KRFI\nD:long section 1,m\nD:long section 2,m\n$$$$\n"
#define ROW " 1.0000000 2.0000000\n"

static void test_crg_truncated(void)
{
    static const struct { const char *name, *text, *f1; } bad[] = {
        /* cut inside the last field: "2.00" would have been read as 2.00 */
        {"cut_field.crg", HEAD LRFI ROW ROW ROW " 1.0000000 2.00", "last field has only 5 characters"},
        {"cut_field_nl.crg", HEAD LRFI ROW ROW ROW " 1.0000000   2\n", "last field has only 4 characters (field 2 of 2)"},
        {"cut_first_field.crg", HEAD LRFI ROW ROW ROW "   1.0", "last field has only 6"},
        /* cut at a field boundary with no end_u: the count cannot be checked */
        {"cut_row.crg", HEAD LRFI ROW ROW ROW " 1.0000000", "ends in the middle of a line"},
        {"cut_kernel.crg", HEAD KRFI " 1.0000000 2.0000000 1.0000000 2.0000000 1.0000000 2.0000000 "
                           "1.0000000 2.0000000\n 1.0000000 2.0000000", "ends in the middle of a line"},
        /* a short record in the middle of kernel data shifts every value after it */
        {"short_record.crg", HEAD KRFI " 1.0000000 2.0000000\n 1.0000000 2.0000000 1.0000000 "
                             "2.0000000\n", "only the last record may be short"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        vs_crg *g = NULL;
        vs_error e = {0};
        vs_status st = vs_crg_parse(bad[i].text, strlen(bad[i].text), bad[i].name, &g, &e);
        CHECK(st == VS_ERR_FORMAT);
        CHECK_CONTAINS(e.message, bad[i].name);
        CHECK_CONTAINS(e.message, "line ");
        CHECK_CONTAINS(e.message, bad[i].f1);
        if (st == VS_OK)
            vs_crg_free(g);
        rows++;
    }
    /* complete files still load: with and without a final newline when end_u
     * counts the rows, placeholders left-aligned, a short last kernel record */
    static const char *const good[] = {
        HEAD LRFI ROW ROW ROW,
        HEAD "REFERENCE_LINE_END_U = 2.0\n" LRFI ROW ROW " 1.0000000 2.0000000",
        HEAD LRFI ROW ROW " 1.0000000 *\n",
        HEAD KRFI " 1.0000000 2.0000000 1.0000000 2.0000000 1.0000000 2.0000000 1.0000000 "
                  "2.0000000\n 1.0000000 2.0000000\n",
    };
    for (size_t i = 0; i < sizeof good / sizeof good[0]; i++) {
        vs_crg *g = NULL;
        vs_error e = {0};
        vs_status st = vs_crg_parse(good[i], strlen(good[i]), "good.crg", &g, &e);
        CHECK(st == VS_OK);
        if (st != VS_OK)
            fprintf(stderr, "  good CRG %zu: %s\n", i + 1, e.message);
        vs_crg_free(g);
        rows++;
    }
}

/* ---- repeated x and wild splines ----------------------------------------------------- */

static void test_duplicates(void)
{
    vs_error e = {0};
    vs_route *r = NULL;
    /* text files name both lines, whatever the comments and blank lines between */
    static const struct { const char *text, *f1, *f2; } files[] = {
        {"0 0\n1 0\n2 0.05\n2 0\n3 0\n", "x = 2 appears more than once with different heights",
         "y = 0.05 (line 3) and y = 0 (line 4)"},
        {"# kerb\n0 0\n\n1 0\n# the step\n1 0.05\n2 0.05\n", "x = 1 appears",
         "y = 0 (line 4) and y = 0.05 (line 6)"},
        {"3 0\n1 0.01\n2 0\n1 0.02\n", "x = 1 appears", "(line 2) and y = 0.02 (line 4)"},
        {"0,0\n5,1e-5\n5,0\n10,0\n", "x = 5 appears", "y = 1e-05 (line 2) and y = 0 (line 3)"},
    };
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
        vs_profile p;
        CHECK(vs_profile_parse_text(files[i].text, strlen(files[i].text), "dup.txt", &p, &e) == VS_OK);
        CHECK(vs_route_from_profile(&p, VS_ROUTE_REFUSE, "dup.txt", &r, &e) == VS_ERR_INPUT);
        CHECK_CONTAINS(e.message, "dup.txt: ");
        CHECK_CONTAINS(e.message, files[i].f1);
        CHECK_CONTAINS(e.message, files[i].f2);
        vs_profile_free(&p);
        rows++;
    }
    /* arrays name the points; an equal repeat is merged */
    const double x[] = {0, 1, 1, 2, 3}, y_same[] = {0, 0.1, 0.1, 0, 0}, y_diff[] = {0, 0.1, 0.2, 0, 0};
    CHECK(vs_route_new(x, y_diff, 5, VS_ROUTE_REFUSE, "road", &r, &e) == VS_ERR_INPUT);
    CHECK_CONTAINS(e.message, "y = 0.1 (point 2) and y = 0.2 (point 3)");
    CHECK(vs_route_new(x, y_same, 5, VS_ROUTE_REFUSE, "road", &r, &e) == VS_OK);
    if (r) {
        CHECK(r->n == 4 && r->merged == 1 && r->nudged == 0);
        vs_route_free(r);
    }
    rows += 2;

    /* a nudged repeat with another height: built on request, flagged wild with
     * the numbers; the spline leaves the data by orders of magnitude */
    const double xs[] = {0, 1, 2, 3, 3, 4, 5, 6};
    struct { double step; double at_least; } steps[] = {{1e-5, 1e-3}, {0.05, 10.0}};
    for (int k = 0; k < 2; k++) {
        double ys[8] = {0, 0, 0, 0, steps[k].step, steps[k].step, steps[k].step, steps[k].step};
        CHECK(vs_route_new(xs, ys, 8, VS_ROUTE_REFUSE, "kerb", &r, &e) == VS_ERR_INPUT);
        CHECK(vs_route_new(xs, ys, 8, VS_ROUTE_NUDGE, "kerb", &r, &e) == VS_OK);
        if (!r)
            continue;
        CHECK(r->nudged == 1 && vs_route_wild(r));
        CHECK(r->overshoot > steps[k].at_least); /* a 0.01 mm step swings > 1 mm, 5 cm > 10 m */
        printf("  a %g m step nudged 1 µm apart: the spline leaves the data by %.3g m at x = %.6g\n",
               steps[k].step, r->overshoot, r->overshoot_x);
        vs_route_free(r);
        rows += 2;
    }

    /* the overshoot found is the spline's true extreme: compare with a dense
     * sampling of the route through vs_route_eval (an independent evaluation) */
    const double bx[] = {0, 1, 1.5, 2, 10}, by[] = {0, 0, 0.05, 0, 0};
    CHECK(vs_route_new(bx, by, 5, VS_ROUTE_NUDGE, "bump", &r, &e) == VS_OK);
    if (r) {
        double lowest = 0, at = 0;
        for (int i = 0; i <= 100000; i++) {
            double xq = 10.0 * i / 100000, h, sl;
            vs_route_eval(r, NULL, xq, &h, &sl);
            if (h < lowest) {
                lowest = h;
                at = xq;
            }
        }
        CHECK_NEAR(r->overshoot, -lowest, 1e-8);
        CHECK_NEAR(r->overshoot_x, at, 1e-3);
        vs_route_free(r);
    }
    CHECK(vs_route_new(bx, by, 5, VS_ROUTE_REFUSE, "bump", &r, &e) == VS_ERR_INPUT);
    CHECK_CONTAINS(e.message, "bump: the spline through the points swings to y = -0.2286 m");
    rows += 2;
    /* well-spaced data passes: a sine road, a ramp */
    double sx[200], sy[200];
    for (int i = 0; i < 200; i++) {
        sx[i] = 0.1 * i;
        sy[i] = 0.02 * sin(0.7 * i);
    }
    CHECK(vs_route_new(sx, sy, 200, VS_ROUTE_REFUSE, "sine", &r, &e) == VS_OK);
    if (r)
        CHECK(r->overshoot < 0.01 * 0.04);
    vs_route_free(r);
    rows++;
}

int main(void)
{
    test_duplicates();
    test_crg_truncated();
    test_negative_slopes();
    test_speed_and_memory();
    test_interrupt();
    printf("hostile-input table, second round (C): %d rows\n", rows);
    return check_summary("test_hostile2");
}
