/* optim_dynq.c — Dynamic-Q (Snyman & Hay 2002) per docs/theory/optimisers.md.
 *
 * At the iterate xⁱ (evaluated with gradients: one batch of n + 1 points
 * through the shared layer, optim_eval.c) every function c ∈ {f, g_j, h_j} is
 * replaced by its spherical quadratic approximation
 *     c̃(x) = c(xⁱ) + ∇c(xⁱ)ᵀd + ½·a_c·‖d‖²,   d = x − xⁱ,
 * the subproblem  min f̃ s.t. g̃_j ≤ 0, h̃_j = 0, |d_k| ≤ ρ_k, bounds
 * is solved by LFOPC on these analytic functions (exact gradients, no
 * simulations), and the subproblem's solution is the trial point.
 *
 * Choices (each documented here, as docs/theory/optimisers.md says):
 *  1. Curvatures. f's model is DIAGONAL by default (options.spherical = 0):
 *     f̃ = f(xⁱ) + ∇f(xⁱ)ᵀd + ½·Σ_k D_k·d_k², D_k the component-wise secant
 *     of the two gradients (update_diagonal). With one curvature for all
 *     directions the model is isotropic and behaves like a gradient method
 *     in a curved valley: HS1 (Rosenbrock) and HS38 (Wood) failed; with
 *     D_k both pass, 40 of the 44 HS problems against 38, and the vehicle
 *     studies need as many or fewer simulations (docs/optimisation.md).
 *     The spherical value, for the constraints always and for f with
 *     options.spherical = 1 (and D_k's fallback):
 *     a_c = 2[c(xᵖ) − c(xⁱ) − ∇c(xⁱ)ᵀ(xᵖ − xⁱ)] / ‖xᵖ − xⁱ‖²,
 *     the formula of docs/theory/optimisers.md, for f and every g_j, h_j, where xᵖ is
 *     the previous iterate (a = 0 at x0). A non-finite value (an infinite
 *     g, allowed as "far outside") keeps the old curvature. Constraint
 *     curvatures may be negative; f's is floored at
 *         a_min = CURV_FLOOR·‖∇f ∘ ρ‖ / ‖ρ‖²
 *     (the quadratic term can change f̃ by at most 1e-6 of the linear term
 *     over the move limits; 1e-300 when ∇f = 0), so f̃ is strictly convex
 *     and every subproblem bounded (the move limits bound it anyway).
 *  2. Rejected trial points feed the constraint models: after a
 *     rejection the curvatures of g_j, h_j at xⁱ are recomputed with the
 *     same formula from the trial point xᵗ in place of xᵖ, so they are exact
 *     along the direction that failed and the re-solved step lands on a
 *     curved constraint (in effect a second-order correction). f's
 *     curvature is NOT updated on rejection: measured (spherical model),
 *     replacing it or taking the larger made HS1, HS27, HS100 worse; with
 *     the diagonal model, raising D_k to the rejected step's secant solved
 *     34 of 44 HS problems instead of 38 (measured before the stall rule of
 *     choice 8 got its long-step reset) — the exact curvature across a curved valley is large
 *     and then throttles every later step along it; the shrunk move limit
 *     is what keeps the next step safe.
 *  3. Move limits ρ_k: ρ_k(0) = options.delta·max(1, |x0_k|), at most half
 *     the range where both bounds are finite. Together with the bounds
 *     and the floor they form one box [lo_k, hi_k] around xⁱ, given to the
 *     subproblem as its bounds (LFOPC's bounds are linear inequality
 *     constraints with exact gradients, i.e. the move limits as linear
 *     inequalities). Rejection: ρ ← ½·ρ·min(1, t), t = max_k |d_k|/ρ_k (half
 *     the extent of the failed step). Acceptance with a step on the move
 *     limit (t > 0.9): ρ ← 2ρ (up to 1000 ρ(0) and the range). Measured on
 *     the HS problems: without growth, problems that start far from their
 *     minimum (HS36, HS37, HS21) spend their iterations crawling ρ(0) at a
 *     time.
 *  4. Scaling of the subproblem: LFOPC works in y = (x − xⁱ)/ρ (the move
 *     box is [−1, 1]ⁿ, cut by the bounds), f̃ is divided by ‖∇f ∘ ρ‖ (its
 *     linear change over the box, so O(1)) and each g̃_j, h̃_j by
 *     ‖∇c ∘ ρ‖ (values become signed distances in y). LFOPC's fixed
 *     penalty parameters (1e2, 1e4) and step limit then fit every
 *     subproblem the same way, whatever the units of f, g, h and x. The
 *     subproblem runs with LFOPC's defaults except δ = SUB_DELTA and
 *     εx = SUB_EPS_X (in y units). Its answer is clipped into the box.
 *     An infeasible subproblem (linearised constraints and move limits
 *     disjoint) is no special case: LFOPC returns its least-violation
 *     point, a feasibility-restoration step.
 *  5. Acceptance (merit): feasibility first, then f, non-monotone in f.
 *     With v = largest violation of the user's g, h (bounds are always met,
 *     choice 6), τ = options.feasibility × VS_OPTIM_AIM (optim.h), f_ref = the largest f of the
 *     last NONMONOTONE = 8 accepted iterates (x0 included), the trial xᵗ
 *     replaces xⁱ when
 *         f(xᵗ) < f_ref and v(xᵗ) ≤ max(v(xⁱ), τ) + A   (better f, no
 *                                                    worse feasibility), or
 *         v(xⁱ) > τ and v(xᵗ) < v(xⁱ)                (more feasible),
 *     with the allowance A = VIOL_ALLOW·max_j|a_j|·‖d‖² (a_j: the
 *     constraint curvatures): a step along a curved constraint violates it
 *     to second order even from a point on it, and refusing that (the
 *     Maratos effect) shrank the move limits to nothing on HS27, HS31,
 *     HS42, HS43. The next subproblem restores the linearised constraint,
 *     so v stays O(‖d‖²) and vanishes as the steps do. Non-monotone f
 *     (Grippo–Lampariello–Lucidi style): the spherical model is a
 *     Barzilai–Borwein-like gradient method, which zigzags down curved
 *     valleys; a monotone test (NONMONOTONE 1) took 3 to 10 times as many
 *     evaluations on HS1, HS2 and converged to HS2's far minimum less
 *     often. No penalty parameter is needed (its right size depends on the
 *     unknown multipliers and on units).
 *     The ANSWER is the best point seen, not the last iterate: the
 *     evaluation layer's best feasible point (within options.feasibility,
 *     optim_eval.c), or
 *     when none was feasible the least infeasible one.
 *     The subproblem calls vs_optim_lfopc directly (it is valid by
 *     construction), not through the method dispatcher.
 *  6. Bounds and floor: x0 is moved into the bounds and up to the floor
 *     (HS21 starts outside its bounds); the trial point is clipped into
 *     the box, so every point evaluated respects the bounds and the floor
 *     (the evaluation layer applies the floor again).
 *  7. Trial points are evaluated WITH gradients: one batch of n + 1 points
 *     per iteration, accepted or not. For the vehicle layer that is one
 *     parallel round per iteration; values first and the gradient after
 *     acceptance would be two rounds and one repeated simulation per
 *     accepted iterate, for 12 % fewer evaluations over the 44 HS problems
 *     (9326 against 10615, measured with an experimental build; only this
 *     default is built and tested).
 *  8. Stopping. Before each evaluation, on the subproblem's step d:
 *       - ‖d‖/(1 + ‖xⁱ‖) ≥ εx (options.eps_x, default 1e-3): evaluate xᵗ;
 *       - xⁱ infeasible (v > τ): evaluate anyway (a restoration step);
 *       - the move limits collapsed, ‖ρ‖/(1 + ‖xⁱ‖) < RHO_MIN·εx = 1e-6
 *         relative: stop ("move limits < eps_x");
 *       - otherwise the short step may only mean that f's curvature is
 *         overestimated (across a valley: the spherical model's weakness;
 *         HS1 stopped at f = 0.2 when the step test alone decided). The
 *         LINEAR model (f's curvature at its floor) within the move limits
 *         is solved: if it predicts a relative decrease below εf, stop
 *         (converged: xⁱ is the answer, xᵗ is not evaluated); else f's
 *         curvature is multiplied by RELAX = 0.1 and the subproblem solved
 *         again, until the step reaches εx or the linear model's step is
 *         taken. These extra solves cost no simulations.
 *     After an accepted step: |Δf|/(1 + |f|) < εf on F_TEST_COUNT = 2
 *     consecutive accepted iterations → converged. εf = options.eps_f
 *     (default 1e-5, the value it had when it borrowed eps_g). Also:
 *     STALL_ITERATIONS without a better best point. Also: options.max_steps iterations (1000),
 *     the evaluation limit, the progress callback (clean stops: the best
 *     point). "converged" also requires v(x) ≤ options.feasibility, as for
 *     LFOPC.
 *  9. History and progress: step 0 is x0; then one record per iteration
 *     for the trial point evaluated there (accepted or not: it is what was
 *     simulated), phase 0, F = f, grad_norm = ‖∇f‖ there, dt = 0. The
 *     callback is called with each record; non-zero stops the run. One
 *     phase summary (steps = iterations, restarts = rejected trials,
 *     delta = the final largest ρ_k).
 * 10. Non-convex subproblems. When an inequality's model curves downwards
 *     (a_j < 0, e.g. the outside of a sphere), y = 0 can be a saddle of the
 *     subproblem: on HS33 the iterate (0, 0, 2) sits on the sphere
 *     x1² + x2² + x3² = 4 with x2 = 0 at its bound, every function's
 *     x2-derivative is zero there, and LFOPC started at y = 0 never moves
 *     y2, although the model (and the problem: f falls as x2²/4 along the
 *     sphere, so the point is a KKT point but not a minimum) decreases
 *     along it. When such a subproblem's answer is a step below εx (the
 *     run would stop), it is also solved from y = ±ALT_START·e_k (inside
 *     the box; 2n more solves, no simulations), and an answer replaces the
 *     first when it is at least as feasible (in the scaled model, or within
 *     ALT_FEAS) and ALT_GAIN lower in the scaled model f. Measured: HS33
 *     (f = −4 → the published −4.586) and HS16 (from the vertex
 *     (−0.5, 1/√2), f = 23.14, on to the published 0.25), 42 of 44 instead
 *     of 40. Only before a stop: tried at every non-convex subproblem, the
 *     realistic seven-variable study took 552 simulations instead of 192
 *     (the other answers, each a little lower in the model, changed the
 *     path for the same optimum).
 */
