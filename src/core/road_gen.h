/* road_gen.h — synthetic road profiles: obstacles and ISO 8608 random roads.
 *
 * Every generator fills a vs_profile of (x, height) points, SI units (m), with
 * x strictly increasing from x = 0. Every road starts with a level lead-in at
 * height 0 and ends with a level run-out, so that a vehicle starts on level
 * ground under all wheels and its motion can die out (docs/theory/cases.md, "The roads").
 *
 * The points are later fed to a natural cubic spline (route.h), which cannot
 * follow a slope discontinuity: it overshoots over a few intervals either side
 * of a corner, by roughly (slope jump) x (local spacing) / 10. The generators
 * therefore sample with a graded spacing: VS_ROAD_CORNER_DX either side of
 * every corner, growing by at most VS_ROAD_GROWTH per interval to at most
 * VS_ROAD_FLAT_DX on level and straight parts; smooth curved parts are sampled
 * at a fixed fraction of their length scale (stated per generator).
 *
 * Output: *out is overwritten (not freed first — pass an empty or fresh
 * profile) and owned by the caller (vs_profile_free). On failure *out is left
 * empty. Bad parameters (non-finite, non-positive where a length is required,
 * or a road needing more than VS_ROAD_MAX_POINTS points) return VS_ERR_INPUT
 * with a message naming the generator, the parameter and its value, e.g.
 * "half_round: radius = -0.2 must be > 0".
 *
 * vs_road_iso8608 and vs_road_iso8608_field create an FFTW plan, and FFTW's
 * planner is not thread-safe: call them from one thread at a time. All other
 * generators are pure functions of their arguments. */
#ifndef VS_ROAD_GEN_H
#define VS_ROAD_GEN_H

#include <stddef.h>
#include <stdint.h>

#include "error.h"
#include "profile.h"

#define VS_ROAD_FLAT_DX 0.05          /* m, largest spacing on level/straight parts */
#define VS_ROAD_CORNER_DX 0.5e-3      /* m, spacing either side of a corner         */
#define VS_ROAD_GROWTH 0.2            /* spacing grows <= 20 % per interval         */
#define VS_ROAD_MAX_POINTS 100000000  /* refuse roads needing more points (~1.6 GB) */
#define VS_ROAD_STEP_TRANSITION 0.005 /* m, suggested transition length for a step  */

/* Level road at height 0 over [0, length]: ceil(length/dx) equal intervals
 * (spacing length/N <= dx). length > 0, dx > 0. */
vs_status vs_road_level(double length, double dx, vs_profile *out, vs_error *err);

/* Ramp: level at 0 for lead_in, then a constant slope rise/length up (or down,
 * rise < 0) to height rise over `length`, then level at `rise` for run_out.
 *   y = 0                          x <= a            (a = lead_in)
 *   y = rise (x - a) / length      a <= x <= a + length
 *   y = rise                       x >= a + length
 * lead_in, length, run_out > 0; rise finite. Total length a + length + run_out. */
vs_status vs_road_ramp(double lead_in, double length, double rise, double run_out,
                       vs_profile *out, vs_error *err);

/* Step of `height` (negative: a step down). A spline cannot represent a true
 * discontinuity, so the step is a half-cosine ramp of explicit length
 * `transition` (VS_ROAD_STEP_TRANSITION = 5 mm is a good value), slope 0 at
 * both ends, sampled at transition/32:
 *   y = 0                                      x <= a        (a = lead_in)
 *   y = height (1 - cos(pi (x - a)/transition)) / 2   a <= x <= a + transition
 *   y = height                                 x >= a + transition
 * lead_in, transition, run_out > 0; height finite. */
vs_status vs_road_step(double lead_in, double height, double transition, double run_out,
                       vs_profile *out, vs_error *err);

/* Sine wave of `cycles` periods starting at a zero crossing going up:
 *   y = amplitude sin(2 pi (x - a)/wavelength)   a <= x <= a + cycles wavelength
 * level at 0 before; level after at the final height (0 when 2·cycles is an
 * integer). Sampled at min(wavelength/64, VS_ROAD_FLAT_DX); the slope jumps at
 * both ends are corners. lead_in, wavelength, cycles, run_out > 0; amplitude
 * finite. */
vs_status vs_road_sine(double lead_in, double amplitude, double wavelength, double cycles,
                       double run_out, vs_profile *out, vs_error *err);

/* Half-round bump, the exact circle (the thesis's 200 mm qualification bump
 * has radius 0.2):
 *   y = sqrt(R^2 - (x - xc)^2)   |x - xc| <= R,  xc = lead_in + R,
 *   y = 0 elsewhere.
 * The circle is sampled at equal angles, arc length <= dx apart (an even
 * number of intervals, at least 16, so the crest is a sample); the x spacing
 * shrinks as R(1 - cos) towards the vertical flanks, and heights are computed
 * from the stored x. A vertical tangent cannot be interpolated: a natural
 * spline through the points misses the circle by ~0.32·dx inside the first
 * interval of each flank and dips ~0.09·dx below the level just before each
 * foot (measured for R = 0.2, dx 0.5-5 mm). dx = 1 mm is a good value. Total
 * length lead_in + 2R + run_out. lead_in, radius, run_out, dx > 0. */
