/* test_road_gen.c — the road generators against their geometry, and the
 * ISO 8608 synthesis against the variance formula, a direct cosine sum and
 * its spectrum (docs/theory/ride-comfort.md, "ISO 8608 road roughness"). */
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L /* clock_gettime; the CMake tree defines it too */
#endif

#include <fftw3.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "check.h"
#include "road_gen.h"

#define PI 3.14159265358979323846

/* ---- helpers ---------------------------------------------------------------- */

/* Every road: x starts at 0 and increases strictly; level at 0 up to lead_in;
 * level at y_end from x_end - run_out to the end; x_end = total length. */
static void check_road(const vs_profile *p, double lead_in, double run_out, double y_end,
                       double total)
{
    CHECK(p->n >= 4);
    if (p->n < 4)
        return;
    CHECK(p->x[0] == 0);
    CHECK(p->y[0] == 0);
    size_t bad = 0;
    for (size_t i = 1; i < p->n; i++)
        bad += !(p->x[i] > p->x[i - 1]);
    CHECK(bad == 0);
    CHECK_NEAR(p->x[p->n - 1], total, 1e-12 * total);
    size_t in_lead = 0, in_run = 0, off = 0;
    for (size_t i = 0; i < p->n; i++) {
        if (p->x[i] <= lead_in) {
            in_lead++;
            off += p->y[i] != 0;
        }
        if (p->x[i] >= total - run_out * (1 - 1e-12)) {
            in_run++;
            off += !(fabs(p->y[i] - y_end) <= 1e-12);
        }
    }
    CHECK(in_lead >= 2); /* at least two points: slope 0 at the start */
    CHECK(in_run >= 2);
    CHECK(off == 0);
}

typedef double (*truth_fn)(double x, const double *q);

/* Largest |profile y - truth| at the sample points. */
static double max_point_error(const vs_profile *p, truth_fn f, const double *q)
{
    double e = 0;
    for (size_t i = 0; i < p->n; i++)
        e = fmax(e, fabs(p->y[i] - f(p->x[i], q)));
    return e;
}

/* A natural cubic spline (independent of route.c) through p, evaluated at 7
 * points inside every interval: the largest |spline - truth|. This is how the
 * profiles will be used, so it measures whether the sampling is dense enough. */
static double max_spline_error(const vs_profile *p, truth_fn f, const double *q)
{
    size_t n = p->n;
    double *m = calloc(n, sizeof *m), *c = calloc(n, sizeof *c), *d = calloc(n, sizeof *d);
    const double *x = p->x, *y = p->y;
    /* Thomas algorithm for h[i-1] m[i-1] + 2(h[i-1]+h[i]) m[i] + h[i] m[i+1] = r[i] */
    for (size_t i = 1; i + 1 < n; i++) {
        double h0 = x[i] - x[i - 1], h1 = x[i + 1] - x[i];
        double r = 6 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
        double b = 2 * (h0 + h1) - (i > 1 ? h0 * c[i - 1] : 0);
        c[i] = h1 / b;
        d[i] = (r - (i > 1 ? h0 * d[i - 1] : 0)) / b;
    }
    for (size_t i = n - 2; i >= 1; i--) {
        m[i] = d[i] - c[i] * m[i + 1];
        if (i == 1)
            break;
    }
    double e = 0;
    for (size_t i = 0; i + 1 < n; i++) {
        double h = x[i + 1] - x[i];
        for (int k = 1; k <= 7; k++) {
            double t = x[i] + h * k / 8.0, a = (x[i + 1] - t) / h, b = 1 - a;
            double s = a * y[i] + b * y[i + 1] +
                       ((a * a * a - a) * m[i] + (b * b * b - b) * m[i + 1]) * h * h / 6;
            e = fmax(e, fabs(s - f(t, q)));
        }
    }
    free(m);
    free(c);
    free(d);
    return e;
}

/* ---- truths from the header's formulas ---------------------------------------- */

static double ramp_truth(double x, const double *q) /* lead, len, rise */
{
    if (x <= q[0])
        return 0;
    if (x >= q[0] + q[1])
        return q[2];
    return q[2] * (x - q[0]) / q[1];
}

static double step_truth(double x, const double *q) /* lead, height, transition */
{
    if (x <= q[0])
        return 0;
    if (x >= q[0] + q[2])
        return q[1];
    return q[1] * (1 - cos(PI * (x - q[0]) / q[2])) / 2;
}

static double sine_truth(double x, const double *q) /* lead, amp, wavelength, cycles */
{
    double s = x - q[0];
    if (s <= 0)
        return 0;
    if (s >= q[2] * q[3])
        s = q[2] * q[3];
    return q[1] * sin(2 * PI * s / q[2]);
}

