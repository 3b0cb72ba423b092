/* run.h — a simulation run: equilibrium, fixed-step RK4, channels.
 *
 * vs_simulate copies the vehicle into a model, finds its equilibrium (or
 * starts where asked), integrates with classical RK4 at step dt and records
 * every channel of docs/reference.md ("Runs") at each output instant t = k·output_dt.
 * Channels are stored channel by channel (contiguous arrays), which is what
 * statistics, ride-comfort filters and CSV writers want. */
#ifndef VS_RUN_H
#define VS_RUN_H

#include <stddef.h>

#include "equilibrium.h"
#include "model.h"

typedef struct vs_sim_options {
    double speed;      /* m/s (the Lua layer takes km/h)                          */
    double dt;         /* RK4 step (s), default 0.001                             */
    double output_dt;  /* output interval (s), a multiple of dt, default 0.01     */
    double t_end;      /* end time (s), default 25                                */
    vs_tyre_model tyre;
    vs_equilibrium_option equilibrium;
    vs_wheel_equation wheel_equation;
    double q0[VS_MAX_DOF];  /* perturbation added to the equilibrium displacements */
    double qd0[VS_MAX_DOF]; /* initial velocities                                  */
    double max_memory_mb;   /* cap on the run's channels (MB); 0: the default below */
} vs_sim_options;

/* A run's channels may take this much memory unless max_memory_mb says more:
 * 25 s of the demo 4x4 at 0.01 s take 0.1 MB, a 1e5 s drive 100 MB. */
#define VS_RUN_MEMORY_MB_DEFAULT 1024.0

void vs_sim_options_default(vs_sim_options *o);

#define VS_CHANNEL_NAME_MAX (VS_NAME_MAX + 24) /* a point name + ".az" etc. */
/* The most channels a run has: time, cg, pitch, 3 per point, 11 per axle. */
#define VS_CHANNEL_MAX (7 + 3 * VS_MAX_POINTS + 11 * VS_MAX_AXLES)

/* The channels of a vehicle (the one list of them, also used by linear.c):
 * how many, their names in order, and their values at time t in state
 * y = (q, q̇) with the model's evaluation e there (out: vs_channel_count). */
int vs_channel_count(const vs_vehicle *v);
void vs_channel_names(const vs_vehicle *v, char (*names)[VS_CHANNEL_NAME_MAX]);
void vs_channel_values(const vs_model *m, double t, const double *y, const vs_eval *e,
                       double *out);

typedef struct vs_run {
    int n_dof, n_axles, n_points;
    int n_channels;
    char (*names)[VS_CHANNEL_NAME_MAX]; /* n_channels names                       */
    size_t n_out;                       /* output instants recorded               */
    size_t capacity;                    /* instants allocated                     */
    double *data;                       /* n_channels × capacity, channel-major   */
    vs_sim_options options;
    vs_equilibrium_result equilibrium;
    vs_vehicle vehicle;                 /* as simulated (preloads after equilibrium) */
    size_t steps;                       /* RK4 steps taken                         */
    /* what happened on the road */
    double t_past_end[VS_MAX_AXLES];    /* first output time wheel i was past the road's end, or -1 */
    double t_airborne[VS_MAX_AXLES];    /* time wheel i was off the ground (s), sampled at output instants */
    int diverged;                       /* the run stopped early (see the error)           */
    double t_stopped;                   /* time of the last good state                     */
} vs_run;

/* Run a simulation. On VS_ERR_DIVERGED *out still holds the run up to the
 * last finite state (the caller frees it); other errors leave *out NULL.
 * VS_ERR_INTERRUPTED: vs_interrupt_pending() was seen (before the start or
 * within 1024 RK4 steps of the request). */
vs_status vs_simulate(const vs_vehicle *v, const vs_route *route, const vs_sim_options *opt,
                      vs_run **out, vs_error *err);

void vs_run_free(vs_run *run);

/* vs_simulate in its phases, for drivers that advance several runs together
 * (the lock-step lanes of batch.c): start; then for each output instant k
 * output, and (but after the last) per_output times interrupt_check, a step
 * of y from step·dt (the first from e) and step_done; finish. Any phase that
 * fails has stopped the run: go to finish with its status. */
typedef struct vs_sim_run {
    vs_model m;
    vs_run *r;
    const vs_sim_options *opt;
    size_t n_out, step;
    int per_output;
    double y[2 * VS_MAX_DOF]; /* the state (q, q̇) at step·dt */
    vs_eval e;                /* the evaluation at the last output instant */
} vs_sim_run;
vs_status vs_sim_start(vs_sim_run *s, const vs_vehicle *v, const vs_route *route,
                       const vs_sim_options *opt, vs_error *err);
vs_status vs_sim_output(vs_sim_run *s, size_t k, vs_error *err);
vs_status vs_sim_interrupt_check(const vs_sim_run *s, vs_error *err);
vs_status vs_sim_step_done(vs_sim_run *s, const double *last_good, int bad, vs_error *err);
vs_status vs_sim_finish(vs_sim_run *s, vs_status status, vs_run **out);

/* Index of a channel by name, or -1. */
int vs_run_channel_index(const vs_run *run, const char *name);

/* The n_out samples of channel idx. */
static inline const double *vs_run_channel(const vs_run *run, int idx)
{
    return run->data + (size_t)idx * run->capacity;
}

#endif
