/* test_optim_answer.c — what every optimiser returns (optim_eval.c): the best
 * feasible point evaluated, or "no feasible point found" with the least
 * infeasible one; no point outside [max(lower, floor), upper] ever reaches
 * the callbacks, for every method on every Hock–Schittkowski problem, with
 * the relative and with the thesis's absolute ΔX = 0.05 step; and options
 * that are not finite numbers in range are refused by name and value. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "hs_problems.h"
#include "optim_eval.h"

/* ---- the box: no evaluation outside it ------------------------------------------ */

typedef struct box_user {
    const hs_problem *pb;
    double floor;
    long evals, outside;
    double worst; /* largest excess seen */
} box_user;

static void box_check(box_user *u, const double *x)
{
    for (int k = 0; k < u->pb->n; k++) {
        double lo = fmax(u->pb->lower[k], u->floor), hi = u->pb->upper[k];
        double excess = fmax(lo - x[k], x[k] - hi);
        if (excess > 0) {
            u->outside++;
            u->worst = fmax(u->worst, excess);
        }
    }
}

static vs_status box_eval(void *user, const double *x, double *f, double *g, double *h,
                          vs_error *err)
{
    (void)err;
    box_user *u = user;
    u->evals++;
    box_check(u, x);
    u->pb->fn(x, f, g, h);
    return VS_OK;
}

static const char *const all_methods[] = {"lfopc",     "dynamic-q",    "nlopt.slsqp", "nlopt.ccsaq",
                                          "nlopt.mma", "nlopt.cobyla", "nlopt.bobyqa"};
#define N_METHODS ((int)(sizeof all_methods / sizeof *all_methods))

static int has_bounds(const hs_problem *pb)
{
    for (int k = 0; k < pb->n; k++)
        if (isfinite(pb->lower[k]) || isfinite(pb->upper[k]))
            return 1;
    return 0;
}

static void test_box_every_method(void)
{
    long runs = 0, points = 0, passes = 0;
    for (int mi = 0; mi < N_METHODS; mi++)
        for (int absolute = 0; absolute < 2; absolute++)
            for (int i = 0; i < HS_COUNT; i++) {
                const hs_problem *pb = &hs_problems[i];
                if (!has_bounds(pb))
                    continue;
                if (strcmp(all_methods[mi], "nlopt.bobyqa") == 0 && (pb->m || pb->r))
                    continue; /* refused: bounds only */
                vs_optim_problem p;
                box_user u = {.pb = pb, .floor = -INFINITY};
                vs_optim_problem_init(&p, pb->n, pb->m, pb->r);
                p.lower = pb->lower;
                p.upper = pb->upper;
                p.eval = box_eval;
                p.user = &u;
                p.fd_step = absolute ? 0.05 : 0;
                vs_optim_options o;
                vs_optim_options_default(&o);
                o.max_evaluations = 3000; /* enough to reach the bounds; quick */
                vs_optim_result res;
                vs_error err = {0};
                vs_status st = vs_optim_minimize(all_methods[mi], &p, pb->x0, &o, &res, &err);
                CHECK(st == VS_OK);
                if (u.outside)
                    fprintf(stderr, "%s HS%d (fd_step %g): %ld of %ld points outside the box, "
                                    "by up to %g\n",
                            all_methods[mi], pb->id, p.fd_step, u.outside, u.evals, u.worst);
                CHECK(u.outside == 0);
                if (st == VS_OK) { /* the answer too */
                    for (int k = 0; k < pb->n; k++)
                        CHECK(res.x[k] >= pb->lower[k] && res.x[k] <= pb->upper[k]);
                    passes += hs_pass(pb, res.f, res.max_violation);
                }
                vs_optim_result_free(&res);
                runs++;
                points += u.evals;
            }
    printf("box: %ld runs of %d methods on the bounded HS problems (%ld pass), %ld points, "
           "none outside\n", runs, N_METHODS, passes, points);
    CHECK(runs > 100);
}

/* ---- finite differences at the walls ---------------------------------------------- */

typedef struct quad_user {
    long evals;
    double lo, hi;
    long outside;
} quad_user;

static vs_status quad_eval(void *user, const double *x, double *f, double *g, double *h,
                           vs_error *err)
{
    (void)g, (void)h, (void)err;
    quad_user *u = user;
    u->evals++;
    if (x[0] < u->lo || x[0] > u->hi)
        u->outside++;
    *f = (x[0] - 3) * (x[0] - 3) + 2 * (x[1] + 1) * (x[1] + 1);
    return VS_OK;
}

