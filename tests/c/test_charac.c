/* test_charac.c — characteristics against an independent formulation.
 *
 * docs/theory/model.md writes F(x) with break-point formulas (2.1-2.6). The same function
 * is the integral of its piecewise-constant slope from 0 to x; the tests
 * compute that integral interval by interval (an independent route to the same
 * numbers) and compare. */
#include "charac.h"
#include "check.h"

static const double X[6] = {-5, -2.5, -0.2, 0.55, 2.5, 5};
static const double C[6] = {2000, 3310, 16175, 11818, 37368, 20000};

/* slope of the characteristic on (a, b), a segment that lies inside one piece */
static double piece_slope(double mid)
{
    if (mid < X[1]) return C[0];
    if (mid < X[2]) return C[1];
    if (mid < 0) return C[2];
    if (mid < X[3]) return C[3];
    if (mid < X[4]) return C[4];
    return C[5];
}

/* F(x) = integral from 0 to x of the slope, summed exactly over the pieces */
static double integral_force(double x)
{
    const double breaks[] = {X[1], X[2], 0.0, X[3], X[4]};
    double lo = x < 0 ? x : 0, hi = x < 0 ? 0 : x, total = 0, a = lo;
    for (int k = 0; k <= 5; k++) {
        double b = k < 5 ? breaks[k] : hi;
        if (b <= a) continue;
        if (b > hi) b = hi;
        total += piece_slope(0.5 * (a + b)) * (b - a);
        a = b;
        if (a >= hi) break;
    }
    return x < 0 ? -total : total;
}

static void test_eval_matches_integral(void)
{
    vs_charac ch;
    vs_error err;
    CHECK(vs_charac_init(&ch, X, C, "damper", &err) == VS_OK);
    for (double x = -8.0; x <= 8.0; x += 0.0137) {
        double want = integral_force(x);
        CHECK_NEAR(vs_charac_eval(&ch, x), want, 1e-9 * (1 + fabs(want)));
    }
    /* values at the break points, by hand: F(x3) = c3 x3, F(x4) = c4 x4 */
    CHECK_NEAR(vs_charac_eval(&ch, -0.2), 16175 * -0.2, 1e-9);
    CHECK_NEAR(vs_charac_eval(&ch, 0.55), 11818 * 0.55, 1e-9);
    CHECK_NEAR(vs_charac_eval(&ch, 0.0), 0.0, 0.0);
    /* beyond x1 and x6 the end slopes continue */
    CHECK_NEAR(vs_charac_eval(&ch, -10) - vs_charac_eval(&ch, -9), -2000, 1e-8);
    CHECK_NEAR(vs_charac_eval(&ch, 10) - vs_charac_eval(&ch, 9), 20000, 1e-8);
}

static void test_continuity(void)
{
    vs_charac ch;
    CHECK(vs_charac_init(&ch, X, C, "damper", NULL) == VS_OK);
    const double bp[] = {X[1], X[2], 0.0, X[3], X[4]};
    for (int k = 0; k < 5; k++) {
        double l = vs_charac_eval(&ch, bp[k] - 1e-12), r = vs_charac_eval(&ch, bp[k] + 1e-12);
        CHECK_NEAR(l, r, 1e-6); /* max slope 37368 N/m x 2e-12 m, plus rounding */
    }
}

static void test_slope(void)
{
    vs_charac ch;
    CHECK(vs_charac_init(&ch, X, C, "damper", NULL) == VS_OK);
    CHECK_NEAR(vs_charac_slope(&ch, -6), 2000, 0);
    CHECK_NEAR(vs_charac_slope(&ch, -1), 3310, 0);
    CHECK_NEAR(vs_charac_slope(&ch, -0.1), 16175, 0);
    CHECK_NEAR(vs_charac_slope(&ch, 0.1), 11818, 0);
    CHECK_NEAR(vs_charac_slope(&ch, 1), 37368, 0);
    CHECK_NEAR(vs_charac_slope(&ch, 6), 20000, 0);
}

static void test_linear_and_zero(void)
{
    vs_charac ch;
    vs_error err;
    CHECK(vs_charac_linear(&ch, 288e3, 0.3, &err) == VS_OK);
    for (double x = -1; x <= 1; x += 0.01)
        CHECK_NEAR(vs_charac_eval(&ch, x), 288e3 * x, 1e-7);
    CHECK(vs_charac_linear(&ch, 1, 0, &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "span = 0");
    vs_charac_zero(&ch);
    CHECK(vs_charac_is_zero(&ch));
    CHECK_NEAR(vs_charac_eval(&ch, 0.7), 0, 0);
    CHECK_NEAR(vs_charac_eval(&ch, -7), 0, 0);
}

static void test_scaling(void)
{
    vs_charac ch, scaled;
    vs_error err;
    CHECK(vs_charac_init(&ch, X, C, "damper", NULL) == VS_OK);
    const double fc[6] = {2, 2, 2, 0.5, 0.5, 0.5};
    CHECK(vs_charac_scale(&ch, NULL, fc, "damper", &scaled, &err) == VS_OK);
    for (double x = -6; x <= 6; x += 0.1) {
        double f = vs_charac_eval(&ch, x);
        CHECK_NEAR(vs_charac_eval(&scaled, x), x < 0 ? 2 * f : 0.5 * f, 1e-8);
    }
    /* scaling x3 by 20 puts it beyond x2: refused, not clamped */
    const double fx[6] = {1, 1, 20, 1, 1, 1};
    CHECK(vs_charac_scale(&ch, fx, NULL, "damper of axle 1", &scaled, &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "damper of axle 1");
    CHECK_CONTAINS(err.message, "out of order");
    CHECK_CONTAINS(err.message, "x2 = -2.5");
}

static void test_invalid(void)
{
    vs_charac ch;
    vs_error err;
    double x[6], c[6];
    for (int i = 0; i < 6; i++) { x[i] = X[i]; c[i] = C[i]; }

    x[2] = 0.0;
    CHECK(vs_charac_init(&ch, x, c, "spring", &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "x3 = 0 must be < 0");
    x[2] = X[2];

    x[3] = -0.1;
    CHECK(vs_charac_init(&ch, x, c, "spring", &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "spring");
    x[3] = X[3];

    x[4] = x[5];
    CHECK(vs_charac_init(&ch, x, c, "bump stop", &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "x5 = 5 >= x6 = 5");
    x[4] = X[4];

    c[3] = NAN;
    CHECK(vs_charac_init(&ch, x, c, "tyre", &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "c4");
    c[3] = C[3];

    x[0] = -INFINITY;
    CHECK(vs_charac_init(&ch, x, c, "tyre", &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "x1 = -inf");
}

int main(void)
{
    test_eval_matches_integral();
    test_continuity();
    test_slope();
    test_linear_and_zero();
    test_scaling();
    test_invalid();
    return check_summary("test_charac");
}
