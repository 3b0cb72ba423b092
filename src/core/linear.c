/* linear.c — linearisation, modes, frequency responses and spectral ride
 * values of the pitch-plane vehicle (see linear.h for the method). */
#include "linear.h"
#include "road_gen.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

/* Central-difference steps: displacements (m, rad), velocities (m/s, rad/s)
 * and road heights (m). Far below any characteristic's break-point spacing
 * (millimetres) and far above rounding (the truncation error of a smooth
 * function is O(h²) ~ 1e-12 relative; rounding ~ eps/h ~ 1e-10). */
#define STEP_Q 1e-6
#define STEP_QD 1e-6
#define STEP_ROAD 1e-6

/* LAPACK's general eigen-solver (Fortran calling convention). */
extern void dgeev_(const char *jobvl, const char *jobvr, const int *n, double *a, const int *lda,
                   double *wr, double *wi, double *vl, const int *ldvl, double *vr,
                   const int *ldvr, double *work, const int *lwork, int *info);

static const char *const damping_names[] = {"mean", "compression", "rebound"};

vs_status vs_linear_damping_parse(const char *name, vs_linear_damping *d, vs_error *err)
{
    for (int i = 0; i < 3; i++)
        if (strcmp(name, damping_names[i]) == 0) {
            *d = (vs_linear_damping)i;
            return VS_OK;
        }
    return vs_error_set(err, VS_ERR_INPUT,
                        "damping = \"%s\": expected \"mean\", \"compression\" or \"rebound\"", name);
}

void vs_linear_options_default(vs_linear_options *o)
{
    o->equilibrium = VS_EQ_EQUAL_SPRINGS_RESET;
    o->wheel_equation = VS_WHEEL_CORRECTED;
    o->damping = VS_LINEAR_MEAN;
}

int vs_linear_output_index(const vs_linear *lin, const char *name)
{
    for (int k = 0; k < lin->n_outputs; k++)
        if (strcmp(lin->output_names[k], name) == 0)
            return k;
    return -1;
}

/* ---- linearisation ----------------------------------------------------------- */

/* A damper that uses one side's slope at zero rate on both sides. */
static vs_status one_sided(vs_charac *ch, vs_linear_damping d, vs_error *err)
{
    if (d == VS_LINEAR_MEAN || vs_charac_is_zero(ch))
        return VS_OK;
    double c[6];
    memcpy(c, ch->c, sizeof c);
    if (d == VS_LINEAR_COMPRESSION)
        c[3] = c[2];
    else
        c[2] = c[3];
    return vs_charac_init(ch, ch->x, c, "damper", err);
}

/* The derivative (q̇, q̈) and every channel but time at state y, time 0. */
static int evaluate(vs_model *m, const double *y, double *dy, double *out)
{
    const int n = m->n_dof;
    vs_eval e;
    int bad = vs_model_eval(m, 0.0, y, y + n, &e);
    for (int j = 0; j < n; j++) {
        dy[j] = y[n + j];
        dy[n + j] = e.qdd[j];
    }
    double all[VS_CHANNEL_MAX];
    vs_channel_values(m, 0.0, y, &e, all);
    memcpy(out, all + 1, (size_t)(vs_channel_count(&m->veh) - 1) * sizeof *out);
    return bad;
}

/* Columns of A and C: ∂/∂y_j by central differences. */
static void state_columns(vs_model *m, const double *y0, vs_linear *lin)
{
    const int ns = lin->n_states, no = lin->n_outputs;
    for (int j = 0; j < ns; j++) {
        double h = j < lin->n_dof ? STEP_Q : STEP_QD;
        double yp[VS_LINEAR_MAX_STATES], ym[VS_LINEAR_MAX_STATES];
        double fp[VS_LINEAR_MAX_STATES], fm[VS_LINEAR_MAX_STATES];
        double op[VS_LINEAR_MAX_OUTPUTS], om[VS_LINEAR_MAX_OUTPUTS];
        memcpy(yp, y0, (size_t)ns * sizeof *yp);
        memcpy(ym, y0, (size_t)ns * sizeof *ym);
        yp[j] += h;
        ym[j] -= h;
        evaluate(m, yp, fp, op);
        evaluate(m, ym, fm, om);
        for (int r = 0; r < ns; r++)
            lin->a[r * ns + j] = (fp[r] - fm[r]) / (2 * h);
        for (int k = 0; k < no; k++)
            lin->c[k * ns + j] = (op[k] - om[k]) / (2 * h);
    }
}