static double circle_truth(double x, const double *q) /* lead, radius */
{
    double xc = q[0] + q[1], d = x - xc;
    return fabs(d) < q[1] ? sqrt(q[1] * q[1] - d * d) : 0;
}

static double trapezoid_truth(double x, const double *q) /* lead, h, up, top, down */
{
    double a = q[0], b = a + q[2], c = b + q[3], d = c + q[4];
    if (x <= a || x >= d)
        return 0;
    if (x < b)
        return q[1] * (x - a) / q[2];
    if (x <= c)
        return q[1];
    return q[1] * (d - x) / q[4];
}

static double ditch_truth(double x, const double *q) /* lead, depth, dw, gap, bh, bw */
{
    double a = q[0], b = a + q[2] + q[3];
    if (x > a && x < a + q[2])
        return -q[1] * (1 - cos(2 * PI * (x - a) / q[2])) / 2;
    if (x > b && x < b + q[5])
        return q[4] * (1 - cos(2 * PI * (x - b) / q[5])) / 2;
    return 0;
}

/* ---- obstacles ----------------------------------------------------------------- */

static void test_level(void)
{
    vs_profile p;
    vs_error err = {0};
    CHECK(vs_road_level(10, 0.3, &p, &err) == VS_OK);
    CHECK(p.n == 35); /* ceil(10/0.3) = 34 intervals */
    check_road(&p, 10, 10, 0, 10);
    CHECK(p.x[1] <= 0.3);
    vs_profile_free(&p);
    CHECK(vs_road_level(2200, 0.05, &p, &err) == VS_OK);
    CHECK(p.n == 44001); /* 2200/0.05 is 44000 + 7e-12 in binary: not 44001 intervals */
    vs_profile_free(&p);
}

static void test_ramp(void)
{
    vs_profile p;
    vs_error err = {0};
    double q[] = {5, 2, 0.1};
    CHECK(vs_road_ramp(5, 2, 0.1, 8, &p, &err) == VS_OK);
    check_road(&p, 5, 8, 0.1, 15);
    CHECK_NEAR(max_point_error(&p, ramp_truth, q), 0, 1e-12);
    /* corners refined: a point within VS_ROAD_CORNER_DX either side of x = 5 */
    size_t near = 0;
    for (size_t i = 0; i < p.n; i++)
        near += fabs(p.x[i] - 5) > 0 && fabs(p.x[i] - 5) <= VS_ROAD_CORNER_DX * (1 + 1e-9);
    if (near != 2)
        for (size_t i = 0; i < p.n; i++)
            if (fabs(p.x[i] - 5) < 3e-3)
                printf("  x - 5 = %.6g\n", p.x[i] - 5);
    CHECK(near == 2);
    double es = max_spline_error(&p, ramp_truth, q);
    printf("ramp 0.1 m over 2 m: %zu points, spline error %.3g m\n", p.n, es);
    CHECK_NEAR(es, 0, 0.05 * VS_ROAD_CORNER_DX / 8); /* slope jump x spacing / 8 */
    vs_profile_free(&p);
}

static void test_step(void)
{
    vs_profile p;
    vs_error err = {0};
    double q[] = {3, -0.08, VS_ROAD_STEP_TRANSITION};
    CHECK(vs_road_step(3, -0.08, VS_ROAD_STEP_TRANSITION, 4, &p, &err) == VS_OK);
    check_road(&p, 3, 4, -0.08, 7.005);
    CHECK_NEAR(max_point_error(&p, step_truth, q), 0, 1e-12);
    double es = max_spline_error(&p, step_truth, q);
    printf("step 80 mm in 5 mm: %zu points, spline error %.3g m\n", p.n, es);
    CHECK_NEAR(es, 0, 0.5e-3 * 0.08); /* 0.05 % of the height */
    vs_profile_free(&p);
}

static void test_sine(void)
{
    vs_profile p;
    vs_error err = {0};
    double q[] = {4, 0.05, 2, 3};
    CHECK(vs_road_sine(4, 0.05, 2, 3, 6, &p, &err) == VS_OK);
    check_road(&p, 4, 6, 0, 16);
    CHECK_NEAR(max_point_error(&p, sine_truth, q), 0, 1e-12);
    double es = max_spline_error(&p, sine_truth, q);
    printf("sine 50 mm x 2 m x 3: %zu points, spline error %.3g m\n", p.n, es);
    CHECK_NEAR(es, 0, 1e-5); /* slope jump 0.157 at the ends */
    vs_profile_free(&p);
    /* half a cycle: ends at height 0 too; 1.25 cycles: level at the crest */
    CHECK(vs_road_sine(1, 0.02, 1, 1.25, 2, &p, &err) == VS_OK);
    check_road(&p, 1, 2, 0.02, 4.25);
    vs_profile_free(&p);
}

