/* model_lanes.h — up to eight models integrated in lock step (issue 18).
 *
 * The n + 1 simulations of a finite-difference gradient, a sweep row or a
 * multi-start batch share the route, speed, step and options and differ only
 * in the vehicle's parameters. vs_lanes holds those parameters in
 * structure-of-arrays form (one array of VS_LANES values per parameter) so
 * that the model's derivative is computed across the design points with SIMD:
 * the lane loops of model_lanes.c vectorise (AVX-512, AVX2 or SSE2, chosen at
 * run time), and each lane does exactly the arithmetic of vs_model_eval
 * (model_kernel.h), so a lane's state is bit-identical to the scalar run's.
 * Point-follower tyre only (the sector tyre's contact search stays scalar).
 * batch.c drives it (vs_simulate_many groups compatible jobs into lanes). */
#ifndef VS_MODEL_LANES_H
#define VS_MODEL_LANES_H

#include "model.h"

#define VS_LANES 8

/* Each lane array on its own 64-byte line (one AVX-512 vector, two AVX2):
 * vector loads never straddle two cache lines. Every array is a multiple
 * of 64 bytes, so aligning the first of a struct aligns them all. */
#define VS_LANE_ALIGN _Alignas(64)

/* A characteristic per lane: the inner abscissas x2..x5 (x[1..4]), the six
 * slopes and the break-point forces (charac.h); and the piece last used in
 * each lane, F0 + c·(x − X0), while its argument stays in [lo, hi). */
typedef struct vs_lane_charac {
    VS_LANE_ALIGN double x[4][VS_LANES];
    double c[6][VS_LANES];
    double f2[VS_LANES], f3[VS_LANES], f4[VS_LANES], f5[VS_LANES];
    struct vs_lane_piece {
        VS_LANE_ALIGN double lo[VS_LANES], hi[VS_LANES], slope[VS_LANES], x0[VS_LANES],
            f0[VS_LANES];
    } piece;
} vs_lane_charac;

typedef struct vs_lane_axle {
    VS_LANE_ALIGN double radius[VS_LANES], initial[VS_LANES]; /* tyre r and δ^t      */
    double inv_t[VS_LANES], t_arm[VS_LANES];      /* 1/t_i, t_i              */
    double px[VS_LANES], py[VS_LANES];            /* pivot, body frame       */
    double sign[VS_LANES], arm_e[VS_LANES];       /* vs_model's arm_sign, e  */
    double mwg[VS_LANES], inv_mw[VS_LANES];       /* m·g, 1/m                */
    double tyre_count[VS_LANES];
    double sp_ratio[VS_LANES], sp_initial[VS_LANES], sp_count[VS_LANES];
    double bs_ratio[VS_LANES], bs_initial[VS_LANES], bs_count[VS_LANES];
    double dm_ratio[VS_LANES], dm_count[VS_LANES];
    vs_lane_charac stiffness, damping, spring, bumpstop, damper;
} vs_lane_axle;

typedef struct vs_lanes {
    int n_lanes;  /* lanes holding a model; the others repeat lane 0 */
    int width;    /* 4 or 8: the lane loops' length                   */
    int n_axles, n_dof, thesis;
    int isa;      /* the instruction set's copy of the step, chosen at init */
    const vs_route *route;
    double speed;
    VS_LANE_ALIGN double cg_h[VS_LANES], cg_x[VS_LANES], inv_mass[VS_LANES], inv_inertia[VS_LANES];
    vs_lane_axle axle[VS_MAX_AXLES];
    vs_route_cursor cursor[VS_MAX_AXLES][VS_LANES];
    /* each wheel's road piece (vs_route_piece) while x stays in [lo, hi):
     * coefficients, origin, and level (1: off the profile, t = 0) */
    struct vs_lane_road {
        VS_LANE_ALIGN double lo[VS_LANES], hi[VS_LANES], c[4][VS_LANES], origin[VS_LANES],
            level[VS_LANES];
    } road[VS_MAX_AXLES];
} vs_lanes;

/* Can models a and b share lanes? Same route, speed, tyre (the point
 * follower), wheel equation and number of axles. */
int vs_lanes_compatible(const vs_model *a, const vs_model *b);

/* Load models[0..n-1] (1 <= n <= VS_LANES, compatible, as set up and brought
 * to equilibrium) into lanes 0..n-1. */
void vs_lanes_init(vs_lanes *L, const vs_model *const *models, int n);

/* Lane l's parameters from model m (a lane of a running batch can be refilled). */
void vs_lanes_set(vs_lanes *L, int l, const vs_model *m);

/* One RK4 step of every lane from t to t + dt: y[j][l] is component j of
 * lane l's state (q, q̇), updated in place. k1, when not NULL, holds each
 * lane's q̈ at (t, y) (k1[j][l], from vs_model_eval at an output instant),
 * used as the first stage as vs_model_rk4_step_from does. bad[l]: what
 * vs_model_rk4_step_from would return for lane l (0, or the 1-based axle
 * out of its arm's reach at the first stage that failed); a lane that fails
 * still completes the step with clamped values (its result is to be
 * discarded, as the scalar step discards it), the others are undisturbed.
 * Returns the number of lanes (of the width) whose step failed or whose new
 * state has a component that is not finite: when 0, no lane needs a look. */
int vs_lanes_rk4_step(vs_lanes *L, double t, double dt, double (*y)[VS_LANES],
                      const double (*k1)[VS_LANES], int *bad);

/* vs_charac_eval of ch at x[0..n-1], in that order, through the lanes' path:
 * one lane's cached piece, found again when x leaves it (for tests: the
 * results must equal vs_charac_eval's bit for bit). */
void vs_lanes_charac_walk(const vs_charac *ch, int n, const double *x, double *f);

/* The instruction set the lane loops run with here ("avx512": AVX-512 F, VL
 * and DQ; "avx2"; or "default": SSE2 on x86-64, the compiler's baseline
 * elsewhere), for reports. */
const char *vs_lanes_isa(void);

/* Run the lanes with instruction set `name` at most (tests compare every one
 * the processor has). Returns 0, changing nothing, when the processor lacks
 * it. Not thread-safe: call it while no batch runs. */
int vs_lanes_use_isa(const char *name);

#endif
