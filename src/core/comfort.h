/* comfort.h — ride comfort: frequency weightings and the measures built on
 * weighted accelerations (docs/theory/ride-comfort.md; BS 6841, ISO 2631-1, ISO 8041).
 *
 * Weightings. Each W is the analog product K·Hh·Hl·Ht·Hs of docs/theory/ride-comfort.md
 * evaluated exactly (vs_weighting_response). vs_weight applies it to a
 * sampled signal in the frequency domain: the signal is zero-padded, FFT'd
 * (FFTW), multiplied bin by bin by the exact complex W(f) and transformed
 * back. The padding is at least the time the slowest pole of W needs to decay
 * by 10⁻⁷ (vs_weighting_settling_time: ln(10⁷)/σ_min, σ_min the smallest
 * |Re p| of W's poles — 9.1 s for Wb, 45 s for Wf), so the filter's response
 * to the end of the record never wraps round onto its beginning: the result
 * is the linear (not circular) filtering of the record by the band-limited
 * version of W, started at rest like an analog filter switched on at the
 * first sample. A sinusoid therefore comes out with exactly |W(f)| and arg
 * W(f) in its steady part, at any sampling rate, up to the Nyquist frequency
 * (no bilinear warping). The record's mean is not removed: W(0) = 0, and a
 * DC offset gives the high-pass's start transient, as a real filter would.
 *
 * Measures work on the weighted signal a[0..n) sampled every dt; each sample
 * stands for one interval dt, so a record's duration is T = n·dt, the r.m.s.
 * is √(Σa²/n) and VDV = (dt·Σa⁴)^¼ (rectangle rule: exact for a sinusoid over
 * an integer number of cycles). Running r.m.s.: ISO 2631-1 §6.3.1 with
 * τ = 1 s by default, exponential integration (the form of ISO 8041's
 * instruments, eq. (2) of §6.3.1) by default, linear integration on request.
 *
 * Thread safety: everything is reentrant except FFTW's planner, which is not
 * thread-safe; vs_weight (and spectrum.c) take their plans from fft_plans.h,
 * made once per length under one process-wide mutex (vs_fftw_lock in
 * spectrum.h) with FFTW_ESTIMATE and executed outside it on the caller's
 * arrays, so vs_weight may be called from several threads at once. W(f) on
 * a record's bins is likewise computed once per (weighting, length, dt) and
 * kept (comfort.c). Anything else in the process that plans FFTW transforms
 * should take the same lock. */
#ifndef VS_COMFORT_H
#define VS_COMFORT_H

#include <stddef.h>

#include "error.h"

typedef enum vs_weighting {
    VS_WEIGHTING_NONE = 0, /* no weighting: W = 1                       */
    VS_WEIGHTING_WB,       /* BS 6841 vertical, seat                    */
    VS_WEIGHTING_WK,       /* ISO 2631-1 vertical, seat                 */
    VS_WEIGHTING_WD,       /* horizontal, seat                          */
    VS_WEIGHTING_WC,       /* fore-aft, backrest                        */
    VS_WEIGHTING_WE,       /* rotational (rad/s²)                       */
    VS_WEIGHTING_WJ,       /* vertical, head                            */
    VS_WEIGHTING_WF,       /* motion sickness                           */
    VS_WEIGHTING_COUNT
} vs_weighting;

/* "Wb", "Wk", ... (as docs/theory/ride-comfort.md spells them) or "none". Fills err with
 * the bad name and the valid ones. */
vs_status vs_weighting_parse(const char *name, vs_weighting *w, vs_error *err);
const char *vs_weighting_name(vs_weighting w);

/* The exact analog W(j2πf): real and imaginary parts; |W| and arg W (rad). */
void vs_weighting_response(vs_weighting w, double f, double *re, double *im);
double vs_weighting_magnitude(vs_weighting w, double f);
double vs_weighting_phase(vs_weighting w, double f);

/* Time (s) for the envelope e^(−σ_min·t) of W's impulse response to fall to
 * `ratio` (0 < ratio < 1); 0 for VS_WEIGHTING_NONE. */
double vs_weighting_settling_time(vs_weighting w, double ratio);

/* Check a record: n >= 1 samples, all finite, dt > 0 finite. Messages name
 * the argument ("dt = -1: ...", "samples[3] = nan: ..." with 1-based index). */
vs_status vs_comfort_check(const double *x, size_t n, double dt, vs_error *err);

/* out[0..n) = x weighted by w (out may be x). Reentrant (see above). */
vs_status vs_weight(const double *x, size_t n, double dt, vs_weighting w, double *out,
                    vs_error *err);

/* Measures of a (weighted) signal; n >= 1 (not checked: see vs_comfort_check). */
double vs_comfort_rms(const double *a, size_t n);
double vs_comfort_vdv(const double *a, size_t n, double dt);
double vs_comfort_peak(const double *a, size_t n);  /* max |a| */
double vs_comfort_crest(const double *a, size_t n); /* peak / rms; NaN if rms = 0 */

/* VDV(t0) = VDV(t1)·(t0/t1)^¼; vdv >= 0, t1 > 0, t0 > 0. */
vs_status vs_comfort_vdv_exposure(double vdv, double t1, double t0, double *out, vs_error *err);
#define VS_COMFORT_4H 14400.0

/* eVDV = 1.4·a_w·T^¼ (a_w the weighted r.m.s., T the duration). */
double vs_comfort_evdv(double rms, double duration);

/* (Σ vᵢ⁴)^¼ over n >= 1 values vᵢ >= 0. */
vs_status vs_comfort_combine(const double *v, size_t n, double *out, vs_error *err);

typedef enum vs_running {
    VS_RUNNING_EXPONENTIAL = 0, /* (1/τ)∫ a²(t)·e^((t−t0)/τ) dt, from rest        */
    VS_RUNNING_LINEAR           /* (1/τ)∫_{t0−τ}^{t0} a² dt, zeros before the start */
} vs_running;

/* out[k] = running r.m.s. at sample k. Exponential: the exact discretisation
 * for a² held over each interval, m[k] = α·m[k−1] + (1−α)·a[k]², α = e^(−dt/τ),
 * m[−1] = 0. Linear: the mean of a² over the last round(τ/dt) samples. */
vs_status vs_comfort_running_rms(const double *a, size_t n, double dt, double tau,
                                 vs_running kind, double *out, vs_error *err);

/* MTVV: the maximum of the running r.m.s. (over the whole record). */
vs_status vs_comfort_mtvv(const double *a, size_t n, double dt, double tau, vs_running kind,
                          double *mtvv, vs_error *err);

/* All measures of x weighted by w at once (one weighting pass). */
typedef struct vs_comfort_measures {
    double rms, vdv, peak, crest, mtvv, evdv, duration;
} vs_comfort_measures;

vs_status vs_comfort_measure(const double *x, size_t n, double dt, vs_weighting w,
                             vs_comfort_measures *m, vs_error *err);

#endif
