/* run.c — simulation runs (see run.h; docs/theory/model.md "Integration", "Outputs"). */
#include "run.h"
#include "tyre.h"

#include "interrupt.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void vs_sim_options_default(vs_sim_options *o)
{
    memset(o, 0, sizeof *o);
    o->speed = 30.0 / 3.6;
    o->dt = 1e-3;
    o->output_dt = 1e-2;
    o->t_end = 25.0;
    o->tyre = VS_TYRE_POINT;
    o->equilibrium = VS_EQ_EQUAL_SPRINGS_RESET;
    o->wheel_equation = VS_WHEEL_CORRECTED;
}

static const char *const dof_names[] = {"cg.z", "pitch.angle", "wheel1.z", "wheel2.z",
                                        "wheel3.z", "wheel4.z"};

/* Channel layout: time; cg z/vz/az; pitch angle/rate/acc; per point z/vz/az;
 * per wheel z/vz/az/tyre_deflection/tyre_rate/force; per axle deflection,
 * rate, spring/damper/bumpstop force; per wheel force_angle/area_factor (the
 * tyre contact's φ and area factor, after the older channels so that their
 * positions stay). */
enum { PER_POINT = 3, PER_WHEEL = 6, PER_AXLE = 5, PER_TYRE = 2, FIXED = 7 };

int vs_channel_count(const vs_vehicle *v)
{
    return FIXED + PER_POINT * v->n_points + (PER_WHEEL + PER_AXLE + PER_TYRE) * v->n_axles;
}

void vs_channel_names(const vs_vehicle *v, char (*names)[VS_CHANNEL_NAME_MAX])
{
    int k = 0;
#define NAME(...) snprintf(names[k++], VS_CHANNEL_NAME_MAX, __VA_ARGS__)
    NAME("time");
    NAME("cg.z"); NAME("cg.vz"); NAME("cg.az");
    NAME("pitch.angle"); NAME("pitch.rate"); NAME("pitch.acc");
    for (int p = 0; p < v->n_points; p++) {
        NAME("%s.z", v->point[p].name); NAME("%s.vz", v->point[p].name); NAME("%s.az", v->point[p].name);
    }
    for (int i = 1; i <= v->n_axles; i++) {
        NAME("wheel%d.z", i); NAME("wheel%d.vz", i); NAME("wheel%d.az", i);
        NAME("wheel%d.tyre_deflection", i); NAME("wheel%d.tyre_rate", i); NAME("wheel%d.force", i);
    }
    for (int i = 1; i <= v->n_axles; i++) {
        NAME("axle%d.deflection", i); NAME("axle%d.rate", i); NAME("axle%d.spring_force", i);
        NAME("axle%d.damper_force", i); NAME("axle%d.bumpstop_force", i);
    }
    for (int i = 1; i <= v->n_axles; i++) {
        NAME("wheel%d.force_angle", i); NAME("wheel%d.area_factor", i);
    }
#undef NAME
}

int vs_run_channel_index(const vs_run *run, const char *name)
{
    for (int k = 0; k < run->n_channels; k++)
        if (strcmp(run->names[k], name) == 0)
            return k;
    return -1;
}

void vs_channel_values(const vs_model *m, double t, const double *y, const vs_eval *e,
                       double *out)
{
    const int n = m->n_dof;
    const double *q = y, *qd = y + n, *qdd = e->qdd;
    int k = 0;
#define PUT(value) (out[k++] = (value))
    PUT(t);
    PUT(q[0]); PUT(qd[0]); PUT(qdd[0]);
    PUT(q[1]); PUT(qd[1]); PUT(qdd[1]);
    for (int p = 0; p < m->veh.n_points; p++) {
        double xb, yb, z, vz, az;
        vs_model_point_body(m, p, &xb, &yb);
        vs_model_body_point(q, qd, qdd, xb, yb, &z, &vz, &az);
        PUT(z); PUT(vz); PUT(az);
    }
    for (int i = 0; i < m->n_axles; i++) {
        const vs_axle_state *s = &e->axle[i];
        PUT(q[2 + i]); PUT(qd[2 + i]); PUT(qdd[2 + i]);
        PUT(s->tyre_deflection); PUT(s->tyre_rate); PUT(s->wheel_force);
    }
    for (int i = 0; i < m->n_axles; i++) {
        const vs_axle_state *s = &e->axle[i];
        PUT(s->deflection); PUT(s->rate); PUT(s->spring_force);
        PUT(s->damper_force); PUT(s->bumpstop_force);
    }
    for (int i = 0; i < m->n_axles; i++) {
        const vs_axle_state *s = &e->axle[i];
        PUT(s->phi);
        /* the point follower's depth is its deflection: a ratio of two equal
         * areas, 1 exactly, without their four atan2 calls */
        PUT(s->tyre_depth == -s->tyre_deflection
                ? 1.0
                : vs_tyre_area_factor(m->veh.axle[i].tyre.radius, s->tyre_deflection, s->tyre_depth));
    }
#undef PUT
}