static void test_fd_narrow_box(void)
{
    /* x1 in [0, 0.03] is narrower than ΔX = 0.05 both ways from 0.01: the
     * step goes to the roomier side (up, 0.02); x2 in [2, 2] is fixed */
    double lo[2] = {0, 2}, hi[2] = {0.03, 2};
    quad_user u = {.lo = 0, .hi = 0.03};
    vs_optim_problem p;
    vs_optim_problem_init(&p, 2, 0, 0);
    p.eval = quad_eval;
    p.user = &u;
    p.lower = lo;
    p.upper = hi;
    p.fd_step = 0.05;
    vs_optim_eval ev;
    vs_error err;
    CHECK(vs_optim_eval_init(&ev, &p, NULL, &err) == VS_OK);
    vs_optim_point pt;
    CHECK(vs_optim_point_alloc(&pt, &ev, &err) == VS_OK);
    double x[2] = {0.01, 2};
    CHECK(vs_optim_eval_point(&ev, x, 1, &pt, &err) == VS_OK);
    CHECK(u.outside == 0);
    /* forward over 0.02: ((x + s - 3)² - (x - 3)²)/s = 2(x - 3) + s */
    CHECK_NEAR(pt.df[0], 2 * (0.01 - 3) + 0.02, 1e-12);
    CHECK(pt.df[1] == 0); /* fixed: no step, zero derivative */
    /* nearer the top: down has more room (0.025 against 0.005) */
    x[0] = 0.025;
    CHECK(vs_optim_eval_point(&ev, x, 1, &pt, &err) == VS_OK);
    CHECK_NEAR(pt.df[0], 2 * (0.025 - 3) - 0.025, 1e-12);
    /* a point outside is moved in before it is evaluated */
    x[0] = -1;
    CHECK(vs_optim_eval_point(&ev, x, 0, &pt, &err) == VS_OK);
    CHECK(pt.x[0] == 0 && u.outside == 0);
    vs_optim_point_free(&pt);
    vs_optim_eval_free(&ev);
}

/* ---- the answer ------------------------------------------------------------------------ */

/* f = x1, g1 = x2 (feasible when x2 <= 0): points chosen by the test. */
static vs_status line_eval(void *user, const double *x, double *f, double *g, double *h,
                           vs_error *err)
{
    (void)user, (void)h, (void)err;
    *f = x[0];
    g[0] = x[1];
    return VS_OK;
}

static void eval_at(vs_optim_eval *ev, vs_optim_point *pt, double x1, double x2)
{
    vs_error err;
    double x[2] = {x1, x2};
    CHECK(vs_optim_eval_point(ev, x, 0, pt, &err) == VS_OK);
}

static void test_answer_bookkeeping(void)
{
    vs_optim_problem p;
    vs_optim_problem_init(&p, 2, 1, 0);
    p.eval = line_eval;
    vs_optim_options o;
    vs_optim_options_default(&o);
    vs_optim_eval ev;
    vs_error err;
    CHECK(vs_optim_eval_init(&ev, &p, &o, &err) == VS_OK);
    vs_optim_point pt;
    CHECK(vs_optim_point_alloc(&pt, &ev, &err) == VS_OK);
    eval_at(&ev, &pt, 3, -1);     /* feasible, f = 3 */
    eval_at(&ev, &pt, 2, 0.5e-4); /* feasible within the default 1e-4, f = 2 */
    eval_at(&ev, &pt, 1, 0.2);    /* infeasible, f = 1 */
    eval_at(&ev, &pt, 0.5, 0.3);  /* infeasible, f = 0.5: the method's last point */
    vs_optim_progress_info info = {0};
    vs_optim_progress_best(&ev, &info);
    CHECK(info.best_feasible == 1 && info.best_f == 2 && info.best_x && info.best_x[0] == 2);
    vs_optim_result res;
    CHECK(vs_optim_result_init(&res, &p, "test", &err) == VS_OK);
    vs_optim_result_finish(&res, &ev, &pt, 1, "phase 2: step < eps_x");
    CHECK(res.x[0] == 2 && res.f == 2 && res.feasible);
    CHECK(!res.converged); /* it ended on an infeasible point */
    CHECK_CONTAINS(res.reason, "phase 2: step < eps_x, but there a constraint is violated by 0.3");
    CHECK_CONTAINS(res.reason, "the best feasible point seen is returned");
    CHECK_CONTAINS(res.reason, "points with f down to 0.5 were evaluated but violated");
    /* ended on a feasible point: converged, the same answer */
    eval_at(&ev, &pt, 2.5, -2);
    vs_optim_result_finish(&res, &ev, &pt, 1, "phase 2: step < eps_x");
    CHECK(res.converged && res.x[0] == 2);
    vs_optim_result_free(&res);
    vs_optim_eval_free(&ev);

    /* nothing feasible: the least infeasible point, and it says so */
    CHECK(vs_optim_eval_init(&ev, &p, &o, &err) == VS_OK);
    eval_at(&ev, &pt, 1, 0.2);
    eval_at(&ev, &pt, 5, 0.1);
    eval_at(&ev, &pt, 0, 0.4);
    vs_optim_progress_best(&ev, &info);
    CHECK(info.best_feasible == 0 && info.best_f == 5 && info.best_violation == 0.1);
    CHECK(vs_optim_result_init(&res, &p, "test", &err) == VS_OK);
    vs_optim_result_finish(&res, &ev, &pt, 1, "phase 0: gradient norm <= eps_g");
    CHECK(res.x[0] == 5 && !res.feasible && !res.converged);
    CHECK_NEAR(res.max_violation, 0.1, 0);
    CHECK_CONTAINS(res.reason, "no feasible point found (tolerance 0.0001)");
    CHECK_CONTAINS(res.reason, "violated by 0.1");
    vs_optim_result_free(&res);
    vs_optim_eval_free(&ev);
    vs_optim_point_free(&pt);
}

