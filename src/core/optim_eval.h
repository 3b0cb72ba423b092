/* optim_eval.h — the evaluation layer every optimiser method stands on
 * (optim_eval.c). Private to the core: not installed, not part of the API
 * (C programs call vs_optim_minimize, optim.h); the methods and the core's
 * tests include it. */
#ifndef VS_OPTIM_EVAL_H
#define VS_OPTIM_EVAL_H

#include "optim.h"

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
 * else one batch of n + 1 points (see optim_eval.c). VS_ERR_NOCONVERGE with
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
