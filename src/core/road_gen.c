/* road_gen.c — synthetic road profiles (see road_gen.h). */
#include "road_gen.h"

#include <ctype.h>
#include <fftw3.h>
#include <math.h>
#include <string.h>

#define PI 3.14159265358979323846
#define ISO_N0 VS_ISO8608_N0 /* cycle/m, ISO 8608 reference spatial frequency */

/* ---- parameter checks ------------------------------------------------------ */

static vs_status need_positive(const char *gen, const char *name, double v, vs_error *err)
{
    if (!isfinite(v))
        return vs_error_set(err, VS_ERR_INPUT, "%s: %s = %g must be finite", gen, name, v);
    if (!(v > 0))
        return vs_error_set(err, VS_ERR_INPUT, "%s: %s = %.10g must be > 0", gen, name, v);
    return VS_OK;
}

static vs_status need_nonnegative(const char *gen, const char *name, double v, vs_error *err)
{
    if (!isfinite(v))
        return vs_error_set(err, VS_ERR_INPUT, "%s: %s = %g must be finite", gen, name, v);
    if (!(v >= 0))
        return vs_error_set(err, VS_ERR_INPUT, "%s: %s = %.10g must be >= 0", gen, name, v);
    return VS_OK;
}

static vs_status need_finite(const char *gen, const char *name, double v, vs_error *err)
{
    if (!isfinite(v))
        return vs_error_set(err, VS_ERR_INPUT, "%s: %s = %g must be finite", gen, name, v);
    return VS_OK;
}

/* Number of equal intervals of at most h covering len: ceil(len/h), except
 * that a ratio within 1e-9 of an integer counts as that integer (2200/0.05 is
 * 44000.000000000007 in binary). The caller has bounded len/h. */
static size_t intervals(double len, double h)
{
    double q = len / h, r = round(q);
    if (r >= 1 && fabs(q - r) <= 1e-9 * r)
        return (size_t)r;
    return (size_t)ceil(q);
}

static vs_status too_many(const char *gen, double points, vs_error *err)
{
    return vs_error_set(err, VS_ERR_INPUT,
                        "%s: the road would need %.3g points, more than the limit %d "
                        "(make the road shorter or the spacing coarser)",
                        gen, points, VS_ROAD_MAX_POINTS);
}

/* ---- piecewise roads --------------------------------------------------------
 * A road is a chain of segments, each a shape offset added to the height at
 * its start. Points are placed in two passes (count, then fill) so that the
 * profile is allocated once with vs_profile_alloc. */

typedef enum seg_kind {
    SEG_FLAT,    /* 0                                             */
    SEG_LINE,    /* a s/len             (a = rise)                */
    SEG_HALFCOS, /* a (1 - cos(pi s/len))/2                       */
    SEG_SINE,    /* a sin(2 pi s/b)     (b = wavelength)          */
    SEG_CIRCLE   /* sqrt(a^2 - (s - a)^2), len = 2a, b = arc step */
} seg_kind;

typedef struct seg {
    seg_kind kind;
    double len;    /* m                                              */
    double a, b;   /* shape parameters, see seg_kind                 */
    double h_max;  /* largest spacing inside the segment             */
    double h_edge; /* spacing wanted next to its ends (corners etc.) */
} seg;

static double seg_offset(const seg *s, double t)
{
    switch (s->kind) {
    case SEG_FLAT: return 0;
    case SEG_LINE: return s->a * (t / s->len);
    case SEG_HALFCOS: return s->a * 0.5 * (1 - cos(PI * t / s->len));
    case SEG_SINE: return s->a * sin(2 * PI * t / s->b);
    case SEG_CIRCLE: break; /* sampled by circle_points */
    }
    return 0;
}

static size_t circle_intervals(const seg *s)
{
    /* even, so that the crest is a sample */
    size_t m = (size_t)ceil(PI * s->a / s->b);
    m += m % 2;
    return m < 16 ? 16 : m;
}

/* Offsets s_1 < ... < s_m = len from 0 with spacing that starts at <= ha,
 * grows linearly with the distance from either end (ratio ~1 + GROWTH per
 * interval), is at most hmax and ends at <= hb. With s == NULL only counts.
 * The marched positions are scaled down so the last lands on len. */