/* A road through knots at every contact point: `height` under wheel i, 0
 * under the others, and 0 one metre beyond the first and last wheel. */
static vs_status bump_route(const vs_linear *lin, int i, double height, vs_route **out,
                            vs_error *err)
{
    double x[VS_MAX_AXLES + 2], y[VS_MAX_AXLES + 2];
    int n = 0;
    double lo = lin->contact_x[0], hi = lin->contact_x[0];
    for (int j = 0; j < lin->n_axles; j++) {
        x[n] = lin->contact_x[j];
        y[n++] = j == i ? height : 0.0;
        lo = fmin(lo, lin->contact_x[j]);
        hi = fmax(hi, lin->contact_x[j]);
    }
    x[n] = lo - 1.0;
    y[n++] = 0.0;
    x[n] = hi + 1.0;
    y[n++] = 0.0;
    return vs_route_new(x, y, (size_t)n, VS_ROUTE_REFUSE, "linearisation road", out, err);
}

/* Columns of B_h and D_h: the road height under wheel i, ±STEP_ROAD. */
static vs_status road_columns(const vs_model *m0, const double *y0, vs_linear *lin, vs_error *err)
{
    const int ns = lin->n_states, no = lin->n_outputs, na = lin->n_axles;
    for (int i = 0; i < na; i++) {
        double f[2][VS_LINEAR_MAX_STATES], o[2][VS_LINEAR_MAX_OUTPUTS];
        for (int side = 0; side < 2; side++) {
            vs_route *route;
            vs_status s = bump_route(lin, i, side ? -STEP_ROAD : STEP_ROAD, &route, err);
            if (s != VS_OK)
                return s;
            vs_model m = *m0;
            m.route = route;
            for (int j = 0; j < na; j++)
                m.cursor[j].i = 0;
            evaluate(&m, y0, f[side], o[side]);
            vs_route_free(route);
        }
        for (int r = 0; r < ns; r++)
            lin->b_height[r * na + i] = (f[0][r] - f[1][r]) / (2 * STEP_ROAD);
        for (int k = 0; k < no; k++)
            lin->d_height[k * na + i] = (o[0][k] - o[1][k]) / (2 * STEP_ROAD);
    }
    return VS_OK;
}

/* Central-difference slope of a characteristic at x (the mean at a kink). */
static double slope_at(const vs_charac *ch, double x, double h)
{
    return (vs_charac_eval(ch, x + h) - vs_charac_eval(ch, x - h)) / (2 * h);
}

/* Columns of B_r and D_r from the height columns (linear.h, "Road inputs"). */
static vs_status rate_columns(const vs_model *m, vs_linear *lin, vs_error *err)
{
    const int ns = lin->n_states, no = lin->n_outputs, na = lin->n_axles;
    for (int i = 0; i < na; i++) {
        const vs_tyre *ty = &m->veh.axle[i].tyre;
        double defl = lin->equilibrium.eval.axle[i].tyre_deflection;
        double ks = slope_at(&ty->stiffness, defl, STEP_ROAD);
        double cs = slope_at(&ty->damping, 0.0, STEP_QD);
        if (!(ks > 0))
            return vs_error_set(err, VS_ERR_INPUT,
                                "linearise: the tyre of axle %d has stiffness slope %g N/m at its "
                                "equilibrium deflection %g m (must be > 0)", i + 1, ks, defl);
        double ratio = cs / ks;
        char name[VS_CHANNEL_NAME_MAX];
        snprintf(name, sizeof name, "wheel%d.tyre_deflection", i + 1);
        int k_defl = vs_linear_output_index(lin, name);
        snprintf(name, sizeof name, "wheel%d.tyre_rate", i + 1);
        int k_rate = vs_linear_output_index(lin, name);
        for (int r = 0; r < ns; r++)
            lin->b_rate[r * na + i] = lin->b_height[r * na + i] * ratio;
        for (int k = 0; k < no; k++)
            lin->d_rate[k * na + i] = k == k_defl ? 0.0
                                      : k == k_rate ? -1.0
                                                    : lin->d_height[k * na + i] * ratio;
    }
    return VS_OK;
}