#include "optim_dynq.h"
#include "optim_lfopc.h"
#include "optim_vec.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CURV_FLOOR 1e-6  /* choice 1 */
#define GROW 2.0         /* choice 3 */
#define GROW_AT 0.9
#define GROW_MAX 1e3
#define SHRINK 0.5
#define SUB_DELTA 0.3    /* choice 4: LFOPC step limit in y (box [-1, 1]) */
#define SUB_EPS_X 1e-5   /* LFOPC step tolerance in y                     */
#define F_TEST_COUNT 2   /* choice 8 */
/* Stagnation (choice 8): iterations in a row in which the best point did not
 * improve f by more than εf (relative) end the run. With simulation noise
 * (ΔX = 0.05 differences of VDVs) the demo study reached its optimum in 6
 * iterations and then made 994 trials 1e-10 apart at an active bound,
 * every one a real set of simulations. */
#define STALL_ITERATIONS 12
/* With the diagonal model the count restarts at every step longer than
 * STALL_STEP (relative, as εx): with the nonmonotone acceptance (choice
 * 5) such steps explore without improving the best point for a while:
 * Wood's function (HS38) stopped at f = 40 after 14 iterations, 12 of them
 * long steps to the move limits, and HS26 at f = 21. Measured, the other
 * ways (long steps not counted; only long accepted descents reset) solved
 * 39 of the 44 HS problems against 40. The spherical model keeps the rule
 * as it was: with the reset, the two-variable demo study's noisy iterates
 * bounced across the optimum at long steps for 708 simulations (57
 * without). */
