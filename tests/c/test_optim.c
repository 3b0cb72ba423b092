/* test_optim.c — the optimisers on the Hock–Schittkowski problems
 * (hs_problems.h) and the shared evaluation layer: forward differences
 * (batch, backward step at the upper bound, floor), evaluation counting,
 * clean stops, history, and the error messages.
 *
 * LFOPC must pass every problem (docs/theory/optimisers.md's criterion:
 * |f - f*| <= 1e-3 max(1, |f*|) with every constraint violated by less than
 * 1e-3, f* the published optimum of hs_problems.h) with forward
 * differences and with analytic gradients where the problem has them,
 * except the "known hard" list below, each with its reason and ending at
 * its named point; the table, the pass rate and the count of problems
 * solved with forward differences are printed and the count asserted
 * (LFOPC_FD_SOLVED, DYNQ_FD_SOLVED). The NLopt peers run on the same problems:
 * they must run, and must pass the docs/theory/optimisers.md problems where the method
 * applies. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "hs_problems.h"
#include "optim_eval.h"

typedef struct hs_user {
    const hs_problem *pb;
    long evals, batches, batched, below_floor, above_upper;
    double floor;
    const double *upper;
} hs_user;

static vs_status hs_eval(void *user, const double *x, double *f, double *g, double *h,
                         vs_error *err)
{
    (void)err;
    hs_user *u = user;
    u->evals++;
    for (int k = 0; k < u->pb->n; k++) {
        if (x[k] < u->floor)
            u->below_floor++;
        if (u->upper && x[k] > u->upper[k])
            u->above_upper++;
    }
    u->pb->fn(x, f, g, h);
    return VS_OK;
}

static vs_status hs_batch(void *user, int count, const double *x, double *f, double *g, double *h,
                          vs_error *err)
{
    hs_user *u = user;
    u->batches++;
    u->batched += count;
    for (int i = 0; i < count; i++)
        hs_eval(user, x + (size_t)i * u->pb->n, f + i, g + (size_t)i * u->pb->m,
                h + (size_t)i * u->pb->r, err);
    return VS_OK;
}

static vs_status hs_gradient(void *user, const double *x, double *df, double *dg, double *dh,
                             vs_error *err)
{
    (void)err;
    hs_user *u = user;
    u->pb->grad(x, df, dg, dh);
    return VS_OK;
}

static void setup(vs_optim_problem *p, hs_user *u, const hs_problem *pb, int analytic)
{
    memset(u, 0, sizeof *u);
    u->pb = pb;
    u->floor = -INFINITY;
    vs_optim_problem_init(p, pb->n, pb->m, pb->r);
    p->lower = pb->lower;
    p->upper = pb->upper;
    p->eval = hs_eval;
    p->batch = hs_batch;
    p->gradient = analytic ? hs_gradient : NULL;
    p->user = u;
    p->fd_step = 0; /* relative √ε step: smooth analytic functions */
}

typedef struct outcome {
    int ok, pass, alt;
    double f, error, violation;
    long evaluations;
    char reason[400];
} outcome;

static outcome run(const hs_problem *pb, const char *method, int analytic,
                   const vs_optim_options *o)
{
    vs_optim_problem p;
    hs_user u;
    setup(&p, &u, pb, analytic);
    vs_optim_result res;
    vs_error err = {0};
    outcome out = {0};
    vs_status st = vs_optim_minimize(method, &p, pb->x0, o, &res, &err);
    out.ok = st == VS_OK;
    if (out.ok) {
        out.f = res.f;
        out.error = fabs(res.f - pb->fstar);
        out.violation = res.max_violation;
        out.evaluations = res.evaluations;
        out.pass = hs_pass(pb, res.f, res.max_violation);
        out.alt = !out.pass && !isnan(pb->f_alt) &&
                  fabs(res.f - pb->f_alt) <= 1e-3 * fmax(1, fabs(pb->f_alt)) &&
                  res.max_violation < 1e-3;
        snprintf(out.reason, sizeof out.reason, "%s", res.reason);
        if (res.evaluations != u.evals)
            fprintf(stderr, "HS%d %s: counted %ld evaluations, callback saw %ld\n", pb->id,
                    method, res.evaluations, u.evals);
        CHECK(res.evaluations == u.evals);
    } else {
        snprintf(out.reason, sizeof out.reason, "%.150s", err.message);
    }
    vs_optim_result_free(&res);
    return out;
}

