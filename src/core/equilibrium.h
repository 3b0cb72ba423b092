/* equilibrium.h — the static equilibrium a run starts from (docs/theory/model.md
 * "Equilibrium", thesis §2.1.2 and §3.11).
 *
 * The static equations (v = 0, q̇ = 0, q̈ = 0) are solved by a damped Newton
 * method with a finite-difference Jacobian; when Newton fails, the vehicle
 * is left to settle at v = 0 (RK4) and Newton polishes the result. The
 * options may first adjust the springs' initial deflections of the model's
 * own vehicle copy (never the caller's vehicle). */
#ifndef VS_EQUILIBRIUM_H
#define VS_EQUILIBRIUM_H

#include "model.h"

typedef enum vs_equilibrium_option {
    VS_EQ_EQUAL_SPRINGS_RESET = 0, /* equal spring forces, equilibrium, reset bump stops (default) */
    VS_EQ_EQUAL_SPRINGS,           /* equal spring forces, equilibrium                          */
    VS_EQ_RESET,                   /* equilibrium, reset bump stops                              */
    VS_EQ_EQUILIBRIUM,             /* equilibrium only                                           */
    VS_EQ_NONE                     /* start from the prescribed position                         */
} vs_equilibrium_option;

/* Parse "equal_springs_reset_bumpstops", "equal_springs", "reset_bumpstops",
 * "equilibrium", "none". */
vs_status vs_equilibrium_option_parse(const char *name, vs_equilibrium_option *opt,
                                      vs_error *err);
const char *vs_equilibrium_option_name(vs_equilibrium_option opt);

typedef enum vs_equilibrium_method {
    VS_EQ_METHOD_NONE = 0,  /* option "none"                        */
    VS_EQ_METHOD_NEWTON,    /* damped Newton converged              */
    VS_EQ_METHOD_SETTLING   /* Newton failed; settled at v = 0 first */
} vs_equilibrium_method;

typedef struct vs_equilibrium_result {
    vs_equilibrium_option option;
    vs_equilibrium_method method;
    double q[VS_MAX_DOF];      /* equilibrium displacements                   */
    double residual;           /* max |q̈| at the solution                     */
    int iterations;            /* Newton iterations (Jacobians) for q           */
    int reset_passes;          /* Newton iterations of the bump-stop reset      */
    double settling_time;      /* simulated settling (s), 0 if not needed     */
    double spring_initial[VS_MAX_AXLES]; /* the springs' initial deflections used */
    vs_eval eval;              /* every force at equilibrium                  */
} vs_equilibrium_result;

/* Thesis's convergence test (docs/theory/model.md): Σ|q̈ vertical| < 0.005 + 0.005·n_axles
 * and |q̈2| < 0.005. We iterate to VS_EQ_TOLERANCE (max |q̈|), far tighter. */
#define VS_EQ_TOLERANCE 1e-9

/* Find the equilibrium of model m (its speed is taken as 0 meanwhile) and
 * leave the adjusted preloads in m->veh. Fails with VS_ERR_NOCONVERGE and a
 * message giving the residual when neither Newton nor settling converges. */
vs_status vs_equilibrium(vs_model *m, vs_equilibrium_option opt, vs_equilibrium_result *res,
                         vs_error *err);

#endif
