/* test_comfort.c — frequency weightings and ride-comfort measures (comfort.h)
 * against independent truth: the spec's check values, the ISO 2631-1 tables
 * (tests/data/iso2631_weights.csv), closed forms for sinusoids. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "comfort.h"

#define PI 3.14159265358979323846

static const vs_weighting ALL[] = {VS_WEIGHTING_WB, VS_WEIGHTING_WK, VS_WEIGHTING_WD, VS_WEIGHTING_WC,
                                   VS_WEIGHTING_WE, VS_WEIGHTING_WJ, VS_WEIGHTING_WF};
#define N_ALL (sizeof ALL / sizeof ALL[0])

/* docs/theory/ride-comfort.md: |W| at 100 rad/s, 4 significant figures (± half a unit). */
static void test_check_values(void)
{
    double f = 100.0 / (2.0 * PI);
    CHECK_NEAR(vs_weighting_magnitude(VS_WEIGHTING_WB, f), 0.8126, 0.00005);
    CHECK_NEAR(vs_weighting_magnitude(VS_WEIGHTING_WD, f), 0.1261, 0.00005);
    CHECK_NEAR(vs_weighting_magnitude(VS_WEIGHTING_WE, f), 0.06287, 0.000005);
    /* BS 6841 writes Wb as 0.4 × a unit-DC step: between the high-pass and the
     * step (0.4 Hz << f << 2.5 Hz) |Wb| tends to 0.4·Hh; at 1 Hz Hh = (1 + 0.4⁴)^−½ */
    CHECK_NEAR(vs_weighting_magnitude(VS_WEIGHTING_WB, 1.0) / 0.4, 1.0 / sqrt(1.0 + pow(0.4, 4)), 0.04);
    CHECK_NEAR(vs_weighting_magnitude(VS_WEIGHTING_NONE, 3.0), 1.0, 0.0);
    CHECK_NEAR(vs_weighting_magnitude(VS_WEIGHTING_WK, 0.0), 0.0, 0.0);
    double re, im;
    vs_weighting_response(VS_WEIGHTING_WK, -2.0, &re, &im); /* W(−f) = conj W(f) */
    double re2, im2;
    vs_weighting_response(VS_WEIGHTING_WK, 2.0, &re2, &im2);
    CHECK_NEAR(re, re2, 1e-15);
    CHECK_NEAR(im, -im2, 1e-15);
}

/* ISO 2631-1 Tables 3/4 at the nominal band centres. The printed values are
 * not all correctly rounded (Wk 1.25 Hz: 484.55 printed 484; 16 Hz: 768.70
 * printed 768; 2.5 Hz: 630.52 printed 631), so the tolerance is one unit of
 * the last printed digit, and all but two must be within half a unit. At the
 * exact centres 10^(n/10) the table would be off by up to 2.6 %. */
static void test_iso_table(void)
{
    FILE *fp = fopen(VS_SOURCE_DIR "/tests/data/iso2631_weights.csv", "r");
    CHECK(fp != NULL);
    if (!fp)
        return;
    char line[256];
    int rows = 0, skipped = 0, within_half = 0;
    double worst = 0.0;
    while (fgets(line, sizeof line, fp)) {
        if (line[0] == '#' || strncmp(line, "weighting", 9) == 0)
            continue;
        char name[8], value[32], note[32] = "";
        double f;
        if (sscanf(line, "%7[^,],%lf,%31[^,\n],%31[^\n]", name, &f, value, note) < 3)
            continue;
        vs_weighting w;
        CHECK(vs_weighting_parse(name, &w, NULL) == VS_OK);
        const char *dot = strchr(value, '.');
        double ulp = dot ? pow(10.0, -(double)strlen(dot + 1)) : 1.0;
        double got = 1000.0 * vs_weighting_magnitude(w, f), want = atof(value);
        if (strcmp(note, "misprint") == 0) {
            skipped++;
            continue;
        }
        CHECK_NEAR(got, want, ulp);
        worst = fmax(worst, fabs(got - want) / ulp);
        within_half += fabs(got - want) <= 0.5 * ulp;
        rows++;
    }
    fclose(fp);
    CHECK(rows == 96);
    printf("ISO 2631-1 table: %d values, %d within half a unit of the last digit, worst %.2f unit; "
           "%d misprint skipped\n", rows, within_half, worst, skipped);
    CHECK(within_half >= rows - 2);
}