static void test_half_round(void)
{
    vs_profile p;
    vs_error err = {0};
    double r = 0.2, lead = 20, q[] = {lead, r};
    CHECK(vs_road_half_round(lead, r, 30, 1e-3, &p, &err) == VS_OK);
    check_road(&p, lead, 30, 0, lead + 2 * r + 30);
    double xc = lead + r, peak = 0, ecirc = 0, eradius = 0;
    size_t on = 0;
    for (size_t i = 0; i < p.n; i++) {
        double d = p.x[i] - xc;
        peak = fmax(peak, p.y[i]);
        if (fabs(d) <= r) {
            on++;
            /* every point of the bump, the feet included, lies on the circle */
            eradius = fmax(eradius, fabs(hypot(d, p.y[i]) - r));
            /* heights from the formula where it is well conditioned (not at the
             * feet, where |d| = R to rounding and sqrt amplifies it) */
            if (fabs(d) < r * (1 - 1e-9))
                ecirc = fmax(ecirc, fabs(p.y[i] - sqrt(r * r - d * d)));
        }
    }
    CHECK(on == 630 + 1); /* ceil(pi R/dx) = 629 intervals, made even: crest sampled */
    CHECK_NEAR(ecirc, 0, 1e-12);
    CHECK_NEAR(eradius, 0, 1e-12);
    CHECK_NEAR(peak, r, 1e-12);
    double es = max_spline_error(&p, circle_truth, q);
    printf("half-round R 0.2, dx 1 mm: %zu points, spline error %.3g m\n", p.n, es);
    CHECK_NEAR(es, 0, 0.35e-3); /* the vertical flanks: ~0.32 dx, see road_gen.h */
    vs_profile_free(&p);

    /* a coarse dx still gives at least 16 intervals */
    CHECK(vs_road_half_round(1, 0.2, 1, 1, &p, &err) == VS_OK);
    check_road(&p, 1, 1, 0, 2.4);
    vs_profile_free(&p);
}

static void test_trapezoid(void)
{
    vs_profile p;
    vs_error err = {0};
    double q[] = {10, 0.15, 0.6, 1.0, 0.3};
    CHECK(vs_road_trapezoid(10, 0.15, 0.6, 1.0, 0.3, 12, &p, &err) == VS_OK);
    check_road(&p, 10, 12, 0, 23.9);
    CHECK_NEAR(max_point_error(&p, trapezoid_truth, q), 0, 1e-12);
    double es = max_spline_error(&p, trapezoid_truth, q);
    printf("trapezoid 150 mm: %zu points, spline error %.3g m\n", p.n, es);
    CHECK_NEAR(es, 0, 0.5 * VS_ROAD_CORNER_DX / 8); /* largest slope jump 0.5 */
    vs_profile_free(&p);
    /* no top: a triangle */
    double q2[] = {1, 0.1, 0.5, 0, 0.5};
    CHECK(vs_road_trapezoid(1, 0.1, 0.5, 0, 0.5, 1, &p, &err) == VS_OK);
    check_road(&p, 1, 1, 0, 3);
    CHECK_NEAR(max_point_error(&p, trapezoid_truth, q2), 0, 1e-12);
    vs_profile_free(&p);
}

static void test_ditch_bump(void)
{
    vs_profile p;
    vs_error err = {0};
    double q[] = {15, 0.3, 1.5, 0.5, 0.3, 0.6};
    CHECK(vs_road_ditch_bump(15, 0.3, 1.5, 0.5, 0.3, 0.6, 20, &p, &err) == VS_OK);
    check_road(&p, 15, 20, 0, 37.6);
    CHECK_NEAR(max_point_error(&p, ditch_truth, q), 0, 1e-12);
    double lo = 0, hi = 0;
    for (size_t i = 0; i < p.n; i++) {
        lo = fmin(lo, p.y[i]);
        hi = fmax(hi, p.y[i]);
    }
    CHECK_NEAR(lo, -0.3, 1e-12); /* ditch bottom and bump top are sampled exactly */
    CHECK_NEAR(hi, 0.3, 1e-12);
    double es = max_spline_error(&p, ditch_truth, q);
    printf("ditch 0.3x1.5 + bump 0.3x0.6: %zu points, spline error %.3g m\n", p.n, es);
    CHECK_NEAR(es, 0, 1e-5);
    vs_profile_free(&p);
    double q0[] = {1, 0.1, 1, 0, 0.1, 1};
    CHECK(vs_road_ditch_bump(1, 0.1, 1, 0, 0.1, 1, 1, &p, &err) == VS_OK);
    check_road(&p, 1, 1, 0, 4);
    CHECK_NEAR(max_point_error(&p, ditch_truth, q0), 0, 1e-12);
    vs_profile_free(&p);
}

/* ---- ISO 8608 -------------------------------------------------------------------- */

