/* hs_problems.h — Hock–Schittkowski test problems for the optimisers
 * (W. Hock, K. Schittkowski, "Test Examples for Nonlinear Programming
 * Codes", Lecture Notes in Economics and Mathematical Systems 187,
 * Springer 1981), shared by tests/c/test_optim.c and bench/bench_optim.c.
 *
 * The collection writes constraints as g(x) >= 0; here they are negated to
 * vehsim's g(x) <= 0. x0, f* (and the bounds) are taken from machine-
 * readable transcriptions of the collection, cited per problem:
 *   [OPTI]  OPTI Toolbox, J. Currie (I2C2, 2011), nlp_HS.m ("Return an OPTI
 *           NLP from the Hock-Schittkowski Collection": fun, nlcon, lb, ub,
 *           x0, sol, fmin for problems 1–50)
 *   [CUTE]  the CUTE AMPL models hsNNN.mod (R. Vanderbei; github.com/ampl/
 *           global-optimization, cute/), with the GAMS/PSwarm copies that
 *           quote the same x0 and f*
 *   [G09]   HS100 is also problem g09 of Michalewicz & Schoenauer (1996),
 *           quoted with x* and f* = 680.6300573 after Hock & Schittkowski.
 * f* is never derived with the code under test. */
#ifndef VS_HS_PROBLEMS_H
#define VS_HS_PROBLEMS_H

#include <math.h>

#define HS_MAXN 8
#define HS_MAXC 8
#define HS_INF INFINITY

typedef void (*hs_fn)(const double *x, double *f, double *g, double *h);
typedef void (*hs_grad)(const double *x, double *df, double *dg, double *dh);

typedef struct hs_problem {
    int id, n, m, r;
    double x0[HS_MAXN], lower[HS_MAXN], upper[HS_MAXN];
    double fstar;
    hs_fn fn;
    hs_grad grad;   /* analytic gradients, or NULL                 */
    double f_alt;   /* a known second local minimum (NAN if none) */
    const char *source;
} hs_problem;

static double sq(double v) { return v * v; }

