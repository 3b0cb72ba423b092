/* optim.h — the problem and result every vehsim optimiser shares.
 *
 * Problem form (docs/theory/optimisers.md, thesis 2.51–2.54):
 *     minimise f(x), x in R^n, subject to g_j(x) <= 0 (j < m), h_j(x) = 0 (j < r)
 *     and lower_k <= x_k <= upper_k.
 * The optimisers know nothing of vehicles: the caller gives C callbacks. One
 * evaluation ("a simulation") yields f, all g and all h at one point; the
 * optional BATCH callback evaluates several independent points at once, which
 * is how the vehicle layer runs the n + 1 simulations of a forward-difference
 * gradient in parallel. Bounds are inequality constraints with exact
 * gradients (never differenced, never evaluated by the callback).
 *
 *   vs_optim_problem p;  vs_optim_problem_init(&p, n, m, r);
 *   p.eval = my_eval;  p.user = &my_data;  p.lower = lo;  p.upper = hi;
 *   vs_optim_options o;  vs_optim_options_default(&o);
 *   vs_optim_result res;
 *   if (vs_optim_minimize("lfopc", &p, x0, &o, &res, &err) != VS_OK) ... err.message
 *   ... res.x, res.f, res.evaluations, res.history ...;  vs_optim_result_free(&res);
 *
 * Every method (LFOPC, the NLopt peers, later Dynamic-Q) takes this problem
 * and fills this result, so they can be compared evaluation for evaluation.
 * Layers, each calling only the ones below it: optim.c (the method table,
 * vs_optim_check, vs_optim_minimize) on the methods (optim_lfopc.c,
 * optim_dynq.c, optim_nlopt.c) on the evaluation layer (optim_eval.c, with
 * the private header optim_eval.h, not installed). */
#ifndef VS_OPTIM_H
#define VS_OPTIM_H

#include "error.h"

/* Evaluate f, g[0..m-1] (<= 0 feasible) and h[0..r-1] (= 0) at x[0..n-1].
 * Return VS_OK, or a failure with err filled ("simulation diverged at ...");
 * a failure ends the optimisation with that error. */
typedef vs_status (*vs_optim_eval_fn)(void *user, const double *x, double *f, double *g,
                                      double *h, vs_error *err);

/* Evaluate `count` independent points: point i is x[i*n .. i*n+n-1], its
 * results go to f[i], g[i*m ..], h[i*r ..]. Optional (NULL: eval is called
 * once per point); a worker pool may run the points concurrently. */
typedef vs_status (*vs_optim_batch_fn)(void *user, int count, const double *x, double *f,
                                       double *g, double *h, vs_error *err);

/* Optional analytic gradients at x: df[n], dg[m*n] and dh[r*n] row-major
 * (dg[j*n + k] = d g_j / d x_k). Called right after eval at the same x. */
typedef vs_status (*vs_optim_grad_fn)(void *user, const double *x, double *df, double *dg,
                                      double *dh, vs_error *err);

/* Evaluate g[0..m-1] and h[0..r-1] alone at x (no f). Optional, with a
 * gradient callback that gives df only: the evaluation layer then
 * differences the constraints through this (forward steps of fd_step, or
 * the relative sqrt(eps)·max(1, |x_k|) when fd_step <= 0), n calls per
 * gradient, never f. */
typedef vs_status (*vs_optim_constraints_fn)(void *user, const double *x, double *g, double *h,
                                             vs_error *err);

/* What the progress callback sees once per optimiser step (an LFOP step,
 * an NLopt gradient evaluation, a Dynamic-Q iteration). */