/* Note a characteristic whose equilibrium deflection x is near a break point. */
static void note_kink(vs_linear *lin, const vs_charac *ch, double x, int axle, const char *what)
{
    if (vs_charac_is_zero(ch))
        return;
    /* break points x2, x3, 0, x4, x5 and the slopes either side of each */
    const double at[5] = {ch->x[1], ch->x[2], 0.0, ch->x[3], ch->x[4]};
    const double below[5] = {ch->c[0], ch->c[1], ch->c[2], ch->c[3], ch->c[4]};
    const double above[5] = {ch->c[1], ch->c[2], ch->c[3], ch->c[4], ch->c[5]};
    for (int b = 0; b < 5; b++)
        if (fabs(x - at[b]) < VS_LINEAR_KINK_NEAR && below[b] != above[b] &&
            lin->n_kinks < (int)(sizeof lin->kinks / sizeof *lin->kinks)) {
            snprintf(lin->kinks[lin->n_kinks++], sizeof lin->kinks[0],
                     "axle%d.%s at %.9g m, %.2g m from the break point at %g m between slopes "
                     "%g and %g", axle + 1, what, x, fabs(x - at[b]), at[b], below[b], above[b]);
            return;
        }
}

static void note_kinks(vs_linear *lin, const vs_model *m)
{
    for (int i = 0; i < m->n_axles; i++) {
        const vs_axle *a = &m->veh.axle[i];
        const vs_axle_state *s = &lin->equilibrium.eval.axle[i];
        note_kink(lin, &a->spring.ch, a->spring.ratio * s->deflection + a->spring.initial, i, "spring");
        note_kink(lin, &a->bumpstop.ch, a->bumpstop.ratio * s->deflection + a->bumpstop.initial, i,
                  "bumpstop");
        note_kink(lin, &a->tyre.stiffness, s->tyre_deflection, i, "tyre");
    }
}

static void name_states(vs_linear *lin, const vs_vehicle *v)
{
    char ch[VS_CHANNEL_MAX][VS_CHANNEL_NAME_MAX];
    vs_channel_names(v, ch);
    for (int k = 0; k < lin->n_outputs; k++)
        memcpy(lin->output_names[k], ch[k + 1], VS_CHANNEL_NAME_MAX);
    const char *body[2][2] = {{"cg.z", "cg.vz"}, {"pitch.angle", "pitch.rate"}};
    for (int j = 0; j < lin->n_dof; j++)
        for (int d = 0; d < 2; d++) {
            char *dst = lin->state_names[j + d * lin->n_dof];
            if (j < 2)
                snprintf(dst, VS_CHANNEL_NAME_MAX, "%s", body[j][d]);
            else
                snprintf(dst, VS_CHANNEL_NAME_MAX, "wheel%d.%s", j - 1, d ? "vz" : "z");
        }
}

vs_status vs_linearise(const vs_vehicle *v, const vs_linear_options *o, vs_linear *out,
                       vs_error *err)
{
    memset(out, 0, sizeof *out);
    out->options = *o;
    vs_model m;
    vs_status s = vs_model_init(&m, v, NULL, 0.0, VS_TYRE_POINT, err);
    if (s != VS_OK)
        return s;
    m.wheel_equation = o->wheel_equation;
    if ((s = vs_equilibrium(&m, o->equilibrium, &out->equilibrium, err)) != VS_OK)
        return s;
    for (int i = 0; i < m.n_axles; i++) {
        if (out->equilibrium.eval.axle[i].airborne)
            return vs_error_set(err, VS_ERR_INPUT,
                                "linearise: the wheel of axle %d is off the ground at equilibrium",
                                i + 1);
        vs_axle *a = &m.veh.axle[i];
        if ((s = one_sided(&a->damper.ch, o->damping, err)) != VS_OK ||
            (s = one_sided(&a->tyre.damping, o->damping, err)) != VS_OK)
            return s;
    }
    out->n_dof = m.n_dof;
    out->n_states = 2 * m.n_dof;
    out->n_axles = m.n_axles;
    out->n_outputs = vs_channel_count(v) - 1;
    name_states(out, v);
    out->dof_mass[0] = v->mass;
    out->dof_mass[1] = v->pitch_inertia;
    for (int i = 0; i < m.n_axles; i++) {
        out->dof_mass[2 + i] = v->axle[i].unsprung_mass;
        out->contact_x[i] = out->equilibrium.eval.axle[i].wheel_x;
    }
    double y0[VS_LINEAR_MAX_STATES] = {0}, f0[VS_LINEAR_MAX_STATES];
    memcpy(y0, out->equilibrium.q, (size_t)m.n_dof * sizeof *y0);
    if (evaluate(&m, y0, f0, out->y0))
        return vs_error_set(err, VS_ERR_INPUT, "linearise: a wheel is out of its arm's reach at "
                            "equilibrium");
    note_kinks(out, &m);
    state_columns(&m, y0, out);
    if ((s = road_columns(&m, y0, out, err)) != VS_OK)
        return s;
    return rate_columns(&m, out, err);
}