/* HS1 [OPTI case 1]: Rosenbrock, x2 >= -1.5 (a bound). */
static void hs1(const double *x, double *f, double *g, double *h)
{
    (void)g, (void)h;
    *f = 100 * sq(x[1] - x[0] * x[0]) + sq(1 - x[0]);
}
static void hs1_grad(const double *x, double *df, double *dg, double *dh)
{
    (void)dg, (void)dh;
    df[0] = -400 * x[0] * (x[1] - x[0] * x[0]) - 2 * (1 - x[0]);
    df[1] = 200 * (x[1] - x[0] * x[0]);
}
/* HS3 [OPTI case 3] */
static void hs3(const double *x, double *f, double *g, double *h)
{
    (void)g, (void)h;
    *f = x[1] + 1e-5 * sq(x[1] - x[0]);
}
static void hs3_grad(const double *x, double *df, double *dg, double *dh)
{
    (void)dg, (void)dh;
    df[0] = -2e-5 * (x[1] - x[0]);
    df[1] = 1 + 2e-5 * (x[1] - x[0]);
}
/* HS4 [OPTI case 4] */
static void hs4(const double *x, double *f, double *g, double *h)
{
    (void)g, (void)h;
    *f = pow(x[0] + 1, 3) / 3 + x[1];
}
static void hs4_grad(const double *x, double *df, double *dg, double *dh)
{
    (void)dg, (void)dh;
    df[0] = sq(x[0] + 1);
    df[1] = 1;
}
/* HS5 [OPTI case 5] */
static void hs5(const double *x, double *f, double *g, double *h)
{
    (void)g, (void)h;
    *f = sin(x[0] + x[1]) + sq(x[0] - x[1]) - 1.5 * x[0] + 2.5 * x[1] + 1;
}
static void hs5_grad(const double *x, double *df, double *dg, double *dh)
{
    (void)dg, (void)dh;
    double c = cos(x[0] + x[1]);
    df[0] = c + 2 * (x[0] - x[1]) - 1.5;
    df[1] = c - 2 * (x[0] - x[1]) + 2.5;
}
/* HS6 [OPTI case 6] */
static void hs6(const double *x, double *f, double *g, double *h)
{
    (void)g;
    *f = sq(1 - x[0]);
    h[0] = 10 * (x[1] - x[0] * x[0]);
}
static void hs6_grad(const double *x, double *df, double *dg, double *dh)
{
    (void)dg;
    df[0] = -2 * (1 - x[0]);
    df[1] = 0;
    dh[0] = -20 * x[0];
    dh[1] = 10;
}
/* HS7 [OPTI case 7] */
static void hs7(const double *x, double *f, double *g, double *h)
{
    (void)g;
    *f = log(1 + x[0] * x[0]) - x[1];
    h[0] = sq(1 + x[0] * x[0]) + x[1] * x[1] - 4;
}
/* HS10 [OPTI case 10] */
static void hs10(const double *x, double *f, double *g, double *h)
{
    (void)h;
    *f = x[0] - x[1];
    g[0] = -(-3 * x[0] * x[0] + 2 * x[0] * x[1] - x[1] * x[1] + 1);
}
/* HS11 [OPTI case 11] */
static void hs11(const double *x, double *f, double *g, double *h)
{
    (void)h;
    *f = sq(x[0] - 5) + x[1] * x[1] - 25;
    g[0] = -(-x[0] * x[0] + x[1]);
}
/* HS12 [OPTI case 12] */
static void hs12(const double *x, double *f, double *g, double *h)
{
    (void)h;
    *f = 0.5 * x[0] * x[0] + x[1] * x[1] - x[0] * x[1] - 7 * x[0] - 7 * x[1];
    g[0] = -(25 - 4 * x[0] * x[0] - x[1] * x[1]);
}
/* HS14 [OPTI case 14] */
static void hs14(const double *x, double *f, double *g, double *h)
{
    *f = sq(x[0] - 2) + sq(x[1] - 1);
    g[0] = -(-0.25 * x[0] * x[0] - x[1] * x[1] + 1);
    h[0] = x[0] - 2 * x[1] + 1;
}
/* HS15 [OPTI case 15] */
static void hs15(const double *x, double *f, double *g, double *h)
{
    (void)h;
    *f = 100 * sq(x[1] - x[0] * x[0]) + sq(1 - x[0]);
    g[0] = -(x[0] * x[1] - 1);
    g[1] = -(x[0] + x[1] * x[1]);
}
/* HS16 [OPTI case 16] */
static void hs16(const double *x, double *f, double *g, double *h)
{
    (void)h;
    *f = 100 * sq(x[1] - x[0] * x[0]) + sq(1 - x[0]);
    g[0] = -(x[0] + x[1] * x[1]);
    g[1] = -(x[0] * x[0] + x[1]);
}
/* HS18 [OPTI case 18] */
static void hs18(const double *x, double *f, double *g, double *h)
{
    (void)h;
    *f = 0.01 * x[0] * x[0] + x[1] * x[1];
    g[0] = -(x[0] * x[1] - 25);
    g[1] = -(x[0] * x[0] + x[1] * x[1] - 25);
}
/* HS20 [OPTI case 20] */
static void hs20(const double *x, double *f, double *g, double *h)
{
    (void)h;
    *f = 100 * sq(x[1] - x[0] * x[0]) + sq(1 - x[0]);
    g[0] = -(x[0] + x[1] * x[1]);
    g[1] = -(x[0] * x[0] + x[1]);
    g[2] = -(x[0] * x[0] + x[1] * x[1] - 1);
}
/* HS21 [OPTI case 21] */
static void hs21(const double *x, double *f, double *g, double *h)
{
    (void)h;
    *f = 0.01 * x[0] * x[0] + x[1] * x[1] - 100;
    g[0] = -(10 * x[0] - x[1] - 10);
}
static void hs21_grad(const double *x, double *df, double *dg, double *dh)
{
    (void)dh;
    df[0] = 0.02 * x[0];
    df[1] = 2 * x[1];
    dg[0] = -10;
    dg[1] = 1;
}
/* HS22 [OPTI case 22] */
static void hs22(const double *x, double *f, double *g, double *h)
{
    (void)h;
    *f = sq(x[0] - 2) + sq(x[1] - 1);
    g[0] = -(-x[0] - x[1] + 2);
    g[1] = -(-x[0] * x[0] + x[1]);
}
/* HS23 [OPTI case 23] */
static void hs23(const double *x, double *f, double *g, double *h)
{
    (void)h;
    *f = x[0] * x[0] + x[1] * x[1];
    g[0] = -(x[0] + x[1] - 1);
    g[1] = -(x[0] * x[0] + x[1] * x[1] - 1);
    g[2] = -(9 * x[0] * x[0] + x[1] * x[1] - 9);
    g[3] = -(x[0] * x[0] - x[1]);
    g[4] = -(x[1] * x[1] - x[0]);
}
/* HS24 [OPTI case 24] */
static void hs24(const double *x, double *f, double *g, double *h)
{
    (void)h;
    *f = (sq(x[0] - 3) - 9) * pow(x[1], 3) / (27 * sqrt(3.0));
    g[0] = -(x[0] / sqrt(3.0) - x[1]);
    g[1] = -(x[0] + sqrt(3.0) * x[1]);
    g[2] = -(-x[0] - sqrt(3.0) * x[1] + 6);
}
/* HS26 [OPTI case 26] */
static void hs26(const double *x, double *f, double *g, double *h)
{
    (void)g;
    *f = sq(x[0] - x[1]) + pow(x[1] - x[2], 4);
    h[0] = (1 + x[1] * x[1]) * x[0] + pow(x[2], 4) - 3;
}
/* HS27 [OPTI case 27] */
static void hs27(const double *x, double *f, double *g, double *h)
{
    (void)g;
    *f = 0.01 * sq(x[0] - 1) + sq(x[1] - x[0] * x[0]);
    h[0] = x[0] + x[2] * x[2] + 1;
}
/* HS28 [OPTI case 28] */
static void hs28(const double *x, double *f, double *g, double *h)
{
    (void)g;
    *f = sq(x[0] + x[1]) + sq(x[1] + x[2]);
    h[0] = x[0] + 2 * x[1] + 3 * x[2] - 1;
}
/* HS29 [OPTI case 29] */
static void hs29(const double *x, double *f, double *g, double *h)
{
    (void)h;
    *f = -x[0] * x[1] * x[2];
    g[0] = -(-x[0] * x[0] - 2 * x[1] * x[1] - 4 * x[2] * x[2] + 48);
}
/* HS30 [OPTI case 30] */
static void hs30(const double *x, double *f, double *g, double *h)
{
    (void)h;
    *f = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
    g[0] = -(x[0] * x[0] + x[1] * x[1] - 1);
}
/* HS31 [OPTI case 31] */
static void hs31(const double *x, double *f, double *g, double *h)
{
    (void)h;
    *f = 9 * x[0] * x[0] + x[1] * x[1] + 9 * x[2] * x[2];
    g[0] = -(x[0] * x[1] - 1);
}
/* HS32 [OPTI case 32] */
static void hs32(const double *x, double *f, double *g, double *h)
{
    *f = sq(x[0] + 3 * x[1] + x[2]) + 4 * sq(x[0] - x[1]);
    g[0] = -(6 * x[1] + 4 * x[2] - pow(x[0], 3) - 3);
    h[0] = 1 - x[0] - x[1] - x[2];
}
/* HS33 [OPTI case 33] */
static void hs33(const double *x, double *f, double *g, double *h)
{
    (void)h;
    *f = (x[0] - 1) * (x[0] - 2) * (x[0] - 3) + x[2];
    g[0] = -(x[2] * x[2] - x[1] * x[1] - x[0] * x[0]);
    g[1] = -(x[0] * x[0] + x[1] * x[1] + x[2] * x[2] - 4);
}
/* HS34 [OPTI case 34] */
static void hs34(const double *x, double *f, double *g, double *h)
{
    (void)h;
    *f = -x[0];
    g[0] = -(x[1] - exp(x[0]));
    g[1] = -(x[2] - exp(x[1]));
}
/* HS35 [OPTI case 35] */
static void hs35(const double *x, double *f, double *g, double *h)
{
    (void)h;
    *f = 9 - 8 * x[0] - 6 * x[1] - 4 * x[2] + 2 * x[0] * x[0] + 2 * x[1] * x[1] + x[2] * x[2] +
         2 * x[0] * x[1] + 2 * x[0] * x[2];
    g[0] = -(3 - x[0] - x[1] - 2 * x[2]);
}
static void hs35_grad(const double *x, double *df, double *dg, double *dh)
{
    (void)dh;
    df[0] = -8 + 4 * x[0] + 2 * x[1] + 2 * x[2];
    df[1] = -6 + 4 * x[1] + 2 * x[0];
    df[2] = -4 + 2 * x[2] + 2 * x[0];
    dg[0] = 1;
    dg[1] = 1;
    dg[2] = 2;
}
/* HS36 [OPTI case 36] */
static void hs36(const double *x, double *f, double *g, double *h)
{
    (void)h;
    *f = -x[0] * x[1] * x[2];
    g[0] = -(72 - x[0] - 2 * x[1] - 2 * x[2]);
}
/* HS37 [OPTI case 37] */
static void hs37(const double *x, double *f, double *g, double *h)
{
    (void)h;
    *f = -x[0] * x[1] * x[2];
    g[0] = -(72 - x[0] - 2 * x[1] - 2 * x[2]);
    g[1] = -(x[0] + 2 * x[1] + 2 * x[2]);
}
/* HS38 [OPTI case 38]: Colville, bounds only */
static void hs38(const double *x, double *f, double *g, double *h)
{
    (void)g, (void)h;
    *f = 100 * sq(x[1] - x[0] * x[0]) + sq(1 - x[0]) + 90 * sq(x[3] - x[2] * x[2]) +
         sq(1 - x[2]) + 10.1 * (sq(x[1] - 1) + sq(x[3] - 1)) + 19.8 * (x[1] - 1) * (x[3] - 1);
}
/* HS39 [OPTI case 39] */
static void hs39(const double *x, double *f, double *g, double *h)
{
    (void)g;
    *f = -x[0];
    h[0] = x[1] - pow(x[0], 3) - x[2] * x[2];
    h[1] = x[0] * x[0] - x[1] - x[3] * x[3];
}
/* HS42 [OPTI case 42] */
static void hs42(const double *x, double *f, double *g, double *h)
{
    (void)g;
    *f = sq(x[0] - 1) + sq(x[1] - 2) + sq(x[2] - 3) + sq(x[3] - 4);
    h[0] = x[0] - 2;
    h[1] = x[2] * x[2] + x[3] * x[3] - 2;
}
/* HS43 [OPTI case 43] (Rosen–Suzuki) */
static void hs43(const double *x, double *f, double *g, double *h)
{
    (void)h;
    *f = x[0] * x[0] + x[1] * x[1] + 2 * x[2] * x[2] + x[3] * x[3] - 5 * x[0] - 5 * x[1] -
         21 * x[2] + 7 * x[3];
    g[0] = -(8 - x[0] * x[0] - x[1] * x[1] - x[2] * x[2] - x[3] * x[3] - x[0] + x[1] - x[2] + x[3]);
    g[1] = -(10 - x[0] * x[0] - 2 * x[1] * x[1] - x[2] * x[2] - 2 * x[3] * x[3] + x[0] + x[3]);
    g[2] = -(5 - 2 * x[0] * x[0] - x[1] * x[1] - x[2] * x[2] - 2 * x[0] + x[1] + x[3]);
}
/* HS44 [OPTI case 44] */
static void hs44(const double *x, double *f, double *g, double *h)
{
    (void)h;
    *f = x[0] - x[1] - x[2] - x[0] * x[2] + x[0] * x[3] + x[1] * x[2] - x[1] * x[3];
    g[0] = -(8 - x[0] - 2 * x[1]);
    g[1] = -(12 - 4 * x[0] - x[1]);
    g[2] = -(12 - 3 * x[0] - 4 * x[1]);
    g[3] = -(8 - 2 * x[2] - x[3]);
    g[4] = -(8 - x[2] - 2 * x[3]);
    g[5] = -(5 - x[2] - x[3]);
}
/* HS48 [OPTI case 48] */
static void hs48(const double *x, double *f, double *g, double *h)
{
    (void)g;
    *f = sq(x[0] - 1) + sq(x[1] - x[2]) + sq(x[3] - x[4]);
    h[0] = x[0] + x[1] + x[2] + x[3] + x[4] - 5;
    h[1] = x[2] - 2 * (x[3] + x[4]) + 3;
}
/* HS49 [OPTI case 49] */
static void hs49(const double *x, double *f, double *g, double *h)
{
    (void)g;
    *f = sq(x[0] - x[1]) + sq(x[2] - 1) + pow(x[3] - 1, 4) + pow(x[4] - 1, 6);
    h[0] = x[0] + x[1] + x[2] + 4 * x[3] - 7;
    h[1] = x[2] + 5 * x[4] - 6;
}
/* HS50 [OPTI case 50] */
static void hs50(const double *x, double *f, double *g, double *h)
{
    (void)g;
    *f = sq(x[0] - x[1]) + sq(x[1] - x[2]) + pow(x[2] - x[3], 4) + sq(x[3] - x[4]);
    h[0] = x[0] + 2 * x[1] + 3 * x[2] - 6;
    h[1] = x[1] + 2 * x[2] + 3 * x[3] - 6;
    h[2] = x[2] + 2 * x[3] + 3 * x[4] - 6;
}
/* HS65 [CUTE hs065.mod] */
static void hs65(const double *x, double *f, double *g, double *h)
{
    (void)h;
    *f = sq(x[0] - x[1]) + sq(x[0] + x[1] - 10) / 9 + sq(x[2] - 5);
    g[0] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] - 48;
}
/* HS66 [CUTE hs066.mod] */
static void hs66(const double *x, double *f, double *g, double *h)
{
    (void)h;
    *f = 0.2 * x[2] - 0.8 * x[0];
    g[0] = -(x[1] - exp(x[0]));
    g[1] = -(x[2] - exp(x[1]));
}
/* HS71 [CUTE hs071.mod] */
static void hs71(const double *x, double *f, double *g, double *h)
{
    *f = x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
    g[0] = -(x[0] * x[1] * x[2] * x[3] - 25);
    h[0] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3] - 40;
}
/* HS76 [CUTE hs076.mod] */
static void hs76(const double *x, double *f, double *g, double *h)
{
    (void)h;
    *f = x[0] * x[0] + 0.5 * x[1] * x[1] + x[2] * x[2] + 0.5 * x[3] * x[3] - x[0] * x[2] +
         x[2] * x[3] - x[0] - 3 * x[1] + x[2] - x[3];
    g[0] = -(5 - x[0] - 2 * x[1] - x[2] - x[3]);
    g[1] = -(4 - 3 * x[0] - x[1] - 2 * x[2] + x[3]);
    g[2] = -(x[1] + 4 * x[2] - 1.5);
}
/* HS100 [CUTE hs100.mod; G09] */
static void hs100(const double *x, double *f, double *g, double *h)
{
    (void)h;
    *f = sq(x[0] - 10) + 5 * sq(x[1] - 12) + pow(x[2], 4) + 3 * sq(x[3] - 11) +
         10 * pow(x[4], 6) + 7 * x[5] * x[5] + pow(x[6], 4) - 4 * x[5] * x[6] - 10 * x[5] -
         8 * x[6];
    g[0] = -(127 - 2 * x[0] * x[0] - 3 * pow(x[1], 4) - x[2] - 4 * x[3] * x[3] - 5 * x[4]);
    g[1] = -(282 - 7 * x[0] - 3 * x[1] - 10 * x[2] * x[2] - x[3] + x[4]);
    g[2] = -(196 - 23 * x[0] - x[1] * x[1] - 6 * x[5] * x[5] + 8 * x[6]);
    g[3] = -(-4 * x[0] * x[0] - x[1] * x[1] + 3 * x[0] * x[1] - 2 * x[2] * x[2] - 5 * x[5] +
             11 * x[6]);
}

