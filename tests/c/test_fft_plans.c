/* test_fft_plans.c — FFTW plans kept per length (fft_plans.h): a kept plan
 * run on other arrays gives the bits of a plan made for those arrays; a
 * length is planned once however often it is weighted; and two threads
 * weighting at once (the study's two workers) get exactly what one thread
 * gets alone. */
#include "check.h"
#include "comfort.h"
#include "fft_plans.h"
#include "spectrum.h"

#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

static void signal_of(double *x, size_t n, unsigned seed)
{
    unsigned s = seed;
    for (size_t i = 0; i < n; i++) {
        s = s * 1103515245u + 12345u;
        x[i] = sin(0.37 * (double)i) + ((double)(s >> 8) / 16777216.0 - 0.5);
    }
}

/* kept plan + new-array execute == a fresh plan on the same arrays, bit for bit */
static void test_kept_plan_same_bits(void)
{
    const size_t lengths[] = {1, 2, 7, 100, 2048, 3000, 21000};
    for (size_t li = 0; li < sizeof lengths / sizeof lengths[0]; li++) {
        size_t n = lengths[li], nc = n / 2 + 1;
        double *x = fftw_malloc(n * sizeof *x), *back_kept = fftw_malloc(n * sizeof *x),
               *back_fresh = fftw_malloc(n * sizeof *x);
        fftw_complex *a = fftw_malloc(nc * sizeof *a), *b = fftw_malloc(nc * sizeof *b);
        signal_of(x, n, (unsigned)n);
        fftw_plan kept = vs_fft_plan(VS_FFT_R2C, n), kept_inv = vs_fft_plan(VS_FFT_C2R, n);
        CHECK(kept && kept_inv);
        fftw_execute_dft_r2c(kept, x, a);
        vs_fftw_lock();
        fftw_plan fresh = fftw_plan_dft_r2c_1d((int)n, x, b, FFTW_ESTIMATE);
        vs_fftw_unlock();
        fftw_execute(fresh);
        CHECK(memcmp(a, b, nc * sizeof *a) == 0);
        /* the inverse (it destroys its input: one copy each) */
        fftw_complex *a2 = fftw_malloc(nc * sizeof *a2);
        memcpy(a2, a, nc * sizeof *a);
        fftw_execute_dft_c2r(kept_inv, a2, back_kept);
        vs_fftw_lock();
        fftw_plan fresh_inv = fftw_plan_dft_c2r_1d((int)n, b, back_fresh, FFTW_ESTIMATE);
        vs_fftw_unlock();
        memcpy(b, a, nc * sizeof *a);
        fftw_execute(fresh_inv);
        CHECK(memcmp(back_kept, back_fresh, n * sizeof *x) == 0);
        vs_fftw_lock();
        fftw_destroy_plan(fresh);
        fftw_destroy_plan(fresh_inv);
        vs_fftw_unlock();
        vs_fft_plan_release(kept);
        vs_fft_plan_release(kept_inv);
        fftw_free(x);
        fftw_free(back_kept);
        fftw_free(back_fresh);
        fftw_free(a);
        fftw_free(a2);
        fftw_free(b);
    }
}

/* a length is planned once: 50 weightings of one record make 2 plans (r2c, c2r) */
static void test_planned_once(void)
{
    enum { N = 1234 };
    double x[N], y0[N], y[N];
    signal_of(x, N, 7);
    size_t before = vs_fft_plans_made();
    CHECK(vs_weight(x, N, 0.01, VS_WEIGHTING_WB, y0, NULL) == VS_OK);
    size_t after_first = vs_fft_plans_made();
    CHECK(after_first - before <= 2); /* 0 if an earlier test planned this length */
    int same = 1;
    for (int k = 0; k < 50; k++) {
        CHECK(vs_weight(x, N, 0.01, k % 2 ? VS_WEIGHTING_WB : VS_WEIGHTING_WE, y, NULL) == VS_OK);
        if (k % 2)
            same &= memcmp(y, y0, sizeof y) == 0;
    }
    CHECK(same);
    CHECK(vs_fft_plans_made() == after_first);
}

/* two threads at once == one thread alone, bit for bit */
enum { THREAD_N = 20071, ROUNDS = 12 };
typedef struct {
    const double *x;
    double *want[3];
    int identical;
} worker_ctx;

static const vs_weighting THREAD_W[3] = {VS_WEIGHTING_WB, VS_WEIGHTING_WE, VS_WEIGHTING_WK};

static void *worker(void *p)
{
    worker_ctx *c = p;
    double *y = malloc(THREAD_N * sizeof *y);
    c->identical = y != NULL;
    for (int r = 0; r < ROUNDS && y; r++) {
        int k = r % 3;
        c->identical &= vs_weight(c->x, THREAD_N, 0.01, THREAD_W[k], y, NULL) == VS_OK;
        c->identical &= memcmp(y, c->want[k], THREAD_N * sizeof *y) == 0;
    }
    free(y);
    return NULL;
}

static void test_two_threads(void)
{
    double *x = malloc(THREAD_N * sizeof *x), *want[3];
    signal_of(x, THREAD_N, 99);
    for (int k = 0; k < 3; k++) {
        want[k] = malloc(THREAD_N * sizeof *want[k]);
        CHECK(vs_weight(x, THREAD_N, 0.01, THREAD_W[k], want[k], NULL) == VS_OK);
    }
    worker_ctx ctx[2];
    pthread_t th[2];
    for (int i = 0; i < 2; i++) {
        ctx[i] = (worker_ctx){x, {want[0], want[1], want[2]}, 0};
        CHECK(pthread_create(&th[i], NULL, worker, &ctx[i]) == 0);
    }
    for (int i = 0; i < 2; i++) {
        pthread_join(th[i], NULL);
        CHECK(ctx[i].identical);
    }
    for (int k = 0; k < 3; k++)
        free(want[k]);
    free(x);
}

static void *new_lengths(void *p)
{
    int *ok = p;
    double x[600], y[600], z[600];
    signal_of(x, 600, 3);
    for (size_t n = 400; n < 600; n += 7) {
        *ok &= vs_weight(x, n, 0.002, VS_WEIGHTING_WK, y, NULL) == VS_OK;
        *ok &= vs_weight(x, n, 0.002, VS_WEIGHTING_WK, z, NULL) == VS_OK;
        *ok &= memcmp(y, z, n * sizeof *y) == 0;
    }
    return NULL;
}

/* new lengths planned from two threads at once */
static void test_two_threads_planning(void)
{
    int ok[2] = {1, 1};
    pthread_t th[2];
    for (int i = 0; i < 2; i++)
        CHECK(pthread_create(&th[i], NULL, new_lengths, &ok[i]) == 0);
    for (int i = 0; i < 2; i++) {
        pthread_join(th[i], NULL);
        CHECK(ok[i]);
    }
}

int main(void)
{
    test_kept_plan_same_bits();
    test_planned_once();
    test_two_threads();
    test_two_threads_planning();
    return check_summary("test_fft_plans");
}
