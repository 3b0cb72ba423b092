/* model.c — forces and accelerations of the pitch-plane vehicle (docs/theory/model.md;
 * the thesis's eqs. 2.7-2.46 with (2.46) corrected). The hot path of every
 * simulation: no allocation, no branches that depend on anything but the
 * state, the road and the characteristics. */
#include "model.h"
#include "model_kernel.h"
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
        m->arm_sign[i] = a->arm_d > 0 ? -1.0 : 1.0;
        m->unsprung_weight[i] = a->unsprung_mass * VS_GRAVITY;
        m->tyre_count[i] = a->tyre.count;
        m->spring_count[i] = a->spring.count;
        m->damper_count[i] = a->damper.count;
        m->bumpstop_count[i] = a->bumpstop.count;
        m->cursor[i].i = 0;
        m->tyre_map[i] = NULL;
        if (tyre == VS_TYRE_SECTOR && route &&
            !(m->tyre_map[i] = vs_tyre_map_get(route, a->tyre.radius, VS_TYRE_SPOKES, err)))
            return VS_ERR_MEMORY;
    }
    return VS_OK;
}

/* The tyre contact of axle i (2.21-2.28; the sector model adds the direction
 * φ and the area factor A, docs/theory/sector-tyre.md) into st, and the wheel
 * force from it. */
static inline __attribute__((always_inline)) void tyre_force(vs_model *m, int i, double wy, double wqd, vs_axle_state *st)
{
    const vs_tyre *ty = &m->veh.axle[i].tyre;
    vs_tyre_contact c;
    if (m->tyre_map[i]) {
        vs_tyre_map_contact(m->tyre_map[i], &m->cursor[i], st->wheel_x, wy, st->wheel_vx, wqd, &c);
    } else if (m->tyre != VS_TYRE_POINT) { /* exact, or the sector model on level road */
        vs_tyre_sector(m->route, &m->cursor[i], ty->radius, VS_TYRE_SPOKES, st->wheel_x, wy,
                       st->wheel_vx, wqd, &c);
    } else { /* the point follower, inline: the hot case, as the lanes compute it */
        vs_route_piece p = {0};
        c.off_profile = m->route ? vs_route_piece_at(m->route, &m->cursor[i], st->wheel_x, &p) : 0;
        vs_kernel_road(p.c[0], p.c[1], p.c[2], p.c[3], p.t, &c.road_height, &c.road_slope);
        double defl = vs_kernel_point_deflection(wy, ty->radius, c.road_height);
        c.airborne = defl > 0;
        c.deflection = c.airborne ? 0.0 : defl;
        c.depth = c.airborne ? 0.0 : -defl;
        c.rate = c.airborne ? 0.0 : vs_kernel_point_rate(wqd, c.road_slope, st->wheel_vx);
        c.phi = 0;
        c.sin_phi = 0;
        c.cos_phi = 1;
        c.area = 1;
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
    st->wheel_force = vs_kernel_wheel_force(c.airborne ? 1.0 : 0.0, vs_charac_eval(&ty->stiffness, c.deflection),
                                            vs_charac_eval(&ty->damping, c.rate),
                                            m->tyre_count[i], c.area);
}

/* sin and cos of the pitch angle: the series up to 0.25 rad, libm beyond. */
static inline void small_sincos(double x, double *s, double *c)
{
    if (fabs(x) <= VS_KERNEL_SINCOS_POLY_MAX) {
        vs_kernel_sincos_poly(x, s, c);
    } else {
        *s = sin(x);
        *c = cos(x);
    }
}

/* The evaluation, inlined into both callers: in the RK4 stages (state_derivative)
 * only q̈ is read, so the compiler drops the stores of the per-axle channels
 * there; vs_model_eval keeps them all. The arithmetic is model_kernel.h's,
 * shared with the lock-step lanes (model_lanes.c). */
static inline __attribute__((always_inline)) int model_eval(vs_model *m, double t,
                                                            const double *q, const double *qd,
                                                            vs_eval *out)
{
    const vs_vehicle *v = &m->veh;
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
        const double px = m->pivot_x[i], py = m->pivot_y[i];
        vs_kernel_arm k;
        if (!vs_kernel_arm_eval(q[2 + i], qd[2 + i], qd[0], thetad, cy, cx, st_, ct, m->speed,
                                a->tyre.radius, a->tyre.initial, m->inv_arm_length[i],
                                m->arm_length[i], px, py, m->arm_sign[i], a->arm_e, &k) &&
            !bad_axle)
            bad_axle = i + 1; /* keep going; the caller stops the run */
        s->sin_beta = k.sb;
        s->cos_beta = k.cb;
        s->sin_rel = k.s_rel;
        s->cos_rel = k.c_rel;
        s->deflection = k.deflection;
        s->rate = k.rate;
        s->wheel_x = k.wheel_x;
        s->wheel_vx = k.wheel_vx;

        tyre_force(m, i, k.wy, qd[2 + i], s);

        /* suspension forces (2.31-2.37) */
        const vs_element *sp = &a->spring, *dm = &a->damper, *bs = &a->bumpstop;
        s->spring_force = vs_kernel_element(vs_charac_eval(&sp->ch, sp->ratio * s->deflection + sp->initial),
                                            m->spring_count[i], sp->ratio);
        s->bumpstop_force = vs_kernel_element(vs_charac_eval(&bs->ch, bs->ratio * s->deflection + bs->initial),
                                              m->bumpstop_count[i], bs->ratio);
        s->damper_force = vs_kernel_element(vs_charac_eval(&dm->ch, dm->ratio * s->rate),
                                            m->damper_count[i], dm->ratio);
        s->suspension_force = s->spring_force + s->damper_force + s->bumpstop_force;
        vs_kernel_loads(s->suspension_force, s->wheel_force, s->sin_phi, s->cos_phi, &k,
                        m->unsprung_weight[i], ct, px, py, &s->arm_force, &body_force,
                        &body_moment);
    }

    double qdd1, qdd2;
    vs_kernel_body(body_force, body_moment, m->inv_mass, m->inv_inertia, &qdd1, &qdd2);
    out->qdd[0] = qdd1;
    out->qdd[1] = qdd2;
    for (int i = 0; i < m->n_axles; i++) {
        const vs_axle_state *s = &out->axle[i];
        out->qdd[2 + i] = vs_kernel_wheel_acc(s->suspension_force, s->wheel_force, s->sin_phi,
                                              s->cos_phi, s->sin_rel, s->cos_rel, s->cos_beta,
                                              m->unsprung_weight[i], m->inv_unsprung[i],
                                              m->pivot_x[i], m->pivot_y[i], st_, ct, qdd1, qdd2,
                                              m->wheel_equation == VS_WHEEL_THESIS);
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