/* splitmix64 written from its published definition (Steele, Lea, Flood 2014). */
static uint64_t sm_state;
static uint64_t sm_next(void)
{
    uint64_t z = (sm_state += UINT64_C(0x9E3779B97F4A7C15));
    z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
    return z ^ (z >> 31);
}

static double variance(const double *h, size_t n)
{
    double s = 0, s2 = 0;
    for (size_t i = 0; i < n; i++)
        s += h[i];
    double mean = s / (double)n;
    for (size_t i = 0; i < n; i++)
        s2 += (h[i] - mean) * (h[i] - mean);
    return s2 / (double)n;
}

static vs_iso8608 road_22km(double gd, uint64_t seed)
{
    return (vs_iso8608){.gd_n0 = gd, .length = 2200, .dx = 0.05, .n_min = 0.01, .n_max = 4,
                        .fade = 50, .lead_in = 20, .run_out = 30, .seed = seed};
}

static void test_iso_classes(void)
{
    double gd;
    vs_error err = {0};
    const char *cls[] = {"A", "b", "C", "D", "E", "F", "G", "H"};
    double want[] = {16, 64, 256, 1024, 4096, 16384, 65536, 262144};
    for (int i = 0; i < 8; i++) {
        CHECK(vs_iso8608_class_gd(cls[i], &gd, &err) == VS_OK);
        CHECK_REL(gd, want[i] * 1e-6, 1e-15);
    }
}

static void test_iso_direct_sum(void)
{
    /* PRNG pinned to the published splitmix64 outputs for seed 0 */
    sm_state = 0;
    CHECK(sm_next() == UINT64_C(0xE220A8397B1DCDAF));
    CHECK(sm_next() == UINT64_C(0x6E789E6AA1B965F4));
    CHECK(sm_next() == UINT64_C(0x06C45D188009454F));

    /* small case: N = 128, harmonics i = 3..38 (n 0.234..2.97 cycle/m) */
    vs_iso8608 p = {.gd_n0 = 256e-6, .length = 12.8, .dx = 0.1, .n_min = 0.2, .n_max = 3,
                    .fade = 2, .lead_in = 1, .run_out = 1, .seed = 12345};
    vs_profile f, r;
    vs_error err = {0};
    CHECK(vs_road_iso8608_field(&p, &f, &err) == VS_OK);
    CHECK(f.n == 128);
    double amp[40], phi[40], e = 0;
    sm_state = p.seed;
    for (int i = 1; i <= 38; i++) {
        double n = i / p.length, g = p.gd_n0 * pow(n / 0.1, -2);
        amp[i] = sqrt(2 * g / p.length);
        phi[i] = 2 * PI * (double)(sm_next() >> 11) * 0x1.0p-53;
    }
    for (size_t k = 0; k < f.n; k++) {
        double x = 0.1 * (double)k, h = 0;
        for (int i = 3; i <= 38; i++)
            h += amp[i] * cos(2 * PI * (i / p.length) * x + phi[i]);
        e = fmax(e, fabs(f.y[k] - h));
        CHECK_NEAR(f.x[k], x, 1e-12);
    }
    printf("iso8608 FFT vs direct cosine sum (128 points): max diff %.3g m\n", e);
    CHECK_NEAR(e, 0, 1e-12); /* brief asks 1e-9; the FFT is good to rounding */

    /* the road is the field, faded, after a level lead-in */
    CHECK(vs_road_iso8608(&p, &r, &err) == VS_OK);
    check_road(&r, 1, 1, 0, 1 + 12.8 + 1);
    size_t m_in = 10, mism = 0;
    for (size_t k = 0; k <= 128; k++) {
        double s = 0.1 * (double)k, w = 1;
        if (s < 2)
            w = (1 - cos(PI * s / 2)) / 2;
        else if (12.8 - s < 2)
            w = (1 - cos(PI * (12.8 - s) / 2)) / 2;
        mism += !(fabs(r.y[m_in + k] - w * f.y[k % 128]) <= 1e-15);
        mism += !(fabs(r.x[m_in + k] - (1 + s)) <= 1e-12);
    }
    CHECK(mism == 0);
    vs_profile_free(&f);
    vs_profile_free(&r);
}

/* Euler-Maclaurin: sum_{i=a}^{b} i^-2 - int_a^b i^-2 di
 *   = (a^-2 + b^-2)/2 + (2a^-3 - 2b^-3)/12 - (24a^-5 - 24b^-5)/720 + ... */
static double em_excess(double a, double b)
{
    return (1 / (a * a) + 1 / (b * b)) / 2 + (2 / (a * a * a) - 2 / (b * b * b)) / 12 -
           (24 / pow(a, 5) - 24 / pow(b, 5)) / 720;
}