/* Weighted steady sinusoid: r.m.s., VDV and the complex amplitude over a
 * window of whole cycles, after the filter's start transient has died out.
 * The sinusoid is faded in over `ramp` seconds (raised cosine) so that the
 * switch-on excites the low-frequency modes only weakly, then the window
 * starts a further settling time (10⁻⁷ decay of the slowest mode) later. */
static double sweep(double fs, vs_weighting w, double *worst_f)
{
    const double dt = 1.0 / fs, window = 20.0, ramp = 10.0, amp = 1.7, phase0 = 0.3;
    double settle = vs_weighting_settling_time(w, 1e-7);
    size_t n_skip = (size_t)ceil((ramp + settle) * fs), n_win = (size_t)(window * fs);
    size_t n = n_skip + n_win + (size_t)(5.0 * fs);
    double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y);
    double worst = 0.0;
    for (double fn = 0.5;; fn *= pow(10.0, 0.05)) { /* 1/6-octave steps, then fs/5 itself */
        int last = fn >= fs / 5.0;
        double f = last ? fs / 5.0 : round(fn * window) / window; /* whole cycles in the window */
        for (size_t i = 0; i < n; i++) {
            double t = (double)i * dt;
            double env = t < ramp ? 0.5 * (1.0 - cos(PI * t / ramp)) : 1.0;
            x[i] = amp * env * sin(2.0 * PI * f * t + phase0);
        }
        vs_error err;
        CHECK(vs_weight(x, n, dt, w, y, &err) == VS_OK);
        double mag = vs_weighting_magnitude(w, f), arg = vs_weighting_phase(w, f);
        const double *a = y + n_skip;
        double rms = vs_comfort_rms(a, n_win), vdv = vs_comfort_vdv(a, n_win, dt);
        double want_rms = amp * mag / sqrt(2.0), want_vdv = amp * mag * pow(3.0 * window / 8.0, 0.25);
        /* complex amplitude: project on the sinusoid at the window's times */
        double c = 0.0, s = 0.0;
        for (size_t i = 0; i < n_win; i++) {
            double ph = 2.0 * PI * f * (double)(i + n_skip) * dt + phase0;
            c += a[i] * cos(ph);
            s += a[i] * sin(ph);
        }
        c *= 2.0 / (double)n_win;
        s *= 2.0 / (double)n_win;
        double dre = s - amp * mag * cos(arg), dim = c - amp * mag * sin(arg);
        double e = fmax(fabs(rms / want_rms - 1.0), fabs(vdv / want_vdv - 1.0));
        e = fmax(e, hypot(dre, dim) / (amp * mag));
        CHECK_REL(rms, want_rms, 0.01);
        CHECK_REL(vdv, want_vdv, 0.01);
        CHECK_NEAR(hypot(dre, dim), 0.0, 0.01 * amp * mag);
        if (e > worst) {
            worst = e;
            *worst_f = f;
        }
        if (last)
            break;
    }
    free(x);
    free(y);
    return worst;
}

static void test_sinusoid_sweep(void)
{
    const double rates[] = {100.0, 1000.0};
    for (int r = 0; r < 2; r++) {
        double overall = 0.0;
        for (size_t i = 0; i < N_ALL; i++) {
            double f_worst = 0.0, e = sweep(rates[r], ALL[i], &f_worst);
            printf("sweep fs = %4.0f Hz, %s: worst relative error %.2e (at %.2f Hz)\n", rates[r],
                   vs_weighting_name(ALL[i]), e, f_worst);
            overall = fmax(overall, e);
        }
        printf("sweep fs = %4.0f Hz: worst over all weightings %.2e (spec: 1e-2)\n", rates[r], overall);
    }
}

/* The padding keeps the circular wrap-around out: weighting a record, and the
 * same record followed by 200 s of zeros (which makes the transform much
 * longer, so nothing can wrap there), must agree on the record's samples to
 * 1e-6 of the signal's peak (the impulse response has decayed by 1e-7 within
 * the padding). The record ends on a large value and has a DC offset, the
 * worst case for the tail. */