typedef struct vs_optim_progress_info {
    const char *method;   /* "lfopc", "nlopt.slsqp", ...                           */
    int phase;            /* LFOPC: 0, 1, 2; other methods 0                       */
    int step;             /* counts on through the phases, as in lfopc.out         */
    int n;
    const double *x;      /* the point of this step                                */
    double f;             /* objective f(x)                                        */
    double F;             /* the function the method minimises (LFOPC: P(x, mu))   */
    double grad_norm;     /* ||grad F(x)||                                         */
    double dt;            /* LFOP time step (0 elsewhere)                          */
    double max_violation; /* largest max(g_j, 0), |h_j|, bound excess at x         */
    long evaluations;     /* points evaluated so far (simulations)                 */
    /* The answer so far (vs_optim_progress_best): the best feasible point
     * evaluated, or while there is none the least infeasible one
     * (best_feasible = 0); best_x is NULL before the first evaluation. */
    int best_feasible;
    double best_f, best_violation;
    const double *best_x;
} vs_optim_progress_info;

/* Non-zero return asks the optimiser to stop cleanly: it returns VS_OK with
 * the best point so far and reason "stopped by the progress callback". */
typedef int (*vs_optim_progress_fn)(void *user, const vs_optim_progress_info *info);

typedef struct vs_optim_problem {
    int n, m, r;                 /* variables, inequalities g, equalities h         */
    const double *lower, *upper; /* n entries each, or NULL; +-INFINITY = none      */
    vs_optim_eval_fn eval;       /* required                                        */
    vs_optim_batch_fn batch;     /* optional: several points at once                */
    vs_optim_grad_fn gradient;   /* optional: analytic gradients (else differences) */
    vs_optim_constraints_fn constraints; /* optional, with gradient: it gives df only,
                                            dg and dh are differenced through this */
    void *user;                  /* passed to eval, batch, gradient                 */
    /* Forward-difference step Delta X (absolute; the thesis's default 0.05 for
     * normalised design variables, deliberately large against simulation
     * noise). <= 0 selects a relative step sqrt(eps) * max(1, |x_k|), right
     * for smooth analytic functions. */
    double fd_step;
    /* No variable is ever evaluated below `floor` (-INFINITY: no floor): the
     * vehicle layer passes 2 * Delta X so that a baseline quantity never
     * changes sign (thesis §6.3). Trajectories are held at the floor, and
     * in the same way inside [lower, upper]. */
    double floor;
    vs_optim_progress_fn progress; /* optional, once per step                       */
    void *progress_user;
} vs_optim_problem;

/* Zero everything, set n, m, r, fd_step = 0.05 (the thesis's Delta X) and
 * floor = -INFINITY. */
void vs_optim_problem_init(vs_optim_problem *p, int n, int m, int r);

/* Method parameters. Defaults (vs_optim_options_default) are the thesis's
 * Fig. 4.6; methods ignore what does not apply to them. */
typedef struct vs_optim_options {
    double delta;      /* LFOP maximum step (thesis default 1; ||ranges||/10)     */
    double xmu;        /* penalty parameter of phase 0 (100)                      */
    double xmumax;     /* penalty parameter of phases 1 and 2 (1e4)               */
    double eps_x;      /* step-size tolerance (1e-3); NLopt: xtol_abs = eps_x/1000 */
    double eps_g;      /* gradient-norm tolerance (1e-5)                          */
    int max_steps;     /* steps per LFOPC phase (1000); NLopt: iterations         */
    long max_evaluations; /* all points evaluated (0: no limit)                   */
    double feasibility;   /* a point is FEASIBLE when every g_j <= feasibility
                             and every |h_j| <= feasibility (default 1e-4);
                             the answer is the best feasible point. The
                             methods aim VS_OPTIM_AIM times lower (LFOPC's
                             projection, Dynamic-Q's acceptance), so that
                             their end points are feasible with a margin    */
    int literal;       /* LFOPC: 1 = the literal algorithm, without the
                          robustness measures (for comparison only)              */
    int keep_history;  /* 1 (default): record every step in result.history       */
    double noise;      /* LFOPC: the noise of F at the ΔX scale. 0 (default):
                          measured on the trajectory when gradients are
                          differenced with an absolute ΔX (fd_step > 0);
                          > 0: this value; < 0: no noise test. A phase ends
                          when NOISE_STEPS steps in a row promise a gain
                          below it (optim_lfopc.c, deviation 13)           */
    double eps_f;      /* Dynamic-Q: relative change of f that ends the run
                          (two accepted iterations in a row; default 1e-5)    */
    int spherical;     /* Dynamic-Q: 1 = one curvature per function (Snyman &
                          Hay 2002); 0 (default) = f's curvature per
                          direction, a diagonal model (optim_dynq.c)          */
    int saddle;        /* LFOPC: escapes from a saddle per phase (default 2; 0
                          off): a phase that ends on the gradient or step test
                          probes F at ±h along each axis and restarts from a
                          probe that shows negative curvature (optim_lfopc.c,
                          deviation 16)                                      */
    int end_point;     /* 1: the answer is the point the method ended at, not the
                          best feasible point (for inner solvers: Dynamic-Q's
                          subproblem, where LFOPC's trajectory passes within
                          the tolerance of a constraint at a lower f than the
                          limit point it converges to). Default 0            */
} vs_optim_options;