/* ---- modes -------------------------------------------------------------------- */

/* Normalise the eigenvector v (n_states complex entries) by the entry of its
 * dominant DOF and fill the mode's shape. */
static void fill_mode(const vs_linear *lin, double re, double im, double complex *v, vs_mode *md)
{
    const int n = lin->n_dof, ns = lin->n_states;
    md->re = re;
    md->im = im;
    md->frequency = hypot(re, im) / (2 * PI);
    md->damped_frequency = im / (2 * PI);
    md->damping = md->frequency > 0 ? -re / hypot(re, im) : 1.0;
    int dom = 0;
    double best = -1;
    for (int k = 0; k < n; k++) {
        double e = lin->dof_mass[k] * creal(v[k] * conj(v[k]));
        if (e > best) {
            best = e;
            dom = k;
        }
    }
    md->dominant = dom;
    double complex scale = v[dom] != 0 ? 1.0 / v[dom] : 1.0;
    for (int k = 0; k < ns; k++) {
        double complex z = v[k] * scale;
        md->vec_re[k] = creal(z);
        md->vec_im[k] = cimag(z);
        if (k < n) {
            md->shape[k] = cabs(z);
            md->phase[k] = carg(z) * 180 / PI;
        }
    }
}

static int by_frequency(const void *a, const void *b)
{
    double fa = ((const vs_mode *)a)->frequency, fb = ((const vs_mode *)b)->frequency;
    return (fa > fb) - (fa < fb);
}

/* Eigenvalues wr + i·wi and right eigenvectors of A (LAPACK's real format:
 * for a pair j, j+1 with wi[j] > 0, columns j and j+1 of vr hold Re and Im). */
static vs_status eigen(const vs_linear *lin, double *wr, double *wi, double *vr, vs_error *err)
{
    const int ns = lin->n_states;
    double a[VS_LINEAR_MAX_STATES * VS_LINEAR_MAX_STATES]; /* column-major for LAPACK */
    for (int r = 0; r < ns; r++)
        for (int c = 0; c < ns; c++)
            a[c * ns + r] = lin->a[r * ns + c];
    double work[64 * VS_LINEAR_MAX_STATES], dummy;
    int lwork = (int)(sizeof work / sizeof *work), info = 0, one = 1;
    dgeev_("N", "V", &ns, a, &ns, wr, wi, &dummy, &one, vr, &ns, work, &lwork, &info);
    if (info != 0)
        return vs_error_set(err, VS_ERR_NOCONVERGE, "modes: LAPACK dgeev failed (info = %d)", info);
    return VS_OK;
}

vs_status vs_linear_modes(const vs_linear *lin, vs_mode *osc, int *n_osc, vs_mode *real,
                          int *n_real, vs_error *err)
{
    const int ns = lin->n_states;
    double wr[VS_LINEAR_MAX_STATES], wi[VS_LINEAR_MAX_STATES];
    double vr[VS_LINEAR_MAX_STATES * VS_LINEAR_MAX_STATES];
    vs_status st = eigen(lin, wr, wi, vr, err);
    if (st != VS_OK)
        return st;
    *n_osc = *n_real = 0;
    for (int j = 0; j < ns; j++) {
        double complex v[VS_LINEAR_MAX_STATES];
        if (wi[j] == 0) {
            for (int k = 0; k < ns; k++)
                v[k] = vr[j * ns + k];
            fill_mode(lin, wr[j], 0.0, v, &real[(*n_real)++]);
        } else {
            /* a conjugate pair: columns j, j+1 hold Re and Im of the one with Im λ > 0 */
            for (int k = 0; k < ns; k++)
                v[k] = vr[j * ns + k] + I * vr[(j + 1) * ns + k];
            fill_mode(lin, wr[j], fabs(wi[j]), v, &osc[(*n_osc)++]);
            if (wi[j] < 0) /* dgeev gives the positive one first; be safe */
                for (int k = 0; k < ns; k++) {
                    osc[*n_osc - 1].vec_im[k] = -osc[*n_osc - 1].vec_im[k];
                    if (k < lin->n_dof)
                        osc[*n_osc - 1].phase[k] = -osc[*n_osc - 1].phase[k];
                }
            j++;
        }
    }
    qsort(osc, (size_t)*n_osc, sizeof *osc, by_frequency);
    qsort(real, (size_t)*n_real, sizeof *real, by_frequency);
    return VS_OK;
}