/* Record every channel at output instant `slot`. */
static void record(vs_run *r, const vs_model *m, size_t slot, double t, const double *y,
                   const vs_eval *e)
{
    double values[VS_CHANNEL_MAX];
    vs_channel_values(m, t, y, e, values);
    for (int k = 0; k < r->n_channels; k++)
        r->data[(size_t)k * r->capacity + slot] = values[k];
}

static vs_status check_options(const vs_sim_options *o, size_t *n_out, int *steps_per_output,
                               vs_error *err)
{
    if (!(o->dt > 0) || !isfinite(o->dt))
        return vs_error_set(err, VS_ERR_INPUT, "dt = %g must be a finite number > 0", o->dt);
    if (!(o->output_dt > 0) || !isfinite(o->output_dt))
        return vs_error_set(err, VS_ERR_INPUT, "output_dt = %g must be a finite number > 0",
                            o->output_dt);
    if (!(o->t_end >= 0) || !isfinite(o->t_end))
        return vs_error_set(err, VS_ERR_INPUT, "t_end = %g must be a finite number >= 0", o->t_end);
    if (!isfinite(o->speed))
        return vs_error_set(err, VS_ERR_INPUT, "speed = %g is not a finite number", o->speed);
    double ratio = o->output_dt / o->dt;
    double whole = floor(ratio + 0.5);
    if (whole < 1 || fabs(ratio - whole) > 1e-9 * whole)
        return vs_error_set(err, VS_ERR_INPUT,
                            "output_dt = %g is not a whole multiple of dt = %g (ratio %.9g)",
                            o->output_dt, o->dt, ratio);
    double outputs = floor(o->t_end / o->output_dt + 1e-9) + 1;
    if (outputs * whole > 1e10)
        return vs_error_set(err, VS_ERR_INPUT, "t_end = %g with dt = %g needs %.3g steps, too many",
                            o->t_end, o->dt, outputs * whole);
    if (outputs > 1e8)
        return vs_error_set(err, VS_ERR_INPUT, "t_end / output_dt = %.3g output instants, too many",
                            outputs);
    for (int j = 0; j < VS_MAX_DOF; j++)
        if (!isfinite(o->q0[j]) || !isfinite(o->qd0[j]))
            return vs_error_set(err, VS_ERR_INPUT, "initial perturbation of q%d is not finite", j + 1);
    *n_out = (size_t)outputs;
    *steps_per_output = (int)whole;
    return VS_OK;
}

/* What a run on this vehicle and road may be asked: the vehicle drives forward
 * (speed > 0; speed 0 only with no road, for free vibration and drop tests:
 * on a road it would sit on the first point, a road never crossed), and the
 * channels it will hold fit under the stated memory cap (t_end = 1e6 s at
 * 0.01 s is 1e8 instants × 40 channels = 32 GB: refused before allocating). */
static vs_status check_physical(const vs_vehicle *v, const vs_route *route,
                                const vs_sim_options *o, size_t n_out, vs_error *err)
{
    if (o->speed < 0 || (route && o->speed == 0))
        return vs_error_set(err, VS_ERR_INPUT,
                            "speed = %g km/h (%g m/s) must be > 0: the vehicle drives forward along "
                            "the road%s", o->speed * 3.6, o->speed,
                            route ? " (speed 0 is for runs without a road)" : "");
    double cap_mb = o->max_memory_mb > 0 ? o->max_memory_mb : VS_RUN_MEMORY_MB_DEFAULT;
    if (!(o->max_memory_mb >= 0) || !isfinite(o->max_memory_mb))
        return vs_error_set(err, VS_ERR_INPUT, "max_memory_mb = %g must be a finite number >= 0",
                            o->max_memory_mb);
    double mb = (double)n_out * vs_channel_count(v) * sizeof(double) / (1024.0 * 1024.0);
    if (mb > cap_mb)
        return vs_error_set(err, VS_ERR_INPUT,
                            "t_end = %g s at output_dt = %g s: %zu output instants × %d channels "
                            "need %.0f MB, over the cap of %.0f MB (raise it with the option "
                            "max_memory_mb, or give a larger output_dt)", o->t_end, o->output_dt,
                            n_out, vs_channel_count(v), mb, cap_mb);
    return VS_OK;
}