#define STALL_STEP 0.1

#define VIOL_ALLOW 1.0   /* choice 5 */
#define RESTORE_MIN 1e-12 /* choice 8 */
#define RELAX 0.1        /* choice 8: curvature relaxation factor */
#define LIN_TOL 1     /* choice 8 */
#define RHO_MIN 1e-3     /* choice 8: move limits collapsed below RHO_MIN·eps_x */
#define NONMONOTONE 8     /* choice 5 */
#define DIAG_MIN_STEP 1e-3 /* choice 1 */
#define ALT_START 0.5      /* choice 10: the other starts y = ±ALT_START·e_k   */
#define ALT_FEAS 1e-6      /* ... an answer this feasible (scaled) or better   */
#define ALT_GAIN 1e-4      /* ... and this much lower in the scaled model f    */


typedef enum { STOP_NONE, STOP_STEP, STOP_RHO, STOP_FTOL, STOP_STALL, STOP_STEPS, STOP_LIMIT, STOP_USER } stop_kind;

static const char *stop_text(stop_kind s)
{
    switch (s) {
    case STOP_STEP: return "relative step < eps_x";
    case STOP_RHO: return "move limits < eps_x";
    case STOP_FTOL: return "relative change in f < eps_f (twice)";
    case STOP_STALL: return "no improvement of the best point in 12 iterations";
    case STOP_STEPS: return "max_steps iterations reached";
    case STOP_LIMIT: return "evaluation limit reached";
    case STOP_USER: return "stopped by the progress callback";
    default: return "";
    }
}

typedef struct dynq {
    const vs_optim_problem *p;
    const vs_optim_options *o;
    vs_optim_result *res;
    vs_error *err;
    vs_optim_eval ev;
    int n, m, r;
    vs_optim_point cur, trial;
    double *rho, *rho0, *range;  /* n each                                    */
    double *curv;                /* 1 + m + r: f, g_j, h_j (spherical)        */
    double *diag;                /* n: f's curvature per direction (choice 1) */
    double *diag_saved;          /* n scratch (choice 8's relaxation)         */
    double *scale;               /* 1 + m + r: divisors of the subproblem     */
    double *lo, *hi;             /* n: the box in x                           */
    double *ylo, *yhi, *y0;      /* n: the box in y                           */
    double *d;                   /* n scratch                                 */
    double *xt;                  /* n: the trial point                        */
    int step;                    /* iterations so far                         */
    int stalled;                 /* iterations without a better best point    */
    int f_small;                 /* accepted steps in a row with small Δf     */
    int rejections;              /* rejected trial points                     */
    int n_fref;                  /* choice 5: the last f values of iterates   */
    double fref[NONMONOTONE];
    long sub_evaluations;        /* subproblem function evaluations (cheap)   */
    char limit_message[VS_ERROR_MSG_MAX];
} dynq;

/* ---- the approximations -------------------------------------------------------- */

/* Gradient row of function c (0 = f, 1..m = g, m+1.. = h) at pt. */
static const double *grad_row(const dynq *q, const vs_optim_point *pt, int c)
{
    if (c == 0)
        return pt->df;
    if (c <= q->m)
        return pt->dg + (size_t)(c - 1) * q->n;
    return pt->dh + (size_t)(c - 1 - q->m) * q->n;
}

static double value_of(const dynq *q, const vs_optim_point *pt, int c)
{
    if (c == 0)
        return pt->f;
    if (c <= q->m)
        return pt->g[c - 1];
    return pt->h[c - 1 - q->m];
}

