/* model.c — forces and accelerations of the pitch-plane vehicle (docs/theory/model.md;
 * the thesis's eqs. 2.7-2.46 with (2.46) corrected). The hot path of every
 * simulation: no allocation, no branches that depend on anything but the
 * state, the road and the characteristics. */
#include "model.h"
#include "tyre.h"
#include "tyre_map.h"

#include <math.h>

vs_status vs_model_init(vs_model *m, const vs_vehicle *v, const vs_route *route, double speed,
                        vs_tyre_model tyre, vs_error *err)
{
    vs_status s = vs_vehicle_validate(v, err);
    if (s != VS_OK)
        return s;
    if (!isfinite(speed))
        return vs_error_set(err, VS_ERR_INPUT, "speed = %g is not a finite number", speed);
    if (tyre != VS_TYRE_POINT && tyre != VS_TYRE_SECTOR && tyre != VS_TYRE_SECTOR_EXACT)
        return vs_error_set(err, VS_ERR_INPUT, "unknown tyre model %d", (int)tyre);
    m->veh = *v;
    m->route = route;
    m->speed = speed;
    m->tyre = tyre;
    m->wheel_equation = VS_WHEEL_CORRECTED;
    m->n_axles = v->n_axles;
    m->inv_mass = 1.0 / v->mass;
    m->inv_inertia = 1.0 / v->pitch_inertia;
    m->n_dof = 2 + v->n_axles;
    for (int i = 0; i < v->n_axles; i++) {
        const vs_axle *a = &v->axle[i];
        m->wheel_ahead[i] = vs_vehicle_wheel_ahead(v, i);
        m->arm_length[i] = hypot(a->arm_d, a->arm_e);
        m->inv_arm_length[i] = 1.0 / m->arm_length[i];
        m->inv_unsprung[i] = 1.0 / a->unsprung_mass;
        m->pivot_x[i] = m->wheel_ahead[i] + a->arm_d;
        m->pivot_y[i] = -(v->cg_h - a->tyre.radius - a->tyre.initial) + a->arm_e;
        m->cursor[i].i = 0;
        m->tyre_map[i] = NULL;
        if (tyre == VS_TYRE_SECTOR && route &&
            !(m->tyre_map[i] = vs_tyre_map_get(route, a->tyre.radius, VS_TYRE_SPOKES, err)))
            return VS_ERR_MEMORY;
    }
    return VS_OK;
}

/* The wheel force of axle i from its tyre contact (2.21-2.28; the sector
 * model adds the direction φ and the area factor A, docs/theory/sector-tyre.md). */
static inline __attribute__((always_inline)) void tyre_force(vs_model *m, int i, double wy, double wqd, vs_axle_state *st)
{
    const vs_tyre *ty = &m->veh.axle[i].tyre;
    vs_tyre_contact c;
    if (m->tyre_map[i])
        vs_tyre_map_contact(m->tyre_map[i], &m->cursor[i], st->wheel_x, wy, st->wheel_vx, wqd, &c);
    else if (m->tyre != VS_TYRE_POINT) /* exact, or the sector model on level road */
        vs_tyre_sector(m->route, &m->cursor[i], ty->radius, VS_TYRE_SPOKES, st->wheel_x, wy,
                       st->wheel_vx, wqd, &c);
    else { /* the point follower, inline (vs_tyre_point): the hot case */
        double h = 0.0, slope = 0.0;
        int off = m->route ? vs_route_eval_near(m->route, &m->cursor[i], st->wheel_x, &h, &slope) : 0;
        vs_tyre_point_contact(off, h, slope, ty->radius, wy, st->wheel_vx, wqd, &c);
    }
    st->off_profile = c.off_profile;
    st->road_height = c.road_height;
    st->road_slope = c.road_slope;
    st->phi = c.phi;
    st->sin_phi = c.sin_phi;
    st->cos_phi = c.cos_phi;
    st->area = c.area;
    st->tyre_depth = c.depth;
    st->airborne = c.airborne;
    st->tyre_deflection = c.deflection;
    st->tyre_rate = c.rate;
    if (c.airborne) {
        st->wheel_force = 0.0;
        return;
    }
    double f = (vs_charac_eval(&ty->stiffness, c.deflection) + vs_charac_eval(&ty->damping, c.rate)) *
               ty->count * c.area;
    st->wheel_force = f < 0.0 ? f : 0.0; /* a tyre pushes, never pulls */
}

/* sin and cos of the pitch angle: Taylor series for |θ| <= 0.25 rad (the
 * first omitted terms, θ^13/13! and θ^14/14!, are below 2.5e-18 there: the
 * sums are exact to rounding, within an ulp or two of libm's), libm beyond.
 * Saves the call and its argument reduction in every evaluation. */