static vs_run *run_alloc(const vs_vehicle *v, size_t capacity)
{
    vs_run *r = calloc(1, sizeof *r);
    if (!r)
        return NULL;
    r->n_channels = vs_channel_count(v);
    r->names = calloc((size_t)r->n_channels, sizeof *r->names);
    r->data = malloc((size_t)r->n_channels * capacity * sizeof *r->data);
    if (!r->names || !r->data) {
        vs_run_free(r);
        return NULL;
    }
    r->capacity = capacity;
    vs_channel_names(v, r->names);
    return r;
}

void vs_run_free(vs_run *run)
{
    if (!run)
        return;
    free(run->names);
    free(run->data);
    free(run);
}

/* Stop the run: the state after the step from t was not finite (bad_dof,
 * 0-based position in (q, q̇)) or not physical (bad_axle, 1-based). The
 * message names the time, the DOF or axle, and the last good state. */
static vs_status stop_run(vs_run *r, const vs_model *m, double t, const double *last_good,
                          int bad_dof, int bad_axle, vs_error *err)
{
    const int n = m->n_dof;
    char state[320];
    int len = 0;
    for (int j = 0; j < 2 * n && len < (int)sizeof state; j++)
        len += snprintf(state + len, sizeof state - (size_t)len, "%s%s%s = %.6g", j ? ", " : "",
                        dof_names[j % n], j < n ? "" : " rate", last_good[j]);
    r->diverged = 1;
    r->t_stopped = t;
    if (bad_axle)
        return vs_error_set(err, VS_ERR_DIVERGED,
                            "simulation stopped at t = %.6g s: the wheel of axle %d is out of its "
                            "arm's reach (suspension deflection beyond the arm length); last "
                            "state: %s", t, bad_axle, state);
    return vs_error_set(err, VS_ERR_DIVERGED,
                        "simulation diverged at t = %.6g s: %s%s is no longer finite; last "
                        "finite state: %s", t, dof_names[bad_dof % n], bad_dof < n ? "" : " rate",
                        state);
}

/* Phases of a run, shared by vs_simulate and the lock-step lanes of batch.c
 * (run.h, vs_sim_run). The set-up: checks, model, channels, equilibrium and
 * the initial state. On error nothing is left allocated. */
vs_status vs_sim_start(vs_sim_run *s, const vs_vehicle *v, const vs_route *route,
                       const vs_sim_options *opt, vs_error *err)
{
    s->r = NULL;
    s->opt = opt;
    s->step = 0;
    s->n_out = 0;
    s->per_output = 1;
    vs_status st = check_options(opt, &s->n_out, &s->per_output, err);
    if (st != VS_OK)
        return st;
    if ((st = check_physical(v, route, opt, s->n_out, err)) != VS_OK)
        return st;
    if (vs_interrupt_pending()) /* a batch's jobs not yet started when Ctrl-C came */
        return vs_error_set(err, VS_ERR_INTERRUPTED, "simulation not started: interrupted");
    vs_model *m = &s->m;
    if ((st = vs_model_init(m, v, route, opt->speed, opt->tyre, err)) != VS_OK)
        return st;
    m->wheel_equation = opt->wheel_equation;

    vs_run *r = run_alloc(v, s->n_out);
    if (!r)
        return vs_error_set(err, VS_ERR_MEMORY, "out of memory for %zu output instants", s->n_out);
    r->options = *opt;
    r->n_dof = m->n_dof;
    r->n_axles = m->n_axles;
    r->n_points = v->n_points;
    for (int i = 0; i < m->n_axles; i++)
        r->t_past_end[i] = -1;

    if ((st = vs_equilibrium(m, opt->equilibrium, &r->equilibrium, err)) != VS_OK) {
        vs_run_free(r);
        return st;
    }
    r->vehicle = m->veh;
    s->r = r;
    const int n = m->n_dof;
    for (int j = 0; j < n; j++) {
        s->y[j] = r->equilibrium.q[j] + opt->q0[j];
        s->y[n + j] = opt->qd0[j];
    }
    return VS_OK;
}

/* Output instant k at t = step·dt: evaluate the model at s->y into s->e,
 * record every channel, and what happened on the road. */