static void test_no_wraparound(void)
{
    const double dt = 0.01;
    const size_t n = 2500, n_long = n + 20000;
    double *x = calloc(n_long, sizeof *x), *y = malloc(n_long * sizeof *y), *z = malloc(n * sizeof *z);
    for (size_t i = 0; i < n; i++)
        x[i] = 0.3 + sin(0.05 * (double)i) + 0.5 * sin(1.3 * (double)i) + (i > n - 50 ? 4.0 : 0.0);
    for (size_t i = 0; i < N_ALL; i++) {
        vs_error err;
        CHECK(vs_weight(x, n, dt, ALL[i], z, &err) == VS_OK);
        CHECK(vs_weight(x, n_long, dt, ALL[i], y, &err) == VS_OK);
        double diff = 0.0, peak = 0.0;
        for (size_t k = 0; k < n; k++) {
            diff = fmax(diff, fabs(z[k] - y[k]));
            peak = fmax(peak, fabs(y[k]));
        }
        CHECK(peak > 0.0);
        CHECK_NEAR(diff / peak, 0.0, 1e-6);
    }
    free(x);
    free(y);
    free(z);
}

static void test_measures(void)
{
    /* unweighted sinusoid over whole cycles: exact closed forms */
    const double dt = 0.01, amp = 2.0, f = 1.0;
    size_t n = 2000; /* 20 s, 20 cycles; samples hit the peaks (t = 0.25 + k) */
    double *x = malloc(n * sizeof *x), *r = malloc(n * sizeof *r);
    for (size_t i = 0; i < n; i++)
        x[i] = amp * sin(2.0 * PI * f * (double)i * dt);
    double T = (double)n * dt;
    CHECK_REL(vs_comfort_rms(x, n), amp / sqrt(2.0), 1e-12);
    CHECK_REL(vs_comfort_vdv(x, n, dt), amp * pow(3.0 * T / 8.0, 0.25), 1e-12);
    CHECK_REL(vs_comfort_crest(x, n), sqrt(2.0), 1e-12);
    CHECK_REL(vs_comfort_peak(x, n), amp, 1e-12);
    CHECK_REL(vs_comfort_evdv(0.5, 16.0), 1.4, 1e-15);

    /* MTVV, exponential τ = 1 s: in steady state the mean square is
     * A²/2·(1 − g·cos(2ωt + φ)) with g the gain of the discrete first-order
     * averager at 2ω; its maximum gives MTVV = rms·√(1 + g). */
    double mtvv;
    vs_error err;
    CHECK(vs_comfort_mtvv(x, n, dt, 1.0, VS_RUNNING_EXPONENTIAL, &mtvv, &err) == VS_OK);
    double alpha = exp(-dt / 1.0), w2 = 2.0 * 2.0 * PI * f * dt;
    double g = (1.0 - alpha) / hypot(1.0 - alpha * cos(w2), alpha * sin(w2));
    CHECK_REL(mtvv, amp / sqrt(2.0) * sqrt(1.0 + g), 1e-3);
    CHECK(g < 0.08); /* the ripple at 1 Hz: MTVV within 4 % of the r.m.s. */
    /* linear integration, τ = 1 s = a whole number of half periods: no ripple */
    CHECK(vs_comfort_mtvv(x, n, dt, 1.0, VS_RUNNING_LINEAR, &mtvv, &err) == VS_OK);
    CHECK_REL(mtvv, amp / sqrt(2.0), 1e-9);
    CHECK(vs_comfort_running_rms(x, n, dt, 1.0, VS_RUNNING_LINEAR, r, &err) == VS_OK);
    CHECK_REL(r[n - 1], amp / sqrt(2.0), 1e-9);
    CHECK_REL(r[49], amp / sqrt(2.0) * sqrt(0.5), 1e-9); /* half a window from rest: half the energy */
    /* a transient: MTVV catches the burst the overall r.m.s. dilutes */
    for (size_t i = 0; i < n; i++)
        x[i] = (i >= 1000 && i < 1100) ? 3.0 : 0.0;
    CHECK(vs_comfort_mtvv(x, n, dt, 1.0, VS_RUNNING_LINEAR, &mtvv, &err) == VS_OK);
    CHECK_REL(mtvv, 3.0, 1e-9);
    CHECK(vs_comfort_mtvv(x, n, dt, 1.0, VS_RUNNING_EXPONENTIAL, &mtvv, &err) == VS_OK);
    CHECK_REL(mtvv, 3.0 * sqrt(1.0 - pow(alpha, 100)), 1e-9); /* 1 s of a² = 9 from rest */

    /* VDV(t0) = VDV(t1)·(t0/t1)^¼: 25 s to 4 h is ×576^¼ = ×√24 */
    double v;
    CHECK(vs_comfort_vdv_exposure(1.5, 25.0, VS_COMFORT_4H, &v, &err) == VS_OK);
    CHECK_REL(v, 1.5 * sqrt(24.0), 1e-14);
    /* combination: (1 + 16 + 81)^¼ */
    const double parts[] = {1.0, 2.0, 3.0};
    CHECK(vs_comfort_combine(parts, 3, &v, &err) == VS_OK);
    CHECK_REL(v, pow(98.0, 0.25), 1e-14);
    /* combining the VDVs of two halves of a record gives the record's VDV */
    for (size_t i = 0; i < n; i++)
        x[i] = sin(0.37 * (double)i) + 0.5 * cos(0.011 * (double)i * (double)i);
    double halves[2] = {vs_comfort_vdv(x, n / 2, dt), vs_comfort_vdv(x + n / 2, n - n / 2, dt)};
    CHECK(vs_comfort_combine(halves, 2, &v, &err) == VS_OK);
    CHECK_REL(v, vs_comfort_vdv(x, n, dt), 1e-13);

    vs_comfort_measures m;
    CHECK(vs_comfort_measure(x, n, dt, VS_WEIGHTING_WB, &m, &err) == VS_OK);
    CHECK(vs_weight(x, n, dt, VS_WEIGHTING_WB, r, &err) == VS_OK);
    CHECK_REL(m.rms, vs_comfort_rms(r, n), 1e-15);
    CHECK_REL(m.vdv, vs_comfort_vdv(r, n, dt), 1e-15);
    CHECK_REL(m.duration, 20.0, 1e-15);
    CHECK_REL(m.evdv, 1.4 * m.rms * pow(20.0, 0.25), 1e-15);
    /* in place */
    CHECK(vs_weight(x, n, dt, VS_WEIGHTING_WB, x, &err) == VS_OK);
    CHECK_NEAR(x[123], r[123], 1e-15);
    free(x);
    free(r);
}

