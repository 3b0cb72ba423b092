/* test_optim_noise.c — issue 19: LFOPC's stop on the noise of F
 * (optim_lfopc.c, deviation 13), Dynamic-Q's diagonal model of f and its
 * eps_f option (optim_dynq.c, choices 1 and 8), and the pass counts on the
 * Hock–Schittkowski set (hs_problems.h) that these changes reached.
 *
 * The noisy problem: a separable quadratic in four variables plus a jitter
 * of amplitude SIGMA that changes at every scale (a hash of the bits of x),
 * differenced with the thesis's ΔX = 0.05, as a simulated objective is;
 * the fourth variable barely matters (weight 1e-3, like the Okapi study's
 * sixth), so that the noisy gradient keeps the particle wandering. The
 * minimum is known analytically (the quadratic's, f = 0, inside the
 * bounds); with ΔX the forward difference of w·(x − c)² is biased by w·ΔX,
 * which moves the limit by ΔX/2 per variable (f up by Σ w·(ΔX/2)² =
 * 0.0022), the flat variable left at its start costs at most
 * 1e-3·(3 − 1)² = 0.004, and the jitter adds ~SIGMA: ALLOWANCE. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "hs_problems.h"
#include "optim.h"

#define SIGMA 1e-3
#define ALLOWANCE (0.0022 + 0.004 + 5 * SIGMA)
static const double centre[4] = {0.5, 2, 0.3, 3}, weight[4] = {1, 2, 0.5, 1e-3};

/* a deterministic value in [-1, 1] from the bits of x */
static double jitter(const double *x, int n)
{
    uint64_t h = 1469598103934665603ull;
    for (int k = 0; k < n; k++) {
        uint64_t b;
        memcpy(&b, &x[k], sizeof b);
        h ^= b;
        h *= 1099511628211ull;
        h ^= h >> 29;
    }
    return (double)(h >> 11) / 4503599627370496.0 - 1.0;
}

static vs_status noisy_eval(void *user, const double *x, double *f, double *g, double *h,
                            vs_error *err)
{
    (void)g, (void)h, (void)err;
    long *count = user;
    ++*count;
    double s = 0;
    for (int k = 0; k < 4; k++)
        s += weight[k] * sq(x[k] - centre[k]);
    *f = s + SIGMA * jitter(x, 4);
    return VS_OK;
}

typedef struct run_out {
    double f;
    long evaluations;
    int converged;
    char reason[400];
} run_out;

static run_out run_noisy(double noise_option)
{
    static const double lo[4] = {0.12, 0.12, 0.12, 0.12}, hi[4] = {5, 5, 5, 5};
    static const double x0[4] = {1, 1, 1, 1};
    long count = 0;
    vs_optim_problem p;
    vs_optim_problem_init(&p, 4, 0, 0);
    p.eval = noisy_eval;
    p.user = &count;
    p.lower = lo;
    p.upper = hi;
    p.fd_step = 0.05;
    p.floor = 0.1;
    vs_optim_options o;
    vs_optim_options_default(&o);
    o.noise = noise_option;
    vs_optim_result res;
    vs_error err;
    run_out out = {0};
    CHECK(vs_optim_minimize("lfopc", &p, x0, &o, &res, &err) == VS_OK);
    out.f = res.f;
    out.evaluations = res.evaluations;
    out.converged = res.converged;
    snprintf(out.reason, sizeof out.reason, "%s", res.reason);
    CHECK(count == res.evaluations);
    vs_optim_result_free(&res);
    return out;
}

static void test_lfopc_noise_stop(void)
{
    run_out on = run_noisy(0), off = run_noisy(-1);
    printf("noisy quadratic, LFOPC: noise test on  %5ld evaluations, f = %.5f (%s)\n",
           on.evaluations, on.f, on.reason);
    printf("                        noise test off %5ld evaluations, f = %.5f (%s)\n",
           off.evaluations, off.f, off.reason);
    CHECK_CONTAINS(on.reason, "predicted gain below the noise of F");
    CHECK(on.converged);
    /* the minimum as far as ΔX and the jitter allow: the bias of the
     * forward difference (0.0028, header) plus a few SIGMA */
    CHECK(on.f < ALLOWANCE);
    /* and cheaper than running on to the step tolerance in the noise
     * (measured: 170 against 330 evaluations) */
    CHECK(3 * on.evaluations < 2 * off.evaluations);
    /* no better answer was being missed: the run without the test ends
     * within the same allowance */
    CHECK(off.f < ALLOWANCE);

    /* a noise level given by the user: larger, so it stops sooner */
    run_out given = run_noisy(0.05);
    printf("                        noise = 0.05   %5ld evaluations, f = %.5f\n",
           given.evaluations, given.f);
    CHECK_CONTAINS(given.reason, "(0.05)");
    CHECK(given.evaluations <= on.evaluations);
}