/* The f floor of choice 1 at the current iterate and move limits. */
static double curv_floor(const dynq *q)
{
    double s = 0, rr = 0;
    for (int k = 0; k < q->n; k++) {
        s += (q->cur.df[k] * q->rho[k]) * (q->cur.df[k] * q->rho[k]);
        rr += q->rho[k] * q->rho[k];
    }
    double a = rr > 0 ? CURV_FLOOR * sqrt(s) / rr : 0;
    return a > 1e-300 ? a : 1e-300;
}

/* Choice 1, f's model: the curvature per direction. Spherical
 * (options.spherical): every D_k = a_f. Diagonal (default): the
 * component-wise secant D_k = (∂_k f(xᵖ) − ∂_k f(xⁱ)) / (xᵖ_k − xⁱ_k), from
 * the gradients both points already have (it satisfies the weak secant
 * condition sᵀDs = sᵀy, and is exact for a separable quadratic); where the
 * step barely moved x_k (|s_k| < DIAG_MIN_STEP·‖s‖∞) the component says
 * nothing and D_k = a_f. A non-finite value keeps the old D_k; negative
 * values are floored in the subproblem as a_f is. */
static void update_diagonal(dynq *q, const vs_optim_point *other)
{
    const int n = q->n;
    double smax = 0;
    for (int k = 0; k < n; k++)
        smax = fmax(smax, fabs(q->d[k]));
    for (int k = 0; k < n; k++) {
        double a = q->curv[0];
        if (!q->o->spherical && other->has_gradient && q->cur.has_gradient &&
            fabs(q->d[k]) >= DIAG_MIN_STEP * smax && q->d[k] != 0)
            a = (other->df[k] - q->cur.df[k]) / q->d[k];
        if (isfinite(a))
            q->diag[k] = a;
    }
}

/* Curvatures at the current iterate from the other point `other` (the
 * previous iterate, or a rejected trial point). */
static void update_curvatures(dynq *q, const vs_optim_point *other, int rejected)
{
    const int n = q->n;
    for (int k = 0; k < n; k++)
        q->d[k] = other->x[k] - q->cur.x[k];
    double dd = vs_vec_dot(q->d, q->d, n);
    if (dd > 0) {
        for (int c = 0; c < 1 + q->m + q->r; c++) {
            double a = 2 * (value_of(q, other, c) - value_of(q, &q->cur, c) -
                            vs_vec_dot(grad_row(q, &q->cur, c), q->d, n)) /
                       dd;
            if (!isfinite(a))
                continue;
            if (rejected && c == 0)
                continue; /* choice 2: f's curvature is kept on rejection */
            q->curv[c] = a;
        }
        if (!rejected) /* choice 2: f's model is kept on rejection */
            update_diagonal(q, other);
    }
}

/* Subproblem callbacks: y in the scaled box, x = xⁱ + ρ∘y. */
static vs_status sub_eval(void *user, const double *y, double *f, double *g, double *h,
                          vs_error *err)
{
    (void)err;
    dynq *q = user;
    const int n = q->n;
    double dd = 0;
    for (int k = 0; k < n; k++) {
        q->d[k] = q->rho[k] * y[k];
        dd += q->d[k] * q->d[k];
    }
    q->sub_evaluations++;
    double fq = 0; /* f's quadratic term, per direction */
    for (int k = 0; k < n; k++)
        fq += q->diag[k] * q->d[k] * q->d[k];
    for (int c = 0; c < 1 + q->m + q->r; c++) {
        double v = vs_vec_dot(grad_row(q, &q->cur, c), q->d, n) +
                   0.5 * (c == 0 ? fq : q->curv[c] * dd);
        if (c > 0)
            v += value_of(q, &q->cur, c);
        v /= q->scale[c];
        if (c == 0)
            *f = v;
        else if (c <= q->m)
            g[c - 1] = v;
        else
            h[c - 1 - q->m] = v;
    }
    return VS_OK;
}

static vs_status sub_gradient(void *user, const double *y, double *df, double *dg, double *dh,
                              vs_error *err)
{
    (void)err;
    dynq *q = user;
    const int n = q->n;
    for (int c = 0; c < 1 + q->m + q->r; c++) {
        const double *row = grad_row(q, &q->cur, c);
        double *out = c == 0 ? df : c <= q->m ? dg + (size_t)(c - 1) * n
                                              : dh + (size_t)(c - 1 - q->m) * n;
        for (int k = 0; k < n; k++) {
            double a = c == 0 ? q->diag[k] : q->curv[c];
            out[k] = q->rho[k] * (row[k] + a * q->rho[k] * y[k]) / q->scale[c];
        }
    }
    return VS_OK;
}

static double diag_max(const dynq *q)
{
    double a = 0;
    for (int k = 0; k < q->n; k++)
        a = fmax(a, q->diag[k]);
    return a;
}

/* One LFOPC solve of the subproblem sp from y0 into *sr (freed by the caller
 * on success; on failure freed here and the error set). */
static vs_status sub_solve(dynq *q, const vs_optim_problem *sp, const vs_optim_options *so,
                           const double *y0, vs_optim_result *sr)
{
    vs_error e2 = {0};
    /* LFOPC itself, not through the dispatcher: the subproblem is valid by
     * construction (y0 inside its box) */
    vs_status st = vs_optim_result_init(sr, sp, "lfopc", &e2);
    if (st == VS_OK)
        st = vs_optim_lfopc(sp, y0, so, sr, &e2);
    if (st != VS_OK) {
        vs_optim_result_free(sr);
        return vs_error_set(q->err, st, "dynamic-q: subproblem at iteration %d: %s", q->step,
                            e2.message);
    }
    return VS_OK;
}