vs_status vs_road_half_round(double lead_in, double radius, double run_out, double dx,
                             vs_profile *out, vs_error *err);

/* Trapezoid: level at 0, a straight ramp up to `height` over ramp_up_length, a
 * level top of top_length, a straight ramp down to 0 over ramp_down_length,
 * level at 0 for run_out. Negative height: a pothole with sloping walls.
 * lead_in, ramp lengths, run_out > 0; top_length >= 0; height finite. */
vs_status vs_road_trapezoid(double lead_in, double height, double ramp_up_length,
                            double top_length, double ramp_down_length, double run_out,
                            vs_profile *out, vs_error *err);

/* Ditch followed by a bump, like crossing a fallen tree (reconstructed: the
 * thesis gives no dimensions). Both are full cosine waves, slope 0 at their
 * ends (so the road is C1), sampled at min(width/64, VS_ROAD_FLAT_DX):
 *   ditch  y = -ditch_depth (1 - cos(2 pi s/ditch_width)) / 2,  s = x - a,
 *          a = lead_in, 0 <= s <= ditch_width
 *   level  y = 0 for `gap` (may be 0)
 *   bump   y = bump_height (1 - cos(2 pi s/bump_width)) / 2,  s = x - b,
 *          b = a + ditch_width + gap, 0 <= s <= bump_width
 *   level  y = 0 for run_out.
 * A plausible fallen-tree crossing: ditch 0.3 m deep, 1.5 m wide, gap 0.5 m,
 * bump 0.3 m high, 0.6 m wide. lead_in, depth, widths, height, run_out > 0;
 * gap >= 0. */
vs_status vs_road_ditch_bump(double lead_in, double ditch_depth, double ditch_width,
                             double gap, double bump_height, double bump_width,
                             double run_out, vs_profile *out, vs_error *err);

/* ISO 8608 random road (docs/theory/ride-comfort.md, "ISO 8608 road roughness"). */
typedef struct vs_iso8608 {
    double gd_n0;   /* G_d(n0), m^3, at n0 = 0.1 cycle/m (vs_iso8608_class_gd)  */
    double length;  /* m, the random section = one period of the synthesis      */
    double dx;      /* m, largest spacing; actual = length / ceil(length/dx)    */
    double n_min;   /* cycle/m, lowest spatial frequency, >= 1/length           */
    double n_max;   /* cycle/m, highest, below the Nyquist frequency 1/(2 dx)   */
    double fade;    /* m, fade-in at the start and fade-out at the end, > 0     */
    double lead_in; /* m, level at 0 before the random section, >= 0            */
    double run_out; /* m, level at 0 after it, >= 0                             */
    uint64_t seed;  /* phases; same seed -> same phases on every platform       */
} vs_iso8608;

/* G_d(n0) in m^3 of an ISO 8608 class, the class's geometric mean: "A" 16e-6,
 * "B" 64e-6, ... "H" 262144e-6 (x4 per class; case-insensitive). */
vs_status vs_iso8608_class_gd(const char *cls, double *gd_n0, vs_error *err);

/* The raw periodic random field, one period: N = ceil(length/dx) points
 * x_k = k·length/N, k = 0..N-1 (no fade, no lead-in),
 *   h(x) = sum_i sqrt(2 G_d(n_i) dn) cos(2 pi n_i x + phi_i),
 *   n_i = i dn, dn = 1/length, i = ceil(n_min/dn) .. floor(n_max/dn),
 *   G_d(n) = gd_n0 (n/0.1)^-2.
 * It has zero mean (no i = 0 term) and variance exactly sum_i G_d(n_i) dn over
 * the period, a Riemann sum of sigma^2 = gd_n0 n0^2 (1/n_min - 1/n_max).
 * Phase phi_i = 2 pi u_i, u_i = (z_i >> 11)·2^-53, where z_i is the i-th
 * output (i = 1, 2, ...) of splitmix64 started at state `seed`; harmonics
 * below n_min consume their draw, so phi_i depends only on seed and i. The
 * heights are then bit-identical run to run with the same FFTW build and CPU;
 * another platform's FFTW may pick other codelets and differ by rounding. */
vs_status vs_road_iso8608_field(const vs_iso8608 *p, vs_profile *out, vs_error *err);

/* The road: level at 0 over [0, lead_in) sampled <= dx apart; then the field
 * over [lead_in, lead_in + length] (N+1 points, the last one closing the
 * period) multiplied by a window w that rises as (1 - cos(pi s/fade))/2 over
 * the first `fade` metres, is 1 in the middle and falls symmetrically over
 * the last `fade` metres, so the road starts and ends level at 0 (slope 0);
 * then level at 0 for run_out. Requires 2·fade <= length. */
vs_status vs_road_iso8608(const vs_iso8608 *p, vs_profile *out, vs_error *err);

/* b appended after a: b's x shifted to start at a's last x and its heights
 * shifted so that the join is continuous; b's first point is dropped (it
 * coincides with a's last), so out has a.n + b.n - 1 points. a and b need at
 * least 2 points each with finite values and x strictly increasing. out may
 * be a or b (the old arrays are then freed); otherwise *out is overwritten.
 * On failure *out is untouched. */
vs_status vs_road_concat(const vs_profile *a, const vs_profile *b, vs_profile *out,
                         vs_error *err);

#endif