void vs_optim_options_default(vs_optim_options *o);

/* The methods' own feasibility target is options.feasibility × VS_OPTIM_AIM
 * (1e-6 with the default: the value both used before the answer's
 * tolerance became an option of its own). */
#define VS_OPTIM_AIM 1e-2

/* One step of the history (LFOPC's lfopc.out, convergence plots). */
typedef struct vs_optim_step {
    int phase, step;
    double f, F, grad_norm, dt, max_violation;
    long evaluations;
    double *x; /* n values, owned by the result */
} vs_optim_step;

/* What each phase did (LFOPC: phases 0..2; other methods one entry). */
typedef struct vs_optim_phase {
    int phase;
    int steps;            /* LFOP steps (gradient evaluations) in the phase       */
    int restarts;         /* LFOP restarts (optim_lfopc.c)                        */
    long evaluations;     /* points evaluated during the phase                    */
    double mu;            /* penalty parameter                                    */
    double delta;         /* step limit used                                      */
    double F, f, grad_norm, max_violation; /* at the phase's result               */
    int active;           /* constraints in the active set (phase 1 result)      */
    char stop[64];        /* why the phase ended                                  */
} vs_optim_phase;

#define VS_OPTIM_MAX_PHASES 8

typedef struct vs_optim_result {
    int n, m, r;
    double *x;            /* n: the solution                                      */
    double f;             /* f(x)                                                 */
    double *g, *h;        /* m and r constraint values at x (bounds not included) */
    double max_violation; /* largest violation at x, bounds included              */
    long evaluations;     /* points evaluated (simulations), FD points included   */
    long gradients;       /* gradient evaluations (one FD batch or analytic call) */
    int converged;        /* the method's own convergence test was met, a
                             feasible point was found, and the method did not
                             end on an infeasible point (vs_optim_result_finish) */
    int feasible;         /* x is feasible (else: no feasible point was found,
                             x is the least infeasible one)                    */
    int stopped;          /* the progress callback asked to stop                  */
    char method[32];
    char reason[400];     /* why it ended, in words                               */
    int n_phases;
    vs_optim_phase phases[VS_OPTIM_MAX_PHASES];
    int n_history, cap_history;
    vs_optim_step *history;
} vs_optim_result;

void vs_optim_result_free(vs_optim_result *res);

/* "lfopc", "nlopt.slsqp", "nlopt.ccsaq", "nlopt.mma", "nlopt.cobyla",
 * "nlopt.bobyqa". Checks the problem (sizes, bounds, x0 inside them), runs
 * the method from x0 and fills res (always initialised, free it even on
 * failure). An unknown method lists the known ones. */
vs_status vs_optim_minimize(const char *method, const vs_optim_problem *p, const double *x0,
                            const vs_optim_options *o, vs_optim_result *res, vs_error *err);

/* The checks vs_optim_minimize makes before it runs (method, sizes, bounds,
 * x0, every option's range), alone: a study refuses bad options before it
 * touches its output directory. */
vs_status vs_optim_check(const char *method, const vs_optim_problem *p, const double *x0,
                         const vs_optim_options *o, vs_error *err);

/* The method names, NULL-terminated, and as one comma-separated string. */
extern const char *const vs_optim_method_names[];
const char *vs_optim_method_list(void);

#endif