static size_t graded_offsets(double len, double ha, double hb, double hmax, double *s)
{
    size_t m = 0;
    double pos = 0;
    ha = fmin(ha, hmax);
    hb = fmin(hb, hmax);
    while (pos < len - 1e-6 * hb) {
        /* towards the end: the interval after the new point must be at most
         * 1 + GROWTH times smaller, h <= hb + GROWTH (len - pos - h) */
        double h_end = (hb + VS_ROAD_GROWTH * (len - pos)) / (1 + VS_ROAD_GROWTH);
        double h = fmin(hmax, fmin(ha + VS_ROAD_GROWTH * pos, h_end));
        pos += h;
        if (s)
            s[m] = pos;
        m++;
    }
    if (s) {
        double k = len / pos;
        for (size_t i = 0; i < m; i++)
            s[i] *= k;
        s[m - 1] = len;
    }
    return m;
}

/* An upper bound on graded_offsets' count, computed without marching. */
static double graded_bound(double len, double ha, double hb, double hmax)
{
    ha = fmin(ha, hmax);
    hb = fmin(hb, hmax);
    return len / hmax + (log(hmax / ha) + log(hmax / hb)) / log1p(VS_ROAD_GROWTH) + 4;
}

/* Spacing at the start (ha) and end (hb) of segment i: at a joint the finer of
 * the two neighbours' edge spacings; at the ends of the road its own h_max. */
static void seg_ends(const seg *segs, size_t nseg, size_t i, double *ha, double *hb)
{
    *ha = i == 0 ? segs[i].h_max : fmin(segs[i - 1].h_edge, segs[i].h_edge);
    *hb = i + 1 == nseg ? segs[i].h_max : fmin(segs[i].h_edge, segs[i + 1].h_edge);
}

static vs_status build(const char *gen, const seg *segs, size_t nseg, vs_profile *out,
                       vs_error *err)
{
    out->n = 0;
    out->x = out->y = NULL;
    double bound = 1;
    for (size_t i = 0; i < nseg; i++) {
        double ha, hb;
        seg_ends(segs, nseg, i, &ha, &hb);
        bound += segs[i].kind == SEG_CIRCLE ? PI * segs[i].a / segs[i].b + 17
                                            : graded_bound(segs[i].len, ha, hb, segs[i].h_max);
    }
    if (!(bound <= VS_ROAD_MAX_POINTS))
        return too_many(gen, bound, err);

    size_t n = 1;
    for (size_t i = 0; i < nseg; i++) {
        double ha, hb;
        seg_ends(segs, nseg, i, &ha, &hb);
        n += segs[i].kind == SEG_CIRCLE ? circle_intervals(&segs[i])
                                        : graded_offsets(segs[i].len, ha, hb, segs[i].h_max, NULL);
    }
    vs_status st = vs_profile_alloc(out, n, err);
    if (st != VS_OK) {
        vs_error_prefix(err, "%s: ", gen);
        return st;
    }

    double *x = out->x, *y = out->y;
    size_t k = 0;
    x[0] = 0;
    y[0] = 0;
    for (size_t i = 0; i < nseg; i++) {
        const seg *s = &segs[i];
        double x0 = x[k], y0 = y[k];
        if (s->kind == SEG_CIRCLE) {
            /* Equal angles; heights from the stored x so that every point lies
             * on the circle to rounding; the far foot is exactly level. */
            double r = s->a, xc = x0 + r;
            size_t m = circle_intervals(s);
            for (size_t j = 1; j <= m; j++) {
                double xj = x0 + r * (1 - cos(PI * (double)j / (double)m));
                double d = xj - xc;
                x[k + j] = j == m ? x0 + s->len : xj;
                y[k + j] = j == m ? y0 : y0 + sqrt(fmax(0, (r - d) * (r + d)));
            }
            k += m;
        } else {
            double ha, hb;
            seg_ends(segs, nseg, i, &ha, &hb);
            size_t m = graded_offsets(s->len, ha, hb, s->h_max, x + k + 1);
            for (size_t j = 1; j <= m; j++) {
                double t = x[k + j];
                x[k + j] = x0 + t;
                y[k + j] = y0 + seg_offset(s, t);
            }
            k += m;
        }
    }
    return VS_OK;
}