/* ---- frequency response -------------------------------------------------------- */

/* |re| + |im|: a pivot size without a square root. */
static double norm1(double complex z) { return fabs(creal(z)) + fabs(cimag(z)); }

/* Solve M x = b (n complex unknowns) by Gaussian elimination with partial
 * pivoting; M and b are overwritten. Returns 0 when M is singular. */
static int solve_complex(int n, double complex *mat, double complex *b)
{
    for (int col = 0; col < n; col++) {
        int piv = col;
        for (int r = col + 1; r < n; r++)
            if (norm1(mat[r * n + col]) > norm1(mat[piv * n + col]))
                piv = r;
        if (mat[piv * n + col] == 0)
            return 0;
        if (piv != col) {
            for (int c = 0; c < n; c++) {
                double complex t = mat[col * n + c];
                mat[col * n + c] = mat[piv * n + c];
                mat[piv * n + c] = t;
            }
            double complex t = b[col];
            b[col] = b[piv];
            b[piv] = t;
        }
        double complex inv = 1.0 / mat[col * n + col];
        for (int r = col + 1; r < n; r++) {
            double complex f = mat[r * n + col] * inv;
            if (f == 0)
                continue;
            for (int c = col; c < n; c++)
                mat[r * n + c] -= f * mat[col * n + c];
            b[r] -= f * b[col];
        }
    }
    for (int r = n - 1; r >= 0; r--) {
        double complex s = b[r];
        for (int c = r + 1; c < n; c++)
            s -= mat[r * n + c] * b[c];
        b[r] = s / mat[r * n + r];
    }
    return 1;
}

static double complex frf(const vs_linear *lin, int k, double speed, double f, int *ok)
{
    const int ns = lin->n_states, na = lin->n_axles;
    const double w = 2 * PI * f;
    double complex mat[VS_LINEAR_MAX_STATES * VS_LINEAR_MAX_STATES], x[VS_LINEAR_MAX_STATES];
    double complex delay[VS_MAX_AXLES], direct = 0;
    for (int i = 0; i < na; i++) {
        double tau = (lin->contact_x[0] - lin->contact_x[i]) / speed;
        delay[i] = cexp(-I * w * tau);
        direct += delay[i] * (lin->d_height[k * na + i] + I * w * lin->d_rate[k * na + i]);
    }
    for (int r = 0; r < ns; r++) {
        x[r] = 0;
        for (int i = 0; i < na; i++)
            x[r] += delay[i] * (lin->b_height[r * na + i] + I * w * lin->b_rate[r * na + i]);
        for (int c = 0; c < ns; c++)
            mat[r * ns + c] = (r == c ? I * w : 0) - lin->a[r * ns + c];
    }
    *ok = solve_complex(ns, mat, x);
    double complex h = direct;
    for (int c = 0; c < ns; c++)
        h += lin->c[k * ns + c] * x[c];
    return h;
}

static vs_status check_output(const vs_linear *lin, int k, double speed, const char *fn,
                              vs_error *err)
{
    if (k < 0 || k >= lin->n_outputs)
        return vs_error_set(err, VS_ERR_INPUT, "%s: output %d out of range 1..%d", fn, k + 1,
                            lin->n_outputs);
    if (!(speed > 0) || !isfinite(speed))
        return vs_error_set(err, VS_ERR_INPUT, "%s: speed = %g m/s must be a finite number > 0",
                            fn, speed);
    return VS_OK;
}