vs_status vs_sim_output(vs_sim_run *s, size_t k, vs_error *err)
{
    vs_run *r = s->r;
    vs_model *m = &s->m;
    const int n = m->n_dof;
    double t = (double)s->step * s->opt->dt; /* from the step count: no accumulated round-off */
    int bad = vs_model_eval(m, t, s->y, s->y + n, &s->e);
    if (bad)
        return stop_run(r, m, t, s->y, 0, bad, err);
    record(r, m, k, t, s->y, &s->e);
    r->n_out = k + 1;
    /* a derived channel (a point's acceleration, a force) can overflow
     * while the state is still finite: nothing non-finite is handed out */
    int bad_channel = -1;
    for (int c = 0; c < r->n_channels && bad_channel < 0; c++)
        if (!isfinite(r->data[(size_t)c * r->capacity + k]))
            bad_channel = c;
    if (bad_channel >= 0) {
        r->n_out = k;
        r->diverged = 1;
        r->t_stopped = t;
        return vs_error_set(err, VS_ERR_DIVERGED, "simulation stopped at t = %.6g s: channel %s "
                            "is no longer finite", t, r->names[bad_channel]);
    }
    /* what happened on the road, sampled at the output instants */
    for (int i = 0; i < m->n_axles; i++) {
        if (s->e.axle[i].airborne && k > 0)
            r->t_airborne[i] += s->opt->output_dt;
        if (r->t_past_end[i] < 0 && s->e.axle[i].off_profile > 0)
            r->t_past_end[i] = t;
    }
    return VS_OK;
}

/* Before the step from s->step: a stop request (Ctrl-C) is honoured within
 * 1024 steps, not at the end. */
vs_status vs_sim_interrupt_check(const vs_sim_run *s, vs_error *err)
{
    if ((s->step & 1023) == 0 && vs_interrupt_pending())
        return vs_error_set(err, VS_ERR_INTERRUPTED,
                            "simulation stopped at t = %.6g s of t_end = %g s: interrupted",
                            (double)s->step * s->opt->dt, s->opt->t_end);
    return VS_OK;
}

/* After the step from s->step to s->y (last_good: the state before it; bad:
 * what the step returned): stop the run when the step failed or the state
 * is not finite, else count the step. */
vs_status vs_sim_step_done(vs_sim_run *s, const double *last_good, int bad, vs_error *err)
{
    const int n2 = 2 * s->m.n_dof;
    int bad_dof = -1;
    for (int j = 0; j < n2 && bad_dof < 0; j++)
        if (!isfinite(s->y[j]))
            bad_dof = j;
    if (bad || bad_dof >= 0)
        return stop_run(s->r, &s->m, (double)s->step * s->opt->dt, last_good, bad_dof, bad, err);
    s->step++;
    return VS_OK;
}

/* The end of a run with status: the run to the caller (*out), or freed
 * (interrupted). Returns status. */
vs_status vs_sim_finish(vs_sim_run *s, vs_status status, vs_run **out)
{
    vs_run *r = s->r;
    *out = NULL;
    r->steps = s->step;
    if (status == VS_ERR_INTERRUPTED) {
        vs_run_free(r);
        return status;
    }
    if (status == VS_OK)
        r->t_stopped = (double)s->step * s->opt->dt;
    *out = r;
    return status;
}

vs_status vs_simulate(const vs_vehicle *v, const vs_route *route, const vs_sim_options *opt,
                      vs_run **out, vs_error *err)
{
    *out = NULL;
    vs_sim_run s;
    vs_status status = vs_sim_start(&s, v, route, opt, err);
    if (status != VS_OK)
        return status;
    double last_good[2 * VS_MAX_DOF];
    for (size_t k = 0; k < s.n_out && status == VS_OK; k++) {
        if ((status = vs_sim_output(&s, k, err)) != VS_OK)
            break;
        for (int sub = 0; sub < s.per_output && k + 1 < s.n_out; sub++) {
            if ((status = vs_sim_interrupt_check(&s, err)) != VS_OK)
                break;
            memcpy(last_good, s.y, sizeof s.y);
            /* the first step after an output instant starts from its evaluation e */
            int bad = vs_model_rk4_step_from(&s.m, (double)s.step * opt->dt, opt->dt, s.y,
                                             sub == 0 ? &s.e : NULL);
            if ((status = vs_sim_step_done(&s, last_good, bad, err)) != VS_OK)
                break;
        }
    }
    return vs_sim_finish(&s, status, out);
}