static seg flat(double len)
{
    return (seg){SEG_FLAT, len, 0, 0, VS_ROAD_FLAT_DX, VS_ROAD_FLAT_DX};
}

static seg line(double len, double rise)
{
    return (seg){SEG_LINE, len, rise, 0, VS_ROAD_FLAT_DX, VS_ROAD_CORNER_DX};
}

/* ---- the obstacle generators ------------------------------------------------ */

vs_status vs_road_level(double length, double dx, vs_profile *out, vs_error *err)
{
    out->n = 0;
    out->x = out->y = NULL;
    vs_status st;
    if ((st = need_positive("level", "length", length, err)) != VS_OK ||
        (st = need_positive("level", "dx", dx, err)) != VS_OK)
        return st;
    if (!(length / dx + 1 <= VS_ROAD_MAX_POINTS))
        return too_many("level", length / dx + 1, err);
    size_t m = intervals(length, dx);
    if ((st = vs_profile_alloc(out, m + 1, err)) != VS_OK) {
        vs_error_prefix(err, "level: ");
        return st;
    }
    for (size_t i = 0; i <= m; i++) {
        out->x[i] = length * ((double)i / (double)m);
        out->y[i] = 0;
    }
    return VS_OK;
}

vs_status vs_road_ramp(double lead_in, double length, double rise, double run_out,
                       vs_profile *out, vs_error *err)
{
    const char *g = "ramp";
    vs_status st;
    out->n = 0;
    out->x = out->y = NULL;
    if ((st = need_positive(g, "lead_in", lead_in, err)) != VS_OK ||
        (st = need_positive(g, "length", length, err)) != VS_OK ||
        (st = need_finite(g, "rise", rise, err)) != VS_OK ||
        (st = need_positive(g, "run_out", run_out, err)) != VS_OK)
        return st;
    seg s[] = {flat(lead_in), line(length, rise), flat(run_out)};
    return build(g, s, 3, out, err);
}

vs_status vs_road_step(double lead_in, double height, double transition, double run_out,
                       vs_profile *out, vs_error *err)
{
    const char *g = "step";
    vs_status st;
    out->n = 0;
    out->x = out->y = NULL;
    if ((st = need_positive(g, "lead_in", lead_in, err)) != VS_OK ||
        (st = need_finite(g, "height", height, err)) != VS_OK ||
        (st = need_positive(g, "transition", transition, err)) != VS_OK ||
        (st = need_positive(g, "run_out", run_out, err)) != VS_OK)
        return st;
    double h = fmin(transition / 32, VS_ROAD_FLAT_DX);
    seg s[] = {flat(lead_in), {SEG_HALFCOS, transition, height, 0, h, h}, flat(run_out)};
    return build(g, s, 3, out, err);
}

vs_status vs_road_sine(double lead_in, double amplitude, double wavelength, double cycles,
                       double run_out, vs_profile *out, vs_error *err)
{
    const char *g = "sine";
    vs_status st;
    out->n = 0;
    out->x = out->y = NULL;
    if ((st = need_positive(g, "lead_in", lead_in, err)) != VS_OK ||
        (st = need_finite(g, "amplitude", amplitude, err)) != VS_OK ||
        (st = need_positive(g, "wavelength", wavelength, err)) != VS_OK ||
        (st = need_positive(g, "cycles", cycles, err)) != VS_OK ||
        (st = need_positive(g, "run_out", run_out, err)) != VS_OK)
        return st;
    if (!isfinite(cycles * wavelength))
        return vs_error_set(err, VS_ERR_INPUT, "sine: cycles = %g times wavelength = %g overflows",
                            cycles, wavelength);
    seg s[] = {flat(lead_in),
               {SEG_SINE, cycles * wavelength, amplitude, wavelength,
                fmin(wavelength / 64, VS_ROAD_FLAT_DX), VS_ROAD_CORNER_DX},
               flat(run_out)};
    return build(g, s, 3, out, err);
}