/* Choice 10: a subproblem is non-convex when an inequality's model curves
 * downwards (a_j < 0): its feasible set is then not convex, and y = 0 can
 * be a saddle of the subproblem that a gradient method started there never
 * leaves. */
static int nonconvex(const dynq *q)
{
    for (int c = 1; c <= q->m; c++)
        if (q->curv[c] < 0)
            return 1;
    return 0;
}

/* Choice 10: the subproblem's answer y is a step below eps_x (relative, as
 * propose_trial tests it): the run would stop here. */
static int short_step(const dynq *q, const double *y)
{
    double dd = 0;
    for (int k = 0; k < q->n; k++) {
        double d = isfinite(y[k]) ? q->rho[k] * y[k] : 0;
        dd += d * d;
    }
    return sqrt(dd) / (1 + vs_vec_norm(q->cur.x, q->n)) < q->o->eps_x;
}

/* Build the box and the scales at the current iterate and solve the
 * subproblem; xt gets the trial point (clipped into the box), t the step's
 * extent max_k |d_k|/ρ_k, fpred the model's f at xt. */
static vs_status solve_subproblem(dynq *q, double *xt, double *t, double *fpred)
{
    const vs_optim_problem *p = q->p;
    const int n = q->n;
    for (int k = 0; k < n; k++) {
        double lo = q->cur.x[k] - q->rho[k], hi = q->cur.x[k] + q->rho[k];
        if (p->lower && lo < p->lower[k])
            lo = p->lower[k];
        if (p->upper && hi > p->upper[k])
            hi = p->upper[k];
        if (lo < p->floor)
            lo = p->floor;
        if (lo > q->cur.x[k]) /* cannot happen with x inside: keep the box valid */
            lo = q->cur.x[k];
        if (hi < q->cur.x[k])
            hi = q->cur.x[k];
        q->lo[k] = lo;
        q->hi[k] = hi;
        q->ylo[k] = (lo - q->cur.x[k]) / q->rho[k];
        q->yhi[k] = (hi - q->cur.x[k]) / q->rho[k];
        q->y0[k] = 0;
    }
    const double afloor = curv_floor(q);
    q->curv[0] = fmax(q->curv[0], afloor);
    for (int k = 0; k < n; k++)
        q->diag[k] = fmax(q->diag[k], afloor);
    double rr = vs_vec_dot(q->rho, q->rho, n);
    for (int c = 0; c < 1 + q->m + q->r; c++) {
        const double *row = grad_row(q, &q->cur, c);
        double s = 0;
        for (int k = 0; k < n; k++)
            s += (row[k] * q->rho[k]) * (row[k] * q->rho[k]);
        s = sqrt(s);
        if (!(s > 0) || !isfinite(s))
            s = fmax(fabs(c == 0 ? diag_max(q) : q->curv[c]) * rr,
                     c > 0 ? fabs(value_of(q, &q->cur, c)) : 0);
        if (!(s > 0) || !isfinite(s))
            s = 1;
        q->scale[c] = s;
    }

    vs_optim_problem sp;
    vs_optim_problem_init(&sp, n, q->m, q->r);
    sp.lower = q->ylo;
    sp.upper = q->yhi;
    sp.eval = sub_eval;
    sp.gradient = sub_gradient;
    sp.user = q;
    vs_optim_options so;
    vs_optim_options_default(&so);
    so.delta = SUB_DELTA;
    so.eps_x = SUB_EPS_X;
    so.end_point = 1; /* the subproblem's limit point (optim.h) */
    so.keep_history = 0;
    /* no saddle probes (optim_lfopc.c, deviation 16): choice 10 tries other
     * starts on a non-convex model; with the probes the realistic demo study
     * took 240 simulations instead of 192 (F 7.9676 instead of 7.9673) */
    so.saddle = 0;
    vs_optim_result sr;
    vs_status st = sub_solve(q, &sp, &so, q->y0, &sr);
    if (st != VS_OK)
        return st;
    if (nonconvex(q) && short_step(q, sr.x)) /* choice 10 */
        for (int k = 0; k < n && st == VS_OK; k++)
            for (int sgn = -1; sgn <= 1 && st == VS_OK; sgn += 2) {
                double yk = fmin(fmax(sgn * ALT_START, q->ylo[k]), q->yhi[k]);
                if (fabs(yk) < 0.2 * ALT_START)
                    continue;
                q->y0[k] = yk;
                vs_optim_result alt;
                st = sub_solve(q, &sp, &so, q->y0, &alt);
                q->y0[k] = 0;
                if (st != VS_OK)
                    break;
                if (alt.max_violation <= fmax(sr.max_violation, ALT_FEAS) &&
                    alt.f < sr.f - ALT_GAIN) {
                    vs_optim_result_free(&sr);
                    sr = alt;
                } else {
                    vs_optim_result_free(&alt);
                }
            }
    if (st != VS_OK) {
        vs_optim_result_free(&sr);
        return st;
    }
    *t = 0;
    double quad = 0, lin = 0;
    for (int k = 0; k < n; k++) {
        double y = sr.x[k];
        if (!isfinite(y))
            y = 0;
        double x = q->cur.x[k] + q->rho[k] * y;
        x = fmin(fmax(x, q->lo[k]), q->hi[k]);
        xt[k] = x;
        double dk = x - q->cur.x[k];
        *t = fmax(*t, fabs(dk) / q->rho[k]);
        quad += q->diag[k] * dk * dk;
        lin += q->cur.df[k] * dk;
    }
    *fpred = q->cur.f + lin + 0.5 * quad;
    vs_optim_result_free(&sr);
    return VS_OK;
}

