/* comfort.c — frequency weightings (exact analog W(f), applied on a zero-padded
 * FFT) and the ride-comfort measures of docs/theory/ride-comfort.md. See comfort.h for
 * the method, its accuracy and what is thread-safe. */
#include "comfort.h"

#include <complex.h>
#include <fftw3.h>
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fft_plans.h"

#define VS_PI 3.14159265358979323846
#define VS_SQRT2 1.41421356237309504880
#define VS_SQRT1_2 0.70710678118654752440

/* docs/theory/ride-comfort.md's table; INFINITY marks a factor that is dropped. */
typedef struct {
    const char *name;
    double f1, f2, f3, f4, q4, f5, q5, f6, q6, k;
} weighting_params;

static const weighting_params PARAMS[VS_WEIGHTING_COUNT] = {
    [VS_WEIGHTING_NONE] = {"none", 0, INFINITY, INFINITY, INFINITY, 0, INFINITY, 0, INFINITY, 0, 1},
    [VS_WEIGHTING_WB] = {"Wb", 0.4, 100, 16, 16, 0.55, 2.5, 0.9, 4, 0.95, 1.024},
    [VS_WEIGHTING_WK] = {"Wk", 0.4, 100, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91, 1},
    [VS_WEIGHTING_WD] = {"Wd", 0.4, 100, 2, 2, 0.63, INFINITY, 0, INFINITY, 0, 1},
    [VS_WEIGHTING_WC] = {"Wc", 0.4, 100, 8, 8, 0.63, INFINITY, 0, INFINITY, 0, 1},
    [VS_WEIGHTING_WE] = {"We", 0.4, 100, 1, 1, 0.63, INFINITY, 0, INFINITY, 0, 1},
    [VS_WEIGHTING_WJ] = {"Wj", 0.4, 100, INFINITY, INFINITY, 0, 3.75, 0.91, 5.32, 0.91, 1},
    [VS_WEIGHTING_WF] = {"Wf", 0.08, 0.63, INFINITY, 0.25, 0.86, 0.0625, 0.80, 0.10, 0.80, 1},
};

vs_status vs_weighting_parse(const char *name, vs_weighting *w, vs_error *err)
{
    for (int i = 0; name && i < VS_WEIGHTING_COUNT; i++)
        if (strcmp(name, PARAMS[i].name) == 0) {
            *w = (vs_weighting)i;
            return VS_OK;
        }
    return vs_error_set(err, VS_ERR_INPUT,
                        "unknown weighting '%s' (use Wb, Wk, Wd, Wc, We, Wj, Wf or none)",
                        name ? name : "(null)");
}

const char *vs_weighting_name(vs_weighting w)
{
    return (unsigned)w < VS_WEIGHTING_COUNT ? PARAMS[w].name : "?";
}

static double complex response(vs_weighting w, double f)
{
    const weighting_params *p = &PARAMS[w];
    if (w == VS_WEIGHTING_NONE)
        return 1.0;
    if (f == 0.0)
        return 0.0; /* every weighting has the band-limiting high-pass */
    const double tau = 2.0 * VS_PI;
    double complex s = I * tau * fabs(f);
    double w1 = tau * p->f1, w2 = tau * p->f2;
    double complex h = p->k;
    h /= 1.0 + VS_SQRT2 * w1 / s + (w1 / s) * (w1 / s);     /* Hh */
    if (isfinite(p->f2))
        h /= 1.0 + VS_SQRT2 * s / w2 + (s / w2) * (s / w2); /* Hl */
    if (isfinite(p->f4)) {                                 /* Ht */
        double w4 = tau * p->f4;
        double complex num = isfinite(p->f3) ? 1.0 + s / (tau * p->f3) : 1.0;
        h *= num / (1.0 + s / (p->q4 * w4) + (s / w4) * (s / w4));
    }
    if (isfinite(p->f5)) { /* Hs */
        double w5 = tau * p->f5, w6 = tau * p->f6;
        h *= (w5 / w6) * (w5 / w6) * (1.0 + s / (p->q5 * w5) + (s / w5) * (s / w5)) /
             (1.0 + s / (p->q6 * w6) + (s / w6) * (s / w6));
    }
    return f < 0 ? conj(h) : h;
}