#define I HS_INF
#define N2 {-I, -I}, {I, I}
#define N3 {-I, -I, -I}, {I, I, I}
#define N4 {-I, -I, -I, -I}, {I, I, I, I}
#define N5 {-I, -I, -I, -I, -I}, {I, I, I, I, I}
#define P3 {0, 0, 0}, {I, I, I}

/* id, n, m, r, x0, lower, upper, f*, fn, grad, f_alt, source */
static const hs_problem hs_problems[] = {
    {1, 2, 0, 0, {-2, 1}, {-I, -1.5}, {I, I}, 0, hs1, hs1_grad, NAN, "OPTI 1"},
    {2, 2, 0, 0, {-2, 1}, {-I, 1.5}, {I, I}, 0.0504261879, hs1, hs1_grad, 4.9412293, "OPTI 2"},
    {3, 2, 0, 0, {10, 1}, {-I, 0}, {I, I}, 0, hs3, hs3_grad, NAN, "OPTI 3"},
    {4, 2, 0, 0, {1.125, 0.125}, {1, 0}, {I, I}, 8.0 / 3, hs4, hs4_grad, NAN, "OPTI 4"},
    {5, 2, 0, 0, {0, 0}, {-1.5, -3}, {4, 3}, -0.8660254037844386 - 1.0471975511965976, hs5,
     hs5_grad, NAN, "OPTI 5"},
    {6, 2, 0, 1, {-1.2, 1}, N2, 0, hs6, hs6_grad, NAN, "OPTI 6"},
    {7, 2, 0, 1, {2, 2}, N2, -1.7320508075688772, hs7, NULL, NAN, "OPTI 7"},
    {10, 2, 1, 0, {-10, 10}, N2, -1, hs10, NULL, NAN, "OPTI 10"},
    {11, 2, 1, 0, {4.9, 0.1}, N2, -8.498464223, hs11, NULL, NAN, "OPTI 11"},
    {12, 2, 1, 0, {0, 0}, N2, -30, hs12, NULL, NAN, "OPTI 12"},
    {14, 2, 1, 1, {2, 2}, N2, 9 - 2.875 * 2.6457513110645906, hs14, NULL, NAN, "OPTI 14"},
    {15, 2, 2, 0, {-2, 1}, {-I, -I}, {0.5, I}, 306.5, hs15, NULL, 360.379767, "OPTI 15"},
    /* HS16's second local minimum, derived by hand: the vertex x1 = -0.5 (the
     * bound; x0 is moved onto it), x2 = 1/sqrt(2) (x1 + x2^2 = 0), where both
     * feasible directions raise f: f = 100(1/sqrt(2) - 1/4)^2 + 9/4 */
    {16, 2, 2, 0, {-2, 1}, {-0.5, -I}, {0.5, 1}, 0.25, hs16, NULL,
     100 * (0.70710678118654752 - 0.25) * (0.70710678118654752 - 0.25) + 2.25, "OPTI 16"},
    {18, 2, 2, 0, {2, 2}, {2, 0}, {50, 50}, 5, hs18, NULL, NAN, "OPTI 18"},
    /* HS20's second local minimum: the vertex x1 = -0.5 (the bound; x0 is
     * moved onto it), x1^2 + x2^2 = 1, f = 100(sqrt(0.75) - 1/4)^2 + 9/4 =
     * 40.1987298 (40.19873724, quoted before, is 7e-6 off; the published
     * minimum is its mirror image (0.5, sqrt(3)/2), 81.5 - 25 sqrt 3) */
    {20, 2, 3, 0, {-2, 1}, {-0.5, -I}, {0.5, I}, 81.5 - 25 * 1.7320508075688772, hs20, NULL,
     100 * (0.86602540378443865 - 0.25) * (0.86602540378443865 - 0.25) + 2.25, "OPTI 20"},
    {21, 2, 1, 0, {-1, -1}, {2, -50}, {50, 50}, -99.96, hs21, hs21_grad, NAN, "OPTI 21"},
    {22, 2, 2, 0, {2, 2}, N2, 1, hs22, NULL, NAN, "OPTI 22"},
    {23, 2, 5, 0, {3, 1}, {-50, -50}, {50, 50}, 2, hs23, NULL, NAN, "OPTI 23"},
    {24, 2, 3, 0, {1, 0.5}, {0, 0}, {I, I}, -1, hs24, NULL, NAN, "OPTI 24"},
    {26, 3, 0, 1, {-2.6, 2, 2}, N3, 0, hs26, NULL, NAN, "OPTI 26"},
    {27, 3, 0, 1, {2, 2, 2}, N3, 0.04, hs27, NULL, NAN, "OPTI 27"},
    {28, 3, 0, 1, {-4, 1, 1}, N3, 0, hs28, NULL, NAN, "OPTI 28"},
    {29, 3, 1, 0, {1, 1, 1}, N3, -16 * 1.4142135623730951, hs29, NULL, NAN, "OPTI 29"},
    {30, 3, 1, 0, {1, 1, 1}, {1, -10, -10}, {10, 10, 10}, 1, hs30, NULL, NAN, "OPTI 30"},
    {31, 3, 1, 0, {1, 1, 1}, {-10, 1, -10}, {10, 10, 1}, 6, hs31, NULL, NAN, "OPTI 31"},
    {32, 3, 1, 1, {0.1, 0.7, 0.2}, P3, 1, hs32, NULL, NAN, "OPTI 32"},
    {33, 3, 2, 0, {0, 0, 3}, {0, 0, 0}, {I, I, 5}, 1.4142135623730951 - 6, hs33, NULL, -4,
     "OPTI 33"},
    {34, 3, 2, 0, {0, 1.05, 2.9}, {0, 0, 0}, {100, 100, 10}, -0.83403244524795594, hs34, NULL,
     NAN, "OPTI 34 (f* = -ln ln 10)"},
    {35, 3, 1, 0, {0.5, 0.5, 0.5}, P3, 1.0 / 9, hs35, hs35_grad, NAN, "OPTI 35"},
    {36, 3, 1, 0, {10, 10, 10}, {0, 0, 0}, {20, 11, 42}, -3300, hs36, NULL, NAN, "OPTI 36"},
    {37, 3, 2, 0, {10, 10, 10}, {0, 0, 0}, {42, 42, 42}, -3456, hs37, NULL, NAN, "OPTI 37"},
    {38, 4, 0, 0, {-3, -1, -3, -1}, {-10, -10, -10, -10}, {10, 10, 10, 10}, 0, hs38, NULL, NAN,
     "OPTI 38"},
    {39, 4, 0, 2, {2, 2, 2, 2}, N4, -1, hs39, NULL, NAN, "OPTI 39"},
    {42, 4, 0, 2, {1, 1, 1, 1}, N4, 28 - 10 * 1.4142135623730951, hs42, NULL, NAN, "OPTI 42"},
    {43, 4, 3, 0, {0, 0, 0, 0}, N4, -44, hs43, NULL, NAN, "OPTI 43"},
    {44, 4, 6, 0, {0, 0, 0, 0}, {0, 0, 0, 0}, {I, I, I, I}, -15, hs44, NULL, NAN, "OPTI 44"},
    {48, 5, 0, 2, {3, 5, -3, 2, -2}, N5, 0, hs48, NULL, NAN, "OPTI 48"},
    {49, 5, 0, 2, {10, 7, 2, -3, 0.8}, N5, 0, hs49, NULL, NAN, "OPTI 49"},
    {50, 5, 0, 3, {35, -31, 11, 5, -5}, N5, 0, hs50, NULL, NAN, "OPTI 50"},
    {65, 3, 1, 0, {-5, 5, 0}, {-4.5, -4.5, -5}, {4.5, 4.5, 5}, 0.9535288567, hs65, NULL, NAN,
     "CUTE hs065"},
    {66, 3, 2, 0, {0, 1.05, 2.9}, {0, 0, 0}, {100, 100, 10}, 0.5181632741, hs66, NULL, NAN,
     "CUTE hs066"},
    {71, 4, 1, 1, {1, 5, 5, 1}, {1, 1, 1, 1}, {5, 5, 5, 5}, 17.0140173, hs71, NULL, NAN,
     "CUTE hs071"},
    {76, 4, 3, 0, {0.5, 0.5, 0.5, 0.5}, {0, 0, 0, 0}, {I, I, I, I}, -4.681818181, hs76, NULL, NAN,
     "CUTE hs076"},
    {100, 7, 4, 0, {1, 2, 0, 4, 0, 1, 1}, {-I, -I, -I, -I, -I, -I, -I}, {I, I, I, I, I, I, I},
     680.6300573, hs100, NULL, NAN, "CUTE hs100, G09"},
};
#undef I
#undef N2
#undef N3
#undef N4
#undef N5
#undef P3

#define HS_COUNT ((int)(sizeof hs_problems / sizeof hs_problems[0]))

/* The pass criterion of docs/theory/optimisers.md. */
static int hs_pass(const hs_problem *pb, double f, double max_violation)
{
    return fabs(f - pb->fstar) <= 1e-3 * fmax(1.0, fabs(pb->fstar)) && max_violation < 1e-3;
}

#endif