/* ---- evaluation, reporting ----------------------------------------------------- */

static double violation(const dynq *q, const vs_optim_point *pt)
{
    return vs_optim_point_violation(&q->ev, pt);
}

static vs_status evaluate(dynq *q, const double *x, int gradient, vs_optim_point *pt,
                          stop_kind *stop)
{
    vs_error e2;
    vs_status st = vs_optim_eval_point(&q->ev, x, gradient, pt, &e2);
    if (st == VS_OK)
        return VS_OK;
    if (q->ev.limit_hit) {
        snprintf(q->limit_message, sizeof q->limit_message, "%s", e2.message);
        *stop = STOP_LIMIT;
        return VS_OK;
    }
    if (q->err)
        *q->err = e2;
    return st;
}

static vs_status report(dynq *q, const vs_optim_point *pt, stop_kind *stop)
{
    vs_optim_progress_info info = {
        .method = "dynamic-q", .phase = 0, .step = q->step, .n = q->n, .x = pt->x, .f = pt->f,
        .F = pt->f, .grad_norm = pt->has_gradient ? vs_vec_norm(pt->df, q->n) : NAN, .dt = 0,
        .max_violation = violation(q, pt), .evaluations = q->ev.evaluations};
    vs_optim_progress_best(&q->ev, &info);
    if (q->o->keep_history) {
        vs_status st = vs_optim_result_add_step(q->res, &info, q->err);
        if (st != VS_OK)
            return st;
    }
    if (q->p->progress && q->p->progress(q->p->progress_user, &info) != 0) {
        q->res->stopped = 1;
        *stop = STOP_USER;
    }
    return VS_OK;
}

/* Choice 5; `allow` is the second-order growth allowance of the violation. */
static int accept(double vt, double ft, double vc, double fref, double tau, double allow)
{
    if (ft < fref && vt <= fmax(vc, tau) + allow)
        return 1;
    return vc > tau && vt < vc;
}

/* Choice 5: a step d along a curved constraint violates it by about
 * ½·|c''|·‖d‖² even when it starts on it; refusing that (the Maratos
 * effect) shrank the move limits to nothing on HS27, HS31, HS42, HS43. */
static double violation_allowance(const dynq *q, const double *xt)
{
    double dd = 0, b = 0;
    for (int k = 0; k < q->n; k++)
        dd += (xt[k] - q->cur.x[k]) * (xt[k] - q->cur.x[k]);
    for (int c = 1; c < 1 + q->m + q->r; c++)
        b = fmax(b, fabs(q->curv[c]));
    return VIOL_ALLOW * b * dd;
}

/* The answer so far (the evaluation layer's, optim_eval.c) and its f. */
static const vs_optim_point *answer(const dynq *q)
{
    return q->ev.have_best ? q->ev.best : q->ev.have_least ? q->ev.least : &q->cur;
}

/* ---- the method ------------------------------------------------------------------ */

static void dynq_free(dynq *q)
{
    free(q->rho);
    free(q->rho0);
    free(q->range);
    free(q->curv);
    free(q->diag);
    free(q->diag_saved);
    free(q->scale);
    free(q->lo);
    free(q->hi);
    free(q->ylo);
    free(q->yhi);
    free(q->y0);
    free(q->d);
    free(q->xt);
    vs_optim_point_free(&q->cur);
    vs_optim_point_free(&q->trial);
    vs_optim_eval_free(&q->ev);
}

/* The vectors and the two points (after the evaluation layer's set-up). */
static vs_status dynq_alloc(dynq *q)
{
    const int n = q->n, nc = 1 + q->m + q->r;
    vs_status st;
    double **vecs[] = {&q->rho, &q->rho0, &q->range, &q->lo, &q->hi, &q->ylo, &q->yhi,
                       &q->y0,  &q->d,    &q->diag,  &q->diag_saved, &q->xt};
    for (size_t i = 0; i < sizeof vecs / sizeof *vecs; i++)
        *vecs[i] = calloc((size_t)n, sizeof(double));
    q->curv = calloc((size_t)nc, sizeof *q->curv);
    q->scale = calloc((size_t)nc, sizeof *q->scale);
    int ok = q->curv && q->scale;
    for (size_t i = 0; i < sizeof vecs / sizeof *vecs; i++)
        ok = ok && *vecs[i];
    if (!ok)
        return vs_error_set(q->err, VS_ERR_MEMORY, "dynamic-q: out of memory");
    if ((st = vs_optim_point_alloc(&q->cur, &q->ev, q->err)) != VS_OK)
        return st;
    return vs_optim_point_alloc(&q->trial, &q->ev, q->err);
}