/* LFOPC failures allowed, each with its reason; each must end at the
 * named point (f_alt, asserted), whose status test_hs_local_minima.c checks
 * without the optimisers. (HS18, HS34 and HS100 were here as "slow" until
 * the penalty scaled each constraint by its gradient: optim_lfopc.c,
 * deviation 14; HS33, whose start lies on a symmetry plane that led the
 * trajectory to a saddle, until the saddle probes of deviation 16.) */
static const struct {
    int id;
    const char *why;
} known_hard[] = {
    {2, "second local minimum f = 4.941 at (-1.221, 1.5) on the bound (KKT, multiplier 1.82): "
        "the trajectory falls into the valley x2 = x1^2 on the side of the start; nlopt.slsqp, "
        "ccsaq, mma and bobyqa also end there"},
    {20, "second local minimum f = 40.199 at the vertex (-0.5, sqrt(3)/2): x0 is moved onto the "
         "bound x1 = -0.5 (f = 58.5), where df/dx1 > 0 holds it, and every feasible point with "
         "x1 = 0 has f >= 76; nlopt.slsqp, ccsaq, mma and cobyla also end there"},
    {0, NULL},
};

static const char *hard_reason(int id)
{
    for (int i = 0; known_hard[i].why; i++)
        if (known_hard[i].id == id)
            return known_hard[i].why;
    return NULL;
}

/* the docs/theory/optimisers.md problems */
static int core_problem(int id)
{
    return id == 1 || id == 2 || id == 3 || id == 4 || id == 5 || id == 6 || id == 21 || id == 35;
}

/* The HS problems LFOPC solves with forward differences and default
 * options (issue 19's target: at least 42 of 44; the other two are the
 * local minima of known_hard). */
#define LFOPC_FD_SOLVED 42

static void test_hs_lfopc(void)
{
    vs_optim_options o;
    vs_optim_options_default(&o);
    int runs = 0, passes = 0, alts = 0, fd_passes = 0;
    printf("\nLFOPC (thesis defaults; forward differences FD, analytic gradients AN)\n");
    printf("%-6s %-3s %10s %12s %10s %6s  %s\n", "HS", "", "evals", "|f - f*|", "viol", "",
           "reason");
    for (int i = 0; i < HS_COUNT; i++) {
        const hs_problem *pb = &hs_problems[i];
        for (int analytic = 0; analytic <= (pb->grad != NULL); analytic++) {
            outcome r = run(pb, "lfopc", analytic, &o);
            const char *hard = hard_reason(pb->id);
            runs++;
            passes += r.pass;
            fd_passes += r.pass && !analytic;
            alts += r.alt;
            printf("HS%-4d %-3s %10ld %12.3e %10.2e %6s  %s%s%s\n", pb->id, analytic ? "AN" : "FD",
                   r.evaluations, r.error, r.violation,
                   r.pass ? "pass" : (r.alt ? "alt" : "FAIL"), r.reason,
                   r.alt ? " [second local minimum]" : "",
                   (!r.pass && hard) ? " [known hard]" : "");
            CHECK(r.ok);
            if (!hard)
                CHECK(r.pass);
            else
                CHECK(r.pass || r.alt); /* the point named in the reason */
        }
    }
    printf("LFOPC pass rate (thesis defaults, f* within 1e-3): %d / %d runs (%.0f%%), %d more at "
           "a known second local minimum\n",
           passes, runs, 100.0 * passes / runs, alts);
    printf("LFOPC with forward differences: %d / %d HS problems solved (asserted >= %d)\n",
           fd_passes, HS_COUNT, LFOPC_FD_SOLVED);
    CHECK(fd_passes >= LFOPC_FD_SOLVED);
    for (int i = 0; known_hard[i].why; i++)
        printf("  known hard: HS%d — %s\n", known_hard[i].id, known_hard[i].why);
}

