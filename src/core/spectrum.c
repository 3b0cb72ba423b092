/* spectrum.c — amplitude spectrum and Welch PSD through FFTW (spectrum.h). */
#include "spectrum.h"
#include "fft_plans.h"

#include <fftw3.h>
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define VS_PI 3.14159265358979323846

static pthread_mutex_t fftw_planner_mutex = PTHREAD_MUTEX_INITIALIZER;

void vs_fftw_lock(void) { pthread_mutex_lock(&fftw_planner_mutex); }
void vs_fftw_unlock(void) { pthread_mutex_unlock(&fftw_planner_mutex); }

vs_status vs_window_parse(const char *name, vs_window *w, vs_error *err)
{
    if (name && strcmp(name, "none") == 0)
        *w = VS_WINDOW_NONE;
    else if (name && strcmp(name, "hann") == 0)
        *w = VS_WINDOW_HANN;
    else
        return vs_error_set(err, VS_ERR_INPUT, "window = '%s': use \"none\" or \"hann\"",
                            name ? name : "(null)");
    return VS_OK;
}

const char *vs_window_name(vs_window w) { return w == VS_WINDOW_HANN ? "hann" : "none"; }

void vs_spectrum_free(vs_spectrum *s)
{
    if (!s)
        return;
    free(s->f);
    free(s->value);
    s->f = s->value = NULL;
    s->count = 0;
}

size_t vs_spectrum_default_segment(size_t n)
{
    size_t m = 1;
    while (m * 2 <= n / 4)
        m *= 2;
    size_t lo = n < 16 ? n : 16;
    return m < lo ? lo : m;
}

/* Periodic ("DFT-even") Hann window: its bins are exactly 1.5 df wide. */
static void window_values(vs_window window, double *w, size_t m)
{
    for (size_t j = 0; j < m; j++)
        w[j] = window == VS_WINDOW_HANN ? 0.5 * (1.0 - cos(2.0 * VS_PI * (double)j / (double)m)) : 1.0;
}

static vs_status check_input(const double *x, size_t n, double dt, vs_error *err)
{
    if (!(dt > 0.0) || !isfinite(dt))
        return vs_error_set(err, VS_ERR_INPUT, "dt = %g: the sampling interval must be a positive number (s)", dt);
    if (n < 2)
        return vs_error_set(err, VS_ERR_INPUT, "samples: %zu given, a spectrum needs at least 2", n);
    if (n > (size_t)INT32_MAX)
        return vs_error_set(err, VS_ERR_INPUT, "samples: %zu are too many", n);
    for (size_t i = 0; i < n; i++)
        if (!isfinite(x[i]))
            return vs_error_set(err, VS_ERR_INPUT, "samples[%zu] = %g is not a finite number", i + 1, x[i]);
    return VS_OK;
}

/* Shared engine: average c_k·|X_k|^p over `averages` segments of length m
 * starting every `step` samples; p = 1 (amplitude) or 2 (power). */
static vs_status transform(const double *x, double dt, size_t m, size_t step, size_t averages,
                           vs_window window, int remove_mean, int power, vs_spectrum *out,
                           vs_error *err)
{
    size_t nc = m / 2 + 1;
    double *buf = fftw_malloc(m * sizeof *buf), *w = malloc(m * sizeof *w);
    fftw_complex *spec = fftw_malloc(nc * sizeof *spec);
    double *f = calloc(nc, sizeof *f), *v = calloc(nc, sizeof *v);
    fftw_plan plan = NULL;
    vs_status st = VS_OK;
    if (!buf || !w || !spec || !f || !v) {
        st = vs_error_set(err, VS_ERR_MEMORY, "spectrum of %zu-sample segments: out of memory", m);
        goto done;
    }
    plan = vs_fft_plan(VS_FFT_R2C, m);
    if (!plan) {
        st = vs_error_set(err, VS_ERR_MEMORY, "spectrum: FFTW could not plan %zu points", m);
        goto done;
    }
    window_values(window, w, m);
    double sw = 0.0, sw2 = 0.0, fs = 1.0 / dt;
    for (size_t j = 0; j < m; j++) {
        sw += w[j];
        sw2 += w[j] * w[j];
    }
    for (size_t s = 0; s < averages; s++) {
        const double *seg = x + s * step;
        double mean = 0.0;
        if (remove_mean) {
            for (size_t j = 0; j < m; j++)
                mean += seg[j];
            mean /= (double)m;
        }
        for (size_t j = 0; j < m; j++)
            buf[j] = (seg[j] - mean) * w[j];
        fftw_execute_dft_r2c(plan, buf, spec);
        for (size_t k = 0; k < nc; k++) {
            double p = spec[k][0] * spec[k][0] + spec[k][1] * spec[k][1];
            v[k] += power ? p : sqrt(p);
        }
    }
    for (size_t k = 0; k < nc; k++) {
        double c = (k == 0 || 2 * k == m) ? 1.0 : 2.0;
        v[k] = power ? c * v[k] / ((double)averages * fs * sw2) : c * v[k] / ((double)averages * sw);
        f[k] = (double)k * fs / (double)m;
    }
    out->f = f;
    out->value = v;
    f = v = NULL;
    out->count = nc;
    out->df = fs / (double)m;
    out->enbw = fs * sw2 / (sw * sw);
    out->segment = m;
    out->overlap = m - step;
    out->averages = averages;
    out->window = window;
done:
    vs_fft_plan_release(plan);
    fftw_free(buf);
    fftw_free(spec);
    free(w);
    free(f);
    free(v);
    return st;
}

vs_status vs_spectrum_amplitude(const double *x, size_t n, double dt, vs_window window,
                                int remove_mean, vs_spectrum *out, vs_error *err)
{
    if (check_input(x, n, dt, err) != VS_OK)
        return err ? err->status : VS_ERR_INPUT;
    vs_status st = transform(x, dt, n, n, 1, window, remove_mean, 0, out, err);
    if (st == VS_OK)
        out->overlap = 0;
    return st;
}

vs_status vs_spectrum_psd(const double *x, size_t n, double dt, size_t segment, double overlap,
                          vs_window window, int remove_mean, vs_spectrum *out, vs_error *err)
{
    if (check_input(x, n, dt, err) != VS_OK)
        return err ? err->status : VS_ERR_INPUT;
    if (segment < 2 || segment > n)
        return vs_error_set(err, VS_ERR_INPUT, "segment = %zu: must be between 2 and the %zu samples", segment, n);
    if (!(overlap >= 0.0 && overlap < 1.0))
        return vs_error_set(err, VS_ERR_INPUT, "overlap = %g: must be a fraction in [0, 1)", overlap);
    size_t shared = (size_t)llround(overlap * (double)segment);
    if (shared >= segment)
        shared = segment - 1;
    size_t step = segment - shared, averages = (n - segment) / step + 1;
    return transform(x, dt, segment, step, averages, window, remove_mean, 1, out, err);
}
