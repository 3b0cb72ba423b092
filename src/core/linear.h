/* linear.h — the vehicle linearised at its static equilibrium: state-space
 * matrices, modes, frequency responses to the road and spectral ride values.
 *
 * Linearisation. The model (model.c) is the one source of the physics, so the
 * matrices are central differences of the same vs_model_eval the integrator
 * calls, about the equilibrium the simulation would start from (same
 * equilibrium options, level road, v = 0, q̇ = 0). The state is
 * x = (q, q̇) (2·n_dof values), the inputs the road height r_i and road rate
 * ṙ_i under each wheel:
 *
 *     ẋ = A x + B_h r + B_r ṙ,     y = C x + D_h r + D_r ṙ,
 *
 * y every channel of a run except time (run.h), as deviations from its
 * value at equilibrium. Characteristics are piecewise linear and the geometry
 * is smooth, so a central difference with a step far below the distance to
 * the next break point is the tangent slope up to rounding, and at a break
 * point exactly at the equilibrium (a damper at zero rate: compression slope
 * c3, rebound slope c4) it is the mean of the two slopes. VS_LINEAR_COMPRESSION
 * / _REBOUND make every damper and tyre damper use c3 / c4 on both sides first.
 *
 * Road inputs. The road height under wheel i is perturbed by a road (spline
 * route) through knots at every wheel's contact point, ±ε at wheel i and 0 at
 * the others; at v = 0 and q̇ = 0 the road's slope enters nothing, so this is
 * exactly ∂/∂r_i. The point-follower tyre (MODEL.md) is linearised; the road
 * reaches everything else only through the wheel force
 * f = (F_s(δ^w) + F_d(δ̇^w))·n with δ^w = q + δ^t − r and δ̇^w = q̇ − ṙ, so the
 * rate columns are the height columns times F_d′/F_s′ (the tyre's damping and
 * stiffness slopes at equilibrium), except the tyre deflection and rate
 * channels themselves (−1 on their own input).
 *
 * Wheelbase filtering: the road under wheel i is the front wheel's road
 * delayed by τ_i = (x_1 − x_i)/v, x_i the wheels' contact points at
 * equilibrium. */
#ifndef VS_LINEAR_H
#define VS_LINEAR_H

#include <stddef.h>

#include "comfort.h"
#include "equilibrium.h"
#include "run.h"

#define VS_LINEAR_MAX_STATES (2 * VS_MAX_DOF)
#define VS_LINEAR_MAX_OUTPUTS (VS_CHANNEL_MAX - 1) /* every channel but time */

typedef enum vs_linear_damping {
    VS_LINEAR_MEAN = 0,     /* at a kink the mean of the two slopes */
    VS_LINEAR_COMPRESSION,  /* dampers at zero rate: c3             */
    VS_LINEAR_REBOUND       /* dampers at zero rate: c4             */
} vs_linear_damping;

/* "mean", "compression", "rebound". */
vs_status vs_linear_damping_parse(const char *name, vs_linear_damping *d, vs_error *err);

typedef struct vs_linear_options {
    vs_equilibrium_option equilibrium;
    vs_wheel_equation wheel_equation;
    vs_linear_damping damping;
} vs_linear_options;

void vs_linear_options_default(vs_linear_options *o);

typedef struct vs_linear {
    int n_dof, n_states, n_axles, n_outputs;
    /* row-major: a[r * n_states + c], b_*[r * n_axles + i], c[k * n_states + c] */
    double a[VS_LINEAR_MAX_STATES * VS_LINEAR_MAX_STATES];
    double b_height[VS_LINEAR_MAX_STATES * VS_MAX_AXLES];
    double b_rate[VS_LINEAR_MAX_STATES * VS_MAX_AXLES];
    double c[VS_LINEAR_MAX_OUTPUTS * VS_LINEAR_MAX_STATES];
    double d_height[VS_LINEAR_MAX_OUTPUTS * VS_MAX_AXLES];
    double d_rate[VS_LINEAR_MAX_OUTPUTS * VS_MAX_AXLES];
    double y0[VS_LINEAR_MAX_OUTPUTS];        /* outputs at equilibrium        */
    char state_names[VS_LINEAR_MAX_STATES][VS_CHANNEL_NAME_MAX]; /* "cg.z", ..., "cg.vz", ... */
    char output_names[VS_LINEAR_MAX_OUTPUTS][VS_CHANNEL_NAME_MAX];
    double contact_x[VS_MAX_AXLES]; /* road x of each wheel's contact at equilibrium (m) */
    double dof_mass[VS_MAX_DOF];    /* m1, I, m2.. (kinetic-energy weights of the DOF) */
    /* springs, bump stops and tyres whose equilibrium deflection lies within
     * VS_LINEAR_KINK_NEAR of a break point of their characteristic, described
     * ("axle1.bumpstop at 0.05 m, 1e-07 m from the break point at 0.05 m between
     * slopes 0 and 3e+05 N/m"): their slope is the mean of the two when on the
     * break point, else the side's, and a mix when within the difference step */
    int n_kinks;
    char kinks[3 * VS_MAX_AXLES][160];
    vs_linear_options options;
    vs_equilibrium_result equilibrium;
} vs_linear;

