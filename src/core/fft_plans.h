/* fft_plans.h — FFTW plans made once per transform length and kept.
 *
 * Planning is the one part of FFTW that is not thread-safe, and a study
 * weights thousands of records of a handful of lengths: so a plan is made
 * once per (kind, length), under vs_fftw_lock (spectrum.h), with
 * FFTW_ESTIMATE on arrays from fftw_malloc, and kept for the process. It is
 * then run on the caller's own arrays with FFTW's new-array execute
 * (fftw_execute_dft_r2c / fftw_execute_dft_c2r), which may be called from
 * several threads at once on one plan. The arrays must come from fftw_malloc
 * (the alignment the plan was made for) and be out of place (input and output
 * distinct), as the plan's were. FFTW_ESTIMATE chooses the algorithm from the
 * length and the alignment alone, so the kept plan is the plan the caller
 * would have made: the same bits (tests/c/test_fft_plans.c).
 *
 * At most VS_FFT_PLANS_KEPT lengths are kept; beyond them a plan is made for
 * the call and vs_fft_plan_release destroys it. */
#ifndef VS_FFT_PLANS_H
#define VS_FFT_PLANS_H

#include <stddef.h>

#include <fftw3.h>

#define VS_FFT_PLANS_KEPT 64

typedef enum vs_fft_kind { VS_FFT_R2C, VS_FFT_C2R } vs_fft_kind;

/* The plan of a real-to-complex (n reals -> n/2 + 1 complex) or
 * complex-to-real transform of length n, or NULL when FFTW cannot plan it. */
fftw_plan vs_fft_plan(vs_fft_kind kind, size_t n);

/* Done with a plan from vs_fft_plan (destroys it only if it was not kept). */
void vs_fft_plan_release(fftw_plan plan);

/* Plans made since the process started (kept or not): what a test counts to
 * see that a study plans each length once. */
size_t vs_fft_plans_made(void);

#endif
