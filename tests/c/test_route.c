/* test_route.c — the spline road against analytic truths: a hand-solved
 * natural spline, exact reproduction of straight lines, the O(h^4)
 * convergence of cubic-spline interpolation on a smooth road, the cursor
 * look-up against bisection, the level continuation, and the text reader. */
#include "check.h"
#include "route.h"

#include <stdlib.h>
#include <unistd.h>

#define PI 3.14159265358979323846

static vs_route *make(const double *x, const double *y, size_t n)
{
    vs_route *r = NULL;
    vs_error err;
    if (vs_route_new(x, y, n, VS_ROUTE_REFUSE, "test road", &r, &err) != VS_OK)
        fprintf(stderr, "unexpected: %s\n", err.message);
    return r;
}

static void test_hand_solved_spline(void)
{
    /* (0,0) (1,1) (2,0): m1 = -3, so on [0,1] S = 1.5x - 0.5x^3 */
    const double x[] = {0, 1, 2}, y[] = {0, 1, 0};
    vs_route *r = make(x, y, 3);
    double h, s;
    CHECK(vs_route_eval(r, NULL, 0.5, &h, &s) == 0);
    CHECK_NEAR(h, 0.6875, 1e-15);
    CHECK_NEAR(s, 1.5 - 1.5 * 0.25, 1e-15);
    vs_route_eval(r, NULL, 0.0, &h, &s);
    CHECK_NEAR(s, 1.5, 1e-15);
    vs_route_eval(r, NULL, 1.5, &h, &s); /* symmetric */
    CHECK_NEAR(h, 0.6875, 1e-15);
    CHECK_NEAR(s, -1.125, 1e-15);
    vs_route_free(r);
}

static void test_straight_line_exact(void)
{
    enum { N = 50 };
    double x[N], y[N];
    for (int i = 0; i < N; i++) {
        x[i] = i * 0.37 + (i % 3) * 0.05; /* uneven spacing */
        y[i] = 0.02 * x[i] - 0.1;
    }
    vs_route *r = make(x, y, N);
    vs_route_cursor cur = {0};
    for (double q = x[0]; q <= x[N - 1]; q += 0.011) {
        double h, s;
        vs_route_eval(r, &cur, q, &h, &s);
        CHECK_NEAR(h, 0.02 * q - 0.1, 1e-14);
        CHECK_NEAR(s, 0.02, 1e-13);
    }
    vs_route_free(r);
}

/* Max interior error of spline interpolation of sin on [0, 2π·3] with n knots,
 * measured away from the ends (the natural end condition is O(h^2) there). */
static double sine_error(int n, double *slope_error)
{
    const double L = 6 * PI;
    double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y);
    for (int i = 0; i < n; i++) {
        x[i] = L * i / (n - 1);
        y[i] = sin(x[i]);
    }
    vs_route *r = make(x, y, (size_t)n);
    double worst = 0, worst_slope = 0;
    vs_route_cursor cur = {0};
    for (double q = 2 * PI; q <= 4 * PI; q += 0.001) {
        double h, s;
        vs_route_eval(r, &cur, q, &h, &s);
        worst = fmax(worst, fabs(h - sin(q)));
        worst_slope = fmax(worst_slope, fabs(s - cos(q)));
    }
    vs_route_free(r);
    free(x);
    free(y);
    *slope_error = worst_slope;
    return worst;
}

static void test_fourth_order_convergence(void)
{
    double s1, s2, s3;
    double e1 = sine_error(61, &s1), e2 = sine_error(121, &s2), e3 = sine_error(241, &s3);
    /* halving h divides the height error by 2^4 = 16 and the slope error by 2^3 */
    printf("spline sin errors: %.3g %.3g %.3g (ratios %.2f %.2f); slope ratios %.2f %.2f\n",
           e1, e2, e3, e1 / e2, e2 / e3, s1 / s2, s2 / s3);
    CHECK_NEAR(e1 / e2, 16.0, 16.0 * 0.15);
    CHECK_NEAR(e2 / e3, 16.0, 16.0 * 0.15);
    CHECK_NEAR(s1 / s2, 8.0, 8.0 * 0.15);
    CHECK_NEAR(s2 / s3, 8.0, 8.0 * 0.15);
}