static void test_hs_nlopt(void)
{
    static const char *const methods[] = {"nlopt.slsqp", "nlopt.ccsaq", "nlopt.mma",
                                          "nlopt.cobyla", "nlopt.bobyqa"};
    vs_optim_options o;
    vs_optim_options_default(&o);
    for (size_t mi = 0; mi < sizeof methods / sizeof *methods; mi++) {
        const char *method = methods[mi];
        int runs = 0, passes = 0;
        printf("\n%s (forward differences)\n", method);
        for (int i = 0; i < HS_COUNT; i++) {
            const hs_problem *pb = &hs_problems[i];
            int bobyqa = strcmp(method, "nlopt.bobyqa") == 0;
            outcome r = run(pb, method, 0, &o);
            if (bobyqa && (pb->m > 0 || pb->r > 0)) { /* refused, clearly */
                CHECK(!r.ok);
                CHECK_CONTAINS(r.reason, "handles bounds only");
                continue;
            }
            runs++;
            passes += r.pass;
            printf("HS%-4d %10ld %12.3e %10.2e %6s  %s\n", pb->id, r.evaluations, r.error,
                   r.violation, r.pass ? "pass" : (r.alt ? "alt" : "fail"), r.reason);
            CHECK(r.ok);
            /* the docs/theory/optimisers.md problems, where the method applies */
            if (core_problem(pb->id) && pb->id != 2 && strcmp(method, "nlopt.slsqp") == 0)
                CHECK(r.pass);
        }
        printf("%s pass rate: %d / %d\n", method, passes, runs);
    }
}

/* ---- the evaluation layer ---------------------------------------------------- */

static vs_status quad_eval(void *user, const double *x, double *f, double *g, double *h,
                           vs_error *err)
{
    (void)g, (void)h, (void)err;
    hs_user *u = user;
    u->evals++;
    for (int k = 0; k < 2; k++) {
        if (x[k] < u->floor)
            u->below_floor++;
        if (u->upper && x[k] > u->upper[k] + 1e-15)
            u->above_upper++;
    }
    *f = sq(x[0] - 3) + 2 * sq(x[1] + 1); /* minimum at (3, -1) */
    return VS_OK;
}

