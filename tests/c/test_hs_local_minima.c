/* test_hs_local_minima.c — the evidence behind the HS failures that
 * tests/c/test_optim.c accepts: the points where LFOPC or Dynamic-Q end (or
 * ended) on HS2, HS16, HS20 and HS33 from the published start, checked
 * without any optimiser, on the problem functions of hs_problems.h alone
 * (HS16 and HS33 are no longer accepted failures; their points are kept as
 * the record of why the methods stopped there: HS33's saddle is what
 * optim_lfopc.c's deviation 16 now escapes, and what tests/c/
 * test_optim_saddle.c models):
 *   - the point itself (HS2's by a golden-section search along its bound;
 *     the vertices in closed form) and its f against hs_problems.h's f_alt;
 *   - first order (KKT): ∇f + Σ λ_j ∇g_j = 0 over the active constraints
 *     (central differences), with λ_j >= 0;
 *   - second order: every feasible point sampled on small circles around
 *     it (720 directions, radii 1e-4 and 1e-3) has f >= f_alt, i.e. a local
 *     minimum — except HS33's (0, 0, 2), which is a KKT point but NOT a
 *     minimum: along the sphere x1² + x2² + x3² = 4, f falls as x2²/4.
 * And why the methods end there from the published start:
 *   - HS20: x0 = (−2, 1) is moved onto the bound x1 = −0.5 (f = 58.5), and
 *     every feasible point with x1 = 0 has f >= 76 (f = 100 x2² + 1 with
 *     x2 >= 0.866 by the circle): no path that descends from the start
 *     stays feasible across to the published minimum (0.5, √3/2).
 *   - HS33: x0 = (0, 0, 3) lies on the plane x2 = 0 where every function's
 *     x2-derivative vanishes, so a first-order trajectory from it keeps
 *     x2 = 0 (checked: the x2-derivatives are 0 at points of that plane). */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "hs_problems.h"

static const hs_problem *problem(int id)
{
    for (int i = 0; i < HS_COUNT; i++)
        if (hs_problems[i].id == id)
            return &hs_problems[i];
    return NULL;
}

/* f, the constraints (g <= 0, bounds included as rows) at x. */
typedef struct rows {
    double f, g[HS_MAXC + 2 * HS_MAXN];
    int count;
} rows;

static rows values(const hs_problem *pb, const double *x)
{
    rows v = {0};
    double h[HS_MAXC];
    pb->fn(x, &v.f, v.g, h);
    v.count = pb->m;
    for (int k = 0; k < pb->n; k++) {
        if (isfinite(pb->lower[k]))
            v.g[v.count++] = pb->lower[k] - x[k];
        if (isfinite(pb->upper[k]))
            v.g[v.count++] = x[k] - pb->upper[k];
    }
    return v;
}

/* Central-difference gradients of f (row 0) and of every constraint row. */
static void gradients(const hs_problem *pb, const double *x, double df[HS_MAXN],
                      double dg[][HS_MAXN], int *count)
{
    const double e = 1e-6;
    for (int k = 0; k < pb->n; k++) {
        double xp[HS_MAXN], xm[HS_MAXN];
        for (int i = 0; i < pb->n; i++)
            xp[i] = xm[i] = x[i];
        xp[k] += e;
        xm[k] -= e;
        rows a = values(pb, xp), b = values(pb, xm);
        df[k] = (a.f - b.f) / (2 * e);
        for (int j = 0; j < a.count; j++)
            dg[j][k] = (a.g[j] - b.g[j]) / (2 * e);
        *count = a.count;
    }
}

/* KKT at x over the rows with |g| <= 1e-9: the multipliers by least squares
 * (normal equations, at most 3 active rows); returns the stationarity
 * residual ‖∇f + Σ λ∇g‖ and puts the smallest λ into *lmin. */
static double kkt(const hs_problem *pb, const double *x, double *lmin, int *n_active)
{
    double df[HS_MAXN], dg[HS_MAXC + 2 * HS_MAXN][HS_MAXN];
    int count = 0, act[3], na = 0;
    gradients(pb, x, df, dg, &count);
    rows v = values(pb, x);
    for (int j = 0; j < count && na < 3; j++)
        if (fabs(v.g[j]) <= 1e-9)
            act[na++] = j;
    /* A λ = −J ∇f with A = J Jᵀ (na × na), by Gaussian elimination */
    double A[3][4] = {{0}};
    for (int a = 0; a < na; a++) {
        for (int b = 0; b < na; b++)
            for (int k = 0; k < pb->n; k++)
                A[a][b] += dg[act[a]][k] * dg[act[b]][k];
        for (int k = 0; k < pb->n; k++)
            A[a][na] -= dg[act[a]][k] * df[k];
    }
    for (int c = 0; c < na; c++)
        for (int r = c + 1; r < na; r++) {
            double m = A[r][c] / A[c][c];
            for (int k = c; k <= na; k++)
                A[r][k] -= m * A[c][k];
        }
    double lam[3];
    for (int r = na - 1; r >= 0; r--) {
        double s = A[r][na];
        for (int k = r + 1; k < na; k++)
            s -= A[r][k] * lam[k];
        lam[r] = s / A[r][r];
    }
    *lmin = INFINITY;
    double res = 0;
    for (int k = 0; k < pb->n; k++) {
        double s = df[k];
        for (int a = 0; a < na; a++)
            s += lam[a] * dg[act[a]][k];
        res += s * s;
    }
    for (int a = 0; a < na; a++)
        *lmin = fmin(*lmin, lam[a]);
    *n_active = na;
    return sqrt(res);
}

/* The lowest f at feasible points on circles of radius r around x in the
 * (i, j) coordinate plane (others fixed); NAN if none was feasible. */