static inline void small_sincos(double x, double *s, double *c)
{
    if (fabs(x) <= 0.25) {
        double x2 = x * x;
        *s = x + x * x2 * (-1.0 / 6 + x2 * (1.0 / 120 + x2 * (-1.0 / 5040 + x2 * (1.0 / 362880 +
             x2 * (-1.0 / 39916800)))));
        *c = 1.0 + x2 * (-0.5 + x2 * (1.0 / 24 + x2 * (-1.0 / 720 + x2 * (1.0 / 40320 +
             x2 * (-1.0 / 3628800 + x2 * (1.0 / 479001600))))));
    } else {
        *s = sin(x);
        *c = cos(x);
    }
}

/* The evaluation, inlined into both callers: in the RK4 stages (state_derivative)
 * only q̈ is read, so the compiler drops the stores of the per-axle channels
 * there; vs_model_eval keeps them all. */
static inline __attribute__((always_inline)) int model_eval(vs_model *m, double t,
                                                            const double *q, const double *qd,
                                                            vs_eval *out)
{
    const vs_vehicle *v = &m->veh;
    const double g = VS_GRAVITY;
    const double theta = q[1], thetad = qd[1];
    double ct, st_;
    small_sincos(theta, &st_, &ct);
    const double cy = v->cg_h + q[0];          /* (2.7) */
    const double cx = m->speed * t - v->cg_x;  /* (2.8) */
    double body_force = 0.0, body_moment = 0.0;
    int bad_axle = 0;

    for (int i = 0; i < m->n_axles; i++) {
        const vs_axle *a = &v->axle[i];
        vs_axle_state *s = &out->axle[i];
        const double t_arm = m->arm_length[i], px = m->pivot_x[i], py = m->pivot_y[i];

        /* arm angle from the wheel's world height (2.14, 2.16, 2.29 solved
         * together): sin(β − θ) = rhs; trailing arms (d > 0) take the branch
         * β − θ = π − asin(rhs), so cos(β − θ) < 0; leading arms the other.
         * Everything below follows from sin and cos of θ and of β − θ, so an
         * evaluation needs no trigonometric call per axle. */
        double wy = q[2 + i] + a->tyre.radius + a->tyre.initial;
        double rhs = (wy - cy + px * st_ - py * ct) * m->inv_arm_length[i];
        if (!(fabs(rhs) <= 1.0)) {
            if (!bad_axle)
                bad_axle = i + 1;
            rhs = rhs > 0 ? 1.0 : -1.0; /* keep going; the caller stops the run */
        }
        double s_rel = rhs, c_rel = sqrt(1.0 - rhs * rhs);
        if (a->arm_d > 0)
            c_rel = -c_rel;
        double sb = st_ * c_rel + ct * s_rel, cb = ct * c_rel - st_ * s_rel; /* β = θ + rel */
        double xb = px + t_arm * cb, yb = py + t_arm * sb; /* wheel centre, body frame */
        s->sin_beta = sb;
        s->cos_beta = cb;
        s->sin_rel = s_rel;
        s->cos_rel = c_rel;
        s->deflection = -t_arm * sb - a->arm_e; /* (2.16) */

        /* exact rates: differentiate the circle constraint and the world height */
        double lever = xb * ct + yb * st_;
        double tbetad = (qd[2 + i] - qd[0] + thetad * lever) / c_rel; /* t_i·β̇_i */
        s->rate = -cb * tbetad;
        s->wheel_x = cx + xb * ct + yb * st_;
        s->wheel_vx = m->speed - tbetad * s_rel + thetad * (-xb * st_ + yb * ct);

        tyre_force(m, i, wy, qd[2 + i], s);

        /* suspension forces (2.31-2.37) */
        const vs_element *sp = &a->spring, *dm = &a->damper, *bs = &a->bumpstop;
        s->spring_force = vs_charac_eval(&sp->ch, sp->ratio * s->deflection + sp->initial) *
                          sp->count * sp->ratio;
        s->bumpstop_force = vs_charac_eval(&bs->ch, bs->ratio * s->deflection + bs->initial) *
                            bs->count * bs->ratio;
        s->damper_force = vs_charac_eval(&dm->ch, dm->ratio * s->rate) * dm->count * dm->ratio;
        s->suspension_force = s->spring_force + s->damper_force + s->bumpstop_force;

        /* arm force and the body's load from this axle (2.39-2.44); with
         * rel = β − θ: sin(θ − β) = −sin(rel), sin(θ + φ − β) = sin(φ − rel) */
        double fe = s->suspension_force, fw = s->wheel_force, mw = a->unsprung_mass;
        double sin_phi_rel = s->sin_phi * c_rel - s->cos_phi * s_rel;
        s->arm_force = fe * sb + fw * sin_phi_rel - mw * g * s_rel;
        body_force += -s->arm_force * s_rel + fe * ct;
        body_moment += fe * xb - s->arm_force * px * sb + s->arm_force * py * cb;
    }

    double qdd1 = -g - body_force * m->inv_mass;
    double qdd2 = body_moment * m->inv_inertia;
    out->qdd[0] = qdd1;
    out->qdd[1] = qdd2;

    for (int i = 0; i < m->n_axles; i++) {
        const vs_axle_state *s = &out->axle[i];
        double mw = v->axle[i].unsprung_mass, c_rel = s->cos_rel, s_rel = s->sin_rel;
        /* acceleration perpendicular to the arm (2.45); cos(rel − φ) expanded */
        double cos_rel_phi = c_rel * s->cos_phi + s_rel * s->sin_phi;
        double a_perp = (-s->suspension_force * s->cos_beta + mw * g * c_rel +
                         s->wheel_force * cos_rel_phi) * m->inv_unsprung[i];
        double px = m->pivot_x[i], py = m->pivot_y[i];
        double apx = qdd2 * (-px * st_ + py * ct), apy = qdd1 - qdd2 * (px * ct + py * st_);
        double nx = s_rel, ny = -c_rel; /* n̂: perpendicular to the arm */
        if (m->wheel_equation == VS_WHEEL_THESIS)
            out->qdd[2 + i] = apy + a_perp * ny; /* (2.46) as printed */
        else
            out->qdd[2 + i] = apy + (a_perp - (nx * apx + ny * apy)) * ny; /* docs/theory/model.md */
    }
    return bad_axle;
}