#define VS_LINEAR_KINK_NEAR 1e-5 /* m */

/* Linearise vehicle v (see above). Fails on an invalid vehicle, an
 * equilibrium that does not converge, or a wheel off the ground at
 * equilibrium; the message names the axle. */
vs_status vs_linearise(const vs_vehicle *v, const vs_linear_options *o, vs_linear *out,
                       vs_error *err);

/* Index of an output by channel name, or -1. */
int vs_linear_output_index(const vs_linear *lin, const char *name);

/* ---- modes ------------------------------------------------------------------ */

typedef struct vs_mode {
    double re, im;           /* eigenvalue λ (im > 0 for an oscillatory mode; 0 when real) */
    double frequency;        /* |λ|/2π, Hz (undamped natural frequency)                   */
    double damped_frequency; /* Im λ/2π, Hz                                               */
    double damping;          /* −Re λ/|λ|                                                 */
    /* the eigenvector's displacement part divided by its dominant DOF's entry
     * (so shape[dominant] = 1); magnitudes and phases (degrees) */
    double shape[VS_MAX_DOF], phase[VS_MAX_DOF];
    int dominant;            /* DOF with the largest kinetic-energy share (m_k·|v_k|²) */
    /* the full state eigenvector (q then q̇), same normalisation */
    double vec_re[VS_LINEAR_MAX_STATES], vec_im[VS_LINEAR_MAX_STATES];
} vs_mode;

/* Eigen-decomposition of A (LAPACK dgeev). Oscillatory modes (one per
 * complex pair) go to osc[] sorted by frequency, real eigenvalues to real[]
 * sorted by |λ|; each array holds VS_LINEAR_MAX_STATES. */
vs_status vs_linear_modes(const vs_linear *lin, vs_mode *osc, int *n_osc, vs_mode *real,
                          int *n_real, vs_error *err);

/* ---- frequency response -------------------------------------------------------- */

/* Complex gain H(f) from the road height under the front wheel (m) to output
 * k, every other wheel seeing the same road τ_i later (speed v > 0, m/s). */
vs_status vs_linear_frf(const vs_linear *lin, int k, double speed, double f, double *re,
                        double *im, vs_error *err);

/* ---- spectral ride values -------------------------------------------------------- */

/* A road's displacement PSD G_d(n), m³ (n in cycle/m): ISO 8608's form when
 * table is NULL, else linear interpolation of (n[j], g[j]) (n increasing),
 * zero outside the table. */
typedef struct vs_road_psd {
    double gd_n0, n0, w;
    const double *n, *g;
    size_t count;
} vs_road_psd;

double vs_road_psd_eval(const vs_road_psd *p, double n);

typedef struct vs_ride_spectrum {
    size_t count;     /* grid points (log-spaced in spatial frequency)             */
    double *f, *psd;  /* temporal frequency (Hz) and weighted response PSD (unit²/Hz) */
    double rms;       /* weighted r.m.s. over [n_low, n_high]·v                     */
} vs_ride_spectrum;

/* Response PSD of output k weighted by w at speed v over the road p, on
 * `count` (>= 16) log-spaced spatial frequencies from n_low to n_high
 * (cycle/m), and its r.m.s. (trapezoid rule in ln n):
 *   S_y(f) = |H(f)|²·|W(f)|²·G_d(f/v)/v,  rms² = ∫ S_y df.
 * out->f and out->psd are allocated (vs_ride_spectrum_free); either may be
 * skipped by passing out = NULL and rms != NULL. */
vs_status vs_linear_ride(const vs_linear *lin, int k, double speed, const vs_road_psd *p,
                         vs_weighting w, double n_low, double n_high, size_t count,
                         vs_ride_spectrum *out, double *rms, vs_error *err);

void vs_ride_spectrum_free(vs_ride_spectrum *s);

#endif