/* x <= 1 and x >= 2 at once: no method may call anything converged */
static vs_status clash_eval(void *user, const double *x, double *f, double *g, double *h,
                            vs_error *err)
{
    (void)user, (void)h, (void)err;
    *f = (x[0] - 5) * (x[0] - 5) + x[1] * x[1];
    g[0] = x[0] - 1;
    g[1] = 2 - x[0];
    return VS_OK;
}

static void test_no_feasible_every_method(void)
{
    for (int mi = 0; mi < N_METHODS; mi++) {
        if (strcmp(all_methods[mi], "nlopt.bobyqa") == 0)
            continue;
        vs_optim_problem p;
        vs_optim_problem_init(&p, 2, 2, 0);
        p.eval = clash_eval;
        p.fd_step = 0;
        double lo[2] = {-10, -10}, hi[2] = {10, 10}, x0[2] = {0, 1};
        p.lower = lo;
        p.upper = hi;
        vs_optim_options o;
        vs_optim_options_default(&o);
        o.max_evaluations = 2000;
        vs_optim_result res;
        vs_error err = {0};
        CHECK(vs_optim_minimize(all_methods[mi], &p, x0, &o, &res, &err) == VS_OK);
        printf("infeasible problem, %-13s x = (%.4g, %.4g), violation %.3g: %s\n",
               all_methods[mi], res.x[0], res.x[1], res.max_violation, res.reason);
        CHECK(!res.converged && !res.feasible);
        CHECK_CONTAINS(res.reason, "no feasible point found");
        CHECK(res.max_violation >= 0.5 - 1e-9); /* the least possible: 0.5 at x1 = 1.5 */
        vs_optim_result_free(&res);
    }
}

/* ---- options ------------------------------------------------------------------------- */

static void test_options_refused(void)
{
    const hs_problem *pb = &hs_problems[0];
    vs_optim_problem p;
    box_user u = {.pb = pb, .floor = -INFINITY};
    vs_optim_problem_init(&p, pb->n, pb->m, pb->r);
    p.eval = box_eval;
    p.user = &u;
    p.lower = pb->lower;
    p.upper = pb->upper;
    vs_optim_options o;
    vs_optim_result res;
    vs_error err;
#define REFUSED(assign, text)                                                          \
    do {                                                                               \
        vs_optim_options_default(&o);                                                  \
        vs_optim_problem_init(&p, pb->n, pb->m, pb->r);                                \
        p.eval = box_eval;                                                             \
        p.user = &u;                                                                   \
        assign;                                                                        \
        CHECK(vs_optim_minimize("lfopc", &p, pb->x0, &o, &res, &err) == VS_ERR_INPUT); \
        CHECK_CONTAINS(err.message, text);                                             \
        vs_optim_result_free(&res);                                                    \
    } while (0)
    REFUSED(o.delta = INFINITY, "delta = inf must be a finite number > 0");
    REFUSED(o.delta = 0, "delta = 0 must be a finite number > 0");
    REFUSED(o.xmu = NAN, "xmu = nan");
    REFUSED(o.xmumax = -1, "xmumax = -1");
    REFUSED(o.eps_x = INFINITY, "eps_x = inf must be a finite number >= 0");
    REFUSED(o.eps_g = -1e-5, "eps_g = -1e-05");
    REFUSED(o.feasibility = 0, "feasibility = 0 must be a finite number > 0");
    REFUSED(o.max_steps = 0, "max_steps = 0 must be a finite number >= 1");
    REFUSED(o.max_evaluations = -3, "max_evaluations = -3");
    REFUSED(p.fd_step = INFINITY, "fd_step = inf must be a finite number");
    REFUSED(p.floor = INFINITY, "floor = inf must be a finite number");
    REFUSED(p.floor = NAN, "floor = nan");
    CHECK(u.evals == 0); /* refused before any evaluation */
#undef REFUSED
}

int main(void)
{
    test_fd_narrow_box();
    test_answer_bookkeeping();
    test_no_feasible_every_method();
    test_options_refused();
    test_box_every_method();
    return check_summary("test_optim_answer");
}