static void test_fd(void)
{
    vs_optim_problem p;
    hs_user u = {0};
    u.floor = -INFINITY;
    double lo[2] = {0, 0}, hi[2] = {1, 5};
    vs_optim_problem_init(&p, 2, 0, 0);
    p.eval = quad_eval;
    p.user = &u;
    p.lower = lo;
    p.upper = hi;
    p.fd_step = 0.05;
    vs_optim_eval ev;
    vs_error err;
    CHECK(vs_optim_eval_init(&ev, &p, NULL, &err) == VS_OK);
    CHECK(ev.mb == 4);
    vs_optim_point pt;
    CHECK(vs_optim_point_alloc(&pt, &ev, &err) == VS_OK);
    u.upper = hi;
    double x[2] = {0.98, 2};
    CHECK(vs_optim_eval_point(&ev, x, 1, &pt, &err) == VS_OK);
    CHECK(ev.evaluations == 3 && ev.gradients == 1);
    CHECK(u.above_upper == 0); /* x1 + 0.05 > 1: stepped backward */
    /* backward: (f(x - h) - f(x)) / (-h) = 2(x - 3) - h */
    CHECK_NEAR(pt.df[0], 2 * (0.98 - 3) - 0.05, 1e-12);
    CHECK_NEAR(pt.df[1], 4 * (2 + 1) + 2 * 0.05, 1e-12); /* forward */
    /* bound constraints, exact: lower 0 - x, upper x - 1 */
    CHECK_NEAR(pt.g[0], -0.98, 1e-15);
    CHECK_NEAR(pt.g[2], 0.98 - 1, 1e-15);
    CHECK(pt.dg[0] == -1 && pt.dg[1] == 0 && pt.dg[2 * 2] == 1);
    /* the floor: never evaluated below it, the point held there */
    p.floor = 0.1;
    u.floor = 0.1;
    vs_optim_eval_free(&ev); /* the box is fixed when the layer is made */
    CHECK(vs_optim_eval_init(&ev, &p, NULL, &err) == VS_OK);
    double xb[2] = {0.02, 0.15};
    CHECK(vs_optim_eval_point(&ev, xb, 1, &pt, &err) == VS_OK);
    CHECK(pt.x[0] == 0.1);
    CHECK(u.below_floor == 0);
    vs_optim_point_free(&pt);
    vs_optim_eval_free(&ev);

    /* a whole LFOPC run with the floor above the minimum's x2 */
    double lo2[2] = {-10, -10}, hi2[2] = {10, 10};
    p.lower = lo2;
    p.upper = hi2;
    u.upper = hi2;
    u.below_floor = 0;
    vs_optim_options o;
    vs_optim_options_default(&o);
    o.delta = 0.3;
    vs_optim_result res;
    double x0[2] = {1, 1};
    CHECK(vs_optim_minimize("lfopc", &p, x0, &o, &res, &err) == VS_OK);
    CHECK(u.below_floor == 0);
    CHECK_NEAR(res.x[1], 0.1, 1e-12); /* held at the floor */
    CHECK_NEAR(res.x[0], 3, 0.1); /* ΔX = 0.05 biases the minimum by ΔX/2 */
    vs_optim_result_free(&res);
    u.below_floor = 0;
    CHECK(vs_optim_minimize("nlopt.slsqp", &p, x0, &o, &res, &err) == VS_OK);
    CHECK(u.below_floor == 0);
    CHECK_NEAR(res.x[1], 0.1, 1e-9);
    vs_optim_result_free(&res);
}

static int stop_after(void *user, const vs_optim_progress_info *info)
{
    int *limit = user;
    return info->step >= *limit;
}

/* Problem HS<id> of the collection (every id asked for is in it). */
static const hs_problem *hs_by_id(int id)
{
    for (int i = 0; i < HS_COUNT; i++)
        if (hs_problems[i].id == id)
            return &hs_problems[i];
    fprintf(stderr, "no HS%d in hs_problems.h\n", id);
    abort();
}

