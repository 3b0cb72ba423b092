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
 * Implemented in optim_fd.c (evaluation layer, finite differences, results,
 * dispatch), optim_lfopc.c and optim_nlopt.c. */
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

/* ---- the evaluation layer (optim_fd.c), used by every method --------------- */

/* Wraps a problem: counts evaluations, keeps every point in the box
 * [max(lower, floor), upper], adds the bounds as inequalities with exact
 * gradients, differences f, g, h through the batch callback, and remembers
 * the answer: the best feasible point evaluated (and the least infeasible
 * one). Values of the "full" inequality set: the m user g's, then one per
 * finite lower bound (lower_k - x_k), then one per finite upper bound
 * (x_k - upper_k). */
typedef struct vs_optim_point vs_optim_point;
typedef struct vs_optim_eval {
    const vs_optim_problem *p;
    int n, m, r, mb;       /* mb: m + number of finite bounds                     */
    int *bound_var;        /* mb - m entries: variable k of each bound constraint */
    double *bound_sign;    /* -1 for a lower bound, +1 for an upper bound         */
    double *bound_value;
    long evaluations, gradients;
    long max_evaluations;  /* 0: none                                             */
    int limit_hit;         /* the last failure was the evaluation limit           */
    double *xs, *fs, *gs, *hs; /* batch scratch: (n+1) points                    */
    double *xc;            /* scratch: a point moved into the box                 */
    double *lo, *hi;       /* the box: max(lower, floor) and upper (n each)       */
    double tol;            /* options.feasibility                                 */
    int end_point;         /* options.end_point                                   */
    /* The answer's candidates: every point evaluated by vs_optim_eval_point
     * (the methods' iterates, not the finite-difference probes around them,
     * so that the answer is a point the history shows). */
    struct vs_optim_point *best;  /* lowest f among feasible points (have_best)  */
    struct vs_optim_point *least; /* least violation among infeasible points     */
    int have_best, have_least;
    double least_violation;
    double f_infeasible;   /* lowest f among the infeasible points (INFINITY)     */
    double f_infeasible_violation; /* ... and its violation                       */
} vs_optim_eval;

/* One point with everything a method needs: f, the full g (mb), h (r), and
 * when gradients were asked for, df (n), dg (mb*n), dh (r*n). */
struct vs_optim_point {
    double *x, f, *g, *h, *df, *dg, *dh;
    int has_gradient;
};

/* o: the evaluation limit and the feasibility tolerance (NULL: defaults). */
vs_status vs_optim_eval_init(vs_optim_eval *e, const vs_optim_problem *p,
                             const vs_optim_options *o, vs_error *err);
void vs_optim_eval_free(vs_optim_eval *e);
vs_status vs_optim_point_alloc(vs_optim_point *pt, const vs_optim_eval *e, vs_error *err);
void vs_optim_point_free(vs_optim_point *pt);
void vs_optim_point_copy(vs_optim_point *dst, const vs_optim_point *src, const vs_optim_eval *e);

/* Move x into the box [max(lower, floor), upper] (component by component). */
void vs_optim_clip(const vs_optim_eval *e, double *x);

/* Evaluate pt at x (moved into the box first; pt->x gets the point evaluated), with
 * gradients when `gradient` is non-zero: analytic when the problem has them,
 * else one batch of n + 1 points (see optim_fd.c). VS_ERR_NOCONVERGE with
 * "evaluation limit" when max_evaluations would be exceeded. */
vs_status vs_optim_eval_point(vs_optim_eval *e, const double *x, int gradient,
                              vs_optim_point *pt, vs_error *err);

/* Largest violation at pt: max over max(g_j, 0) (bounds included) and |h_j|. */
double vs_optim_point_violation(const vs_optim_eval *e, const vs_optim_point *pt);

/* Fill info's best_* fields from the answer so far. */
void vs_optim_progress_best(const vs_optim_eval *e, vs_optim_progress_info *info);

/* Result bookkeeping shared by the methods. */
vs_status vs_optim_result_init(vs_optim_result *res, const vs_optim_problem *p,
                               const char *method, vs_error *err);
vs_status vs_optim_result_add_step(vs_optim_result *res, const vs_optim_progress_info *info,
                                   vs_error *err);
/* Copy the point (x, f, user g, h, violation) into the result. */
void vs_optim_result_set_point(vs_optim_result *res, const vs_optim_eval *e,
                               const vs_optim_point *pt);
/* The end of every method: the answer is the best feasible point evaluated
 * (else the least infeasible one, with "no feasible point found"). `last`
 * is the point the method ended at (NULL: the method's own answer is the
 * best point, as for NLopt), `converged` its own test, `how` why it ended.
 * res->converged = converged, a feasible point exists and `last` is
 * feasible; res->reason says how, and when lower-f points were infeasible. */
void vs_optim_result_finish(vs_optim_result *res, const vs_optim_eval *e,
                            const vs_optim_point *last, int converged, const char *how);

#endif