static void test_knots_and_slope_consistency(void)
{
    enum { N = 400 };
    double x[N], y[N];
    unsigned seed = 12345;
    double xi = 0;
    for (int i = 0; i < N; i++) {
        seed = seed * 1103515245u + 12345u;
        xi += 0.05 + (seed >> 16) % 100 * 0.002;
        x[i] = xi;
        y[i] = 0.03 * sin(xi * 3.0) + ((seed >> 8) % 7) * 0.001;
    }
    vs_route *r = make(x, y, N);
    for (int i = 0; i < N; i++)
        CHECK_NEAR(vs_route_height(r, NULL, x[i]), y[i], 1e-14);
    /* the slope is the derivative of the height: central difference, error O(d^2) */
    const double d = 1e-6;
    for (double q = x[0] + 0.01; q < x[N - 1] - 0.01; q += 0.173) {
        double h, s;
        vs_route_eval(r, NULL, q, &h, &s);
        double fd = (vs_route_height(r, NULL, q + d) - vs_route_height(r, NULL, q - d)) / (2 * d);
        CHECK_NEAR(s, fd, 1e-5 * (1 + fabs(s)));
    }
    vs_route_free(r);
}

static void test_cursor_equals_bisection(void)
{
    enum { N = 10000 };
    double *x = malloc(N * sizeof *x), *y = malloc(N * sizeof *y);
    for (int i = 0; i < N; i++) {
        x[i] = 0.01 * i;
        y[i] = 0.01 * cos(0.7 * i);
    }
    vs_route *r = make(x, y, N);
    vs_route_cursor cur = {0};
    int mismatches = 0;
    /* advancing in small steps, then big jumps back and forth */
    double q = -1.0;
    for (int k = 0; k < 30000; k++) {
        q += (k % 1000 == 999) ? -37.3 : 0.0043;
        if (k % 5000 == 4999) q += 61.7;
        double h1, s1, h2, s2;
        int w1 = vs_route_eval(r, &cur, q, &h1, &s1);
        int w2 = vs_route_eval(r, NULL, q, &h2, &s2);
        if (w1 != w2 || h1 != h2 || s1 != s2) mismatches++;
    }
    CHECK(mismatches == 0);
    vs_route_free(r);
    free(x);
    free(y);
}

static void test_level_beyond_ends(void)
{
    const double x[] = {0, 1, 2, 3}, y[] = {0.1, 0.3, -0.2, 0.05};
    vs_route *r = make(x, y, 4);
    double h, s;
    CHECK(vs_route_eval(r, NULL, -5, &h, &s) == -1);
    CHECK_NEAR(h, 0.1, 0);
    CHECK_NEAR(s, 0, 0);
    CHECK(vs_route_eval(r, NULL, 3.5, &h, &s) == 1);
    CHECK_NEAR(h, 0.05, 0);
    CHECK_NEAR(s, 0, 0);
    CHECK(vs_route_eval(r, NULL, 3.0, &h, &s) == 0);
    CHECK_NEAR(h, 0.05, 1e-15);
    vs_route_free(r);
}

