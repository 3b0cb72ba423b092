/* test_optim_saddle.c — LFOPC's escape from a saddle point (optim_lfopc.c,
 * deviation 16; options.saddle).
 *
 * The model problem: f = x1² + (x2² − 1)² with x2 >= 0, from x0 = (1, 0)
 * on the bound. Its stationary points in the box, analytically: (0, 0),
 * f = 1, a saddle (∂²f/∂x2² = −4 there), and (0, 1), f = 0, the minimum.
 * The start lies on the plane x2 = 0 where ∂f/∂x2 = 4x2(x2² − 1) vanishes,
 * so with the exact gradient the trajectory stays on it (as HS33's does on
 * its x2 = 0, there with forward differences too): without the probes
 * LFOPC ends at the saddle, with them at the minimum. The noise threshold:
 * F given a jitter (sin of a high frequency, amplitude SIGMA) and
 * options.noise = SIGMA, the probes' gain at the saddle (≈ 2h² = 5e-3 for
 * h = ΔX = 0.05) is far above 4·SIGMA: it escapes; with options.noise =
 * 0.01 (4σ above that gain: F dominated by its noise at that scale) it
 * must not. And on a noisy
 * bowl differenced at ΔX (a minimum; the noise measured on the trajectory,
 * deviation 13), no escape is made. HS33 itself is in test_optim.c's count
 * (LFOPC 42 of 44). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "optim.h"

typedef struct model {
    double sigma; /* jitter amplitude (the gradient is the smooth part's) */
    int bowl;     /* 1: the bowl (x1 − 0.5)² + (x2 − 0.5)² instead */
    long evals;
} model;

static vs_status model_eval(void *user, const double *x, double *f, double *g, double *h,
                            vs_error *err)
{
    (void)g, (void)h, (void)err;
    model *m = user;
    m->evals++;
    double s = m->bowl ? (x[0] - 0.5) * (x[0] - 0.5) + (x[1] - 0.5) * (x[1] - 0.5)
                       : x[0] * x[0] + (x[1] * x[1] - 1) * (x[1] * x[1] - 1);
    *f = s + m->sigma * sin(7919.0 * x[0] + 6007.0 * x[1]);
    return VS_OK;
}

static vs_status model_gradient(void *user, const double *x, double *df, double *dg,
                                double *dh, vs_error *err)
{
    (void)dg, (void)dh, (void)err;
    const model *m = user;
    df[0] = m->bowl ? 2 * (x[0] - 0.5) : 2 * x[0];
    df[1] = m->bowl ? 2 * (x[1] - 0.5) : 4 * x[1] * (x[1] * x[1] - 1);
    return VS_OK;
}

typedef struct run_out {
    double f, x[2];
    int escapes, converged;
    long evaluations;
} run_out;

/* LFOPC on the model (analytic: the exact gradient) with options.saddle
 * and options.noise as given. */
static run_out run(double sigma, int bowl, int analytic, int saddle, double noise)
{
    static const double lower[2] = {-INFINITY, 0}, upper[2] = {INFINITY, INFINITY};
    const double x0[2] = {1, 0};
    model m = {.sigma = sigma, .bowl = bowl};
    vs_optim_problem p;
    vs_optim_problem_init(&p, 2, 0, 0);
    p.lower = lower;
    p.upper = upper;
    p.eval = model_eval;
    p.user = &m;
    p.gradient = analytic ? model_gradient : NULL;
    p.fd_step = sigma > 0 ? 0.05 : 0; /* the thesis's ΔX where F is noisy */
    vs_optim_options o;
    vs_optim_options_default(&o);
    o.saddle = saddle;
    o.noise = noise;
    vs_optim_result res;
    vs_error err = {0};
    run_out out = {0};
    CHECK(vs_optim_minimize("lfopc", &p, x0, &o, &res, &err) == VS_OK);
    out.f = res.f;
    out.x[0] = res.x[0];
    out.x[1] = res.x[1];
    out.converged = res.converged;
    out.evaluations = res.evaluations;
    for (int k = 0; k < res.n_phases; k++)
        out.escapes += strstr(res.phases[k].stop, "saddle escape") != NULL;
    printf("sigma %g %s %s saddle %d noise %g: f %.8g at (%.6g, %.6g), %ld evaluations, phase 0: %s\n", sigma,
           bowl ? "bowl" : "saddle model", analytic ? "AN" : "FD", saddle, noise, res.f, res.x[0], res.x[1], res.evaluations,
           res.n_phases ? res.phases[0].stop : "");
    CHECK(res.evaluations == m.evals);
    vs_optim_result_free(&res);
    return out;
}

static void test_smooth(void)
{
    run_out off = run(0, 0, 1, 0, 0), on = run(0, 0, 1, 2, 0);
    /* without the probes: the saddle (0, 0), f = 1 */
    CHECK_NEAR(off.f, 1, 1e-6);
    CHECK_NEAR(off.x[1], 0, 1e-12);
    CHECK(off.escapes == 0);
    /* with them (the default): the minimum (0, 1), f = 0 */
    CHECK_NEAR(on.f, 0, 1e-6);
    CHECK_NEAR(on.x[0], 0, 1e-3);
    CHECK_NEAR(on.x[1], 1, 1e-3);
    CHECK(on.escapes == 1 && on.converged);
    vs_optim_options d;
    vs_optim_options_default(&d);
    CHECK(d.saddle == 2); /* the default escapes per phase */
}

#define SIGMA 1e-4
static void test_noisy(void)
{
    /* the saddle's negative curvature far above the noise: it escapes (f
     * within a few SIGMA of 0: the jitter moves the best point) */
    run_out on = run(SIGMA, 0, 1, 2, SIGMA);
    CHECK(on.escapes == 1);
    CHECK(on.f < 10 * SIGMA);
    CHECK(fabs(on.x[1] - 1) < 0.01);
    /* F dominated by its noise at the probes' scale: no escape, the saddle */
    run_out deaf = run(SIGMA, 0, 1, 2, 0.01);
    CHECK(deaf.escapes == 0);
    CHECK(deaf.f > 0.9);
    /* a noisy minimum differenced at ΔX: the probes find nothing beyond the
     * measured noise */
    run_out bowl = run(1e-3, 1, 0, 2, 0), bowl0 = run(1e-3, 1, 0, 0, 0);
    CHECK(bowl.escapes == 0);
    CHECK(bowl.f < 0.01);
    CHECK(bowl.evaluations > bowl0.evaluations); /* the probes were made */
}

static void test_option(void)
{
    vs_optim_problem p;
    vs_optim_problem_init(&p, 2, 0, 0);
    model m = {0};
    p.eval = model_eval;
    p.user = &m;
    const double x0[2] = {1, 0};
    vs_optim_options o;
    vs_optim_options_default(&o);
    o.saddle = -1;
    vs_optim_result res;
    vs_error err = {0};
    CHECK(vs_optim_minimize("lfopc", &p, x0, &o, &res, &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "saddle = -1");
    vs_optim_result_free(&res);
}

int main(void)
{
    test_smooth();
    test_noisy();
    test_option();
    return check_summary("test_optim_saddle");
}