int vs_model_eval(vs_model *m, double t, const double *q, const double *qd, vs_eval *out)
{
    return model_eval(m, t, q, qd, out);
}

void vs_model_body_point(const double *q, const double *qd, const double *qdd, double xb,
                         double yb, double *z, double *vz, double *az)
{
    double ct = cos(q[1]), st = sin(q[1]);
    *z = q[0] - xb * st + yb * ct - yb;
    *vz = qd[0] - qd[1] * (xb * ct + yb * st);
    *az = qdd[0] - qdd[1] * (xb * ct + yb * st) + qd[1] * qd[1] * (xb * st - yb * ct);
}

void vs_model_point_body(const vs_model *m, int k, double *xb, double *yb)
{
    *xb = m->veh.cg_x - m->veh.point[k].x;
    *yb = m->veh.point[k].h - m->veh.cg_h;
}

/* The derivative of the state (q, q̇): (q̇, q̈). */
static int state_derivative(vs_model *m, double t, const double *y, double *dy)
{
    const int n = m->n_dof;
    vs_eval e;
    int bad = model_eval(m, t, y, y + n, &e);
    for (int j = 0; j < n; j++) {
        dy[j] = y[n + j];
        dy[n + j] = e.qdd[j];
    }
    return bad;
}

int vs_model_rk4_step(vs_model *m, double t, double dt, double *y)
{
    return vs_model_rk4_step_from(m, t, dt, y, NULL);
}

int vs_model_rk4_step_from(vs_model *m, double t, double dt, double *y, const vs_eval *first)
{
    const int n2 = 2 * m->n_dof;
    double k1[2 * VS_MAX_DOF], k2[2 * VS_MAX_DOF], k3[2 * VS_MAX_DOF], k4[2 * VS_MAX_DOF];
    double mid[2 * VS_MAX_DOF] = {0}; /* set below; zeroed so GCC sees it set */
    int bad;
    if (first) { /* the caller's evaluation at (t, y): the same k1, not computed twice */
        for (int j = 0; j < m->n_dof; j++) {
            k1[j] = y[m->n_dof + j];
            k1[m->n_dof + j] = first->qdd[j];
        }
    } else if ((bad = state_derivative(m, t, y, k1)) != 0) {
        return bad;
    }
    for (int j = 0; j < n2; j++) mid[j] = y[j] + 0.5 * dt * k1[j];
    if ((bad = state_derivative(m, t + 0.5 * dt, mid, k2)) != 0)
        return bad;
    for (int j = 0; j < n2; j++) mid[j] = y[j] + 0.5 * dt * k2[j];
    if ((bad = state_derivative(m, t + 0.5 * dt, mid, k3)) != 0)
        return bad;
    for (int j = 0; j < n2; j++) mid[j] = y[j] + dt * k3[j];
    if ((bad = state_derivative(m, t + dt, mid, k4)) != 0)
        return bad;
    for (int j = 0; j < n2; j++)
        y[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
    return 0;
}