static void test_errors(void)
{
    vs_error err;
    vs_weighting w;
    double x[3] = {1, 2, 3}, y[3], v;
    CHECK(vs_weighting_parse("Wz", &w, &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "unknown weighting 'Wz'");
    CHECK(vs_weighting_parse("We", &w, &err) == VS_OK && w == VS_WEIGHTING_WE);
    CHECK(vs_weight(x, 3, 0.0, VS_WEIGHTING_WB, y, &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "dt = 0");
    CHECK(vs_weight(x, 3, -0.01, VS_WEIGHTING_WB, y, &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "dt = -0.01");
    CHECK(vs_weight(x, 0, 0.01, VS_WEIGHTING_WB, y, &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "samples: empty");
    x[1] = NAN;
    CHECK(vs_weight(x, 3, 0.01, VS_WEIGHTING_WB, y, &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "samples[2] = nan");
    CHECK(vs_comfort_vdv_exposure(1.0, 0.0, 3600.0, &v, &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "t1 = 0");
    CHECK(vs_comfort_vdv_exposure(1.0, 10.0, -1.0, &v, &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "t0 = -1");
    const double bad[] = {1.0, -2.0};
    CHECK(vs_comfort_combine(bad, 2, &v, &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "value 2 = -2");
    CHECK(vs_comfort_combine(bad, 0, &v, &err) == VS_ERR_INPUT);
    CHECK(vs_comfort_running_rms(bad, 2, 0.01, 0.0, VS_RUNNING_LINEAR, y, &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "tau = 0");
}

int main(void)
{
    test_check_values();
    test_iso_table();
    test_no_wraparound();
    test_measures();
    test_errors();
    test_sinusoid_sweep();
    return check_summary("test_comfort");
}