void vs_weighting_response(vs_weighting w, double f, double *re, double *im)
{
    double complex h = response(w, f);
    *re = creal(h);
    *im = cimag(h);
}

double vs_weighting_magnitude(vs_weighting w, double f) { return cabs(response(w, f)); }
double vs_weighting_phase(vs_weighting w, double f) { return carg(response(w, f)); }

/* Decay rate of the slowest mode of 1 + s/(Qω) + (s/ω)²: ω/(2Q) when
 * underdamped (Q >= 1/2), the slower real pole otherwise. */
static double decay_rate(double omega, double q)
{
    double r = omega / (2.0 * q);
    return q >= 0.5 ? r : r * (1.0 - sqrt(1.0 - 4.0 * q * q));
}

double vs_weighting_settling_time(vs_weighting w, double ratio)
{
    if (w == VS_WEIGHTING_NONE || (unsigned)w >= VS_WEIGHTING_COUNT)
        return 0.0;
    const weighting_params *p = &PARAMS[w];
    const double tau = 2.0 * VS_PI;
    double sigma = decay_rate(tau * p->f1, VS_SQRT1_2);
    if (isfinite(p->f2))
        sigma = fmin(sigma, decay_rate(tau * p->f2, VS_SQRT1_2));
    if (isfinite(p->f4))
        sigma = fmin(sigma, decay_rate(tau * p->f4, p->q4));
    if (isfinite(p->f6))
        sigma = fmin(sigma, decay_rate(tau * p->f6, p->q6));
    return log(1.0 / ratio) / sigma;
}

vs_status vs_comfort_check(const double *x, size_t n, double dt, vs_error *err)
{
    if (!(dt > 0.0) || !isfinite(dt))
        return vs_error_set(err, VS_ERR_INPUT, "dt = %g: the sampling interval must be a positive number (s)", dt);
    if (n == 0)
        return vs_error_set(err, VS_ERR_INPUT, "samples: empty (need at least one sample)");
    for (size_t i = 0; i < n; i++)
        if (!isfinite(x[i]))
            return vs_error_set(err, VS_ERR_INPUT, "samples[%zu] = %g is not a finite number", i + 1, x[i]);
    return VS_OK;
}

/* Smallest m >= n whose only prime factors are 2, 3, 5, 7 (fast FFTW sizes). */
static size_t fft_size(size_t n)
{
    for (size_t m = n > 1 ? n : 1;; m++) {
        size_t r = m;
        for (size_t p = 2; p <= 7; p++)
            while (r % p == 0)
                r /= p;
        if (r == 1)
            return m;
    }
}

/* Padding: the impulse response decays by 10⁻⁷ before it can wrap round. */
#define SETTLING_RATIO 1e-7

/* Above TAPER_START·fs the weighting is faded to 0 at the Nyquist frequency:
 * W(fs/2) is complex, and a jump there (W against its conjugate on the other
 * side) would make the digital impulse response ring like 1/m for ever. The
 * fade keeps the response smooth, and h short; it touches only 0.4–0.5·fs,
 * beyond the fs/5 up to which the weighting is required to hold. */
#define TAPER_START 0.4

/* The multipliers of bins 0..nfft/2: W(f_k)·taper(f_k)/nfft. */
static void filter_values(vs_weighting w, size_t nfft, double dt, double complex *h)
{
    size_t nc = nfft / 2 + 1;
    double df = 1.0 / ((double)nfft * dt), scale = 1.0 / (double)nfft;
    double f_taper = TAPER_START / dt, f_nyq = 0.5 / dt;
    for (size_t k = 0; k < nc; k++) {
        double f = (double)k * df, taper = 1.0;
        if (f > f_taper) /* raised cosine from 0.4·fs to 0 at fs/2 */
            taper = 0.5 * (1.0 + cos(VS_PI * (f - f_taper) / (f_nyq - f_taper)));
        h[k] = response(w, f) * (taper * scale);
    }
}

