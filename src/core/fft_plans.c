/* fft_plans.c — FFTW plans kept per transform length (fft_plans.h). */
#include "fft_plans.h"
#include "spectrum.h"

#include <pthread.h>

static struct kept {
    vs_fft_kind kind;
    size_t n;
    fftw_plan plan;
} kept[VS_FFT_PLANS_KEPT];
static int n_kept;
static size_t made;
static pthread_mutex_t kept_lock = PTHREAD_MUTEX_INITIALIZER; /* kept, n_kept, made */

static fftw_plan make(vs_fft_kind kind, size_t n)
{
    size_t nc = n / 2 + 1;
    double *re = fftw_malloc(n * sizeof *re);
    fftw_complex *c = fftw_malloc(nc * sizeof *c);
    fftw_plan p = NULL;
    if (re && c) {
        vs_fftw_lock();
        p = kind == VS_FFT_R2C ? fftw_plan_dft_r2c_1d((int)n, re, c, FFTW_ESTIMATE)
                               : fftw_plan_dft_c2r_1d((int)n, c, re, FFTW_ESTIMATE);
        vs_fftw_unlock();
    }
    fftw_free(re);
    fftw_free(c);
    return p;
}

fftw_plan vs_fft_plan(vs_fft_kind kind, size_t n)
{
    pthread_mutex_lock(&kept_lock);
    for (int i = 0; i < n_kept; i++)
        if (kept[i].kind == kind && kept[i].n == n) {
            fftw_plan p = kept[i].plan;
            pthread_mutex_unlock(&kept_lock);
            return p;
        }
    /* made while holding kept_lock: two threads asking for one new length
     * make it once (the planner itself is serialised by vs_fftw_lock anyway) */
    fftw_plan p = make(kind, n);
    if (p) {
        made++;
        if (n_kept < VS_FFT_PLANS_KEPT)
            kept[n_kept++] = (struct kept){kind, n, p};
    }
    pthread_mutex_unlock(&kept_lock);
    return p;
}

void vs_fft_plan_release(fftw_plan plan)
{
    if (!plan)
        return;
    pthread_mutex_lock(&kept_lock);
    int is_kept = 0;
    for (int i = 0; i < n_kept && !is_kept; i++)
        is_kept = kept[i].plan == plan;
    pthread_mutex_unlock(&kept_lock);
    if (!is_kept) {
        vs_fftw_lock();
        fftw_destroy_plan(plan);
        vs_fftw_unlock();
    }
}

size_t vs_fft_plans_made(void)
{
    pthread_mutex_lock(&kept_lock);
    size_t m = made;
    pthread_mutex_unlock(&kept_lock);
    return m;
}