static void test_iso_variance(void)
{
    const char *cls[] = {"A", "B", "C", "D", "E"};
    vs_error err = {0};
    for (int c = 0; c < 5; c++) {
        double gd;
        vs_iso8608_class_gd(cls[c], &gd, &err);
        vs_iso8608 p = road_22km(gd, 2024 + c);
        vs_profile f, r;
        CHECK(vs_road_iso8608_field(&p, &f, &err) == VS_OK);
        CHECK(vs_road_iso8608(&p, &r, &err) == VS_OK);
        /* sigma^2 = Gd(n0) n0^2 (1/n_min - 1/n_max)  (docs/theory/ride-comfort.md) */
        double s2 = gd * 0.01 * (1 / 0.01 - 1 / 4.0);
        /* the harmonic sum's exact variance: sum_i Gd(n_i) dn, i = 22..8800 */
        double dn = 1 / 2200.0, sum = 0;
        for (int i = 22; i <= 8800; i++)
            sum += gd * pow(i * dn / 0.1, -2) * dn;
        /* Riemann bias (sum - integral)/integral from Euler-Maclaurin: with
         * i^-2 summed over i = a..b it is em_excess(a, b)/(1/a - 1/b), about
         * dn/(2 n_min) = 1/44 = 2.3 % here */
        double bias = em_excess(22, 8800) / (1 / 22.0 - 1 / 8800.0);
        double vf = variance(f.y, f.n);
        /* the raw field over one whole period: Parseval, exact to rounding */
        CHECK_REL(vf, sum, 1e-10);
        CHECK_NEAR(sum / s2 - 1, bias, 1e-6);
        /* hence against the formula: the 2.3 % bias plus a margin */
        CHECK_REL(vf, s2, 0.03);
        /* the road between the fades is a part (2100 m) of the period, and the
         * long waves make its variance wander from the period's: over 256
         * seeds (vs/sum - 1) had mean -0.1 %, standard deviation 2.1 %,
         * largest 9.2 %. 15 % is ~7 standard deviations. */
        size_t k0 = 400 + 1000, k1 = 400 + 43000; /* x = lead+fade .. lead+length-fade */
        double vr = variance(r.y + k0, k1 - k0);
        printf("iso8608 class %s: sigma formula %.3f mm, harmonic sum %.3f mm (bias %+.2f %%), "
               "field %.3f mm, road between fades %.3f mm (%+.1f %%)\n",
               cls[c], 1e3 * sqrt(s2), 1e3 * sqrt(sum), 100 * bias, 1e3 * sqrt(vf),
               1e3 * sqrt(vr), 100 * (vr / s2 - 1));
        CHECK_REL(vr, sum, 0.15);
        if (c == 2)
            CHECK_NEAR(sqrt(s2), 0.016, 0.0005); /* "class C: sigma ~ 16 mm" */
        vs_profile_free(&f);
        vs_profile_free(&r);
    }

    /* The between-fades variance averaged over 32 seeds: its standard error is
     * 2.1 %/sqrt(32) = 0.37 %, so within 1.5 % (4 standard errors) of the
     * harmonic sum: the fades bias nothing away from them. */
    double mean = 0, sum = 0, dn = 1 / 2200.0;
    for (int i = 22; i <= 8800; i++)
        sum += 256e-6 * pow(i * dn / 0.1, -2) * dn;
    for (int s = 0; s < 32; s++) {
        vs_iso8608 p = road_22km(256e-6, 1000 + s);
        vs_profile r;
        CHECK(vs_road_iso8608(&p, &r, &err) == VS_OK);
        mean += variance(r.y + 1400, 42000) / 32;
        vs_profile_free(&r);
    }
    printf("iso8608 class C, 32 seeds: mean between-fades variance / harmonic sum = %.4f\n",
           mean / sum);
    CHECK_REL(mean, sum, 0.015);
}

static void test_iso_determinism(void)
{
    vs_iso8608 p = road_22km(1024e-6, 7);
    vs_profile a, b, c;
    vs_error err = {0};
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    CHECK(vs_road_iso8608(&p, &a, &err) == VS_OK);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    printf("iso8608 2.2 km, dx 0.05 m, n 0.01-4 cycle/m: %zu points in %.2f ms\n", a.n,
           1e3 * (double)(t1.tv_sec - t0.tv_sec) + 1e-6 * (double)(t1.tv_nsec - t0.tv_nsec));
    check_road(&a, 20, 30, 0, 2250);
    CHECK(vs_road_iso8608(&p, &b, &err) == VS_OK);
    p.seed = 8;
    CHECK(vs_road_iso8608(&p, &c, &err) == VS_OK);
    CHECK(a.n == b.n && a.n == c.n);
    CHECK(memcmp(a.x, b.x, a.n * sizeof *a.x) == 0);
    CHECK(memcmp(a.y, b.y, a.n * sizeof *a.y) == 0);
    size_t differ = 0;
    for (size_t i = 0; i < a.n; i++)
        differ += a.y[i] != c.y[i];
    CHECK(differ > a.n * 9 / 10); /* all but the level and faded ends */
    vs_profile_free(&a);
    vs_profile_free(&b);
    vs_profile_free(&c);
}