static double lowest_nearby(const hs_problem *pb, const double *x, int i, int j, double r)
{
    double lo = NAN;
    for (int s = 0; s < 720; s++) {
        double y[HS_MAXN], t = 2 * 3.14159265358979323846 * s / 720;
        for (int k = 0; k < pb->n; k++)
            y[k] = x[k];
        y[i] += r * cos(t);
        y[j] += r * sin(t);
        rows v = values(pb, y);
        int feasible = 1;
        for (int q = 0; q < v.count; q++)
            feasible &= v.g[q] <= 0;
        if (feasible && !(v.f >= lo))
            lo = v.f;
    }
    return lo;
}

/* A local minimum: KKT with λ >= 0 and no lower feasible point nearby. */
static void check_minimum(int id, const double *x, int expect_active)
{
    const hs_problem *pb = problem(id);
    double f = values(pb, x).f, lmin;
    int na;
    double res = kkt(pb, x, &lmin, &na);
    printf("HS%-3d point (%.9g, %.9g) f = %.9g (f_alt %.9g, f* %.9g): %d active, "
           "KKT residual %.1e, smallest multiplier %.4g\n",
           id, x[0], x[1], f, pb->f_alt, pb->fstar, na, res, lmin);
    CHECK(na == expect_active);
    CHECK_NEAR(f, pb->f_alt, 1e-6 * fmax(1, fabs(pb->f_alt)));
    CHECK(res < 1e-5);
    CHECK(lmin > 0);
    CHECK(!hs_pass(pb, f, 0)); /* not the published optimum */
    for (double r = 1e-4; r < 2e-3; r *= 10) {
        double lo = lowest_nearby(pb, x, 0, 1, r);
        CHECK(lo >= f); /* feasible points exist at these radii: NAN fails */
    }
}

static void test_hs2(void)
{
    const hs_problem *pb = problem(2);
    /* the minimum of f(x1, 1.5) for x1 in [-1.3, -1.1] by golden section */
    double a = -1.3, b = -1.1, gr = (sqrt(5.0) - 1) / 2;
    for (int it = 0; it < 200 && b - a > 1e-13; it++) {
        double c = b - gr * (b - a), d = a + gr * (b - a);
        double xc[2] = {c, 1.5}, xd[2] = {d, 1.5};
        if (values(pb, xc).f < values(pb, xd).f)
            b = d;
        else
            a = c;
    }
    double x[2] = {0.5 * (a + b), 1.5};
    check_minimum(2, x, 1);
    /* the multiplier of x2 >= 1.5 is ∂f/∂x2 = 200(1.5 − x1²) > 0 */
    CHECK_NEAR(x[0], -1.2210262, 1e-6);
}

static void test_hs16_hs20(void)
{
    double v16[2] = {-0.5, sqrt(0.5)}; /* x1 = -0.5, x1 + x2² = 0 */
    check_minimum(16, v16, 2);
    double v20[2] = {-0.5, sqrt(0.75)}; /* x1 = -0.5, x1² + x2² = 1 */
    check_minimum(20, v20, 2);
    /* HS20: the start moved into the bounds, and the ridge at x1 = 0 */
    const hs_problem *pb = problem(20);
    double x0[2] = {-0.5, 1};
    double f0 = values(pb, x0).f, ridge = INFINITY;
    for (double x2 = sqrt(0.75); x2 < 10; x2 += 1e-4) { /* x1 = 0: feasible iff x2 >= 0.866 */
        double y[2] = {0, x2};
        ridge = fmin(ridge, values(pb, y).f);
    }
    printf("HS20 start in the bounds f = %.4g; lowest feasible f at x1 = 0: %.4g\n", f0, ridge);
    CHECK_NEAR(f0, 58.5, 1e-12);
    CHECK(ridge > f0 + 10);
}

/* HS33's (0, 0, 2): where LFOPC ended before deviation 16's probes, a KKT
 * point that is not a minimum. */
static void test_hs33(void)
{
    const hs_problem *pb = problem(33);
    double x[3] = {0, 0, 2};
    double lmin;
    int na;
    double res = kkt(pb, x, &lmin, &na);
    double f = values(pb, x).f;
    /* active: x1 >= 0 (λ = 11), x2 >= 0 (λ = 0: degenerate), the sphere (λ = 1/4) */
    printf("HS33 point (0, 0, 2) f = %.9g: %d active, KKT residual %.1e, smallest multiplier "
           "%.3g\n",
           f, na, res, lmin);
    CHECK_NEAR(f, pb->f_alt, 1e-12);
    CHECK(na == 3);
    CHECK(res < 1e-5);
    CHECK(fabs(lmin) < 1e-6);
    /* not a minimum: feasible points along the sphere with x2 = t are lower */
    for (double t = 1e-3; t < 0.2; t *= 3) {
        double y[3] = {0, t, sqrt(4 - t * t)};
        rows v = values(pb, y);
        int feasible = 1;
        for (int q = 0; q < v.count; q++)
            feasible &= v.g[q] <= 1e-15;
        CHECK(feasible);
        CHECK_NEAR(v.f - f, -t * t / 4, t * t * t * t / 10); /* −x2²/4 to fourth order */
    }
    /* the plane x2 = 0 is invariant: every x2-derivative is zero on it */
    double df[HS_MAXN], dg[HS_MAXC + 2 * HS_MAXN][HS_MAXN];
    int count = 0;
    double p[3] = {0.3, 0, 2.5};
    gradients(pb, p, df, dg, &count);
    CHECK_NEAR(df[1], 0, 1e-12);
    for (int j = 0; j < pb->m; j++)
        CHECK_NEAR(dg[j][1], 0, 1e-9);
}

int main(void)
{
    test_hs2();
    test_hs16_hs20();
    test_hs33();
    return check_summary("test_hs_local_minima");
}