static void test_runs(void)
{
    const hs_problem *hs35p = hs_by_id(35), *hs6p = hs_by_id(6);
    vs_optim_problem p;
    hs_user u;
    vs_optim_options o;
    vs_optim_options_default(&o);
    vs_optim_result res;
    vs_error err;

    /* batch: one call per gradient, n + 1 points each; history and phases */
    setup(&p, &u, hs35p, 0);
    CHECK(vs_optim_minimize("lfopc", &p, hs35p->x0, &o, &res, &err) == VS_OK);
    CHECK(u.batches == res.gradients);
    CHECK(u.batched == 4 * res.gradients);
    /* the single points: deviation 16's probes, 2n at most at the end of
     * phases 0 and 1, times o.saddle + 1 when a probe finds a way down */
    CHECK(res.evaluations - u.batched <= 2 * 3 * 2 * (o.saddle + 1));
    CHECK(res.n_phases == 3);
    CHECK(res.phases[0].phase == 0 && res.phases[2].phase == 2);
    CHECK(res.phases[1].active == 1); /* the linear constraint */
    CHECK(res.n_history > 3);
    CHECK(res.history[0].phase == 0 && res.history[0].step == 0);
    CHECK(res.history[res.n_history - 1].phase == 2);
    CHECK(res.converged);
    vs_optim_result_free(&res);

    /* a clean stop from the progress callback */
    int limit = 5;
    setup(&p, &u, hs35p, 0);
    p.progress = stop_after;
    p.progress_user = &limit;
    CHECK(vs_optim_minimize("lfopc", &p, hs35p->x0, &o, &res, &err) == VS_OK);
    CHECK(res.stopped && !res.converged);
    CHECK_CONTAINS(res.reason, "stopped by the progress callback");
    CHECK(res.n_history == 6);
    vs_optim_result_free(&res);
    setup(&p, &u, hs35p, 0);
    p.progress = stop_after;
    p.progress_user = &limit;
    CHECK(vs_optim_minimize("nlopt.slsqp", &p, hs35p->x0, &o, &res, &err) == VS_OK);
    CHECK(res.stopped);
    vs_optim_result_free(&res);

    /* the evaluation limit */
    setup(&p, &u, hs6p, 0);
    o.max_evaluations = 40;
    CHECK(vs_optim_minimize("lfopc", &p, hs6p->x0, &o, &res, &err) == VS_OK);
    CHECK(res.evaluations <= 40 && !res.converged);
    CHECK_CONTAINS(res.reason, "max_evaluations = 40");
    vs_optim_result_free(&res);
    o.max_evaluations = 0;

    /* literal LFOPC still runs (for comparison) */
    o.literal = 1;
    setup(&p, &u, hs35p, 0);
    CHECK(vs_optim_minimize("lfopc", &p, hs35p->x0, &o, &res, &err) == VS_OK);
    vs_optim_result_free(&res);
    o.literal = 0;
}