/* ---- the HS set ------------------------------------------------------------------- */

static vs_status hs_eval(void *user, const double *x, double *f, double *g, double *h,
                         vs_error *err)
{
    (void)err;
    ((const hs_problem *)user)->fn(x, f, g, h);
    return VS_OK;
}

/* Run `method` with finite differences (relative step) on HS<id>; 1 = pass. */
static int hs_run(const hs_problem *pb, const char *method, const vs_optim_options *o,
                  char *reason, size_t size)
{
    vs_optim_problem p;
    vs_optim_problem_init(&p, pb->n, pb->m, pb->r);
    p.lower = pb->lower;
    p.upper = pb->upper;
    p.eval = hs_eval;
    p.user = (void *)pb;
    p.fd_step = 0;
    vs_optim_result res;
    vs_error err;
    int pass = 0;
    if (vs_optim_minimize(method, &p, pb->x0, o, &res, &err) == VS_OK) {
        pass = hs_pass(pb, res.f, res.max_violation);
        if (reason)
            snprintf(reason, size, "%s", res.reason);
    }
    vs_optim_result_free(&res);
    return pass;
}

static const hs_problem *hs_find(int id)
{
    for (int i = 0; i < HS_COUNT; i++)
        if (hs_problems[i].id == id)
            return &hs_problems[i];
    return NULL;
}

static void test_dynq_models(void)
{
    vs_optim_options diag, sph;
    vs_optim_options_default(&diag);
    vs_optim_options_default(&sph);
    sph.spherical = 1;
    int n_diag = 0, n_sph = 0;
    for (int i = 0; i < HS_COUNT; i++) {
        n_diag += hs_run(&hs_problems[i], "dynamic-q", &diag, NULL, 0);
        n_sph += hs_run(&hs_problems[i], "dynamic-q", &sph, NULL, 0);
    }
    printf("Dynamic-Q on the %d HS problems (forward differences): diagonal model %d pass, "
           "spherical %d\n", HS_COUNT, n_diag, n_sph);
    /* measured at this commit: 40 (the four others end at documented second
     * local minima: HS2, HS16, HS20, HS33) and 38 */
    CHECK(n_diag >= 40);
    CHECK(n_diag > n_sph);
    /* the curved valleys the spherical model could not follow */
    CHECK(hs_run(hs_find(1), "dynamic-q", &diag, NULL, 0));
    CHECK(hs_run(hs_find(38), "dynamic-q", &diag, NULL, 0));
    CHECK(!hs_run(hs_find(1), "dynamic-q", &sph, NULL, 0));

    /* eps_f: its own option now (it used to be eps_g) */
    char reason[400];
    vs_optim_options loose = diag;
    loose.eps_f = 1e-2;
    loose.eps_g = 1e-30; /* no longer has any effect on Dynamic-Q */
    hs_run(hs_find(5), "dynamic-q", &loose, reason, sizeof reason);
    CHECK_CONTAINS(reason, "relative change in f < eps_f");
    vs_optim_problem p;
    vs_optim_problem_init(&p, 2, 0, 0);
    p.eval = hs_eval;
    p.user = (void *)hs_find(5);
    vs_error err;
    loose.eps_f = -1;
    CHECK(vs_optim_check("dynamic-q", &p, hs_find(5)->x0, &loose, &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "eps_f = -1");
}

static void test_lfopc_count(void)
{
    vs_optim_options o;
    vs_optim_options_default(&o);
    int n = 0;
    for (int i = 0; i < HS_COUNT; i++)
        n += hs_run(&hs_problems[i], "lfopc", &o, NULL, 0);
    printf("LFOPC on the %d HS problems (forward differences): %d pass\n", HS_COUNT, n);
    /* measured at this commit: 38; HS18, HS34, HS100 need more than 1000
     * steps per phase and HS2, HS20, HS33 end at second local minima
     * (test_optim.c, known_hard) */
    CHECK(n >= 38);
}

int main(void)
{
    test_lfopc_noise_stop();
    test_dynq_models();
    test_lfopc_count();
    return check_summary("test_optim_noise");
}