vs_status vs_road_half_round(double lead_in, double radius, double run_out, double dx,
                             vs_profile *out, vs_error *err)
{
    const char *g = "half_round";
    vs_status st;
    out->n = 0;
    out->x = out->y = NULL;
    if ((st = need_positive(g, "lead_in", lead_in, err)) != VS_OK ||
        (st = need_positive(g, "radius", radius, err)) != VS_OK ||
        (st = need_positive(g, "run_out", run_out, err)) != VS_OK ||
        (st = need_positive(g, "dx", dx, err)) != VS_OK)
        return st;
    if (!(PI * radius / dx <= VS_ROAD_MAX_POINTS))
        return too_many(g, PI * radius / dx, err);
    seg c = {SEG_CIRCLE, 2 * radius, radius, dx, dx, 0};
    /* The level ground next to a foot is graded from the circle's first x gap,
     * so the spline does not ring on the flat. */
    c.h_edge = radius * (1 - cos(PI / (double)circle_intervals(&c)));
    seg s[] = {flat(lead_in), c, flat(run_out)};
    return build(g, s, 3, out, err);
}

vs_status vs_road_trapezoid(double lead_in, double height, double ramp_up_length,
                            double top_length, double ramp_down_length, double run_out,
                            vs_profile *out, vs_error *err)
{
    const char *g = "trapezoid";
    vs_status st;
    out->n = 0;
    out->x = out->y = NULL;
    if ((st = need_positive(g, "lead_in", lead_in, err)) != VS_OK ||
        (st = need_finite(g, "height", height, err)) != VS_OK ||
        (st = need_positive(g, "ramp_up_length", ramp_up_length, err)) != VS_OK ||
        (st = need_nonnegative(g, "top_length", top_length, err)) != VS_OK ||
        (st = need_positive(g, "ramp_down_length", ramp_down_length, err)) != VS_OK ||
        (st = need_positive(g, "run_out", run_out, err)) != VS_OK)
        return st;
    seg s[5];
    size_t n = 0;
    s[n++] = flat(lead_in);
    s[n++] = line(ramp_up_length, height);
    if (top_length > 0)
        s[n++] = flat(top_length);
    s[n++] = line(ramp_down_length, -height);
    s[n++] = flat(run_out);
    return build(g, s, n, out, err);
}

vs_status vs_road_ditch_bump(double lead_in, double ditch_depth, double ditch_width,
                             double gap, double bump_height, double bump_width,
                             double run_out, vs_profile *out, vs_error *err)
{
    const char *g = "ditch_bump";
    vs_status st;
    out->n = 0;
    out->x = out->y = NULL;
    if ((st = need_positive(g, "lead_in", lead_in, err)) != VS_OK ||
        (st = need_positive(g, "ditch_depth", ditch_depth, err)) != VS_OK ||
        (st = need_positive(g, "ditch_width", ditch_width, err)) != VS_OK ||
        (st = need_nonnegative(g, "gap", gap, err)) != VS_OK ||
        (st = need_positive(g, "bump_height", bump_height, err)) != VS_OK ||
        (st = need_positive(g, "bump_width", bump_width, err)) != VS_OK ||
        (st = need_positive(g, "run_out", run_out, err)) != VS_OK)
        return st;
    /* Each cosine is built as two half-cosines so that the ditch's bottom and
     * the bump's crest are samples. The curvature jumps where a cosine meets
     * the level road: sampling 4x finer there (and, harmlessly, at the
     * bottom/crest) makes the spline's error there ~16x smaller. */
    double hd = fmin(ditch_width / 64, VS_ROAD_FLAT_DX);
    double hbmp = fmin(bump_width / 64, VS_ROAD_FLAT_DX);
    seg s[7];
    size_t n = 0;
    s[n++] = flat(lead_in);
    s[n++] = (seg){SEG_HALFCOS, ditch_width / 2, -ditch_depth, 0, hd, hd / 4};
    s[n++] = (seg){SEG_HALFCOS, ditch_width / 2, ditch_depth, 0, hd, hd / 4};
    if (gap > 0)
        s[n++] = flat(gap);
    s[n++] = (seg){SEG_HALFCOS, bump_width / 2, bump_height, 0, hbmp, hbmp / 4};
    s[n++] = (seg){SEG_HALFCOS, bump_width / 2, -bump_height, 0, hbmp, hbmp / 4};
    s[n++] = flat(run_out);
    return build(g, s, n, out, err);
}

