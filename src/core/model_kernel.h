/* model_kernel.h — the per-axle arithmetic of the model evaluation, for one
 * design point, written once for the two evaluators: vs_model_eval (model.c,
 * one simulation) and the lock-step lanes (model_lanes.c, up to eight
 * simulations side by side in structure-of-arrays form). Both call these
 * functions with the same operands in the same order, so a lane's results
 * are bit-identical to the scalar run's (both files are compiled with
 * -ffp-contract=off: no fused multiply-add in one and not the other).
 *
 * Every branch is a select of values already computed, so that the lane
 * loops calling these vectorise (compare and blend). Equations: the thesis's
 * (2.x) as in docs/theory/model.md, see model.c. */
#ifndef VS_MODEL_KERNEL_H
#define VS_MODEL_KERNEL_H

#include <math.h>

#include "vehicle.h"

#define VS_KERNEL static inline __attribute__((always_inline))

/* sin and cos of the pitch angle for |x| <= 0.25 rad by Taylor series (the
 * first omitted terms, θ^13/13! and θ^14/14!, are below 2.5e-18 there: the
 * sums are exact to rounding, within an ulp or two of libm's); the callers
 * take libm beyond. Saves the call and its argument reduction. The sums go
 * by Estrin's scheme (pairs of terms in parallel, then powers of u = x²), not
 * Horner's: every evaluation waits for sin θ and cos θ, and this halves the
 * chain of dependent multiply-adds (issue 18's profile: 8-10 % of the step on
 * the series, as latency). */
VS_KERNEL void vs_kernel_sincos_poly(double x, double *s, double *c)
{
    const double u = x * x, u2 = u * u, u4 = u2 * u2;
    /* sin x = x + x·u·(s0 + s1·u + s2·u² + s3·u³ + s4·u⁴) */
    const double s01 = -1.0 / 6 + u * (1.0 / 120), s23 = -1.0 / 5040 + u * (1.0 / 362880);
    const double ps = s01 + u2 * (s23 + u2 * (-1.0 / 39916800));
    /* cos x = 1 + u·(c0 + c1·u + ... + c5·u⁵) */
    const double c01 = -0.5 + u * (1.0 / 24), c23 = -1.0 / 720 + u * (1.0 / 40320),
                 c45 = -1.0 / 3628800 + u * (1.0 / 479001600);
    const double pc = (c01 + u2 * c23) + u4 * c45;
    *s = x + x * u * ps;
    *c = 1.0 + u * pc;
}
#define VS_KERNEL_SINCOS_POLY_MAX 0.25

/* What the arm's kinematics give for one axle (docs/theory/model.md "Kinematics"). */
typedef struct vs_kernel_arm {
    double wy;             /* world height of the wheel centre           */
    double s_rel, c_rel;   /* sin, cos of β − θ                          */
    double sb, cb;         /* sin, cos of the arm angle β                 */
    double xb, yb;         /* wheel centre in the body frame              */
    double deflection, rate; /* δ_i (2.16) and δ̇_i                       */
    double tbetad;         /* t_i·β̇_i                                     */
    double wheel_x, wheel_vx;
} vs_kernel_arm;

/* The arm angle from the wheel's world height (2.14, 2.16, 2.29 solved
 * together): sin(β − θ) = rhs; trailing arms (arm_sign = −1, d > 0) take the
 * branch β − θ = π − asin(rhs), so cos(β − θ) < 0; leading arms (+1) the
 * other. Everything follows from sin and cos of θ and of β − θ: no
 * trigonometric call per axle. Returns 0 when |rhs| > 1 (the wheel is out of
 * the arm's reach; rhs is clamped so that the evaluation goes on and the
 * caller stops the run), else 1. */
VS_KERNEL int vs_kernel_arm_eval(double qi, double qdi, double qd0, double thetad, double cy,
                                 double cx, double st, double ct, double speed, double radius,
                                 double initial, double inv_t, double t_arm, double px,
                                 double py, double arm_sign, double arm_e, vs_kernel_arm *o)
{
    double wy = qi + radius + initial;
    double rhs = (wy - cy + px * st - py * ct) * inv_t;
    int ok = fabs(rhs) <= 1.0;
    rhs = ok ? rhs : (rhs > 0 ? 1.0 : -1.0);
    double s_rel = rhs, c_rel = arm_sign * sqrt(1.0 - rhs * rhs);
    /* 1/cos(β − θ) at once, beside the chain below that needs only c_rel:
     * the division no longer waits for it (the profile's largest single
     * cost, ~14 % of the step, was this division's latency) */
    double inv_c = 1.0 / c_rel;
    double sb = st * c_rel + ct * s_rel, cb = ct * c_rel - st * s_rel; /* β = θ + rel */
    double xb = px + t_arm * cb, yb = py + t_arm * sb; /* wheel centre, body frame */
    /* exact rates: differentiate the circle constraint and the world height */
    double lever = xb * ct + yb * st;
    double tbetad = (qdi - qd0 + thetad * lever) * inv_c;
    o->wy = wy;
    o->s_rel = s_rel;
    o->c_rel = c_rel;
    o->sb = sb;
    o->cb = cb;
    o->xb = xb;
    o->yb = yb;
    o->deflection = -t_arm * sb - arm_e; /* (2.16) */
    o->tbetad = tbetad;
    o->rate = -cb * tbetad;
    o->wheel_x = cx + xb * ct + yb * st;
    o->wheel_vx = speed - tbetad * s_rel + thetad * (-xb * st + yb * ct);
    return ok;
}

