/* model.h — the equations of motion of the pitch-plane vehicle.
 *
 * docs/theory/model.md explains the model; equation numbers "(2.x)" are
 * the thesis's. vs_model_eval is the simulation's inner loop: given time,
 * displacements q and velocities q̇ it computes every force and the
 * accelerations q̈, allocating nothing and calling nothing but the road
 * spline. DOF: q[0] CG vertical (up +), q[1] pitch θ (nose-down +), q[2+i]
 * wheel centre i vertical (up +), all zero in the prescribed position. */
#ifndef VS_MODEL_H
#define VS_MODEL_H

#include "route.h"
#include "vehicle.h"

/* Tyre models: the point follower; the sector model from its contact map
 * (tyre_map.h, the default sector model); the sector model evaluated exactly
 * at every call (slow; for verification). */
typedef enum vs_tyre_model {
    VS_TYRE_POINT = 0,
    VS_TYRE_SECTOR = 1,
    VS_TYRE_SECTOR_EXACT = 2
} vs_tyre_model;

/* Which form of the wheel equation (2.46): the corrected one of docs/theory/model.md
 * (default), or the thesis's printed form, kept only to compare with
 * published Vehsim2d results. */
typedef enum vs_wheel_equation { VS_WHEEL_CORRECTED = 0, VS_WHEEL_THESIS = 1 } vs_wheel_equation;

typedef struct vs_model {
    vs_vehicle veh;            /* a private copy (equilibrium may adjust preloads) */
    const vs_route *route;     /* NULL: level road at height 0                     */
    double speed;              /* forward speed v (m/s)                             */
    vs_tyre_model tyre;
    vs_wheel_equation wheel_equation;
    int n_axles, n_dof;
    double inv_mass, inv_inertia; /* 1/m1, 1/I */
    /* per-axle geometry, constant during a run (docs/theory/model.md "Kinematics") */
    double wheel_ahead[VS_MAX_AXLES]; /* d_i^w                              */
    double arm_length[VS_MAX_AXLES];  /* t_i (2.15)                         */
    double inv_arm_length[VS_MAX_AXLES]; /* 1/t_i, 1/m_{i+1}: no divisions in */
    double inv_unsprung[VS_MAX_AXLES];   /* the inner loop                     */
    double pivot_x[VS_MAX_AXLES];     /* P_i in the body frame              */
    double pivot_y[VS_MAX_AXLES];
    double arm_sign[VS_MAX_AXLES];    /* -1 trailing (d > 0): cos(β − θ) < 0; +1 leading */
    double unsprung_weight[VS_MAX_AXLES]; /* m_{i+1}·g                         */
    double tyre_count[VS_MAX_AXLES], spring_count[VS_MAX_AXLES]; /* the counts n as */
    double damper_count[VS_MAX_AXLES], bumpstop_count[VS_MAX_AXLES]; /* doubles */
    vs_route_cursor cursor[VS_MAX_AXLES]; /* one per wheel: advancing queries */
    struct vs_tyre_map *tyre_map[VS_MAX_AXLES]; /* VS_TYRE_SECTOR on a route: shared maps */
} vs_model;

/* Everything computed for one axle at one instant (channels read these). */
typedef struct vs_axle_state {
    double sin_beta, cos_beta; /* arm angle β_i (atan2 of these)               */
    double sin_rel, cos_rel;   /* of β_i − θ, the arm's angle to the world      */
    double deflection;   /* equivalent suspension deflection δ_i, extension + */
    double rate;         /* δ̇_i                                               */
    double wheel_x;      /* world x of the wheel centre (m, road coordinate)  */
    double wheel_vx;     /* its horizontal speed                               */
    double road_height, road_slope;
    double tyre_deflection; /* δ_i^w, <= 0                                     */
    double tyre_rate;       /* δ̇_i^w, 0 while airborne                         */
    double spring_force, damper_force, bumpstop_force; /* f^s, f^d, f^b (axle totals) */
    double suspension_force; /* f^e = f^s + f^d + f^b                           */
    double wheel_force;      /* f^w <= 0 (the road pushes the wheel up)        */
    double arm_force;        /* f^a (2.39)                                     */
    double phi, area;        /* tyre resultant direction φ and area factor A  */
    double sin_phi, cos_phi; /* of φ, set with it by the tyre model           */
    double tyre_depth;       /* deepest penetration (area_factor channel)     */
    int airborne;            /* the tyre lost contact                          */
    int off_profile;         /* -1 before the road's start, +1 past its end, 0 on it */
} vs_axle_state;

typedef struct vs_eval {
    double qdd[VS_MAX_DOF];
    vs_axle_state axle[VS_MAX_AXLES];
} vs_eval;

/* Set up a model of vehicle v (validated first) on route (may be NULL for a
 * level road) at speed (m/s). */
vs_status vs_model_init(vs_model *m, const vs_vehicle *v, const vs_route *route, double speed,
                        vs_tyre_model tyre, vs_error *err);

/* Forces and accelerations at time t. Returns 0, or the 1-based axle whose
 * wheel is out of the arm's reach (|rhs| > t_i: the state is not physical). */
int vs_model_eval(vs_model *m, double t, const double *q, const double *qd, vs_eval *out);

/* Vertical displacement, velocity and acceleration of a body point at body
 * coordinates (xb ahead of the CG, yb above it), from rigid-body kinematics
 * (exact, including the θ̇² term). */
void vs_model_body_point(const double *q, const double *qd, const double *qdd, double xb,
                         double yb, double *z, double *vz, double *az);

/* Body coordinates of measuring point k of the vehicle. */
void vs_model_point_body(const vs_model *m, int k, double *xb, double *yb);

/* One classical fourth-order Runge-Kutta step (§2.1.1.5) of the state
 * y = (q, q̇) (2·n_dof values) from t to t + dt, in place. Returns what
 * vs_model_eval returned at the first stage that failed (0 on success). */
int vs_model_rk4_step(vs_model *m, double t, double dt, double *y);

/* vs_model_rk4_step with its first stage taken from `first`, what
 * vs_model_eval returned (0) at exactly this t and y (an output instant's
 * evaluation, reused); first == NULL evaluates it. */
int vs_model_rk4_step_from(vs_model *m, double t, double dt, double *y, const vs_eval *first);

#endif