/* Band variance of h[0..n-1] (one period, spacing length/n) over bins
 * i in [i0, i1), from a forward FFT — the opposite transform to the
 * generator's, so an independent view of its spectrum. */
static void band_variances(const double *h, size_t n, const int *edges, int nb, double *var,
                           double *gd_bins)
{
    fftw_complex *out = fftw_malloc((n / 2 + 1) * sizeof *out);
    double *in = fftw_malloc(n * sizeof *in);
    memcpy(in, h, n * sizeof *in);
    fftw_plan pl = fftw_plan_dft_r2c_1d((int)n, in, out, FFTW_ESTIMATE);
    fftw_execute(pl);
    fftw_destroy_plan(pl);
    for (int b = 0; b < nb; b++) {
        var[b] = 0;
        for (int i = edges[b]; i < edges[b + 1]; i++) /* one-sided: 2|X_i|^2/N^2 */
            var[b] += 2 * (out[i][0] * out[i][0] + out[i][1] * out[i][1]) / ((double)n * n);
    }
    if (gd_bins) /* G_d estimate per bin = 2|X_i|^2/N^2/dn, bins 0..n/2 */
        for (size_t i = 0; i <= n / 2; i++)
            gd_bins[i] = 2 * (out[i][0] * out[i][0] + out[i][1] * out[i][1]) / ((double)n * n) *
                         2200.0;
    fftw_free(out);
    fftw_free(in);
}

static void test_iso_spectrum(void)
{
    vs_iso8608 p = road_22km(256e-6, 99);
    vs_profile f, r;
    vs_error err = {0};
    CHECK(vs_road_iso8608_field(&p, &f, &err) == VS_OK);
    CHECK(vs_road_iso8608(&p, &r, &err) == VS_OK);
    size_t n = f.n; /* 44000 */
    double *gdb = malloc((n / 2 + 1) * sizeof *gdb);
    /* octave bands 0.01-0.02-...-2.56 cycle/m = bins 22, 44, ..., 5632 */
    int edges[9];
    for (int b = 0; b <= 8; b++)
        edges[b] = 22 << b;
    double vf[8], vr[8];
    band_variances(f.y, n, edges, 8, vf, gdb);
    band_variances(r.y + 400, n, edges, 8, vr, NULL); /* the faded section, one period */

    /* per-bin PSD of the field: least-squares slope of log Gd vs log n over the
     * band is -2, Gd(0.1) = Gd(n0), and bins outside the band are empty */
    double sx = 0, sy = 0, sxx = 0, sxy = 0, outside = 0, inside_max = 0;
    int m = 0;
    for (size_t i = 1; i <= n / 2; i++) {
        if (i >= 22 && i <= 8800) {
            double lx = log(i / 2200.0), ly = log(gdb[i]);
            sx += lx;
            sy += ly;
            sxx += lx * lx;
            sxy += lx * ly;
            m++;
            inside_max = fmax(inside_max, gdb[i]);
        } else {
            outside = fmax(outside, gdb[i]);
        }
    }
    double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
    printf("iso8608 field periodogram: log-log slope %.9f over %d bins\n", slope, m);
    CHECK_NEAR(slope, -2, 1e-9);
    CHECK_REL(gdb[220], 256e-6, 1e-9); /* n = 220/2200 = 0.1 = n0 */
    CHECK(outside <= 1e-20 * inside_max);

    /* octave bands: for G ~ n^-2 each octave holds half the variance of the one
     * below. On the bins, sum_{i=a}^{2a-1} i^-2 / sum_{2a}^{4a-1} i^-2 -> 2 as
     * a grows (1.98.. at a = 22); compare with that exact discrete ratio. The
     * faded road differs by the window's leakage (its kernel is ~1/fade =
     * 0.02 cycle/m wide, which blurs the lowest octave most): 5 %. */
    for (int b = 0; b + 1 < 8; b++) {
        double s0 = 0, s1 = 0;
        for (int i = edges[b]; i < edges[b + 1]; i++)
            s0 += 1.0 / ((double)i * i);
        for (int i = edges[b + 1]; i < edges[b + 2]; i++)
            s1 += 1.0 / ((double)i * i);
        printf("  octave %.2f-%.2f / next: field %.4f, faded road %.4f, discrete exact %.4f\n",
               edges[b] / 2200.0, edges[b + 1] / 2200.0, vf[b] / vf[b + 1], vr[b] / vr[b + 1],
               s0 / s1);
        CHECK_REL(vf[b] / vf[b + 1], s0 / s1, 1e-9);
        CHECK_REL(vr[b] / vr[b + 1], s0 / s1, 0.05);
    }
    free(gdb);
    vs_profile_free(&f);
    vs_profile_free(&r);
}

