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
    VS_LANE_ALIGN double y[2 * VS_MAX_DOF][VS_LANES], last[2 * VS_MAX_DOF][VS_LANES];
    double k1[VS_MAX_DOF][VS_LANES];
    vs_lanes lanes;
    vs_sim_run run[VS_LANES]; /* lane l's run                              */
    vs_sim_result *res[VS_LANES];
    int alive[VS_LANES];      /* still running (pad lanes never are)     */
    int bad[VS_LANES];
    int n;                    /* lanes with a run                        */
    int n_alive;
    /* the steps taken by every running lane (their runs' step is brought
     * up to it where run.c reads it: output instants, checks, the end) */
    size_t step;
} group;

static void lane_finish(group *g, int l, vs_status status)
{
    g->run[l].step = g->step;
    g->res[l]->status = vs_sim_finish(&g->run[l], status, &g->res[l]->run);
    g->alive[l] = 0;
    g->n_alive--;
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

/* Output instant k of every running lane: its state and road cursors (the
 * lanes' own, so that the evaluation there finds its road interval at
 * once; the interval found does not depend on the cursor) to its run, then
 * run.c's output phase. */
static void output(group *g, size_t k)
{
    const int n2 = 2 * g->run[0].m.n_dof;
    for (int l = 0; l < g->n; l++) {
        if (!g->alive[l])
            continue;
        vs_sim_run *s = &g->run[l];
        s->step = g->step;
        for (int j = 0; j < n2; j++)
            s->y[j] = g->y[j][l];
        for (int i = 0; i < s->m.n_axles; i++)
            s->m.cursor[i] = g->lanes.cursor[i][l];
        vs_status st = vs_sim_output(s, k, &g->res[l]->err);
        if (st != VS_OK)
            lane_finish(g, l, st);
    }
}

/* After a lock-step step (trouble: what vs_lanes_rk4_step returned): the
 * lanes whose step failed or whose state is not finite go through
 * vs_sim_step_done with exactly the scalar step's state (its last good
 * state when a stage failed: the scalar step returns before changing y);
 * the others count the step. Nothing per lane while all is well. */
static void check_step(group *g, int trouble)
{
    const int n2 = 2 * g->run[0].m.n_dof;
    for (int l = 0; trouble && l < g->n; l++) {
        if (!g->alive[l])
            continue;
        int finite = !g->bad[l];
        for (int j = 0; j < n2; j++)
            finite = finite && fabs(g->y[j][l]) <= DBL_MAX;
        if (finite)
            continue;
        vs_sim_run *s = &g->run[l];
        double last_good[2 * VS_MAX_DOF];
        for (int j = 0; j < n2; j++) {
            last_good[j] = g->last[j][l];
            s->y[j] = g->bad[l] ? g->last[j][l] : g->y[j][l];
            g->y[j][l] = g->last[j][l]; /* the lane computes on, unseen, from here */
        }
        s->step = g->step;
        lane_finish(g, l, vs_sim_step_done(s, last_good, g->bad[l], &g->res[l]->err));
    }
    g->step++;
}

/* Before the step from g->step: run.c's stop-request check, whose test
 * (every 1024 steps) is made here once for all lanes. */
static void interrupt_check(group *g)
{
    if ((g->step & 1023) != 0)
        return;
    for (int l = 0; l < g->n; l++)
        if (g->alive[l]) {
            g->run[l].step = g->step;
            vs_status st = vs_sim_interrupt_check(&g->run[l], &g->res[l]->err);
            if (st != VS_OK)
                lane_finish(g, l, st);
        }
}

/* The integration loop of vs_simulate, for all lanes at once. */
static void integrate(group *g)
{
    const size_t n_out = g->run[0].n_out;
    const int per_output = g->run[0].per_output, n2 = 2 * g->run[0].m.n_dof;
    const double dt = g->run[0].opt->dt;
    for (int l = 0; l < g->n; l++)
        for (int j = 0; j < n2; j++)
            g->y[j][l] = g->run[l].y[j];
    for (size_t k = 0; k < n_out && g->n_alive > 0; k++) {
        output(g, k);
        if (k + 1 >= n_out || g->n_alive == 0)
            break;
        load_states(g);
        for (int sub = 0; sub < per_output; sub++) {
            interrupt_check(g);
            if (g->n_alive == 0)
                return;
            memcpy(g->last, g->y, (size_t)n2 * sizeof g->y[0]);
            int trouble = vs_lanes_rk4_step(&g->lanes, (double)g->step * dt, dt, g->y,
                                            sub == 0 ? (const double (*)[VS_LANES])g->k1 : NULL,
                                            g->bad);
            check_step(g, trouble);
        }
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
    g->step = 0;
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
    g->n_alive = g->n;
    if (g->n > 0) {
        const vs_model *models[VS_LANES];
        for (int l = 0; l < g->n; l++)
            models[l] = &g->run[l].m;
        vs_lanes_init(&g->lanes, models, g->n);
        integrate(g);
    }
    free(g);
}