vs_status vs_linear_frf(const vs_linear *lin, int k, double speed, double f, double *re,
                        double *im, vs_error *err)
{
    vs_status s = check_output(lin, k, speed, "frf", err);
    if (s != VS_OK)
        return s;
    if (!(f >= 0) || !isfinite(f))
        return vs_error_set(err, VS_ERR_INPUT, "frf: frequency = %g Hz must be a finite number >= 0",
                            f);
    int ok;
    double complex h = frf(lin, k, speed, f, &ok);
    if (!ok)
        return vs_error_set(err, VS_ERR_INPUT, "frf: the system is singular at %g Hz (an "
                            "undamped mode or a rigid-body motion there)", f);
    *re = creal(h);
    *im = cimag(h);
    return VS_OK;
}

/* ---- spectral ride values -------------------------------------------------------- */

double vs_road_psd_eval(const vs_road_psd *p, double n)
{
    if (!p->n)
        return vs_iso8608_psd(p->gd_n0, p->n0, p->w, n);
    if (p->count == 0 || n < p->n[0] || n > p->n[p->count - 1])
        return 0.0;
    size_t lo = 0, hi = p->count - 1;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (p->n[mid] <= n)
            lo = mid;
        else
            hi = mid;
    }
    if (hi == lo)
        return p->g[lo];
    double t = (n - p->n[lo]) / (p->n[hi] - p->n[lo]);
    return p->g[lo] + t * (p->g[hi] - p->g[lo]);
}

/* The response of output k in modal form, for many frequencies at once: with
 * A = V Λ V⁻¹, H(ω) = Σ_m g_m/(jω − λ_m)·Σ_i e_i(ω)(P_h + jω P_r)[m][i] + Σ_i e_i(ω)(d_h + jω d_r)_i,
 * g = C_k V, P = V⁻¹B, e_i = exp(−jωτ_i): O(n) a frequency instead of O(n³). */
typedef struct modal_form {
    int ns, na;
    double complex lam[VS_LINEAR_MAX_STATES], g[VS_LINEAR_MAX_STATES];
    double complex ph[VS_LINEAR_MAX_STATES][VS_MAX_AXLES], pr[VS_LINEAR_MAX_STATES][VS_MAX_AXLES];
    double dh[VS_MAX_AXLES], dr[VS_MAX_AXLES], tau[VS_MAX_AXLES];
} modal_form;

static double complex modal_frf(const modal_form *mf, double f)
{
    const double w = 2 * PI * f;
    double complex e[VS_MAX_AXLES], h = 0;
    for (int i = 0; i < mf->na; i++) {
        e[i] = cexp(-I * w * mf->tau[i]);
        h += e[i] * (mf->dh[i] + I * w * mf->dr[i]);
    }
    for (int m = 0; m < mf->ns; m++) {
        double complex u = 0;
        for (int i = 0; i < mf->na; i++)
            u += e[i] * (mf->ph[m][i] + I * w * mf->pr[m][i]);
        h += mf->g[m] * u / (I * w - mf->lam[m]);
    }
    return h;
}

/* Build the modal form; returns 0 when A's eigenvectors are too ill-conditioned
 * for it (checked against the direct solve at three frequencies). */