/* The multipliers, computed once per (weighting, length, dt) and kept: a
 * study weights thousands of records of a few lengths, and the exact W(f)
 * (complex divisions, a cosine per bin) cost more than the two FFTs. Kept
 * values are never changed; an entry in use (users > 0) is never replaced;
 * the least recently used idle one is, when all FILTERS_KEPT are taken or
 * FILTERS_BYTES would be exceeded (then the values are the caller's own). */
#define FILTERS_KEPT 16
#define FILTERS_BYTES (64u << 20)
static struct filter {
    vs_weighting w;
    size_t nfft;
    double dt;
    double complex *h;
    int users;
    unsigned long used;
} filters[FILTERS_KEPT];
static unsigned long filters_clock;
static pthread_mutex_t filters_lock = PTHREAD_MUTEX_INITIALIZER;

/* The multipliers for (w, nfft, dt) and the slot to give back (-1: the
 * caller's own, to free); NULL when out of memory. */
static const double complex *filter_get(vs_weighting w, size_t nfft, double dt, int *slot)
{
    size_t bytes = (nfft / 2 + 1) * sizeof(double complex), total = 0;
    pthread_mutex_lock(&filters_lock);
    int victim = -1;
    for (int i = 0; i < FILTERS_KEPT; i++) {
        struct filter *f = &filters[i];
        if (f->h && f->w == w && f->nfft == nfft && f->dt == dt) {
            f->users++;
            f->used = ++filters_clock;
            pthread_mutex_unlock(&filters_lock);
            *slot = i;
            return f->h;
        }
        if (f->h)
            total += (f->nfft / 2 + 1) * sizeof(double complex);
        if (f->users == 0 && (victim < 0 || !f->h || (filters[victim].h && f->used < filters[victim].used)))
            victim = i;
    }
    if (victim >= 0 && filters[victim].h)
        total -= (filters[victim].nfft / 2 + 1) * sizeof(double complex);
    double complex *h = malloc(bytes);
    if (h)
        filter_values(w, nfft, dt, h);
    *slot = -1;
    if (h && victim >= 0 && total + bytes <= FILTERS_BYTES) {
        struct filter *f = &filters[victim];
        free(f->h);
        *f = (struct filter){w, nfft, dt, h, 1, ++filters_clock};
        *slot = victim;
    }
    pthread_mutex_unlock(&filters_lock);
    return h;
}

static void filter_put(const double complex *h, int slot)
{
    if (slot < 0) {
        free((void *)h);
        return;
    }
    pthread_mutex_lock(&filters_lock);
    filters[slot].users--;
    pthread_mutex_unlock(&filters_lock);
}