/* Choice 6: x0 into the bounds and above the floor (into xt); choice 3: ρ(0). */
static void start_point(dynq *q, const double *x0)
{
    const vs_optim_problem *p = q->p;
    for (int k = 0; k < q->n; k++) {
        double lo = p->lower ? p->lower[k] : -INFINITY, hi = p->upper ? p->upper[k] : INFINITY;
        double x = fmin(fmax(x0[k], lo), hi);
        q->xt[k] = fmax(x, p->floor);
        q->range[k] = hi - fmax(lo, p->floor);
        q->rho0[k] = q->o->delta * fmax(1.0, fabs(q->xt[k]));
        if (isfinite(q->range[k]) && q->range[k] > 0)
            q->rho0[k] = fmin(q->rho0[k], 0.5 * q->range[k]);
        if (!(q->rho0[k] > 0)) /* a fixed variable (lower = upper) */
            q->rho0[k] = 1e-300;
        q->rho[k] = q->rho0[k];
    }
}

/* The first iterate with its gradient (step 0 of the history); the
 * evaluation limit before it is an error, not a stop. */
static vs_status first_iterate(dynq *q, stop_kind *stop)
{
    vs_status st = evaluate(q, q->xt, 1, &q->cur, stop);
    if (st != VS_OK)
        return st;
    if (*stop == STOP_LIMIT)
        return vs_error_set(q->err, VS_ERR_INPUT, "dynamic-q: %s before the first gradient",
                            q->limit_message);
    if ((st = report(q, &q->cur, stop)) != VS_OK)
        return st;
    q->fref[q->n_fref++] = q->cur.f;
    return VS_OK;
}

/* The trial point xt from the subproblem, with choice 8's stop tests on a
 * short step: a short step ends the run only when the LINEAR model (f's
 * curvature at its floor) predicts no relative decrease above εf within
 * the move limits, or the move limits have collapsed; otherwise f's
 * curvature was overestimated and is relaxed. *t is the subproblem's
 * step fraction, *rel the step's relative length. */
static vs_status propose_trial(dynq *q, double tau, double *t, double *rel, stop_kind *stop)
{
    const int n = q->n;
    const double eps_f = q->o->eps_f;
    double fpred = 0;
    double xn = 1 + vs_vec_norm(q->cur.x, n);
    vs_status st;
    for (;;) {
        if ((st = solve_subproblem(q, q->xt, t, &fpred)) != VS_OK)
            return st;
        double dx = 0;
        for (int k = 0; k < n; k++)
            dx += (q->xt[k] - q->cur.x[k]) * (q->xt[k] - q->cur.x[k]);
        *rel = sqrt(dx) / xn;
        if (*rel >= q->o->eps_x)
            return VS_OK;
        /* an infeasible iterate takes its short (restoration) step */
        if (violation(q, &q->cur) > tau && *rel > RESTORE_MIN)
            return VS_OK;
        if (vs_vec_norm(q->rho, n) / xn < RHO_MIN * q->o->eps_x) {
            *stop = STOP_RHO;
            return VS_OK;
        }
        double afloor = curv_floor(q);
        if (diag_max(q) <= afloor * (1 + 1e-12)) { /* this was the linear model */
            if (fabs(q->cur.f - fpred) / (1 + fabs(q->cur.f)) < LIN_TOL * eps_f)
                *stop = STOP_STEP;
            return VS_OK; /* else: a short step that still promises a decrease */
        }
        memcpy(q->diag_saved, q->diag, (size_t)n * sizeof *q->diag);
        double a_saved = q->curv[0];
        q->curv[0] = afloor;
        for (int k = 0; k < n; k++)
            q->diag[k] = afloor;
        if ((st = solve_subproblem(q, q->xt, t, &fpred)) != VS_OK)
            return st;
        if (fabs(q->cur.f - fpred) / (1 + fabs(q->cur.f)) < LIN_TOL * eps_f) {
            *stop = STOP_STEP; /* stationary: even the linear model sees nothing */
            return VS_OK;
        }
        q->curv[0] = fmax(afloor, a_saved * RELAX);
        for (int k = 0; k < n; k++)
            q->diag[k] = fmax(afloor, q->diag_saved[k] * RELAX);
    }
}

/* Evaluate the trial point, decide its acceptance (choice 5, against the
 * largest of the last NONMONOTONE iterates' f) and count the stall test
 * (choice 8). *acc is set unless the evaluation limit stopped the run. */
static vs_status judge_trial(dynq *q, double tau, double rel, int *acc, stop_kind *stop)
{
    const double eps_f = q->o->eps_f;
    double best_before = answer(q)->f;
    q->step++;
    vs_status st = evaluate(q, q->xt, 1, &q->trial, stop);
    if (st != VS_OK || *stop == STOP_LIMIT)
        return st;
    double vt = violation(q, &q->trial), vc = violation(q, &q->cur);
    double fmaxref = -INFINITY;
    for (int i = 0; i < q->n_fref; i++)
        fmaxref = fmax(fmaxref, q->fref[i]);
    *acc = accept(vt, q->trial.f, vc, fmaxref, tau, violation_allowance(q, q->xt));
    if ((st = report(q, &q->trial, stop)) != VS_OK)
        return st;
    if (answer(q)->f < best_before - eps_f * (1 + fabs(best_before)) ||
        (!q->o->spherical && rel > STALL_STEP))
        q->stalled = 0;
    else if (++q->stalled >= STALL_ITERATIONS)
        *stop = STOP_STALL;
    return VS_OK;
}

