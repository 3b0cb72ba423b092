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

/* The point follower's contact of axle i from the wheel's position alone
 * (2.21-2.22): road height and slope under the wheel, deflection; and the
 * tyre's stiffness force at it, returned. */
static inline __attribute__((always_inline)) double point_contact(vs_model *m, int i, double wy,
                                                                  vs_axle_state *st)
{
    const vs_tyre *ty = &m->veh.axle[i].tyre;
    vs_route_piece p = {0};
    st->off_profile = m->route ? vs_route_piece_at(m->route, &m->cursor[i], st->wheel_x, &p) : 0;
    vs_kernel_road(p.c[0], p.c[1], p.c[2], p.c[3], p.t, &st->road_height, &st->road_slope);
    double defl = vs_kernel_point_deflection(wy, ty->radius, st->road_height);
    st->airborne = defl > 0;
    st->tyre_deflection = st->airborne ? 0.0 : defl;
    st->tyre_depth = st->airborne ? 0.0 : -defl;
    st->phi = 0;
    st->sin_phi = 0;
    st->cos_phi = 1;
    st->area = 1;
    return vs_charac_eval(&ty->stiffness, st->tyre_deflection);
}

/* The wheel force of axle i (2.21-2.28) into st: for the point follower
 * (point) from point_contact's contact and stiffness force stiff, with the
 * deflection rate; for the other tyre models the whole contact here (the
 * sector model adds the direction φ and the area factor A,
 * docs/theory/sector-tyre.md). */