static void test_sorting_and_duplicates(void)
{
    const double x[] = {2, 0, 1, 1, 3}, y[] = {4, 0, 1, 2, 9};
    vs_route *r = NULL;
    vs_error err;
    CHECK(vs_route_new(x, y, 5, VS_ROUTE_REFUSE, "editor road", &r, &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "editor road: x = 1 appears more than once with different heights, "
                                "y = 1 (point 3) and y = 2 (point 4)");
    CHECK(vs_route_new(x, y, 5, VS_ROUTE_NUDGE, "editor road", &r, &err) == VS_OK);
    CHECK(r->nudged == 1);
    CHECK_NEAR(r->x[0], 0, 0);
    CHECK_NEAR(r->x[1], 1, 0);
    CHECK_NEAR(r->x[2], 1 + VS_ROUTE_NUDGE_REL, 1e-15); /* the later point moves */
    CHECK_NEAR(r->y[2], 2, 0);                          /* stable: input order kept */
    CHECK_NEAR(r->y[3], 4, 0);
    vs_route_free(r);

    const double x2[] = {0, 1}, y2[] = {0, 0};
    CHECK(vs_route_new(x2, y2, 2, VS_ROUTE_NUDGE, "short", &r, &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "short: 2 points, a road needs at least 3");
    const double x3[] = {0, 1, NAN}, y3[] = {0, 0, 0};
    CHECK(vs_route_new(x3, y3, 3, VS_ROUTE_NUDGE, "nan road", &r, &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "point 3");
    const double x4[] = {0, 1, 2}, y4[] = {0, 1e300, 0};
    CHECK(vs_route_new(x4, y4, 3, VS_ROUTE_NUDGE, "huge road", &r, &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "not a road");
}

static void test_text_reader(void)
{
    const char good[] = "# a road\n0 0\n1.5,0.01\n  3\t-0.02  # trailing comment\n\n4 , 0\r\n5e0 1e-3";
    vs_profile p;
    vs_error err;
    CHECK(vs_profile_parse_text(good, sizeof good - 1, "good.txt", &p, &err) == VS_OK);
    CHECK(p.n == 5);
    if (p.n == 5) {
        CHECK_NEAR(p.x[1], 1.5, 0);
        CHECK_NEAR(p.y[1], 0.01, 0);
        CHECK_NEAR(p.y[2], -0.02, 0);
        CHECK_NEAR(p.x[3], 4, 0);
        CHECK_NEAR(p.y[4], 1e-3, 0);
    }
    vs_profile_free(&p);

    const char *bad[] = {"0 0\n1 x\n", "0 0\n1\n", "0 0\n1 2 3\n", "0 0\n1,,2\n", "0 0\n1 nan\n",
                         "0 0\n1 1e999\n"};
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
        CHECK(vs_profile_parse_text(bad[i], strlen(bad[i]), "bad.txt", &p, &err) == VS_ERR_FORMAT);
        CHECK_CONTAINS(err.message, "bad.txt:2:");
    }
    CHECK(vs_profile_parse_text("# nothing\n", 10, "empty.txt", &p, &err) == VS_ERR_FORMAT);
    CHECK_CONTAINS(err.message, "empty.txt: no road points");

    char path[] = "/tmp/vs_route_testXXXXXX";
    int fd = mkstemp(path);
    CHECK(fd >= 0);
    FILE *f = fdopen(fd, "w");
    for (int i = 0; i < 100000; i++) /* a measured-road sized file */
        fprintf(f, "%d %.6f\n", i, 0.001 * (i % 17));
    fclose(f);
    CHECK(vs_profile_read_text(path, &p, &err) == VS_OK);
    CHECK(p.n == 100000);
    if (p.n == 100000)
        CHECK_NEAR(p.y[99999], 0.001 * (99999 % 17), 1e-12);
    vs_profile_free(&p);
    unlink(path);
    CHECK(vs_profile_read_text("/nonexistent/road.txt", &p, &err) == VS_ERR_IO);
    CHECK_CONTAINS(err.message, "/nonexistent/road.txt");
}

int main(void)
{
    test_hand_solved_spline();
    test_straight_line_exact();
    test_fourth_order_convergence();
    test_knots_and_slope_consistency();
    test_cursor_equals_bisection();
    test_level_beyond_ends();
    test_sorting_and_duplicates();
    test_text_reader();
    return check_summary("test_route");
}