vs_status vs_weight(const double *x, size_t n, double dt, vs_weighting w, double *out,
                    vs_error *err)
{
    if ((unsigned)w >= VS_WEIGHTING_COUNT)
        return vs_error_set(err, VS_ERR_INPUT, "weighting %d is not one of the known weightings", (int)w);
    if (vs_comfort_check(x, n, dt, err) != VS_OK)
        return err ? err->status : VS_ERR_INPUT;
    if (w == VS_WEIGHTING_NONE) {
        if (out != x)
            memmove(out, x, n * sizeof *out);
        return VS_OK;
    }
    /* sampled below the weighting's high-pass corner f1, a record holds nothing the
     * weighting passes: every measure would be 0 (a crest factor NaN), silently */
    if (1.0 / (2.0 * dt) <= PARAMS[w].f1)
        return vs_error_set(err, VS_ERR_INPUT,
                            "dt = %g s: the record's Nyquist frequency %.3g Hz is below weighting "
                            "%s's band (from %g Hz); nothing of the signal would pass", dt,
                            1.0 / (2.0 * dt), PARAMS[w].name, PARAMS[w].f1);
    double pad = ceil(vs_weighting_settling_time(w, SETTLING_RATIO) / dt);
    if (pad > 1e9)
        return vs_error_set(err, VS_ERR_INPUT, "dt = %g s is too small for weighting %s (needs %.3g samples of padding)",
                            dt, PARAMS[w].name, pad);
    size_t nfft = fft_size(n + (size_t)pad), nc = nfft / 2 + 1;
    if (nfft > (size_t)INT32_MAX)
        return vs_error_set(err, VS_ERR_INPUT, "%zu samples are too many to weight", n);
    double *buf = fftw_malloc(nfft * sizeof *buf);
    fftw_complex *spec = fftw_malloc(nc * sizeof *spec);
    int slot = -1;
    const double complex *h = buf && spec ? filter_get(w, nfft, dt, &slot) : NULL;
    if (!buf || !spec || !h) {
        fftw_free(buf);
        fftw_free(spec);
        return vs_error_set(err, VS_ERR_MEMORY, "weighting %zu samples: out of memory", n);
    }
    fftw_plan fwd = vs_fft_plan(VS_FFT_R2C, nfft), inv = vs_fft_plan(VS_FFT_C2R, nfft);
    if (!fwd || !inv) {
        vs_fft_plan_release(fwd);
        vs_fft_plan_release(inv);
        filter_put(h, slot);
        fftw_free(buf);
        fftw_free(spec);
        return vs_error_set(err, VS_ERR_MEMORY, "weighting: FFTW could not plan a transform of %zu points", nfft);
    }
    memcpy(buf, x, n * sizeof *buf);
    memset(buf + n, 0, (nfft - n) * sizeof *buf);
    fftw_execute_dft_r2c(fwd, buf, spec);
    for (size_t k = 0; k < nc; k++)
        spec[k] *= h[k]; /* <complex.h> before <fftw3.h>: fftw_complex is double complex */
    fftw_execute_dft_c2r(inv, spec, buf);
    memcpy(out, buf, n * sizeof *out);
    vs_fft_plan_release(fwd);
    vs_fft_plan_release(inv);
    filter_put(h, slot);
    fftw_free(buf);
    fftw_free(spec);
    return VS_OK;
}

double vs_comfort_rms(const double *a, size_t n)
{
    double s = 0.0;
    for (size_t i = 0; i < n; i++)
        s += a[i] * a[i];
    return n ? sqrt(s / (double)n) : NAN;
}

double vs_comfort_vdv(const double *a, size_t n, double dt)
{
    double s = 0.0;
    for (size_t i = 0; i < n; i++) {
        double a2 = a[i] * a[i];
        s += a2 * a2;
    }
    return n ? pow(s * dt, 0.25) : NAN;
}

double vs_comfort_peak(const double *a, size_t n)
{
    double m = 0.0;
    for (size_t i = 0; i < n; i++)
        m = fmax(m, fabs(a[i]));
    return n ? m : NAN;
}

double vs_comfort_crest(const double *a, size_t n)
{
    double r = vs_comfort_rms(a, n);
    return r > 0.0 ? vs_comfort_peak(a, n) / r : NAN;
}

vs_status vs_comfort_vdv_exposure(double vdv, double t1, double t0, double *out, vs_error *err)
{
    if (!(vdv >= 0.0) || !isfinite(vdv))
        return vs_error_set(err, VS_ERR_INPUT, "vdv = %g must be a finite number >= 0", vdv);
    if (!(t1 > 0.0) || !isfinite(t1))
        return vs_error_set(err, VS_ERR_INPUT, "t1 = %g: the measured duration must be > 0 s", t1);
    if (!(t0 > 0.0) || !isfinite(t0))
        return vs_error_set(err, VS_ERR_INPUT, "t0 = %g: the exposure must be > 0 s", t0);
    *out = vdv * pow(t0 / t1, 0.25);
    return VS_OK;
}

double vs_comfort_evdv(double rms, double duration) { return 1.4 * rms * pow(duration, 0.25); }