static inline __attribute__((always_inline)) void tyre_force(vs_model *m, int i, double wy, double wqd,
                                                            double stiff, vs_axle_state *st,
                                                            const int point)
{
    const vs_tyre *ty = &m->veh.axle[i].tyre;
    if (point) { /* inline: the hot case, as the lanes compute it */
        st->tyre_rate = st->airborne ? 0.0 : vs_kernel_point_rate(wqd, st->road_slope, st->wheel_vx);
    } else {
        vs_tyre_contact c;
        if (m->tyre_map[i])
            vs_tyre_map_contact(m->tyre_map[i], &m->cursor[i], st->wheel_x, wy, st->wheel_vx, wqd,
                                &c);
        else /* exact, or the sector model on level road, or the point follower */
            vs_tyre_sector(m->route, &m->cursor[i], ty->radius, VS_TYRE_SPOKES, st->wheel_x, wy,
                           st->wheel_vx, wqd, &c);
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
        stiff = vs_charac_eval(&ty->stiffness, c.deflection);
    }
    st->wheel_force = vs_kernel_wheel_force(st->airborne ? 1.0 : 0.0, stiff,
                                            vs_charac_eval(&ty->damping, st->tyre_rate),
                                            m->tyre_count[i], st->area);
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

/* The evaluation in two phases, inlined into both callers (vs_model_eval
 * and the RK4 step): model_pos takes what depends on the positions q alone
 * (the pitch's sin and cos, the arms' geometry, the road under the wheels,
 * the point follower's stiffness force, springs and bump stops), model_vel
 * the rest, from the rates q̇, down to q̈. In an RK4 step a stage's positions
 * are known before the previous stage's q̈ (they need only its rates), so
 * the step computes them beside it (rk4_step_n). The arithmetic is
 * model_kernel.h's, shared with the lock-step lanes (model_lanes.c). point:
 * the tyre is the point follower (a constant in the step's copies). */
typedef struct model_phase {
    double st, ct;                       /* sin θ, cos θ              */
    vs_kernel_arm arm[VS_MAX_AXLES];
    double stiff[VS_MAX_AXLES];          /* point follower: F^ws(δ^w) */
    int bad_axle;
} model_phase;

static inline __attribute__((always_inline)) void model_pos(vs_model *m, double t, const double *q,
                                                            vs_eval *out, model_phase *ph,
                                                            const int n_axles, const int point)
{
    const vs_vehicle *v = &m->veh;
    small_sincos(q[1], &ph->st, &ph->ct);
    const double st_ = ph->st, ct = ph->ct;
    const double cy = v->cg_h + q[0];          /* (2.7) */
    const double cx = m->speed * t - v->cg_x;  /* (2.8) */
    ph->bad_axle = 0;
    for (int i = 0; i < n_axles; i++) {
        const vs_axle *a = &v->axle[i];
        vs_axle_state *s = &out->axle[i];
        vs_kernel_arm *k = &ph->arm[i];
        if (!vs_kernel_arm_pos(q[2 + i], cy, cx, st_, ct, a->tyre.radius, a->tyre.initial,
                               m->inv_arm_length[i], m->arm_length[i], m->pivot_x[i],
                               m->pivot_y[i], m->arm_sign[i], a->arm_e, k) &&
            !ph->bad_axle)
            ph->bad_axle = i + 1; /* keep going; the caller stops the run */
        s->sin_beta = k->sb;
        s->cos_beta = k->cb;
        s->sin_rel = k->s_rel;
        s->cos_rel = k->c_rel;
        s->deflection = k->deflection;
        s->wheel_x = k->wheel_x;
        ph->stiff[i] = point ? point_contact(m, i, k->wy, s) : 0.0;
        /* suspension forces (2.31-2.37) */
        const vs_element *sp = &a->spring, *bs = &a->bumpstop;
        s->spring_force = vs_kernel_element(vs_charac_eval(&sp->ch, sp->ratio * s->deflection + sp->initial),
                                            m->spring_count[i], sp->ratio);
        s->bumpstop_force = vs_kernel_element(vs_charac_eval(&bs->ch, bs->ratio * s->deflection + bs->initial),
                                              m->bumpstop_count[i], bs->ratio);
    }
}

static inline __attribute__((always_inline)) int model_vel(vs_model *m, const double *qd,
                                                           vs_eval *out, model_phase *ph,
                                                           double *qdd, const int n_axles,
                                                           const int point)
{
    const vs_vehicle *v = &m->veh;
    const double thetad = qd[1], st_ = ph->st, ct = ph->ct;
    double body_force = 0.0, body_moment = 0.0;
    for (int i = 0; i < n_axles; i++) {
        const vs_axle *a = &v->axle[i];
        vs_axle_state *s = &out->axle[i];
        vs_kernel_arm *k = &ph->arm[i];
        const double px = m->pivot_x[i], py = m->pivot_y[i];
        vs_kernel_arm_rate(qd[2 + i], qd[0], thetad, m->speed, k);
        s->rate = k->rate;
        s->wheel_vx = k->wheel_vx;
        tyre_force(m, i, k->wy, qd[2 + i], ph->stiff[i], s, point);
        const vs_element *dm = &a->damper;
        s->damper_force = vs_kernel_element(vs_charac_eval(&dm->ch, dm->ratio * s->rate),
                                            m->damper_count[i], dm->ratio);
        s->suspension_force = s->spring_force + s->damper_force + s->bumpstop_force;
        vs_kernel_loads(s->suspension_force, s->wheel_force, s->sin_phi, s->cos_phi, k,
                        m->unsprung_weight[i], ct, px, py, &s->arm_force, &body_force,
                        &body_moment);
    }

    double qdd1, qdd2;
    vs_kernel_body(body_force, body_moment, m->inv_mass, m->inv_inertia, &qdd1, &qdd2);
    qdd[0] = qdd1;
    qdd[1] = qdd2;
    for (int i = 0; i < n_axles; i++) {
        const vs_axle_state *s = &out->axle[i];
        qdd[2 + i] = vs_kernel_wheel_acc(s->suspension_force, s->wheel_force, s->sin_phi,
                                         s->cos_phi, s->sin_rel, s->cos_rel, s->cos_beta,
                                         m->unsprung_weight[i], m->inv_unsprung[i],
                                         m->pivot_x[i], m->pivot_y[i], st_, ct, qdd1, qdd2,
                                         m->wheel_equation == VS_WHEEL_THESIS);
    }
    return ph->bad_axle;
}

static inline __attribute__((always_inline)) int model_eval_n(vs_model *m, double t,
                                                              const double *q, const double *qd,
                                                              vs_eval *out, double *qdd,
                                                              const int n_axles,
                                                              const int point)
{
    model_phase ph;
    model_pos(m, t, q, out, &ph, n_axles, point);
    return model_vel(m, qd, out, &ph, qdd, n_axles, point);
}

int vs_model_eval(vs_model *m, double t, const double *q, const double *qd, vs_eval *out)
{
    return model_eval_n(m, t, q, qd, out, out->qdd, m->n_axles, m->tyre == VS_TYRE_POINT);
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

/* One RK4 step, for n_axles axles (a constant in the specialised copies
 * below: the stage loops unrolled) and the point follower or not. A stage's
 * derivative is (q̇, q̈) at its state: its q̇ half is read in place from that
 * state (s1..s3 below, y itself for the first), never copied; its q̈ half is
 * written by the evaluation straight into a1..a4. */
static inline __attribute__((always_inline)) int rk4_step_n(vs_model *m, double t, double dt,
                                                            double *y, const vs_eval *first,
                                                            const int n_axles, const int point)
{
    const int n = 2 + n_axles;
    double a1[VS_MAX_DOF], a2[VS_MAX_DOF], a3[VS_MAX_DOF], a4[VS_MAX_DOF]; /* q̈ per stage */
    double s1[2 * VS_MAX_DOF], s2[2 * VS_MAX_DOF], s3[2 * VS_MAX_DOF];   /* stage states */
    const double *v0 = y + n, *v1 = s1 + n, *v2 = s2 + n, *v3 = s3 + n;  /* their q̇ */
    vs_eval e; /* the per-axle values, not read here */
    int bad;
    if (first) { /* the caller's evaluation at (t, y): the same k1, not computed twice */
        for (int j = 0; j < n; j++)
            a1[j] = first->qdd[j];
    } else if ((bad = model_eval_n(m, t, y, v0, &e, a1, n_axles, point)) != 0) {
        return bad;
    }
    for (int j = 0; j < n; j++) {
        s1[j] = y[j] + 0.5 * dt * v0[j];
        s1[n + j] = y[n + j] + 0.5 * dt * a1[j];
    }
    if ((bad = model_eval_n(m, t + 0.5 * dt, s1, v1, &e, a2, n_axles, point)) != 0)
        return bad;
    for (int j = 0; j < n; j++) {
        s2[j] = y[j] + 0.5 * dt * v1[j];
        s2[n + j] = y[n + j] + 0.5 * dt * a2[j];
    }
    if ((bad = model_eval_n(m, t + 0.5 * dt, s2, v2, &e, a3, n_axles, point)) != 0)
        return bad;
    for (int j = 0; j < n; j++) {
        s3[j] = y[j] + dt * v2[j];
        s3[n + j] = y[n + j] + dt * a3[j];
    }
    if ((bad = model_eval_n(m, t + dt, s3, v3, &e, a4, n_axles, point)) != 0)
        return bad;
    for (int j = 0; j < n; j++) /* q first: v0 is y's q̇, still the step's start */
        y[j] += dt / 6.0 * (v0[j] + 2.0 * v1[j] + 2.0 * v2[j] + v3[j]);
    for (int j = 0; j < n; j++)
        y[n + j] += dt / 6.0 * (a1[j] + 2.0 * a2[j] + 2.0 * a3[j] + a4[j]);
    return 0;
}

/* The point follower's step for 1-4 axles (VS_MAX_AXLES), each its own copy. */
#define VS_POINT_STEP(N)                                                                     \
    static int rk4_point_##N(vs_model *m, double t, double dt, double *y, const vs_eval *f)  \
    {                                                                                        \
        return rk4_step_n(m, t, dt, y, f, N, 1);                                             \
    }
VS_POINT_STEP(1)
VS_POINT_STEP(2)
VS_POINT_STEP(3)
VS_POINT_STEP(4)
_Static_assert(VS_MAX_AXLES == 4, "a point-follower step copy for each axle count");

int vs_model_rk4_step(vs_model *m, double t, double dt, double *y)
{
    return vs_model_rk4_step_from(m, t, dt, y, NULL);
}

int vs_model_rk4_step_from(vs_model *m, double t, double dt, double *y, const vs_eval *first)
{
    if (m->tyre == VS_TYRE_POINT) {
        switch (m->n_axles) {
        case 1: return rk4_point_1(m, t, dt, y, first);
        case 2: return rk4_point_2(m, t, dt, y, first);
        case 3: return rk4_point_3(m, t, dt, y, first);
        case 4: return rk4_point_4(m, t, dt, y, first);
        }
    }
    return rk4_step_n(m, t, dt, y, first, m->n_axles, 0);
}
