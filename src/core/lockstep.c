/* lockstep.c — a group of jobs integrated together (see lockstep.h). Each
 * lane is a vs_sim_run driven through run.c's phases in the order
 * vs_simulate calls them; only the RK4 steps between output instants are
 * taken across the lanes at once (vs_lanes_rk4_step). A lane whose run
 * fails or stops is finished with its own error and left out from then on;
 * its lane keeps computing on its last good state, unseen. */
#include "lockstep.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static int same_options(const vs_sim_options *a, const vs_sim_options *b)
{
    return a->speed == b->speed && a->dt == b->dt && a->output_dt == b->output_dt &&
           a->t_end == b->t_end && a->tyre == b->tyre && a->equilibrium == b->equilibrium &&
           a->wheel_equation == b->wheel_equation && a->max_memory_mb == b->max_memory_mb;
}

int vs_lockstep_compatible(const vs_sim_job *a, const vs_sim_job *b)
{
    return a->route == b->route && a->options.tyre == VS_TYRE_POINT &&
           same_options(&a->options, &b->options) && a->vehicle && b->vehicle &&
           a->vehicle->n_axles == b->vehicle->n_axles;
}

typedef struct {
    vs_sim_run run[VS_LANES]; /* lane l's run                              */
    vs_sim_result *res[VS_LANES];
    int alive[VS_LANES];      /* still running (pad lanes never are)     */
    vs_lanes lanes;
    VS_LANE_ALIGN double y[2 * VS_MAX_DOF][VS_LANES], last[2 * VS_MAX_DOF][VS_LANES];
    double k1[VS_MAX_DOF][VS_LANES];
    int bad[VS_LANES];
    int n;                    /* lanes with a run                        */
} group;

static void lane_finish(group *g, int l, vs_status status)
{
    g->res[l]->status = vs_sim_finish(&g->run[l], status, &g->res[l]->run);
    g->alive[l] = 0;
}

static int any_alive(const group *g)
{
    for (int l = 0; l < g->n; l++)
        if (g->alive[l])
            return 1;
    return 0;
}

/* The lanes' states from the runs (pad lanes repeat lane 0), and each run's
 * q̈ at its output instant as the first stage. */
static void load_states(group *g)
{
    const int n2 = 2 * g->run[0].m.n_dof, n = n2 / 2;
    for (int l = 0; l < VS_LANES; l++) {
        int from = l < g->n && g->alive[l] ? l : 0;
        if (l < g->n && !g->alive[l])
            continue; /* a finished lane keeps its last good state */
        for (int j = 0; j < n2; j++)
            g->y[j][l] = g->run[from].y[j];
        for (int j = 0; j < n; j++)
            g->k1[j][l] = g->run[from].e.qdd[j];
    }
}

/* After a lock-step step: the lanes whose step failed or whose state is not
 * finite go through vs_sim_step_done with exactly the scalar step's state
 * (its last good state when a stage failed: the scalar step returns before
 * changing y); the others count the step. */
static void check_step(group *g)
{
    const int n2 = 2 * g->run[0].m.n_dof;
    double finite[VS_LANES]; /* doubles and selects: one vector loop */
    for (int l = 0; l < VS_LANES; l++)
        finite[l] = 1.0;
    for (int j = 0; j < n2; j++)
        for (int l = 0; l < VS_LANES; l++)
            finite[l] = fabs(g->y[j][l]) <= DBL_MAX ? finite[l] : 0.0;
    for (int l = 0; l < g->n; l++) {
        if (!g->alive[l])
            continue;
        vs_sim_run *s = &g->run[l];
        if (!g->bad[l] && finite[l] != 0.0) {
            s->step++;
            continue;
        }
        double last_good[2 * VS_MAX_DOF];
        for (int j = 0; j < n2; j++) {
            last_good[j] = g->last[j][l];
            s->y[j] = g->bad[l] ? g->last[j][l] : g->y[j][l];
            g->y[j][l] = g->last[j][l]; /* the lane computes on, unseen, from here */
        }
        vs_status st = vs_sim_step_done(s, last_good, g->bad[l], &g->res[l]->err);
        lane_finish(g, l, st);
    }
}

/* The integration loop of vs_simulate, for all lanes at once. */
static void integrate(group *g)
{
    const size_t n_out = g->run[0].n_out;
    const int per_output = g->run[0].per_output, n2 = 2 * g->run[0].m.n_dof;
    const double dt = g->run[0].opt->dt;
    for (size_t k = 0; k < n_out && any_alive(g); k++) {
        for (int l = 0; l < g->n; l++)
            if (g->alive[l]) {
                vs_status st = vs_sim_output(&g->run[l], k, &g->res[l]->err);
                if (st != VS_OK)
                    lane_finish(g, l, st);
            }
        if (k + 1 >= n_out || !any_alive(g))
            break;
        load_states(g);
        for (int sub = 0; sub < per_output; sub++) {
            for (int l = 0; l < g->n; l++)
                if (g->alive[l]) {
                    vs_status st = vs_sim_interrupt_check(&g->run[l], &g->res[l]->err);
                    if (st != VS_OK)
                        lane_finish(g, l, st);
                }
            if (!any_alive(g))
                return;
            size_t step = 0;
            for (int l = 0; l < g->n; l++)
                if (g->alive[l])
                    step = g->run[l].step; /* the same in every running lane */
            memcpy(g->last, g->y, (size_t)n2 * sizeof g->y[0]);
            vs_lanes_rk4_step(&g->lanes, (double)step * dt, dt, g->y,
                              sub == 0 ? (const double (*)[VS_LANES])g->k1 : NULL, g->bad);
            check_step(g);
        }
        for (int l = 0; l < g->n; l++)
            if (g->alive[l])
                for (int j = 0; j < n2; j++)
                    g->run[l].y[j] = g->y[j][l];
    }
    for (int l = 0; l < g->n; l++)
        if (g->alive[l])
            lane_finish(g, l, VS_OK);
}

void vs_lockstep_run(const vs_sim_job *jobs, const int *idx, int n, vs_sim_result *results)
{
    group *g = aligned_alloc(_Alignof(group), sizeof(group)); /* as its lane arrays */
    if (!g) { /* no room for the lanes: one at a time */
        for (int m = 0; m < n; m++) {
            vs_sim_result *r = &results[idx[m]];
            const vs_sim_job *j = &jobs[idx[m]];
            r->status = vs_simulate(j->vehicle, j->route, &j->options, &r->run, &r->err);
        }
        return;
    }
    g->n = 0;
    for (int m = 0; m < n; m++) {
        const vs_sim_job *j = &jobs[idx[m]];
        vs_sim_result *r = &results[idx[m]];
        r->run = NULL;
        vs_status st = vs_sim_start(&g->run[g->n], j->vehicle, j->route, &j->options, &r->err);
        if (st != VS_OK) {
            r->status = st;
            continue;
        }
        g->res[g->n] = r;
        g->alive[g->n] = 1;
        g->n++;
    }
    if (g->n > 0) {
        const vs_model *models[VS_LANES];
        for (int l = 0; l < g->n; l++)
            models[l] = &g->run[l].m;
        vs_lanes_init(&g->lanes, models, g->n);
        integrate(g);
    }
    free(g);
}
