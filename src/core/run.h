/* run.h — a simulation run: equilibrium, fixed-step RK4, channels.
 *
 * vs_simulate copies the vehicle into a model, finds its equilibrium (or
 * starts where asked), integrates with classical RK4 at step dt and records
 * each output instant t = k·output_dt (vs_run_record): one row of t, q, q̇, q̈
 * and each axle's ten values that need the road (tyre deflection and rate,
 * wheel force, suspension deflection and rate, spring, damper and bump-stop
 * force, φ, area factor). Every channel of docs/reference.md ("Runs") is a
 * column of these rows, or a measuring point's z, vz, az (from q, q̇, q̈).
 * A channel is laid out channel by channel (a contiguous array, what
 * statistics, ride-comfort filters and CSV writers want) when it is first
 * asked for (vs_run_channel), and kept: a study that reads four channels
 * pays for four, and the numbers are bit for bit those of an eager record
 * (tests/lua/test_lazy_channels.lua). */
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
    int row_len;                        /* doubles per instant in rows            */
    double *rows;                       /* capacity × row_len, instant-major (above) */
    /* the channels laid out so far: column[k] holds channel k's n_out
     * samples, or is NULL until vs_run_channel first asks for it */
    double **column;
    double point_body[VS_MAX_POINTS][2]; /* measuring points' body (x, y), from the model */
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

/* A run of vehicle v with room for `capacity` output instants (nothing
 * recorded yet), or NULL when out of memory. vs_simulate's allocation, for
 * integrators that record runs themselves (batch.c). */
vs_run *vs_run_new(const vs_vehicle *v, size_t capacity);

/* Record output instant `slot` (< capacity, slots in order from 0) of run r:
 * time t, state y = (q, q̇) of model m and its evaluation e there. Keeps the
 * instant's row and what happened on the road (t_airborne, t_past_end), and
 * sets r->n_out = slot + 1. Returns -1, or the index of the first channel
 * that is not finite at this instant (then nothing is kept: r->n_out stays
 * slot; a derived channel can overflow while the state is still finite).
 * The one recording entry point: vs_simulate and lock-step batches call it. */
int vs_run_record(vs_run *r, const vs_model *m, size_t slot, double t, const double *y,
                  const vs_eval *e);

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

/* The n_out samples of channel idx (0 <= idx < n_channels), laid out from
 * the rows on the first call and kept (the run's cache: not to be called on
 * one run from two threads at once; distinct runs are independent). NULL
 * only when the memory for a first layout runs out. */
const double *vs_run_channel(const vs_run *run, int idx);

#endif