/* ---- concat ---------------------------------------------------------------------- */

static void test_concat(void)
{
    vs_profile a, b, c;
    vs_error err = {0};
    CHECK(vs_road_ramp(2, 1, 0.1, 3, &a, &err) == VS_OK);
    CHECK(vs_road_half_round(1, 0.2, 2, 2e-3, &b, &err) == VS_OK);
    CHECK(vs_road_concat(&a, &b, &c, &err) == VS_OK);
    CHECK(c.n == a.n + b.n - 1);
    CHECK_NEAR(c.x[c.n - 1], 6 + 3.4, 1e-12);
    size_t bad = 0;
    for (size_t i = 1; i < c.n; i++)
        bad += !(c.x[i] > c.x[i - 1]);
    CHECK(bad == 0);
    CHECK(memcmp(c.y, a.y, a.n * sizeof *a.y) == 0);
    /* b shifted up by a's end height 0.1 and along by a's length 6 */
    double e = 0;
    for (size_t i = 0; i < b.n; i++) {
        e = fmax(e, fabs(c.y[a.n - 1 + i] - (0.1 + b.y[i])));
        e = fmax(e, fabs(c.x[a.n - 1 + i] - (6 + b.x[i])));
    }
    CHECK_NEAR(e, 0, 1e-12);
    /* continuity at the join: the first step after it is b's first step */
    CHECK_NEAR(c.y[a.n] - c.y[a.n - 1], b.y[1] - b.y[0], 1e-15);
    CHECK_NEAR(c.y[c.n - 1], 0.1, 1e-15);
    /* out may be an input */
    size_t na = a.n;
    CHECK(vs_road_concat(&a, &b, &a, &err) == VS_OK);
    CHECK(a.n == na + b.n - 1);
    CHECK(memcmp(a.y, c.y, c.n * sizeof *c.y) == 0);
    vs_profile_free(&a);
    vs_profile_free(&b);
    vs_profile_free(&c);
}

/* ---- bad parameters ---------------------------------------------------------------- */

/* A generator fails with VS_ERR_INPUT, says frag, and leaves its output
 * empty (concat leaves it untouched instead). */
#define EXPECT_INPUT(call, frag)                                                          \
    do {                                                                                  \
        vs_error e_ = {0};                                                                \
        vs_profile out_ = {0, NULL, NULL, NULL}, *out = &out_;                            \
        CHECK((call) == VS_ERR_INPUT);                                                    \
        CHECK(e_.status == VS_ERR_INPUT);                                                 \
        CHECK_CONTAINS(e_.message, frag);                                                 \
        CHECK(out->n == 0 && out->x == NULL && out->y == NULL);                           \
    } while (0)