static int modal_build(const vs_linear *lin, int k, double speed, double f_check[3], modal_form *mf)
{
    const int ns = lin->n_states, na = lin->n_axles;
    double wr[VS_LINEAR_MAX_STATES], wi[VS_LINEAR_MAX_STATES];
    double vr[VS_LINEAR_MAX_STATES * VS_LINEAR_MAX_STATES];
    vs_error err;
    if (eigen(lin, wr, wi, vr, &err) != VS_OK)
        return 0;
    double complex v[VS_LINEAR_MAX_STATES * VS_LINEAR_MAX_STATES]; /* row-major V */
    for (int j = 0; j < ns; j++) {
        if (wi[j] != 0 && j + 1 < ns) {
            for (int r = 0; r < ns; r++) {
                double complex z = vr[j * ns + r] + I * vr[(j + 1) * ns + r];
                v[r * ns + j] = z;
                v[r * ns + j + 1] = conj(z);
            }
            mf->lam[j] = wr[j] + I * wi[j];
            mf->lam[j + 1] = wr[j] - I * wi[j];
            j++;
        } else {
            for (int r = 0; r < ns; r++)
                v[r * ns + j] = vr[j * ns + r];
            mf->lam[j] = wr[j];
        }
    }
    mf->ns = ns;
    mf->na = na;
    for (int m = 0; m < ns; m++) {
        mf->g[m] = 0;
        for (int c = 0; c < ns; c++)
            mf->g[m] += lin->c[k * ns + c] * v[c * ns + m];
    }
    for (int col = 0; col < 2 * na; col++) { /* P = V⁻¹[B_h B_r], a column at a time */
        double complex mat[VS_LINEAR_MAX_STATES * VS_LINEAR_MAX_STATES], b[VS_LINEAR_MAX_STATES];
        memcpy(mat, v, sizeof(double complex) * (size_t)(ns * ns));
        const double *bm = col < na ? lin->b_height : lin->b_rate;
        for (int r = 0; r < ns; r++)
            b[r] = bm[r * na + col % na];
        if (!solve_complex(ns, mat, b))
            return 0;
        for (int m = 0; m < ns; m++) {
            if (col < na)
                mf->ph[m][col] = b[m];
            else
                mf->pr[m][col - na] = b[m];
        }
    }
    for (int i = 0; i < na; i++) {
        mf->dh[i] = lin->d_height[k * na + i];
        mf->dr[i] = lin->d_rate[k * na + i];
        mf->tau[i] = (lin->contact_x[0] - lin->contact_x[i]) / speed;
    }
    for (int c = 0; c < 3; c++) {
        int ok;
        double complex direct = frf(lin, k, speed, f_check[c], &ok), modal = modal_frf(mf, f_check[c]);
        if (!ok || !(cabs(modal - direct) <= 1e-9 * cabs(direct) + 1e-300))
            return 0;
    }
    return 1;
}

vs_status vs_linear_ride(const vs_linear *lin, int k, double speed, const vs_road_psd *p,
                         vs_weighting w, double n_low, double n_high, size_t count,
                         vs_ride_spectrum *out, double *rms, vs_error *err)
{
    vs_status s = check_output(lin, k, speed, "ride_spectrum", err);
    if (s != VS_OK)
        return s;
    if (!(n_low > 0) || !(n_high > n_low) || !isfinite(n_high))
        return vs_error_set(err, VS_ERR_INPUT, "ride_spectrum: band %g..%g cycle/m must have "
                            "0 < low < high", n_low, n_high);
    if (count < 16 || count > 1000000)
        return vs_error_set(err, VS_ERR_INPUT, "ride_spectrum: count = %zu must be 16..1e6", count);
    if (out) {
        memset(out, 0, sizeof *out);
        out->f = malloc(count * sizeof *out->f);
        out->psd = malloc(count * sizeof *out->psd);
        if (!out->f || !out->psd) {
            vs_ride_spectrum_free(out);
            return vs_error_set(err, VS_ERR_MEMORY, "ride_spectrum: out of memory");
        }
        out->count = count;
    }
    const double step = log(n_high / n_low) / (double)(count - 1);
    double f_check[3] = {speed * n_low, speed * sqrt(n_low * n_high), speed * n_high};
    modal_form mf;
    const int modal = modal_build(lin, k, speed, f_check, &mf);
    double sum = 0;
    for (size_t j = 0; j < count; j++) {
        double n = n_low * exp(step * (double)j), f = speed * n;
        int ok = 1;
        double complex h = modal ? modal_frf(&mf, f) : frf(lin, k, speed, f, &ok);
        if (!ok) {
            vs_ride_spectrum_free(out);
            return vs_error_set(err, VS_ERR_INPUT, "ride_spectrum: the system is singular at "
                                "%g Hz", f);
        }
        double wm = vs_weighting_magnitude(w, f);
        double gain2 = creal(h * conj(h)) * wm * wm;
        double sy = gain2 * vs_road_psd_eval(p, n) / speed; /* unit²/Hz */
        if (out) {
            out->f[j] = f;
            out->psd[j] = sy;
        }
        /* ∫ S_y df = ∫ S_y·f d(ln n): trapezoid weights in ln n */
        sum += (j == 0 || j == count - 1 ? 0.5 : 1.0) * sy * f * step;
    }
    double r = sqrt(sum);
    if (out)
        out->rms = r;
    if (rms)
        *rms = r;
    return VS_OK;
}

void vs_ride_spectrum_free(vs_ride_spectrum *s)
{
    if (!s)
        return;
    free(s->f);
    free(s->psd);
    s->f = s->psd = NULL;
    s->count = 0;
}
