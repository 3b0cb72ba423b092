/* test_optim_constraint_fd.c — an analytic ∇f with a constraints callback
 * (vs_optim_problem.constraints): the evaluation layer differences g and h
 * alone, n calls per gradient and no f, with forward steps whose error is
 * the known ΔX/2·g'' of a quadratic; and a whole SLSQP run on it reaches
 * the analytic optimum. */
#include "check.h"
#include "optim_eval.h"


typedef struct {
    int f_calls, constraint_calls;
} counts;

static double sq(double v) { return v * v; }

/* f = (x1 - 1)² + (x2 - 2)²; g = x1² + x2² - 2 <= 0; h = x1 - x2 = 0:
 * the optimum on the circle of radius √2 along x1 = x2, at (1, 1), f = 1. */
static void constraint_values(const double *x, double *g, double *h)
{
    g[0] = sq(x[0]) + sq(x[1]) - 2;
    h[0] = x[0] - x[1];
}

static vs_status eval(void *user, const double *x, double *f, double *g, double *h, vs_error *err)
{
    (void)err;
    ((counts *)user)->f_calls++;
    *f = sq(x[0] - 1) + sq(x[1] - 2);
    constraint_values(x, g, h);
    return VS_OK;
}

static vs_status gradient(void *user, const double *x, double *df, double *dg, double *dh,
                          vs_error *err)
{
    (void)user, (void)dg, (void)dh, (void)err;
    df[0] = 2 * (x[0] - 1);
    df[1] = 2 * (x[1] - 2);
    return VS_OK;
}

static vs_status constraints(void *user, const double *x, double *g, double *h, vs_error *err)
{
    (void)err;
    ((counts *)user)->constraint_calls++;
    constraint_values(x, g, h);
    return VS_OK;
}

static void problem(vs_optim_problem *p, counts *c, double fd_step)
{
    vs_optim_problem_init(p, 2, 1, 1);
    p->eval = eval;
    p->gradient = gradient;
    p->constraints = constraints;
    p->user = c;
    p->fd_step = fd_step;
}

static void test_differences(void)
{
    counts c = {0};
    vs_optim_problem p;
    problem(&p, &c, 0.05);
    vs_optim_eval ev;
    vs_optim_point pt;
    vs_error err;
    CHECK(vs_optim_eval_init(&ev, &p, NULL, &err) == VS_OK);
    CHECK(vs_optim_point_alloc(&pt, &ev, &err) == VS_OK);
    const double x[2] = {0.3, -0.7};
    CHECK(vs_optim_eval_point(&ev, x, 1, &pt, &err) == VS_OK);
    CHECK(c.f_calls == 1 && c.constraint_calls == 2); /* n = 2 probes, f once */
    CHECK(pt.has_gradient && ev.evaluations == 1 && ev.gradients == 1);
    CHECK(pt.df[0] == 2 * (0.3 - 1) && pt.df[1] == 2 * (-0.7 - 2)); /* analytic, as given */
    /* forward differences of x² : 2x + ΔX exactly (up to rounding) */
    CHECK_NEAR(pt.dg[0], 2 * 0.3 + 0.05, 1e-12);
    CHECK_NEAR(pt.dg[1], 2 * -0.7 + 0.05, 1e-12);
    CHECK_NEAR(pt.dh[0], 1, 1e-12);
    CHECK_NEAR(pt.dh[1], -1, 1e-12);
    /* without gradients: no probes at all */
    CHECK(vs_optim_eval_point(&ev, x, 0, &pt, &err) == VS_OK);
    CHECK(c.f_calls == 2 && c.constraint_calls == 2);
    vs_optim_point_free(&pt);
    vs_optim_eval_free(&ev);
}

static void test_slsqp_reaches_the_optimum(void)
{
    counts c = {0};
    vs_optim_problem p;
    problem(&p, &c, 0); /* relative steps sqrt(eps)·max(1, |x|) */
    const double x0[2] = {0.5, 0.5};
    vs_optim_result res;
    vs_error err;
    CHECK(vs_optim_minimize("nlopt.slsqp", &p, x0, NULL, &res, &err) == VS_OK);
    CHECK(res.feasible);
    CHECK_NEAR(res.x[0], 1, 1e-5);
    CHECK_NEAR(res.x[1], 1, 1e-5);
    CHECK_NEAR(res.f, 1, 1e-5);
    CHECK(c.constraint_calls == 2 * res.gradients); /* n per gradient, nothing else */
    vs_optim_result_free(&res);
}

int main(void)
{
    test_differences();
    test_slsqp_reaches_the_optimum();
    return check_summary("test_optim_constraint_fd");
}
