/* bench_optim.c — LFOPC and Dynamic-Q against their NLopt peers on the Hock–Schittkowski
 * problems (tests/c/hs_problems.h): per problem and method the evaluations
 * used (every point, forward-difference points included — the number of
 * simulations a vehicle study would run) and the final error |f − f*|,
 * with "+" where docs/theory/optimisers.md's pass criterion holds, "a" at a known second
 * local minimum, "-" otherwise, "r" where the method refuses the problem.
 * Forward differences with the relative step; thesis defaults. Second
 * table: the evaluations each method needed to come within 1 % of f*
 * (|f − f*| ≤ 0.01·max(1, |f*|), at a point feasible within 1e-3): every
 * evaluated point is watched through the eval callback (FD points
 * included), "never" if no point got there. Prints figures; never fails. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "../tests/c/hs_problems.h"
#include "optim.h"

typedef struct watch {
    const hs_problem *pb;
    long count, reached; /* evaluations so far; the first one within 1 % (0: never) */
} watch;

static vs_status eval(void *user, const double *x, double *f, double *g, double *h, vs_error *err)
{
    (void)err;
    watch *w = user;
    const hs_problem *pb = w->pb;
    pb->fn(x, f, g, h);
    w->count++;
    if (!w->reached) {
        double v = 0;
        for (int j = 0; j < pb->m; j++)
            v = fmax(v, g[j]);
        for (int j = 0; j < pb->r; j++)
            v = fmax(v, fabs(h[j]));
        for (int k = 0; k < pb->n; k++)
            v = fmax(v, fmax(pb->lower[k] - x[k], x[k] - pb->upper[k]));
        if (v < 1e-3 && fabs(*f - pb->fstar) <= 0.01 * fmax(1, fabs(pb->fstar)))
            w->reached = w->count;
    }
    return VS_OK;
}

int main(void)
{
    /* "dynamic-q/sph": Dynamic-Q with options.spherical (one curvature for f) */
    static const char *const methods[] = {"lfopc",       "dynamic-q",   "dynamic-q/sph",
                                          "nlopt.slsqp", "nlopt.ccsaq", "nlopt.mma",
                                          "nlopt.cobyla", "nlopt.bobyqa"};
    enum { NM = sizeof methods / sizeof *methods };
    int passes[NM] = {0}, runs[NM] = {0};
    long evals[NM] = {0}, reach[HS_COUNT][NM];
    int reached[NM] = {0}, wins[NM] = {0};
    vs_optim_options o;
    vs_optim_options_default(&o);
    printf("evaluations and |f - f*| per problem (+ pass, a second local minimum, - fail, "
           "r refused)\n%-6s", "HS");
    for (int mi = 0; mi < NM; mi++)
        printf(" %19s", methods[mi]);
    printf("\n");
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (int i = 0; i < HS_COUNT; i++) {
        const hs_problem *pb = &hs_problems[i];
        printf("HS%-4d", pb->id);
        for (int mi = 0; mi < NM; mi++) {
            vs_optim_problem p;
            vs_optim_problem_init(&p, pb->n, pb->m, pb->r);
            p.lower = pb->lower;
            p.upper = pb->upper;
            p.eval = eval;
            watch w = {pb, 0, 0};
            p.user = &w;
            reach[i][mi] = -1; /* refused */
            p.fd_step = 0;
            vs_optim_result res;
            vs_error err;
            vs_optim_options om = o;
            om.spherical = strcmp(methods[mi], "dynamic-q/sph") == 0;
            const char *name = om.spherical ? "dynamic-q" : methods[mi];
            if (vs_optim_minimize(name, &p, pb->x0, &om, &res, &err) != VS_OK) {
                printf(" %19s", "r");
                vs_optim_result_free(&res);
                continue;
            }
            reach[i][mi] = w.reached;
            reached[mi] += w.reached > 0;
            int pass = hs_pass(pb, res.f, res.max_violation);
            int alt = !pass && !isnan(pb->f_alt) &&
                      fabs(res.f - pb->f_alt) <= 1e-3 * fmax(1, fabs(pb->f_alt));
            printf(" %8ld %9.2e %c", res.evaluations, fabs(res.f - pb->fstar),
                   pass ? '+' : alt ? 'a' : '-');
            runs[mi]++;
            passes[mi] += pass;
            evals[mi] += res.evaluations;
            vs_optim_result_free(&res);
        }
        printf("\n");
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    printf("%-6s", "pass");
    for (int mi = 0; mi < NM; mi++)
        printf(" %13d / %3d", passes[mi], runs[mi]);
    printf("\n%-6s", "evals");
    for (int mi = 0; mi < NM; mi++)
        printf(" %19ld", evals[mi]);
    printf("\n(all methods, all problems: %.2f s)\n",
           (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec));

    printf("\nevaluations to come within 1 %% of f* (feasible within 1e-3; never; r refused)\n%-6s",
           "HS");
    for (int mi = 0; mi < NM; mi++)
        printf(" %12s", methods[mi]);
    printf("\n");
    for (int i = 0; i < HS_COUNT; i++) {
        long best = 0;
        for (int mi = 0; mi < NM; mi++)
            if (reach[i][mi] > 0 && (!best || reach[i][mi] < best))
                best = reach[i][mi];
        for (int mi = 0; mi < NM; mi++)
            wins[mi] += best && reach[i][mi] == best;
        printf("HS%-4d", hs_problems[i].id);
        for (int mi = 0; mi < NM; mi++) {
            if (reach[i][mi] < 0)
                printf(" %12s", "r");
            else if (reach[i][mi] == 0)
                printf(" %12s", "never");
            else
                printf(" %12ld", reach[i][mi]);
        }
        printf("\n");
    }
    printf("%-6s", "got");
    for (int mi = 0; mi < NM; mi++)
        printf(" %7d / %2d", reached[mi], HS_COUNT);
    printf("\n%-6s", "fewest");
    for (int mi = 0; mi < NM; mi++)
        printf(" %12d", wins[mi]);
    printf("\n");
    /* median over the problems every method (bobyqa aside) got within 1 % */
    printf("%-6s", "median");
    for (int mi = 0; mi < NM; mi++) {
        long v[HS_COUNT];
        int c = 0;
        for (int i = 0; i < HS_COUNT; i++)
            if (reach[i][mi] > 0)
                v[c++] = reach[i][mi];
        for (int a = 1; a < c; a++)
            for (int b = a; b > 0 && v[b] < v[b - 1]; b--) {
                long t = v[b];
                v[b] = v[b - 1];
                v[b - 1] = t;
            }
        if (c)
            printf(" %12ld", v[c / 2]);
        else
            printf(" %12s", "-");
    }
    printf("  (over the problems each method reached)\n");
    return 0;
}