/* ---- ISO 8608 --------------------------------------------------------------- */

double vs_iso8608_psd(double gd_n0, double n0, double w, double n)
{
    if (w == 2.0) /* the standard's waviness, as the generator always computed it */
        return gd_n0 * (n0 / n) * (n0 / n);
    return gd_n0 * pow(n / n0, -w);
}

vs_status vs_iso8608_class_gd(const char *cls, double *gd_n0, vs_error *err)
{
    if (!cls || !cls[0] || cls[1] || toupper((unsigned char)cls[0]) < 'A' ||
        toupper((unsigned char)cls[0]) > 'H')
        return vs_error_set(err, VS_ERR_INPUT, "iso8608: class = '%s' must be one of A..H",
                            cls ? cls : "(null)");
    /* A 16e-6 m^3, x4 per class */
    *gd_n0 = 16e-6 * ldexp(1.0, 2 * (toupper((unsigned char)cls[0]) - 'A'));
    return VS_OK;
}

/* splitmix64 (Steele, Lea, Flood 2014): the z-th output is a fixed function of
 * seed + z·golden-gamma, integer arithmetic only, so identical everywhere. */
static uint64_t splitmix64_at(uint64_t seed, uint64_t i)
{
    uint64_t z = seed + i * UINT64_C(0x9E3779B97F4A7C15);
    z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
    return z ^ (z >> 31);
}

typedef struct iso_grid {
    size_t n;           /* samples per period                */
    double dx;          /* actual spacing length/n           */
    size_t i_min, i_max;/* harmonic index range              */
} iso_grid;

static vs_status iso_check(const vs_iso8608 *p, int whole_road, iso_grid *g, vs_error *err)
{
    const char *n = "iso8608";
    vs_status st;
    if (!p)
        return vs_error_set(err, VS_ERR_INPUT, "iso8608: no parameters given");
    if ((st = need_positive(n, "gd_n0", p->gd_n0, err)) != VS_OK ||
        (st = need_positive(n, "length", p->length, err)) != VS_OK ||
        (st = need_positive(n, "dx", p->dx, err)) != VS_OK ||
        (st = need_positive(n, "n_min", p->n_min, err)) != VS_OK ||
        (st = need_positive(n, "n_max", p->n_max, err)) != VS_OK)
        return st;
    if (whole_road &&
        ((st = need_positive(n, "fade", p->fade, err)) != VS_OK ||
         (st = need_nonnegative(n, "lead_in", p->lead_in, err)) != VS_OK ||
         (st = need_nonnegative(n, "run_out", p->run_out, err)) != VS_OK))
        return st;
    double pts = p->length / p->dx + 2;
    if (whole_road)
        pts += (p->lead_in + p->run_out) / p->dx + 2;
    if (!(pts <= VS_ROAD_MAX_POINTS))
        return too_many(n, pts, err);
    if (!(p->n_max > p->n_min))
        return vs_error_set(err, VS_ERR_INPUT, "iso8608: n_max = %.10g must be > n_min = %.10g",
                            p->n_max, p->n_min);
    if (whole_road && !(2 * p->fade <= p->length))
        return vs_error_set(err, VS_ERR_INPUT,
                            "iso8608: fade = %.10g must be at most length/2 = %.10g", p->fade,
                            p->length / 2);
    g->n = intervals(p->length, p->dx);
    g->dx = p->length / (double)g->n;
    /* n_i = i/length; tolerate rounding in n·length (0.01·2200 = 22.000000000000004) */
    double qmin = p->n_min * p->length, qmax = p->n_max * p->length;
    double imin = ceil(qmin - 1e-9 * qmin), imax = floor(qmax + 1e-9 * qmax);
    if (qmin < 1 - 1e-9)
        return vs_error_set(err, VS_ERR_INPUT,
                            "iso8608: n_min = %.10g must be >= 1/length = %.10g cycle/m", p->n_min,
                            1 / p->length);
    if (!(2 * imax < (double)g->n))
        return vs_error_set(err, VS_ERR_INPUT,
                            "iso8608: n_max = %.10g must be below the Nyquist frequency "
                            "1/(2 dx) = %.10g cycle/m (dx = %.10g)",
                            p->n_max, 0.5 / g->dx, g->dx);
    if (imax < imin)
        return vs_error_set(err, VS_ERR_INPUT,
                            "iso8608: no harmonic i/length lies in [n_min, n_max] = [%.10g, %.10g]",
                            p->n_min, p->n_max);
    g->i_min = (size_t)imin;
    g->i_max = (size_t)imax;
    return VS_OK;
}

