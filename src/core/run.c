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

/* ---- the record: one row per output instant (run.h) ------------------------ */

/* A row: t; q; q̇; q̈; per axle these ten (what needs the road to recompute) */
enum { TYRE_DEFLECTION, TYRE_RATE, WHEEL_FORCE, DEFLECTION, RATE, SPRING_FORCE, DAMPER_FORCE,
       BUMPSTOP_FORCE, FORCE_ANGLE, AREA_FACTOR, AXLE_VALUES };

static int row_length(int n_dof, int n_axles) { return 1 + 3 * n_dof + AXLE_VALUES * n_axles; }

static void fill_row(const vs_model *m, double t, const double *y, const vs_eval *e, double *row)
{
    const int n = m->n_dof;
    row[0] = t;
    memcpy(row + 1, y, 2 * (size_t)n * sizeof *row);
    memcpy(row + 1 + 2 * n, e->qdd, (size_t)n * sizeof *row);
    double *a = row + 1 + 3 * n;
    for (int i = 0; i < m->n_axles; i++, a += AXLE_VALUES) {
        const vs_axle_state *s = &e->axle[i];
        a[TYRE_DEFLECTION] = s->tyre_deflection;
        a[TYRE_RATE] = s->tyre_rate;
        a[WHEEL_FORCE] = s->wheel_force;
        a[DEFLECTION] = s->deflection;
        a[RATE] = s->rate;
        a[SPRING_FORCE] = s->spring_force;
        a[DAMPER_FORCE] = s->damper_force;
        a[BUMPSTOP_FORCE] = s->bumpstop_force;
        a[FORCE_ANGLE] = s->phi;
        /* the point follower's depth is its deflection: a ratio of two equal
         * areas, 1 exactly, without their four atan2 calls */
        a[AREA_FACTOR] = s->tyre_depth == -s->tyre_deflection
                             ? 1.0
                             : vs_tyre_area_factor(m->veh.axle[i].tyre.radius, s->tyre_deflection,
                                                   s->tyre_depth);
    }
}

/* Where channel c (in the order of vs_channel_names) comes from: its column
 * in the row (>= 0), or -1 for measuring point *point's z, vz or az (*which 0-2). */
static int channel_source(int n, int n_axles, int n_points, int c, int *point, int *which)
{
    const int A = 1 + 3 * n, kinematic[3] = {1, 1 + n, 1 + 2 * n}; /* q, q̇, q̈ */
    if (c == 0)
        return 0;
    if (c < FIXED) /* cg z/vz/az, pitch angle/rate/acc */
        return kinematic[(c - 1) % 3] + (c - 1) / 3;
    c -= FIXED;
    if (c < PER_POINT * n_points) {
        *point = c / PER_POINT;
        *which = c % PER_POINT;
        return -1;
    }
    c -= PER_POINT * n_points;
    if (c < PER_WHEEL * n_axles) { /* wheel z/vz/az, tyre deflection/rate, force */
        int i = c / PER_WHEEL, f = c % PER_WHEEL;
        return f < 3 ? kinematic[f] + 2 + i : A + AXLE_VALUES * i + TYRE_DEFLECTION + (f - 3);
    }
    c -= PER_WHEEL * n_axles;
    if (c < PER_AXLE * n_axles) /* deflection, rate, spring/damper/bumpstop force */
        return A + AXLE_VALUES * (c / PER_AXLE) + DEFLECTION + c % PER_AXLE;
    c -= PER_AXLE * n_axles;
    return A + AXLE_VALUES * (c / PER_TYRE) + FORCE_ANGLE + c % PER_TYRE;
}

/* A measuring point's z, vz, az from a row (model.c's one formula). */
static void point_values(const double *row, int n, const double body[2], double out[3])
{
    vs_model_body_point(row + 1, row + 1 + n, row + 1 + 2 * n, body[0], body[1], &out[0], &out[1],
                        &out[2]);
}

/* Every channel of a row; body: the measuring points' body coordinates. */
static void values_from_row(int n, int n_axles, int n_points, const double (*body)[2],
                            const double *row, double *out)
{
    const int count = FIXED + PER_POINT * n_points + (PER_WHEEL + PER_AXLE + PER_TYRE) * n_axles;
    for (int c = 0, p, which; c < count; c++) {
        int src = channel_source(n, n_axles, n_points, c, &p, &which);
        if (src >= 0)
            out[c] = row[src];
    }
    for (int p = 0; p < n_points; p++)
        point_values(row, n, body[p], out + FIXED + PER_POINT * p);
}

static void points_body(const vs_model *m, double (*body)[2])
{
    for (int p = 0; p < m->veh.n_points; p++)
        vs_model_point_body(m, p, &body[p][0], &body[p][1]);
}

void vs_channel_values(const vs_model *m, double t, const double *y, const vs_eval *e,
                       double *out)
{
    double row[1 + 3 * VS_MAX_DOF + AXLE_VALUES * VS_MAX_AXLES], body[VS_MAX_POINTS][2];
    fill_row(m, t, y, e, row);
    points_body(m, body);
    values_from_row(m->n_dof, m->n_axles, m->veh.n_points, (const double (*)[2])body, row, out);
}

/* A measuring point's channels are finite when its row is: with every |value|
 * at most 1e100 (the row's q, q̇, q̈ and the point's body coordinates), each of
 * the few terms of z, vz, az (vs_model_body_point: products of at most three
 * such numbers and a sine or cosine) is at most 1e300. */
#define FINITE_BOUND 1e100