static void test_bad_parameters(void)
{
    double inf = INFINITY, nan = NAN;
    EXPECT_INPUT(vs_road_level(-1, 0.1, out, &e_), "level: length = -1 must be > 0");
    EXPECT_INPUT(vs_road_level(1, 0, out, &e_), "level: dx = 0 must be > 0");
    EXPECT_INPUT(vs_road_level(1e6, 1e-3, out, &e_), "level: the road would need 1e+09 points");
    EXPECT_INPUT(vs_road_ramp(nan, 1, 0.1, 1, out, &e_), "ramp: lead_in = nan must be finite");
    EXPECT_INPUT(vs_road_ramp(1, 1, inf, 1, out, &e_), "ramp: rise = inf must be finite");
    EXPECT_INPUT(vs_road_ramp(1, 0, 0.1, 1, out, &e_), "ramp: length = 0 must be > 0");
    EXPECT_INPUT(vs_road_ramp(1, 1, 0.1, 1e9, out, &e_), "ramp: the road would need");
    EXPECT_INPUT(vs_road_step(1, 0.1, -0.005, 1, out, &e_),
                 "step: transition = -0.005 must be > 0");
    EXPECT_INPUT(vs_road_step(1, nan, 0.005, 1, out, &e_), "step: height = nan");
    EXPECT_INPUT(vs_road_sine(1, 0.01, 0, 2, 1, out, &e_), "sine: wavelength = 0 must be > 0");
    EXPECT_INPUT(vs_road_sine(1, 0.01, 1, -2, 1, out, &e_), "sine: cycles = -2 must be > 0");
    EXPECT_INPUT(vs_road_sine(1, 0.01, 1, 2, 0, out, &e_), "sine: run_out = 0 must be > 0");
    EXPECT_INPUT(vs_road_half_round(1, -0.2, 1, 1e-3, out, &e_),
                 "half_round: radius = -0.2 must be > 0");
    EXPECT_INPUT(vs_road_half_round(1, 0.2, 1, 1e-12, out, &e_),
                 "half_round: the road would need");
    EXPECT_INPUT(vs_road_half_round(1, 0.2, 1, -1e-3, out, &e_), "half_round: dx = -0.001");
    EXPECT_INPUT(vs_road_trapezoid(1, 0.1, 0.5, -1, 0.5, 1, out, &e_),
                 "trapezoid: top_length = -1 must be >= 0");
    EXPECT_INPUT(vs_road_trapezoid(1, 0.1, 0.5, 1, 0, 1, out, &e_),
                 "trapezoid: ramp_down_length = 0 must be > 0");
    EXPECT_INPUT(vs_road_ditch_bump(1, 0.3, 1.5, -0.1, 0.3, 0.6, 1, out, &e_),
                 "ditch_bump: gap = -0.1 must be >= 0");
    EXPECT_INPUT(vs_road_ditch_bump(1, 0, 1.5, 0.5, 0.3, 0.6, 1, out, &e_),
                 "ditch_bump: ditch_depth = 0 must be > 0");
    EXPECT_INPUT(vs_road_ditch_bump(1, 0.3, 1.5, 0.5, 0.3, inf, 1, out, &e_),
                 "ditch_bump: bump_width = inf must be finite");

    vs_iso8608 ok = road_22km(256e-6, 1), p;
    p = ok; p.gd_n0 = 0;
    EXPECT_INPUT(vs_road_iso8608(&p, out, &e_), "iso8608: gd_n0 = 0 must be > 0");
    p = ok; p.length = inf;
    EXPECT_INPUT(vs_road_iso8608(&p, out, &e_), "iso8608: length = inf must be finite");
    p = ok; p.n_max = 20;
    EXPECT_INPUT(vs_road_iso8608(&p, out, &e_),
                 "iso8608: n_max = 20 must be below the Nyquist frequency 1/(2 dx) = 10");
    p = ok; p.n_min = 1e-4;
    EXPECT_INPUT(vs_road_iso8608_field(&p, out, &e_), "iso8608: n_min = 0.0001 must be >= 1/length");
    p = ok; p.n_min = 5;
    EXPECT_INPUT(vs_road_iso8608(&p, out, &e_), "iso8608: n_max = 4 must be > n_min = 5");
    p = ok; p.fade = 1200;
    EXPECT_INPUT(vs_road_iso8608(&p, out, &e_), "iso8608: fade = 1200 must be at most length/2");
    p = ok; p.fade = 0;
    EXPECT_INPUT(vs_road_iso8608(&p, out, &e_), "iso8608: fade = 0 must be > 0");
    p = ok; p.lead_in = -1;
    EXPECT_INPUT(vs_road_iso8608(&p, out, &e_), "iso8608: lead_in = -1 must be >= 0");
    p = ok; p.dx = 1e-6;
    EXPECT_INPUT(vs_road_iso8608(&p, out, &e_), "iso8608: the road would need");
    p = ok; p.n_min = 0.0101; p.n_max = 0.0102; /* 22.2 .. 22.4: no harmonic */
    EXPECT_INPUT(vs_road_iso8608_field(&p, out, &e_), "iso8608: no harmonic");
    EXPECT_INPUT(vs_road_iso8608(NULL, out, &e_), "iso8608: no parameters");
    double gd = 0;
    {
        vs_error e_ = {0};
        CHECK(vs_iso8608_class_gd("Z", &gd, &e_) == VS_ERR_INPUT);
        CHECK_CONTAINS(e_.message, "iso8608: class = 'Z' must be one of A..H");
        CHECK(vs_iso8608_class_gd("CD", &gd, &e_) == VS_ERR_INPUT);
        CHECK(vs_iso8608_class_gd("", &gd, &e_) == VS_ERR_INPUT);
    }

    vs_profile one = {1, (double[]){0}, (double[]){0}, NULL};
    vs_profile back = {3, (double[]){0, 1, 1}, (double[]){0, 0, 0}, NULL};
    vs_profile good = {2, (double[]){0, 1}, (double[]){0, 0}, NULL};
    EXPECT_INPUT(vs_road_concat(&one, &good, out, &e_), "concat: a has 1 points, needs at least 2");
    EXPECT_INPUT(vs_road_concat(&good, &back, out, &e_),
                 "concat: b x[2] = 1 must be > x[1] = 1");
}

int main(void)
{
    test_level();
    test_ramp();
    test_step();
    test_sine();
    test_half_round();
    test_trapezoid();
    test_ditch_bump();
    test_iso_classes();
    test_iso_direct_sum();
    test_iso_variance();
    test_iso_determinism();
    test_iso_spectrum();
    test_concat();
    test_bad_parameters();
    fftw_cleanup();
    return check_summary("test_road_gen");
}