/* The field on the grid into h[0..n-1]. */
static vs_status iso_synthesise(const vs_iso8608 *p, const iso_grid *g, double *h, vs_error *err)
{
    /* On the grid x_k = k·length/N with n_i = i/length, the harmonic sum is
     *   h_k = sum_i A_i cos(2 pi i k/N + phi_i) = sum_j Y_j exp(+2 pi i j k/N)
     * with Y_i = (A_i/2) e^{i phi_i} and Y_{N-i} = conj(Y_i): exactly the
     * inverse real DFT that FFTW's c2r computes (unnormalised), in O(N log N)
     * instead of O(N·harmonics). No i = 0 term (zero mean); i_max < N/2, so
     * the Nyquist bin, whose imaginary part c2r discards, is unused. */
    size_t nc = g->n / 2 + 1;
    fftw_complex *spec = fftw_malloc(nc * sizeof *spec);
    double *buf = fftw_malloc(g->n * sizeof *buf);
    if (!spec || !buf) {
        fftw_free(spec);
        fftw_free(buf);
        return vs_error_set(err, VS_ERR_MEMORY, "iso8608: out of memory for %zu points", g->n);
    }
    memset(spec, 0, nc * sizeof *spec);
    double dn = 1 / p->length;
    for (size_t i = g->i_min; i <= g->i_max; i++) {
        double n = (double)i * dn;
        double gd = vs_iso8608_psd(p->gd_n0, ISO_N0, 2.0, n);
        double a = sqrt(2 * gd * dn);
        double u = (double)(splitmix64_at(p->seed, i) >> 11) * 0x1.0p-53;
        double phi = 2 * PI * u;
        spec[i][0] = 0.5 * a * cos(phi);
        spec[i][1] = 0.5 * a * sin(phi);
    }
    fftw_plan plan = fftw_plan_dft_c2r_1d((int)g->n, spec, buf, FFTW_ESTIMATE);
    if (!plan) {
        fftw_free(spec);
        fftw_free(buf);
        return vs_error_set(err, VS_ERR_MEMORY, "iso8608: FFTW could not plan a transform of %zu points",
                            g->n);
    }
    fftw_execute(plan);
    fftw_destroy_plan(plan);
    memcpy(h, buf, g->n * sizeof *h);
    fftw_free(spec);
    fftw_free(buf);
    return VS_OK;
}

vs_status vs_road_iso8608_field(const vs_iso8608 *p, vs_profile *out, vs_error *err)
{
    out->n = 0;
    out->x = out->y = NULL;
    iso_grid g;
    vs_status st;
    if ((st = iso_check(p, 0, &g, err)) != VS_OK)
        return st;
    if ((st = vs_profile_alloc(out, g.n, err)) != VS_OK) {
        vs_error_prefix(err, "iso8608: ");
        return st;
    }
    if ((st = iso_synthesise(p, &g, out->y, err)) != VS_OK) {
        vs_profile_free(out);
        return st;
    }
    for (size_t k = 0; k < g.n; k++)
        out->x[k] = (double)k * g.dx;
    return VS_OK;
}