/* The road's cubic at t from its interval's left knot (route.h, poly): height
 * and slope, each as two pairs of terms joined by t² (Estrin's scheme: two
 * dependent multiply-adds fewer than Horner's on the path from the wheel's
 * position to its force). */
VS_KERNEL void vs_kernel_road(double c0, double c1, double c2, double c3, double t, double *h,
                              double *slope)
{
    const double t2 = t * t;
    *h = (c0 + t * c1) + t2 * (c2 + t * c3);
    *slope = (c1 + t * (2.0 * c2)) + t2 * (3.0 * c3);
}

/* The point follower's tyre deflection (2.22): > 0 is airborne. */
VS_KERNEL double vs_kernel_point_deflection(double wy, double radius, double h)
{
    return wy - radius - h; /* = q + δ^t − h^r */
}

/* The point follower's deflection rate: the road point moves with the wheel. */
VS_KERNEL double vs_kernel_point_rate(double vy, double slope, double vx)
{
    return vy - slope * vx;
}

/* The wheel force from the tyre's stiffness and damping forces (2.21-2.28):
 * a tyre pushes, never pulls; nothing while airborne (airborne > 0: the
 * point follower's deflection, or 1 for a contact that says so — a double,
 * not an int flag, so that the lanes' selects stay on doubles). */
VS_KERNEL double vs_kernel_wheel_force(double airborne, double stiff, double damp, double count,
                                       double area)
{
    double f = (stiff + damp) * count * area;
    return airborne > 0 ? 0.0 : (f < 0.0 ? f : 0.0);
}

/* One element's force on the axle (2.31-2.37) from its characteristic's
 * force at κ·δ + δ_0 (or κ·δ̇ for the damper). */
VS_KERNEL double vs_kernel_element(double charac_force, double count, double ratio)
{
    return charac_force * count * ratio;
}

/* The arm force and the body's load from this axle (2.39-2.44); with
 * rel = β − θ: sin(θ − β) = −sin(rel), sin(θ + φ − β) = sin(φ − rel). */
VS_KERNEL void vs_kernel_loads(double fe, double fw, double sin_phi, double cos_phi,
                               const vs_kernel_arm *a, double mwg, double ct, double px,
                               double py, double *arm_force, double *body_force,
                               double *body_moment)
{
    double sin_phi_rel = sin_phi * a->c_rel - cos_phi * a->s_rel;
    double fa = fe * a->sb + fw * sin_phi_rel - mwg * a->s_rel;
    *arm_force = fa;
    *body_force += -fa * a->s_rel + fe * ct;
    *body_moment += fe * a->xb - fa * px * a->sb + fa * py * a->cb;
}

/* The body's accelerations from the summed loads. */
VS_KERNEL void vs_kernel_body(double body_force, double body_moment, double inv_mass,
                              double inv_inertia, double *qdd1, double *qdd2)
{
    *qdd1 = -VS_GRAVITY - body_force * inv_mass;
    *qdd2 = body_moment * inv_inertia;
}

/* The wheel's vertical acceleration: the acceleration perpendicular to the
 * arm (2.45; cos(rel − φ) expanded) and the pivot's, by the corrected wheel
 * equation of docs/theory/model.md or (thesis != 0) (2.46) as printed. */
VS_KERNEL double vs_kernel_wheel_acc(double fe, double fw, double sin_phi, double cos_phi,
                                     double s_rel, double c_rel, double cb, double mwg,
                                     double inv_unsprung, double px, double py, double st,
                                     double ct, double qdd1, double qdd2, int thesis)
{
    double cos_rel_phi = c_rel * cos_phi + s_rel * sin_phi;
    double a_perp = (-fe * cb + mwg * c_rel + fw * cos_rel_phi) * inv_unsprung;
    double apx = qdd2 * (-px * st + py * ct), apy = qdd1 - qdd2 * (px * ct + py * st);
    double nx = s_rel, ny = -c_rel; /* n̂: perpendicular to the arm */
    return thesis ? apy + a_perp * ny : apy + (a_perp - (nx * apx + ny * apy)) * ny;
}

#endif