static int first_bad_channel(const vs_run *r, const double *row)
{
    int bounded = 1;
    for (int j = 0; j < r->row_len; j++)
        bounded &= fabs(row[j]) <= FINITE_BOUND; /* false for inf and NaN */
    for (int p = 0; p < r->n_points; p++)
        bounded &= fabs(r->point_body[p][0]) <= FINITE_BOUND && fabs(r->point_body[p][1]) <= FINITE_BOUND;
    if (bounded)
        return -1;
    double values[VS_CHANNEL_MAX]; /* rare: look at every channel */
    values_from_row(r->n_dof, r->n_axles, r->n_points, (const double (*)[2])r->point_body, row, values);
    for (int c = 0; c < r->n_channels; c++)
        if (!isfinite(values[c]))
            return c;
    return -1;
}

int vs_run_record(vs_run *r, const vs_model *m, size_t slot, double t, const double *y,
                  const vs_eval *e)
{
    if (slot == 0)
        points_body(m, r->point_body);
    double *row = r->rows + slot * (size_t)r->row_len;
    fill_row(m, t, y, e, row);
    int bad = first_bad_channel(r, row);
    if (bad >= 0)
        return bad;
    r->n_out = slot + 1;
    /* what happened on the road, sampled at the output instants */
    for (int i = 0; i < m->n_axles; i++) {
        if (e->axle[i].airborne && slot > 0)
            r->t_airborne[i] += r->options.output_dt;
        if (r->t_past_end[i] < 0 && e->axle[i].off_profile > 0)
            r->t_past_end[i] = t;
    }
    return -1;
}

/* Lay out channel idx (and, for a measuring point, its other two) from the
 * rows; 0, or -1 when out of memory. */
static int lay_out(vs_run *r, int idx)
{
    const size_t len = (size_t)r->row_len, room = r->n_out ? r->n_out : 1;
    int p = 0, which = 0, src = channel_source(r->n_dof, r->n_axles, r->n_points, idx, &p, &which);
    if (src >= 0) {
        double *col = malloc(room * sizeof *col);
        if (!col)
            return -1;
        for (size_t k = 0; k < r->n_out; k++)
            col[k] = r->rows[k * len + (size_t)src];
        r->column[idx] = col;
        return 0;
    }
    int first = FIXED + PER_POINT * p;
    double *z = malloc(room * sizeof *z), *vz = malloc(room * sizeof *vz), *az = malloc(room * sizeof *az);
    if (!z || !vz || !az) {
        free(z);
        free(vz);
        free(az);
        return -1;
    }
    for (size_t k = 0; k < r->n_out; k++) {
        double v[3];
        point_values(r->rows + k * len, r->n_dof, r->point_body[p], v);
        z[k] = v[0];
        vz[k] = v[1];
        az[k] = v[2];
    }
    /* the point's three channels together: one sine and cosine per instant */
    free(r->column[first]);
    free(r->column[first + 1]);
    free(r->column[first + 2]);
    r->column[first] = z;
    r->column[first + 1] = vz;
    r->column[first + 2] = az;
    return 0;
}

const double *vs_run_channel(const vs_run *run, int idx)
{
    /* the cache of a finished (immutable) record, so filled through a const run */
    vs_run *r = (vs_run *)run;
    if (!r->column[idx] && lay_out(r, idx) != 0)
        return NULL;
    return r->column[idx];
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

vs_run *vs_run_new(const vs_vehicle *v, size_t capacity)
{
    vs_run *r = calloc(1, sizeof *r);
    if (!r)
        return NULL;
    r->n_channels = vs_channel_count(v);
    r->n_dof = 2 + v->n_axles;
    r->n_axles = v->n_axles;
    r->n_points = v->n_points;
    r->row_len = row_length(r->n_dof, r->n_axles);
    size_t room = capacity ? capacity : 1;
    r->names = calloc((size_t)r->n_channels, sizeof *r->names);
    r->rows = malloc(room * (size_t)r->row_len * sizeof *r->rows);
    r->column = calloc((size_t)r->n_channels, sizeof *r->column);
    if (!r->names || !r->rows || !r->column) {
        vs_run_free(r);
        return NULL;
    }
    r->capacity = capacity;
    for (int i = 0; i < VS_MAX_AXLES; i++)
        r->t_past_end[i] = -1;
    vs_channel_names(v, r->names);
    return r;
}

void vs_run_free(vs_run *run)
{
    if (!run)
        return;
    free(run->names);
    free(run->rows);
    if (run->column)
        for (int k = 0; k < run->n_channels; k++)
            free(run->column[k]);
    free(run->column);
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

    vs_run *r = vs_run_new(v, s->n_out);
    if (!r)
        return vs_error_set(err, VS_ERR_MEMORY, "out of memory for %zu output instants", s->n_out);
    r->options = *opt; /* before the first vs_run_record: it reads output_dt */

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
 * record the instant (vs_run_record: its row and what happened on the road). */
vs_status vs_sim_output(vs_sim_run *s, size_t k, vs_error *err)
{
    vs_run *r = s->r;
    vs_model *m = &s->m;
    const int n = m->n_dof;
    double t = (double)s->step * s->opt->dt; /* from the step count: no accumulated round-off */
    int bad = vs_model_eval(m, t, s->y, s->y + n, &s->e);
    if (bad)
        return stop_run(r, m, t, s->y, 0, bad, err);
    /* a derived channel (a point's acceleration, a force) can overflow
     * while the state is still finite: nothing non-finite is handed out */
    int bad_channel = vs_run_record(r, m, k, t, s->y, &s->e);
    if (bad_channel >= 0) {
        r->diverged = 1;
        r->t_stopped = t;
        return vs_error_set(err, VS_ERR_DIVERGED, "simulation stopped at t = %.6g s: channel %s "
                            "is no longer finite", t, r->names[bad_channel]);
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