vs_status vs_road_iso8608(const vs_iso8608 *p, vs_profile *out, vs_error *err)
{
    out->n = 0;
    out->x = out->y = NULL;
    iso_grid g;
    vs_status st;
    if ((st = iso_check(p, 1, &g, err)) != VS_OK)
        return st;
    size_t m_in = p->lead_in > 0 ? intervals(p->lead_in, p->dx) : 0;
    size_t m_out = p->run_out > 0 ? intervals(p->run_out, p->dx) : 0;
    if ((st = vs_profile_alloc(out, m_in + g.n + 1 + m_out, err)) != VS_OK) {
        vs_error_prefix(err, "iso8608: ");
        return st;
    }
    double *x = out->x, *y = out->y;
    for (size_t j = 0; j < m_in; j++) {
        x[j] = p->lead_in * ((double)j / (double)m_in);
        y[j] = 0;
    }
    double *h = y + m_in; /* the field goes straight into place, then is faded */
    if ((st = iso_synthesise(p, &g, h, err)) != VS_OK) {
        vs_profile_free(out);
        return st;
    }
    h[g.n] = h[0]; /* close the period */
    for (size_t k = 0; k <= g.n; k++) {
        double s = (double)k * g.dx, w = 1;
        if (s < p->fade)
            w = 0.5 * (1 - cos(PI * s / p->fade));
        else if (p->length - s < p->fade)
            w = 0.5 * (1 - cos(PI * fmax(0, p->length - s) / p->fade));
        x[m_in + k] = p->lead_in + s;
        h[k] *= w;
    }
    h[0] = 0; /* w = 0 at both ends exactly: avoid -0.0 */
    h[g.n] = 0;
    double x_end = p->lead_in + p->length;
    x[m_in + g.n] = x_end;
    for (size_t j = 1; j <= m_out; j++) {
        x[m_in + g.n + j] = x_end + p->run_out * ((double)j / (double)m_out);
        y[m_in + g.n + j] = 0;
    }
    return VS_OK;
}

/* ---- concatenation ---------------------------------------------------------- */

static vs_status check_profile(const char *which, const vs_profile *p, vs_error *err)
{
    if (!p || p->n < 2 || !p->x || !p->y)
        return vs_error_set(err, VS_ERR_INPUT, "concat: %s has %zu points, needs at least 2",
                            which, p ? p->n : 0);
    for (size_t i = 0; i < p->n; i++) {
        if (!isfinite(p->x[i]) || !isfinite(p->y[i]))
            return vs_error_set(err, VS_ERR_INPUT, "concat: %s point %zu = (%g, %g) is not finite",
                                which, i, p->x[i], p->y[i]);
        if (i > 0 && !(p->x[i] > p->x[i - 1]))
            return vs_error_set(err, VS_ERR_INPUT,
                                "concat: %s x[%zu] = %.17g must be > x[%zu] = %.17g", which, i,
                                p->x[i], i - 1, p->x[i - 1]);
    }
    return VS_OK;
}

vs_status vs_road_concat(const vs_profile *a, const vs_profile *b, vs_profile *out,
                         vs_error *err)
{
    vs_status st;
    if ((st = check_profile("a", a, err)) != VS_OK || (st = check_profile("b", b, err)) != VS_OK)
        return st;
    if (!(a->n - 1 + b->n <= VS_ROAD_MAX_POINTS))
        return too_many("concat", (double)(a->n - 1 + b->n), err);
    vs_profile r;
    if ((st = vs_profile_alloc(&r, a->n + b->n - 1, err)) != VS_OK) {
        vs_error_prefix(err, "concat: ");
        return st;
    }
    memcpy(r.x, a->x, a->n * sizeof *r.x);
    memcpy(r.y, a->y, a->n * sizeof *r.y);
    double xa = a->x[a->n - 1], ya = a->y[a->n - 1];
    for (size_t i = 1; i < b->n; i++) {
        r.x[a->n - 1 + i] = xa + (b->x[i] - b->x[0]);
        r.y[a->n - 1 + i] = ya + (b->y[i] - b->y[0]);
    }
    /* Far from 0 a tiny first interval of b could round to no advance. */
    for (size_t i = a->n; i < r.n; i++)
        if (!(r.x[i] > r.x[i - 1])) {
            vs_profile_free(&r);
            return vs_error_set(err, VS_ERR_INPUT,
                                "concat: b's interval %zu is too short to keep x increasing "
                                "after the shift by %.17g", i - a->n + 1, xa - b->x[0]);
        }
    if (out == a || out == b)
        vs_profile_free(out);
    *out = r;
    return VS_OK;
}