/* A rejected trial point: its values feed the constraint models (choice
 * 2) and the move limits shrink (choice 3). */
static void reject_trial(dynq *q, double t)
{
    q->rejections++;
    update_curvatures(q, &q->trial, 1);
    for (int k = 0; k < q->n; k++)
        q->rho[k] *= SHRINK * fmin(1.0, t);
    q->f_small = 0;
}

/* An accepted trial point becomes the iterate: the reference values
 * (choice 5), the curvatures (choice 1), the move limits (choice 3) and
 * the relative-change-in-f test (choice 8). */
static void accept_trial(dynq *q, double t, stop_kind *stop)
{
    double fc = q->cur.f;
    if (q->n_fref < NONMONOTONE)
        q->fref[q->n_fref++] = q->trial.f;
    else {
        memmove(q->fref, q->fref + 1, (NONMONOTONE - 1) * sizeof *q->fref);
        q->fref[NONMONOTONE - 1] = q->trial.f;
    }
    /* the new iterate; the old one becomes xᵖ of the curvature formula */
    vs_optim_point tmp = q->cur;
    q->cur = q->trial;
    q->trial = tmp;
    update_curvatures(q, &q->trial, 0);
    for (int k = 0; k < q->n; k++)
        if (t > GROW_AT)
            q->rho[k] = fmin(q->rho[k] * GROW, GROW_MAX * q->rho0[k]);
    for (int k = 0; k < q->n; k++)
        if (isfinite(q->range[k]) && q->range[k] > 0)
            q->rho[k] = fmin(q->rho[k], q->range[k]);
    if (fabs(q->cur.f - fc) / (1 + fabs(fc)) < q->o->eps_f) {
        if (++q->f_small >= F_TEST_COUNT)
            *stop = STOP_FTOL;
    } else {
        q->f_small = 0;
    }
}

/* The result: the answer is the best point by design (choice 5, no
 * `last`), one phase summary (choice 9). */
static void finish(dynq *q, stop_kind stop)
{
    vs_optim_result *res = q->res;
    char how[VS_ERROR_MSG_MAX];
    if (stop == STOP_LIMIT)
        snprintf(how, sizeof how, "iteration %d: %.120s", q->step, q->limit_message);
    else
        snprintf(how, sizeof how, "iteration %d: %s", q->step, stop_text(stop));
    vs_optim_result_finish(res, &q->ev, NULL,
                           stop == STOP_STEP || stop == STOP_RHO || stop == STOP_FTOL ||
                               stop == STOP_STALL,
                           how);
    res->n_phases = 1;
    vs_optim_phase *ph = &res->phases[0];
    memset(ph, 0, sizeof *ph);
    ph->phase = 0;
    ph->steps = q->step;
    ph->restarts = q->rejections;
    ph->evaluations = q->ev.evaluations;
    double rmax = 0;
    for (int k = 0; k < q->n; k++)
        rmax = fmax(rmax, q->rho[k]);
    ph->delta = rmax;
    const vs_optim_point *ans = answer(q);
    ph->F = ph->f = ans->f;
    ph->grad_norm = ans->has_gradient ? vs_vec_norm(ans->df, q->n) : NAN;
    ph->max_violation = res->max_violation;
    snprintf(ph->stop, sizeof ph->stop, "%s", stop_text(stop));
}

vs_status vs_optim_dynq(const vs_optim_problem *p, const double *x0, const vs_optim_options *o,
                        vs_optim_result *res, vs_error *err)
{
    dynq q;
    memset(&q, 0, sizeof q);
    q.p = p;
    q.o = o;
    q.res = res;
    q.err = err;
    q.n = p->n;
    q.m = p->m;
    q.r = p->r;
    stop_kind stop = STOP_NONE;
    vs_status st = vs_optim_eval_init(&q.ev, p, o, err);
    if (st != VS_OK)
        return st;
    if ((st = dynq_alloc(&q)) != VS_OK)
        goto out;
    start_point(&q, x0);
    if ((st = first_iterate(&q, &stop)) != VS_OK)
        goto out;
    const double tau = o->feasibility * VS_OPTIM_AIM; /* optim.h */
    while (stop == STOP_NONE) {
        if (q.step >= o->max_steps) {
            stop = STOP_STEPS;
            break;
        }
        double t = 0, rel = 0;
        int acc = 0;
        if ((st = propose_trial(&q, tau, &t, &rel, &stop)) != VS_OK)
            goto out;
        if (stop != STOP_NONE)
            break;
        if ((st = judge_trial(&q, tau, rel, &acc, &stop)) != VS_OK)
            goto out;
        /* a stop by the progress callback still takes the point's
         * acceptance into the iterate and the move limits */
        if (stop == STOP_LIMIT || stop == STOP_STALL)
            break;
        if (acc)
            accept_trial(&q, t, &stop);
        else
            reject_trial(&q, t);
    }
    finish(&q, stop);
out:
    res->evaluations = q.ev.evaluations;
    res->gradients = q.ev.gradients;
    dynq_free(&q);
    return st;
}