static void test_errors(void)
{
    const hs_problem *pb = &hs_problems[0];
    vs_optim_problem p;
    hs_user u;
    vs_optim_options o;
    vs_optim_options_default(&o);
    vs_optim_result res;
    vs_error err;
    setup(&p, &u, pb, 0);
    CHECK(vs_optim_minimize("newton", &p, pb->x0, &o, &res, &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "method = \"newton\": expected one of lfopc, nlopt.slsqp");
    CHECK_CONTAINS(err.message, "dynamic-q");
    vs_optim_result_free(&res);
    double lo[2] = {0, 3}, hi[2] = {1, 1};
    p.lower = lo;
    p.upper = hi;
    CHECK(vs_optim_minimize("lfopc", &p, pb->x0, &o, &res, &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "variables[2]: lower 3 > upper 1");
    vs_optim_result_free(&res);
    double lo2[2] = {-1, -1};
    p.lower = lo2;
    p.floor = -1.5;
    CHECK(vs_optim_minimize("lfopc", &p, pb->x0, &o, &res, &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "x0[1] = -2 is below the floor -1.5");
    vs_optim_result_free(&res);
    p.floor = -INFINITY;
    const hs_problem *hs21p = hs_by_id(21);
    setup(&p, &u, hs21p, 0);
    CHECK(vs_optim_minimize("nlopt.bobyqa", &p, hs21p->x0, &o, &res, &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "handles bounds only");
    vs_optim_result_free(&res);
    o.delta = -1;
    CHECK(vs_optim_minimize("lfopc", &p, hs21p->x0, &o, &res, &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "delta = -1");
    vs_optim_result_free(&res);
}

/* Dynamic-Q's failures on the HS problems with defaults, each with its
 * reason: both end at the named second local minimum (asserted; see
 * known_hard above and test_hs_local_minima.c). (HS16 and HS33 were here
 * until a non-convex subproblem was also solved from other starts:
 * optim_dynq.c, choice 10.) */
static const struct {
    int id;
    const char *why;
} dynq_hard[] = {
    {2, "second local minimum f = 4.941 at (-1.221, 1.5), as LFOPC"},
    {20, "second local minimum f = 40.199 at the vertex (-0.5, sqrt(3)/2), as LFOPC"},
    {0, NULL},
};

/* The HS problems Dynamic-Q solves with forward differences and defaults
 * (issue 19's target: at least 42 of 44). */
#define DYNQ_FD_SOLVED 42

/* Dynamic-Q beside LFOPC, both with forward differences, on every problem:
 * the table (evaluations, error, pass) is printed; asserted: Dynamic-Q
 * passes at least as many docs/theory/optimisers.md problems as LFOPC (HS2's second
 * local minimum counted as correct for both, as above) and needs fewer
 * evaluations on them in total. */
static void test_hs_dynq(void)
{
    vs_optim_options o;
    vs_optim_options_default(&o);
    int runs = 0, passes = 0, lf_passes = 0, core_dq = 0, core_lf = 0, fewer = 0, n_core = 0;
    long ev_dq = 0, ev_lf = 0, core_ev_dq = 0, core_ev_lf = 0;
    printf("\nDynamic-Q beside LFOPC (forward differences, defaults; * = docs/theory/optimisers.md problem)\n");
    printf("%-7s %9s %10s %5s   %9s %10s %5s  %s\n", "HS", "dq evals", "|f - f*|", "", "lf evals",
           "|f - f*|", "", "dynamic-q reason");
    for (int i = 0; i < HS_COUNT; i++) {
        const hs_problem *pb = &hs_problems[i];
        outcome d = run(pb, "dynamic-q", 0, &o), l = run(pb, "lfopc", 0, &o);
        CHECK(d.ok);
        runs++;
        passes += d.pass;
        lf_passes += l.pass;
        ev_dq += d.evaluations;
        ev_lf += l.evaluations;
        int core = core_problem(pb->id);
        if (pb->id == 1 || pb->id == 38) /* Rosenbrock, Wood/Colville: issue 19 */
            CHECK(d.pass);
        if (!d.pass) { /* a failure is listed and ends at the named point */
            int listed = 0;
            for (int h = 0; dynq_hard[h].why; h++)
                listed |= dynq_hard[h].id == pb->id;
            if (!listed)
                printf("HS%d: dynamic-q failure not in dynq_hard\n", pb->id);
            CHECK(listed && d.alt);
        }
        if (core) {
            n_core++;
            core_dq += d.pass || (pb->id == 2 && d.alt);
            core_lf += l.pass || (pb->id == 2 && l.alt);
            core_ev_dq += d.evaluations;
            core_ev_lf += l.evaluations;
            fewer += d.evaluations < l.evaluations;
        }
        printf("HS%-4d%s %9ld %10.3e %5s   %9ld %10.3e %5s  %s\n", pb->id, core ? "*" : " ",
               d.evaluations, d.error, d.pass ? "pass" : (d.alt ? "alt" : "FAIL"), l.evaluations,
               l.error, l.pass ? "pass" : (l.alt ? "alt" : "FAIL"), d.reason);
    }
    printf("Dynamic-Q: %d / %d passed (LFOPC %d), %ld evaluations in all (LFOPC %ld)\n", passes,
           runs, lf_passes, ev_dq, ev_lf);
    printf("Dynamic-Q with forward differences: %d / %d HS problems solved (asserted >= %d)\n",
           passes, runs, DYNQ_FD_SOLVED);
    CHECK(passes >= DYNQ_FD_SOLVED);
    CHECK(lf_passes >= LFOPC_FD_SOLVED);
    printf("docs/theory/optimisers.md problems: Dynamic-Q %d / %d, LFOPC %d / %d; evaluations %ld against "
           "%ld; fewer on %d of %d\n",
           core_dq, n_core, core_lf, n_core, core_ev_dq, core_ev_lf, fewer, n_core);
    for (int i = 0; dynq_hard[i].why; i++)
        printf("  dynamic-q known hard: HS%d — %s\n", dynq_hard[i].id, dynq_hard[i].why);
    /* every docs/theory/optimisers.md problem, HS1 included since the
     * diagonal model (issue 19) */
    CHECK(core_dq >= core_lf);
    CHECK(core_ev_dq < core_ev_lf);
    CHECK(2 * fewer > n_core);
}

/* Dynamic-Q's bookkeeping: one batch per iteration, the history, a clean
 * stop, the evaluation limit, the floor. */
static void test_dynq_runs(void)
{
    const hs_problem *hs35p = hs_by_id(35), *hs6p = hs_by_id(6);
    vs_optim_problem p;
    hs_user u;
    vs_optim_options o;
    vs_optim_options_default(&o);
    vs_optim_result res;
    vs_error err;

    setup(&p, &u, hs35p, 0);
    CHECK(vs_optim_minimize("dynamic-q", &p, hs35p->x0, &o, &res, &err) == VS_OK);
    CHECK(strcmp(res.method, "dynamic-q") == 0);
    CHECK(u.batches == res.gradients);
    CHECK(res.evaluations == 4 * res.gradients); /* every point with its gradient */
    CHECK(res.n_phases == 1 && res.phases[0].phase == 0);
    CHECK(res.n_history == res.phases[0].steps + 1); /* x0, then one per iteration */
    CHECK(res.history[0].step == 0 && res.history[res.n_history - 1].step == res.phases[0].steps);
    for (int i = 0; i < res.n_history; i++)
        CHECK(res.history[i].phase == 0);
    CHECK(res.converged);
    vs_optim_result_free(&res);

    int limit = 3;
    setup(&p, &u, hs35p, 0);
    p.progress = stop_after;
    p.progress_user = &limit;
    CHECK(vs_optim_minimize("dynamic-q", &p, hs35p->x0, &o, &res, &err) == VS_OK);
    CHECK(res.stopped && !res.converged);
    CHECK_CONTAINS(res.reason, "stopped by the progress callback");
    CHECK(res.n_history == 4);
    vs_optim_result_free(&res);

    setup(&p, &u, hs6p, 0);
    o.max_evaluations = 10;
    CHECK(vs_optim_minimize("dynamic-q", &p, hs6p->x0, &o, &res, &err) == VS_OK);
    CHECK(res.evaluations <= 10 && !res.converged);
    CHECK_CONTAINS(res.reason, "max_evaluations = 10");
    vs_optim_result_free(&res);
    o.max_evaluations = 2;
    CHECK(vs_optim_minimize("dynamic-q", &p, hs6p->x0, &o, &res, &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "before the first gradient");
    vs_optim_result_free(&res);
    o.max_evaluations = 0;

    /* the floor (ΔX = 0.05 as in the vehicle layer) and the upper bound:
     * never evaluated beyond them, the minimum held at the floor */
    double lo[2] = {-10, -10}, hi[2] = {3.02, 10};
    hs_user qu = {0};
    qu.floor = 0.1;
    qu.upper = hi;
    vs_optim_problem_init(&p, 2, 0, 0);
    p.eval = quad_eval;
    p.user = &qu;
    p.lower = lo;
    p.upper = hi;
    p.fd_step = 0.05;
    p.floor = 0.1;
    double x0[2] = {1, 1};
    CHECK(vs_optim_minimize("dynamic-q", &p, x0, &o, &res, &err) == VS_OK);
    CHECK(qu.below_floor == 0 && qu.above_upper == 0);
    CHECK_NEAR(res.x[1], 0.1, 1e-8); /* at the box edge, through LFOPC */
    CHECK_NEAR(res.x[0], 3, 0.05);
    vs_optim_result_free(&res);
}

int main(void)
{
    test_fd();
    test_runs();
    test_errors();
    test_hs_lfopc();
    test_hs_nlopt();
    test_dynq_runs();
    test_hs_dynq();
    return check_summary("test_optim");
}