vs_status vs_comfort_combine(const double *v, size_t n, double *out, vs_error *err)
{
    if (n == 0)
        return vs_error_set(err, VS_ERR_INPUT, "combine: no values (need at least one VDV)");
    double s = 0.0;
    for (size_t i = 0; i < n; i++) {
        if (!(v[i] >= 0.0) || !isfinite(v[i]))
            return vs_error_set(err, VS_ERR_INPUT, "combine: value %zu = %g must be a finite VDV >= 0", i + 1, v[i]);
        double v2 = v[i] * v[i];
        s += v2 * v2;
    }
    *out = pow(s, 0.25);
    return VS_OK;
}

vs_status vs_comfort_running_rms(const double *a, size_t n, double dt, double tau,
                                 vs_running kind, double *out, vs_error *err)
{
    if (!(dt > 0.0) || !isfinite(dt))
        return vs_error_set(err, VS_ERR_INPUT, "dt = %g: the sampling interval must be a positive number (s)", dt);
    if (!(tau > 0.0) || !isfinite(tau))
        return vs_error_set(err, VS_ERR_INPUT, "tau = %g: the running r.m.s. time constant must be > 0 s", tau);
    if (n == 0)
        return vs_error_set(err, VS_ERR_INPUT, "samples: empty (need at least one sample)");
    if (kind == VS_RUNNING_EXPONENTIAL) {
        double alpha = exp(-dt / tau), m = 0.0;
        for (size_t k = 0; k < n; k++) {
            m = alpha * m + (1.0 - alpha) * a[k] * a[k];
            out[k] = sqrt(m);
        }
        return VS_OK;
    }
    if (kind != VS_RUNNING_LINEAR)
        return vs_error_set(err, VS_ERR_INPUT, "running r.m.s.: unknown integration %d", (int)kind);
    double w = round(tau / dt);
    if (w < 1.0)
        return vs_error_set(err, VS_ERR_INPUT, "tau = %g s is shorter than one sample (dt = %g s)", tau, dt);
    size_t m = w > (double)n ? n + 1 : (size_t)w; /* a window longer than the record: zeros before it */
    double s = 0.0;
    for (size_t k = 0; k < n; k++) {
        s += a[k] * a[k];
        if (k >= m)
            s -= a[k - m] * a[k - m];
        if (k % 4096 == 4095) { /* re-sum now and then: no drift from the subtractions */
            s = 0.0;
            for (size_t j = k + 1 > m ? k + 1 - m : 0; j <= k; j++)
                s += a[j] * a[j];
        }
        out[k] = sqrt(fmax(s, 0.0) / w);
    }
    return VS_OK;
}

vs_status vs_comfort_mtvv(const double *a, size_t n, double dt, double tau, vs_running kind,
                          double *mtvv, vs_error *err)
{
    double *r = n ? fftw_malloc(n * sizeof *r) : NULL;
    if (n && !r)
        return vs_error_set(err, VS_ERR_MEMORY, "mtvv: out of memory");
    vs_status st = vs_comfort_running_rms(a, n, dt, tau, kind, r, err);
    if (st == VS_OK)
        *mtvv = vs_comfort_peak(r, n);
    fftw_free(r);
    return st;
}

vs_status vs_comfort_measure(const double *x, size_t n, double dt, vs_weighting w,
                             vs_comfort_measures *m, vs_error *err)
{
    if (vs_comfort_check(x, n, dt, err) != VS_OK)
        return err ? err->status : VS_ERR_INPUT;
    double *a = fftw_malloc(n * sizeof *a);
    if (!a)
        return vs_error_set(err, VS_ERR_MEMORY, "comfort measures of %zu samples: out of memory", n);
    vs_status st = vs_weight(x, n, dt, w, a, err);
    if (st == VS_OK) {
        m->duration = (double)n * dt;
        m->rms = vs_comfort_rms(a, n);
        m->vdv = vs_comfort_vdv(a, n, dt);
        m->peak = vs_comfort_peak(a, n);
        m->crest = vs_comfort_crest(a, n);
        m->evdv = vs_comfort_evdv(m->rms, m->duration);
        st = vs_comfort_mtvv(a, n, dt, 1.0, VS_RUNNING_EXPONENTIAL, &m->mtvv, err);
    }
    fftw_free(a);
    return st;
}
