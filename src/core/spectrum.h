/* spectrum.h — frequency content of a channel through FFTW (docs/theory/ride-comfort.md
 * "Spectra"): the single-sided amplitude spectrum (no window by default, as
 * the thesis §3.13 does) and the Welch power spectral density (Hann window,
 * the caller's segment length and overlap).
 *
 * Both return bins k = 0..M/2 at f_k = k·df, df = 1/(M·dt), M the transform
 * length (the record for the amplitude spectrum, a segment for the PSD), and
 * state their resolution: df, the equivalent noise bandwidth of the window
 * (enbw = fs·Σw²/(Σw)², Hz: df without a window, 1.5·df for Hann) and the
 * number of averaged segments.
 *
 * Scaling (single-sided): amplitude A_k = c_k·|X_k|/Σw, so a sinusoid of
 * amplitude A at a bin frequency gives A_k = A (with or without the Hann
 * window); PSD P_k = c_k·⟨|X_k|²⟩/(fs·Σw²) in unit²/Hz, so Σ P_k·df is the
 * (windowed) mean square; c_k = 2 except at DC and at the Nyquist bin.
 *
 * Thread safety: reentrant; FFTW plans are made under vs_fftw_lock. */
#ifndef VS_SPECTRUM_H
#define VS_SPECTRUM_H

#include <stddef.h>

#include "error.h"

typedef enum vs_window { VS_WINDOW_NONE = 0, VS_WINDOW_HANN } vs_window;

typedef struct vs_spectrum {
    double *f, *value; /* count bins; owned, free with vs_spectrum_free       */
    size_t count;
    double df;         /* bin spacing, Hz                                     */
    double enbw;       /* equivalent noise bandwidth of one bin, Hz           */
    size_t segment;    /* transform length M (samples)                        */
    size_t overlap;    /* samples shared by consecutive segments (PSD)        */
    size_t averages;   /* segments averaged (1 for the amplitude spectrum)    */
    vs_window window;
} vs_spectrum;

/* "none" / "hann"; err names the bad value. */
vs_status vs_window_parse(const char *name, vs_window *w, vs_error *err);
const char *vs_window_name(vs_window w);

/* Amplitude spectrum of x[0..n) (n >= 2) sampled every dt; remove_mean
 * subtracts the record's mean first. */
vs_status vs_spectrum_amplitude(const double *x, size_t n, double dt, vs_window window,
                                int remove_mean, vs_spectrum *out, vs_error *err);

/* Welch PSD: segments of `segment` samples (2 <= segment <= n), consecutive
 * segments overlapping by the fraction `overlap` (0 <= overlap < 1, rounded to
 * whole samples), each windowed (and its mean removed when remove_mean),
 * periodograms averaged. Samples after the last whole segment are unused. */
vs_status vs_spectrum_psd(const double *x, size_t n, double dt, size_t segment, double overlap,
                          vs_window window, int remove_mean, vs_spectrum *out, vs_error *err);

/* The default PSD segment for n samples: the largest power of two <= n/4
 * (about 7 averages at 50 % overlap), at least min(n, 16). */
size_t vs_spectrum_default_segment(size_t n);

void vs_spectrum_free(vs_spectrum *s);

/* The process-wide lock around FFTW's planner (not thread-safe): take it
 * around fftw_plan_* and fftw_destroy_plan, never around fftw_execute. */
void vs_fftw_lock(void);
void vs_fftw_unlock(void);

#endif
