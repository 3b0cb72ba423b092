/* optim_lfopc.c — LFOP (Snyman 1982, 1983) and LFOPC (Snyman 2000) per
 * docs/theory/optimisers.md, with the thesis's defaults (Fig. 4.6): xmu 100, xmumax 1e4,
 * εx 1e-3, εg 1e-5, δ 1, 1000 steps per phase; m = 3, δ1 = 0.001, j = 2.
 *
 * LFOP follows a unit particle in the force field a = −∇F with the
 * leap-frog scheme x_{k+1} = x_k + v_k·Δt, v_{k+1} = v_k + a_{k+1}·Δt and
 * takes energy out when ‖v‖ falls (interference). LFOPC applies it to the
 * penalty function P(x, μ) = f + Σ μ·h² + Σ β_j·g_j² in three phases:
 * μ0 = xmu, μ1 = xmumax, then μ1·(Σ h² + Σ_active g²) alone.
 *
 * Choices where the public descriptions disagree (docs/theory/optimisers.md, LFOP; each
 * chosen and documented here):
 *  - Interference: the midpoint is taken between the rejected point and the
 *    last ACCEPTED point x_k, and the averaged velocity (v_{k+1} + v_k)/4
 *    becomes the velocity the trajectory continues from, so step 8 is
 *    v_{k+1} = v_k(averaged) + a(midpoint)·Δt. (The literal text assigns
 *    v_{k+1} and then overwrites it at step 8, which would make the
 *    averaging dead code.) Repeated interference therefore bisects back
 *    towards the last point where the energy was still rising.
 *  - The s >= m test uses x_{k−1}, v_{k−1} of the last accepted step; it
 *    moves x_k without a new gradient (the next step's gradient is taken at
 *    the new x_{k+1} anyway).
 *
 * Deviations from the literal algorithm, each measured on the
 * Hock–Schittkowski problems of tests/c/test_optim.c (options.literal = 1
 * switches all of them off):
 *  1. The s >= m halving runs at every step, not only on step-limited ones
 *     (docs/theory/optimisers.md, LFOP, measure 1): an oscillation across a narrow penalty
 *     valley is not always step-limited.
 *  2. Phase 1 uses δ/10 (docs/theory/optimisers.md, measure 2): μ is 100 times larger, so the penalty
 *     valley is 10 times narrower and full-length steps only bounce.
 *  3. Phase 2 starts with δ2 = 2·max(|c_j|/‖∇c_j‖) over the active
 *     constraints c (the distance to them, linearised), εx scaled by δ2/δ
 *     (measure 3): with the phase-1 step it jumps across the constraint it
 *     should land on.
 *  4. Each phase returns the lowest-F point of its trajectory, not the last
 *     one: the trajectory is not monotone, F is known at every point for
 *     free, and the last point after an interference can be worse.
 *  5. Restarts: when a phase stops on the step criterion while ‖∇F‖ is
 *     still above εg, LFOP is restarted from the best point with a fresh
 *     Δt and with δ and εx divided by 10 (up to 5 times per phase; after
 *     the first, only while a restart still lowers F). The thesis's
 *     εx = 1e-3 is an absolute step: once interference and Δt halvings
 *     have made the steps short, a phase otherwise ends far from its
 *     minimum in any curved valley (HS38, HS6, HS12 ended with ‖∇F‖ ~ 0.1–8).
 *  6. Phase 2 also keeps the one-sided penalty of the constraints that are
 *     NOT active: moving onto the active set must not push the point
 *     through another constraint (A.7 alone ignores them).
 *  7. The step criterion is only tested on accepted steps: after an
 *     interference the midpoint is, by construction, close to x_k, and a
 *     literal test there ends phases at the first bisection below εx —
 *     unless STUCK_INTERFERENCES interferences came in a row: then the
 *     particle cannot leave x_k and the phase ends there (on the demo
 *     study, a noisy ΔX = 0.05 gradient otherwise halved towards one point
 *     for the remaining 980 steps of phase 0).
 *  8. If phase 2 ends with a violation above options.feasibility ×
 *     VS_OPTIM_AIM (optim.h), a few
 *     Gauss–Newton projection steps x ← x − J⁺c onto the active set follow
 *     (the same gradients, one evaluation each); reported as phase 2 steps.
 * 10. Wall bounces: when F rises by more than 4 × the kinetic energy
 *     ½‖v_k‖² the particle had, the step was not motion but an unstable
 *     integration step into a steep penalty wall; the energy test is then
 *     fooled (the wall's huge gradient INCREASES ‖v‖), and the step limit
 *     throws the particle a full δ back out: on HS12 and HS65 that was a
 *     limit cycle of 1000 steps. Such a step is treated as an interference
 *     with v_k/2 (not the kicked velocity) and Δt halved.
 *  9. The trajectory is held inside the box [max(lower, floor), upper]
 *     (optim.h): components beyond a wall are put on it and their velocity
 *     into the wall is removed.
 * 11. At a wall, the force component into it is the wall's reaction
 *     (wall_reaction): not motion, and not counted in ‖∇F‖.
 * 12. The bounds are walls, as the 2·ΔX floor is (9, 11), not the penalty
 *     constraints of the thesis (A.5: bounds as g_j with exact gradients
 *     in P). With penalties the trajectory crosses an active bound by
 *     about |∂f/∂x|/2μ and is evaluated there (on the demo study with
 *     bounds 0.12, 115 of 309 simulations lay below 0.12, and phases 1
 *     and 2 crept along the bound); a simulation outside the user's range
 *     may not even be meaningful. Measured with walls: the demo took 81
 *     simulations instead of 309 (7 variables: 112 instead of 936; the
 *     Okapi belgian30 study 1 211 instead of 4 403), optima equal to
 *     0.1 %; on the 8 OPTIMISER.md problems 5 042 evaluations instead of
 *     8 861, and the HS pass rates are unchanged. The bound rows stay in the
 *     inequality set (always <= 0 now, so they never add to P or enter
 *     the active set). Unlike the other deviations this holds with
 *     options.literal too: it is the evaluation layer's guarantee.
 * 13. Stopping in the noise (noise_stop): with gradients differenced at an
 *     absolute ΔX (simulations), ‖∇F‖ ≤ εg and the step tolerance are never
 *     met near the optimum: the noisy force keeps the particle moving, and
 *     phases ran to max_steps creeping along the active bounds (the Okapi
 *     belgian30 study: 1 477 simulations, 9 429 with the bounds as
 *     penalties). The noise of F at the ΔX scale is measured on the
 *     trajectory (the trapezoidal residual of accepted steps no longer
 *     than 2·ΔX; noise_meter) and a phase ends when NOISE_STEPS accepted
 *     steps in a row promised, by the linear model aᵀd, a decrease below
 *     it. Measured with the default options: belgian30 231 simulations
 *     (F 11.144, 0.2 % above the long run's 11.120), the two-variable demo
 *     39 instead of 81 (F equal to 0.04 %); on the HS problems (relative
 *     step) it is off, so their results are unchanged. options.noise > 0
 *     gives the level, < 0 switches the test off.
 * 14. Constraint scaling (fix_scales): each constraint enters P as
 *     μ·(s_j·c_j)² with s_j = 1/max(1, ‖∇c_j‖), fixed in each phase where
 *     c_j first enters the penalty (an equality at the phase's start, an
 *     inequality at its first violated point, where its term is still
 *     about zero, so F stays one function along the trajectory). The
 *     penalty valley's curvature across c_j = 0 is 2μ‖∇c_j‖², and LFOP's
 *     stable Δt and the step along the valley shrink with it: in the
 *     collection's units HS18 (x1·x2 ≥ 25, ‖∇c‖ ≈ 16 at x*), HS34 (≈ 10)
 *     and HS100 (≈ 96) made the valleys 250 to 9 000 times narrower than
 *     a unit-gradient constraint's, and all three ran phases 0 and 1 to
 *     their 1 000 steps (they passed with max_steps 3 000–5 000). Scaled,
 *     the three pass with default options; 41 of the 44 HS problems with
 *     forward differences instead of 38, in 68 401 evaluations instead of
 *     121 721. Only gradients above 1 are scaled (s ≤ 1): a constraint
 *     with a small gradient keeps its weight, and the vehicle layer's
 *     constraints, already scaled by their limits, change little (the
 *     realistic seven-variable study: 408 simulations instead of 1 416, F
 *     0.5 % higher). Dynamic-Q's subproblems are scaled already (‖∇c̃‖ ≈ 1).
 * 15. A trial point stops a phase on the gradient test only when it is the
 *     best point of the phase: with 14 the first step of HS24 landed on the
 *     plateau x2 = 0, where f ∝ x2³ has no gradient, above the start.
 * 16. Saddle escapes (saddle_probe; options.saddle escapes per phase,
 *     default 2, 0 off): the gradient and step tests find a stationary
 *     point of F, not a minimum. HS33's start (0, 0, 3) lies on the plane
 *     x2 = 0 on which every x2-derivative vanishes, so the trajectory never
 *     left it and ended at the KKT point (0, 0, 2), f = −4, where f falls
 *     as x2²/4 along the sphere constraint. When phase 0 or 1 (F with f)
 *     ends on one of those two tests, F is probed at x ± h·e_i, h =
 *     max(10 εx, ΔX), in the box (≤ 2n evaluations, no gradients), and a
 *     probe lower than F(x) by more than tol that is also lower than the
 *     first-order model F(x) + ∇Fᵀd by more than tol (negative curvature,
 *     not an unconverged point) restarts the phase from the lowest such
 *     probe. tol: the restarts' relative gain 1e-10·max(1, |F|), or where F
 *     is noisy (deviation 13's conditions) 4 × its noise measured in the
 *     phase, and no probe at all while that is unmeasured, so noise is not
 *     taken for a way down. Measured (forward differences): HS33 reaches
 *     f* = −4.5858 (1 630 evaluations instead of 436), 42 of the 44 HS
 *     problems instead of 41, 70 012 evaluations instead of 68 401 (the
 *     other 43 problems +0.6 %, the probes alone; same results); the four
 *     vehicle studies unchanged (their phases end on the noise test, or
 *     before the noise is measured). Off in Dynamic-Q's subproblems
 *     (optim_dynq.c).
 * Also: the velocity is scaled down so that no step exceeds δ even when Δt
 * was just magnified (the literal order limits before magnifying). */
#include "optim_lfopc.h"
#include "optim_vec.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define LFOP_M 3          /* consecutive non-descent steps before Δt is halved */
#define LFOP_DELTA1 0.001 /* time-step magnification increment                */
#define LFOP_J 2          /* interferences before the velocity is zeroed      */
/* Consecutive interferences after which a midpoint closer than eps_x to the
 * last accepted point does stop the phase (deviation 7): the particle is
 * stuck there (a noisy finite-difference gradient pointing up a valley
 * wall), and without this it would halve towards that point until
 * max_steps. */
#define STUCK_INTERFERENCES 8
#define LFOP_RESTARTS 5    /* deviation 5                                      */
#define RESTART_SHRINK 10  /* δ and εx divided by this at each restart         */
#define RESTART_GAIN 1e-10 /* a restart must lower F by this (relative)        */
#define WALL_FACTOR 4      /* deviation 10: F may rise by at most 4 × ½‖v_k‖²  */
#define NOISE_WINDOW 8     /* deviation 13: residuals in the noise estimate    */
#define NOISE_MIN 4        /* ... needed before the test is made               */
#define NOISE_STEPS 3      /* accepted steps in a row below the noise: stop     */
#define NOISE_SCALE 2      /* residuals only of steps <= 2 ΔX long             */
#define SADDLE_STEP 10     /* ... probes at ±max(10 εx, ΔX) along each axis    */
#define SADDLE_NOISE 4     /* ... a probe must gain 4 × the noise of F          */

typedef enum { STOP_NONE, STOP_GRADIENT, STOP_STEP, STOP_NOISE, STOP_STEPS, STOP_LIMIT, STOP_USER } stop_kind;

static const char *stop_text(stop_kind s)
{
    switch (s) {
    case STOP_GRADIENT: return "gradient norm <= eps_g";
    case STOP_STEP: return "step < eps_x";
    case STOP_NOISE: return "predicted gain below the noise of F";
    case STOP_STEPS: return "max_steps reached";
    case STOP_LIMIT: return "evaluation limit reached";
    case STOP_USER: return "stopped by the progress callback";
    default: return "";
    }
}

typedef struct lfopc {
    const vs_optim_problem *p;
    const vs_optim_options *o;
    vs_optim_result *res;
    vs_optim_eval ev;
    int n, mb, r;
    int phase;
    double mu;
    int with_f;     /* phases 0 and 1: F includes f                       */
    int *active;    /* phase 2: the active inequalities (mb flags)        */
    int step;       /* counts on through the phases, as in lfopc.out      */
    int phase_steps;
    int noise_on;   /* deviation 13 applies (finite differences, ΔX > 0)  */
    double noise;   /* the phase's last noise estimate of F (deviation 13) */
    int escapes;    /* deviation 16: saddle escapes in this phase         */
    double *sg, *sh; /* deviation 14: each constraint's scale (0: not yet) */
    vs_error *err;
    char limit_message[VS_ERROR_MSG_MAX];
} lfopc;

/* ---- the penalty function ----------------------------------------------------- */

/* Weight of inequality j at value g in the current phase. */
static double weight(const lfopc *c, int j, double g)
{
    if (c->with_f)
        return g > 0 ? c->mu : 0;
    if (c->active[j])
        return c->mu;
    return (!c->o->literal && g > 0) ? c->mu : 0; /* deviation 6 */
}

/* The square of a constraint's scale (deviation 14; 1 while not yet set). */
static double scale2(double s)
{
    return s > 0 ? s * s : 1;
}

/* Deviation 14: a constraint's scale is fixed when it first enters the
 * penalty in a phase (an equality at once, an inequality at its first
 * violated point), from its gradient there: 1/max(1, ‖∇c‖), so that μ·(s·c)²
 * measures the violation as a distance. Fixing it where the term is still
 * (nearly) zero keeps F one function along the trajectory, as the energy
 * test needs. */
static void fix_scales(lfopc *c, const vs_optim_point *pt)
{
    if (c->o->literal)
        return;
    for (int j = 0; j < c->r; j++)
        if (!(c->sh[j] > 0))
            c->sh[j] = 1 / fmax(1.0, vs_vec_norm(pt->dh + (size_t)j * c->n, c->n));
    for (int j = 0; j < c->mb; j++)
        if (!(c->sg[j] > 0) && pt->g[j] > 0 && isfinite(pt->g[j]))
            c->sg[j] = 1 / fmax(1.0, vs_vec_norm(pt->dg + (size_t)j * c->n, c->n));
}

/* A new phase: every scale is fixed afresh (deviation 14). */
static void reset_scales(lfopc *c)
{
    for (int j = 0; j < c->r; j++)
        c->sh[j] = 0;
    for (int j = 0; j < c->mb; j++)
        c->sg[j] = 0;
}

/* F at pt and, into a, −∇F (pt must then have gradients); a NULL: F only. */
static double penalty(const lfopc *c, const vs_optim_point *pt, double *a)
{
    const int n = a ? c->n : 0;
    double F = c->with_f ? pt->f : 0;
    for (int i = 0; i < n; i++)
        a[i] = c->with_f ? -pt->df[i] : 0;
    for (int j = 0; j < c->r; j++) {
        double h = pt->h[j], w = c->mu * scale2(c->sh[j]);
        F += w * h * h;
        for (int i = 0; i < n; i++)
            a[i] -= 2 * w * h * pt->dh[(size_t)j * n + i];
    }
    for (int j = 0; j < c->mb; j++) {
        double g = pt->g[j], w = weight(c, j, g) * scale2(c->sg[j]);
        if (w == 0 || !isfinite(g))
            continue;
        F += w * g * g;
        for (int i = 0; i < n; i++)
            a[i] -= 2 * w * g * pt->dg[(size_t)j * n + i];
    }
    return F;
}

/* Evaluate pt at x, with gradients when `gradient`; a limit or a callback
 * failure ends the phase (STOP_LIMIT) or the run (returned status). */
static vs_status evaluate_at(lfopc *c, const double *x, int gradient, vs_optim_point *pt,
                             stop_kind *stop)
{
    vs_error e2;
    vs_status st = vs_optim_eval_point(&c->ev, x, gradient, pt, &e2);
    if (st == VS_OK) {
        if (gradient)
            fix_scales(c, pt);
        return VS_OK;
    }
    if (c->ev.limit_hit) {
        snprintf(c->limit_message, sizeof c->limit_message, "%s", e2.message);
        *stop = STOP_LIMIT;
        return VS_OK;
    }
    if (c->err)
        *c->err = e2;
    return st;
}

static vs_status evaluate(lfopc *c, const double *x, vs_optim_point *pt, stop_kind *stop)
{
    return evaluate_at(c, x, 1, pt, stop);
}

/* Record a step in the history and tell the progress callback. */
static vs_status report(lfopc *c, const vs_optim_point *pt, double F, double gnorm, double dt,
                        stop_kind *stop)
{
    vs_optim_progress_info info = {
        .method = "lfopc", .phase = c->phase, .step = c->step, .n = c->n, .x = pt->x,
        .f = pt->f, .F = F, .grad_norm = gnorm, .dt = dt,
        .max_violation = vs_optim_point_violation(&c->ev, pt), .evaluations = c->ev.evaluations};
    vs_optim_progress_best(&c->ev, &info);
    if (c->o->keep_history) {
        vs_status st = vs_optim_result_add_step(c->res, &info, c->err);
        if (st != VS_OK)
            return st;
    }
    if (c->p->progress && c->p->progress(c->p->progress_user, &info) != 0) {
        c->res->stopped = 1;
        *stop = STOP_USER;
    }
    return VS_OK;
}

/* Scratch vectors of one LFOP run. */
typedef struct lfop_work {
    double *v, *vnew, *vprev, *xk, *xprev, *xnew, *ak, *anew;
    vs_optim_point cur, trial, best;
} lfop_work;

static void work_free(lfop_work *w)
{
    free(w->v);
    free(w->vnew);
    free(w->vprev);
    free(w->xk);
    free(w->xprev);
    free(w->xnew);
    free(w->ak);
    free(w->anew);
    vs_optim_point_free(&w->cur);
    vs_optim_point_free(&w->trial);
    vs_optim_point_free(&w->best);
}

static vs_status work_alloc(lfop_work *w, const lfopc *c, vs_error *err)
{
    memset(w, 0, sizeof *w);
    const size_t n = (size_t)c->n;
    double **vecs[] = {&w->v, &w->vnew, &w->vprev, &w->xk, &w->xprev, &w->xnew, &w->ak, &w->anew};
    for (size_t i = 0; i < sizeof vecs / sizeof *vecs; i++)
        if (!(*vecs[i] = calloc(n, sizeof(double)))) {
            work_free(w);
            return vs_error_set(err, VS_ERR_MEMORY, "lfopc: out of memory");
        }
    vs_status st = vs_optim_point_alloc(&w->cur, &c->ev, err);
    if (st == VS_OK)
        st = vs_optim_point_alloc(&w->trial, &c->ev, err);
    if (st == VS_OK)
        st = vs_optim_point_alloc(&w->best, &c->ev, err);
    if (st != VS_OK)
        work_free(w);
    return st;
}

/* Deviations 11, 12: the floor and the bounds are walls. At one, the part
 * of the force −∇F that pushes into it is taken by the wall (a reaction),
 * so it neither drives the particle nor counts in the gradient-norm test.
 * Without this, a design variable whose penalised optimum lies below 2·ΔX
 * (an active lower bound with μ = 100 lets it sink by |∂f/∂x|/2μ) kept
 * phase 0 running to max_steps: the demo's seven-variable study spent
 * 8 008 simulations there. */
static void wall_reaction(const lfopc *c, const double *x, double *a)
{
    const double *lo = c->ev.lo, *hi = c->ev.hi;
    for (int i = 0; i < c->n; i++) {
        if (a[i] < 0 && x[i] <= lo[i] + 1e-12 * (1 + fabs(lo[i])))
            a[i] = 0;
        if (a[i] > 0 && x[i] >= hi[i] - 1e-12 * (1 + fabs(hi[i])))
            a[i] = 0;
    }
}

/* Deviation 9: a new position beyond a wall is put on it, and the velocity
 * component into the wall is dropped. */
static void hold_in_box(const lfopc *c, double *x, double *v)
{
    const double *lo = c->ev.lo, *hi = c->ev.hi;
    for (int i = 0; i < c->n; i++) {
        if (x[i] < lo[i]) {
            x[i] = lo[i];
            if (v[i] < 0)
                v[i] = 0;
        }
        if (x[i] > hi[i]) {
            x[i] = hi[i];
            if (v[i] > 0)
                v[i] = 0;
        }
    }
}

/* F at pt and, into a, the force that drives the particle: −∇F less the
 * walls' reactions. */
static double force(const lfopc *c, const vs_optim_point *pt, double *a)
{
    double F = penalty(c, pt, a);
    wall_reaction(c, pt->x, a);
    return F;
}

/* Deviation 13: the noise of F at the ΔX scale, measured on the
 * trajectory for free. Over an accepted step d = x_{k+1} − x_k the
 * trapezoidal rule F_{k+1} − F_k = −½(a_k + a_{k+1})ᵀd is exact for a
 * quadratic, so its residual is third order in ‖d‖ for a smooth F; with
 * F from simulations and a ΔX-differenced gradient it is the jitter of F
 * (and the gradient's noise times the step). Only steps up to
 * NOISE_SCALE·ΔX long count: on longer ones the third-order term of a
 * smooth but curved F dominates (the realistic demo study's first steps of
 * length δ = 1 had residuals of 1.7 against a jitter of ~0.01). The
 * estimate is the median |residual| of the last NOISE_WINDOW such steps
 * (options.noise > 0 fixes it instead). */
typedef struct noise_meter {
    double r[NOISE_WINDOW];
    int count, low;
} noise_meter;

static double noise_level(const lfopc *c, const noise_meter *nm)
{
    if (c->o->noise > 0)
        return c->o->noise;
    int k = nm->count < NOISE_WINDOW ? nm->count : NOISE_WINDOW;
    if (k < NOISE_MIN)
        return 0;
    double v[NOISE_WINDOW];
    memcpy(v, nm->r, (size_t)k * sizeof *v);
    for (int i = 1; i < k; i++) /* insertion sort: k <= 8 */
        for (int j = i; j > 0 && v[j - 1] > v[j]; j--) {
            double t = v[j];
            v[j] = v[j - 1];
            v[j - 1] = t;
        }
    return k % 2 ? v[k / 2] : 0.5 * (v[k / 2 - 1] + v[k / 2]);
}

/* After an accepted step from x (force a, value F) to xn (an, Fn): record
 * the residual; return 1 when NOISE_STEPS steps in a row promised (by the
 * linear model, aᵀd) a gain below the noise. */
static int noise_stop(lfopc *c, noise_meter *nm, const double *x, const double *a, double F,
                      const double *xn, const double *an, double Fn)
{
    double lin = 0, trap = 0, dd = 0;
    for (int i = 0; i < c->n; i++) {
        double d = xn[i] - x[i];
        lin += a[i] * d;
        trap += 0.5 * (a[i] + an[i]) * d;
        dd += d * d;
    }
    if (sqrt(dd) <= NOISE_SCALE * c->p->fd_step)
        nm->r[nm->count++ % NOISE_WINDOW] = fabs(Fn - F + trap);
    double sigma = noise_level(c, nm);
    if (!(sigma > 0))
        return 0;
    c->noise = sigma; /* the phase's latest estimate (deviation 16 reuses it) */
    nm->low = lin < sigma ? nm->low + 1 : 0;
    return nm->low >= NOISE_STEPS;
}

/* The state of one LFOP trajectory besides its vectors (lfop_work). */
typedef struct lfop_state {
    double dt, p;       /* time step and its magnification                   */
    double Fbest, Fk;   /* lowest F seen; F at the current position x_k      */
    int interferences;  /* in a row since the last accepted step             */
    int s, j;           /* non-descent steps in a row; LFOP's j              */
    int accepted_step;  /* the trial is the first from x_k (no midpoint yet) */
    noise_meter nm;
} lfop_state;

/* The particle at `start` with its first velocity (a step of length δ/10);
 * returns 1 when the start already passes the gradient test. */
static int lfop_begin(lfopc *c, lfop_work *w, const vs_optim_point *start, double delta,
                      lfop_state *ls)
{
    const int n = c->n;
    vs_optim_point_copy(&w->cur, start, &c->ev);
    vs_optim_point_copy(&w->best, start, &c->ev);
    double F = force(c, &w->cur, w->ak);
    double an = vs_vec_norm(w->ak, n);
    memset(ls, 0, sizeof *ls);
    ls->Fbest = ls->Fk = F;
    if (an <= c->o->eps_g)
        return 1;
    ls->dt = sqrt(delta / (5 * an)); /* first step of length δ/10 */
    for (int i = 0; i < n; i++) {
        w->v[i] = 0.5 * w->ak[i] * ls->dt;
        w->xk[i] = w->cur.x[i];
        w->xprev[i] = w->xk[i];
        w->vprev[i] = w->v[i];
    }
    ls->j = LFOP_J;
    ls->p = 1;
    return 0;
}

/* Step control (the step limit δ, the magnification of Δt, deviation 1's
 * halving) and the new position xnew, held in the box. */
static void lfop_next_position(const lfopc *c, lfop_work *w, double delta, lfop_state *ls)
{
    const int n = c->n, literal = c->o->literal;
    double vn = vs_vec_norm(w->v, n);
    int limited = 0;
    if (vn * ls->dt < delta) {
        ls->p += LFOP_DELTA1;
        ls->dt *= ls->p;
    } else {
        limited = 1;
    }
    if (!literal) {
        vn = vs_vec_norm(w->v, n);
        if (vn * ls->dt > delta) /* limit after the magnification too */
            limited = 1;
    }
    if (limited && vn > 0)
        for (int i = 0; i < n; i++)
            w->v[i] *= delta / (ls->dt * vn);
    if (ls->s >= LFOP_M && (limited || !literal)) { /* deviation 1 */
        ls->dt /= 2;
        for (int i = 0; i < n; i++) {
            w->xk[i] = 0.5 * (w->xk[i] + w->xprev[i]);
            w->v[i] = 0.25 * (w->v[i] + w->vprev[i]);
        }
        ls->s = 0;
    }
    for (int i = 0; i < n; i++)
        w->xnew[i] = w->xk[i] + w->v[i] * ls->dt;
    hold_in_box(c, w->xnew, w->v);
}

/* The trial point accepted (its kinetic energy rose: F fell): it becomes
 * x_k; deviation 13's noise test may stop the run. */
static void lfop_accept(lfopc *c, lfop_work *w, lfop_state *ls, double Fn, stop_kind *stop)
{
    ls->interferences = 0;
    int quiet = c->noise_on && noise_stop(c, &ls->nm, w->xk, w->ak, ls->Fk, w->trial.x, w->anew, Fn);
    ls->Fk = Fn;
    for (int i = 0; i < c->n; i++) {
        w->xprev[i] = w->xk[i];
        w->vprev[i] = w->v[i];
        w->xk[i] = w->trial.x[i];
        w->v[i] = w->vnew[i];
        w->ak[i] = w->anew[i];
    }
    vs_optim_point_copy(&w->cur, &w->trial, &c->ev);
    if (quiet)
        *stop = STOP_NOISE;
}

/* Interference: back to the midpoint, energy out (halved with Δt after an
 * unstable step, deviation 10). */
static void lfop_interfere(const lfopc *c, lfop_work *w, lfop_state *ls, int unstable)
{
    ls->interferences++;
    for (int i = 0; i < c->n; i++) {
        w->xnew[i] = 0.5 * (w->trial.x[i] + w->xk[i]);
        if (unstable)
            w->v[i] = 0.5 * w->v[i];
        else
            w->v[i] = ls->interferences <= ls->j ? 0.25 * (w->vnew[i] + w->v[i]) : 0;
        w->ak[i] = w->anew[i];
    }
    if (unstable)
        ls->dt /= 2;
    if (ls->interferences > ls->j)
        ls->j = 1;
    hold_in_box(c, w->xnew, w->v);
    ls->accepted_step = 0;
}

/* Step 8: the gradient at xnew, the stop tests there, then the point is
 * accepted (*moved) or interferes. */
static vs_status lfop_trial(lfopc *c, lfop_work *w, double eps_x, lfop_state *ls,
                            stop_kind *stop, int *moved)
{
    const int n = c->n, literal = c->o->literal;
    vs_status st = evaluate(c, w->xnew, &w->trial, stop);
    if (st != VS_OK || *stop != STOP_NONE)
        return st;
    c->step++;
    c->phase_steps++;
    double Fn = force(c, &w->trial, w->anew);
    double ann = vs_vec_norm(w->anew, n);
    for (int i = 0; i < n; i++)
        w->vnew[i] = w->v[i] + w->anew[i] * ls->dt;
    if (vs_vec_dot(w->anew, w->ak, n) > 0) {
        ls->s = 0;
    } else {
        ls->s++;
        ls->p = 1;
    }
    if (Fn < ls->Fbest) {
        ls->Fbest = Fn;
        vs_optim_point_copy(&w->best, &w->trial, &c->ev);
    }
    st = report(c, &w->trial, Fn, ann, ls->dt, stop);
    if (st != VS_OK || *stop != STOP_NONE)
        return st;
    double dx = vs_vec_dist(w->trial.x, w->xk, n);
    if (ann <= c->o->eps_g && (literal || Fn <= ls->Fbest)) /* deviation 15 */
        *stop = STOP_GRADIENT;
    else if (dx < eps_x &&
             (ls->accepted_step || literal || ls->interferences >= STUCK_INTERFERENCES))
        *stop = STOP_STEP; /* deviation 7 */
    else if (c->phase_steps >= c->o->max_steps)
        *stop = STOP_STEPS;
    if (*stop != STOP_NONE) {
        vs_optim_point_copy(&w->cur, &w->trial, &c->ev);
        return VS_OK;
    }
    /* deviation 10: a rise of F beyond the kinetic energy the
     * particle had is not motion but a blown-up integration step */
    double vkn = vs_vec_norm(w->v, n);
    int unstable = !literal && Fn - ls->Fk > WALL_FACTOR * 0.5 * vkn * vkn;
    if (!unstable && vs_vec_norm(w->vnew, n) > vs_vec_norm(w->v, n)) { /* kinetic energy rose: F fell */
        lfop_accept(c, w, ls, Fn, stop);
        *moved = 1;
    } else {
        lfop_interfere(c, w, ls, unstable);
    }
    return VS_OK;
}

/* One LFOP run from `start` (evaluated, with gradients), step limit delta,
 * step tolerance eps_x; steps count into c->phase_steps against max_steps.
 * `out` gets the result (best point, or the last one when literal). */
static vs_status lfop_run(lfopc *c, lfop_work *w, const vs_optim_point *start, double delta,
                          double eps_x, vs_optim_point *out, stop_kind *stop)
{
    lfop_state ls;
    *stop = STOP_NONE;
    if (lfop_begin(c, w, start, delta, &ls)) {
        *stop = STOP_GRADIENT;
        vs_optim_point_copy(out, &w->cur, &c->ev);
        return VS_OK;
    }
    while (*stop == STOP_NONE) {
        lfop_next_position(c, w, delta, &ls);
        ls.accepted_step = 1;
        for (int moved = 0; !moved && *stop == STOP_NONE;) {
            vs_status st = lfop_trial(c, w, eps_x, &ls, stop, &moved);
            if (st != VS_OK)
                return st;
        }
    }
    vs_optim_point_copy(out, c->o->literal ? &w->cur : &w->best, &c->ev);
    return VS_OK;
}

/* LFOP with restarts (deviation 5): `pt` is the start (evaluated) and gets
 * the result. */
static vs_status lfop(lfopc *c, lfop_work *w, vs_optim_point *pt, double delta, double eps_x,
                      stop_kind *stop, int *restarts)
{
    *restarts = 0;
    double d = delta, ex = eps_x;
    for (;;) {
        double *a = w->anew;
        double F0 = force(c, pt, a);
        vs_status st = lfop_run(c, w, pt, d, ex, pt, stop);
        if (st != VS_OK || c->o->literal || *stop != STOP_STEP || *restarts >= LFOP_RESTARTS)
            return st;
        double F = force(c, pt, a), gn = vs_vec_norm(a, c->n);
        if (gn <= c->o->eps_g)
            return VS_OK;
        if (*restarts > 0 && !(F < F0 - RESTART_GAIN * fmax(1.0, fabs(F0))))
            return VS_OK;
        if (c->phase_steps >= c->o->max_steps) {
            *stop = STOP_STEPS;
            return VS_OK;
        }
        (*restarts)++;
        d /= RESTART_SHRINK;
        ex /= RESTART_SHRINK;
    }
}

/* Deviation 16: a phase that ends on the gradient or the step test has
 * found a stationary point of F, not necessarily a minimum. From a start on
 * a symmetry plane of the problem (HS33: x0 = (0, 0, 3) on x2 = 0, where
 * every x2-derivative vanishes) the trajectory never leaves the plane and
 * ends at a saddle of F. So F is probed at x ± h·e_i (h = max(SADDLE_STEP
 * εx, ΔX), held in the box; values only, 2n evaluations at most): a probe
 * whose F is lower by more than tol, and lower by more than tol than the
 * first-order model F(x) + ∇Fᵀd predicts (negative curvature along e_i,
 * not merely an unconverged point), is a way down. The best one, evaluated
 * with its gradient, is the new start (*found). Each probe is a step of
 * the history without a gradient (grad_norm NaN; not counted against
 * max_steps), since an evaluated point may become the answer. tol is the larger of the
 * restarts' relative gain and SADDLE_NOISE × the phase's measured noise of
 * F (deviation 13); where F is noisy but its noise not yet measured, no
 * probe is made. */
static vs_status saddle_probe(lfopc *c, lfop_work *w, vs_optim_point *pt, stop_kind *stop,
                              int *found)
{
    const int n = c->n;
    const double *lo = c->ev.lo, *hi = c->ev.hi;
    double *a = w->anew, *xp = w->xnew, *xbest = w->vprev;
    *found = 0;
    double sigma = c->o->noise > 0 ? c->o->noise : c->noise;
    if (c->noise_on && !(sigma > 0))
        return VS_OK;
    double F0 = penalty(c, pt, a); /* −∇F without the walls' reactions */
    double tol = fmax(RESTART_GAIN * fmax(1.0, fabs(F0)), c->noise_on ? SADDLE_NOISE * sigma : 0);
    double h = fmax(SADDLE_STEP * c->o->eps_x, c->p->fd_step), Fbest = F0;
    for (int i = 0; i < n; i++)
        for (int side = -1; side <= 1; side += 2) {
            memcpy(xp, pt->x, (size_t)n * sizeof *xp);
            xp[i] = fmin(fmax(xp[i] + side * h, lo[i]), hi[i]);
            double d = xp[i] - pt->x[i];
            if (fabs(d) < 0.5 * h) /* a wall: no room on this side */
                continue;
            vs_status st = evaluate_at(c, xp, 0, &w->trial, stop);
            if (st != VS_OK || *stop != STOP_NONE)
                return st;
            double Fp = penalty(c, &w->trial, NULL);
            c->step++; /* in the history (it may be the answer), no gradient */
            if ((st = report(c, &w->trial, Fp, NAN, 0, stop)) != VS_OK || *stop != STOP_NONE)
                return st;
            if (Fp < F0 - tol && Fp - F0 + a[i] * d < -tol && Fp < Fbest) {
                Fbest = Fp;
                memcpy(xbest, xp, (size_t)n * sizeof *xbest);
                *found = 1;
            }
        }
    if (!*found)
        return VS_OK;
    vs_status st = evaluate(c, xbest, &w->trial, stop);
    if (st != VS_OK || *stop != STOP_NONE)
        return st;
    c->step++;
    c->phase_steps++;
    vs_optim_point_copy(pt, &w->trial, &c->ev);
    double F = force(c, pt, a);
    return report(c, pt, F, vs_vec_norm(a, n), 0, stop);
}

/* LFOP with restarts, then deviation 16's escapes from saddles (phases 0
 * and 1, where F includes f; not when literal). */
static vs_status lfop_escaping(lfopc *c, lfop_work *w, vs_optim_point *pt, double delta,
                               double eps_x, stop_kind *stop, int *restarts)
{
    vs_status st = lfop(c, w, pt, delta, eps_x, stop, restarts);
    while (st == VS_OK && !c->o->literal && c->with_f && c->escapes < c->o->saddle &&
           (*stop == STOP_GRADIENT || *stop == STOP_STEP)) {
        stop_kind pstop = STOP_NONE;
        int found = 0, more = 0;
        st = saddle_probe(c, w, pt, &pstop, &found);
        if (st != VS_OK || pstop != STOP_NONE) {
            *stop = pstop != STOP_NONE ? pstop : *stop;
            break;
        }
        if (!found)
            break;
        c->escapes++;
        st = lfop(c, w, pt, delta, eps_x, stop, &more);
        *restarts += more;
    }
    return st;
}

/* Report a phase's start point ("START OF PHASE", its step and gradient). */
static vs_status phase_start(lfopc *c, const vs_optim_point *pt, stop_kind *stop)
{
    double *a = malloc((size_t)c->n * sizeof *a);
    if (!a)
        return vs_error_set(c->err, VS_ERR_MEMORY, "lfopc: out of memory");
    double F = force(c, pt, a);
    vs_status st = report(c, pt, F, vs_vec_norm(a, c->n), 0, stop);
    free(a);
    return st;
}

static void phase_summary(lfopc *c, const vs_optim_point *pt, double delta, long evals0,
                          int restarts, stop_kind stop)
{
    vs_optim_result *res = c->res;
    if (res->n_phases >= VS_OPTIM_MAX_PHASES)
        return;
    vs_optim_phase *ph = &res->phases[res->n_phases++];
    double *a = malloc((size_t)c->n * sizeof *a);
    memset(ph, 0, sizeof *ph);
    ph->phase = c->phase;
    ph->steps = c->phase_steps;
    ph->restarts = restarts;
    ph->evaluations = c->ev.evaluations - evals0;
    ph->mu = c->mu;
    ph->delta = delta;
    ph->F = a ? force(c, pt, a) : NAN;
    ph->grad_norm = a ? vs_vec_norm(a, c->n) : NAN;
    ph->f = pt->f;
    ph->max_violation = vs_optim_point_violation(&c->ev, pt);
    for (int j = 0; j < c->mb; j++)
        ph->active += c->active[j];
    if (c->escapes > 0)
        snprintf(ph->stop, sizeof ph->stop, "%s (%d saddle escape%s)", stop_text(stop),
                 c->escapes, c->escapes > 1 ? "s" : "");
    else
        snprintf(ph->stop, sizeof ph->stop, "%s", stop_text(stop));
    free(a);
}

/* Solve the small symmetric positive system A y = b (A n_c × n_c) by
 * Cholesky with a tiny ridge; returns 0 when it fails. */
static int solve_spd(int nc, double *A, double *b)
{
    for (int i = 0; i < nc; i++)
        A[i * nc + i] *= 1 + 1e-12;
    for (int k = 0; k < nc; k++) {
        double d = A[k * nc + k];
        for (int i = 0; i < k; i++)
            d -= A[k * nc + i] * A[k * nc + i];
        if (!(d > 0))
            return 0;
        d = sqrt(d);
        A[k * nc + k] = d;
        for (int r = k + 1; r < nc; r++) {
            double s = A[r * nc + k];
            for (int i = 0; i < k; i++)
                s -= A[r * nc + i] * A[k * nc + i];
            A[r * nc + k] = s / d;
        }
    }
    for (int k = 0; k < nc; k++) {
        double s = b[k];
        for (int i = 0; i < k; i++)
            s -= A[k * nc + i] * b[i];
        b[k] = s / A[k * nc + k];
    }
    for (int k = nc - 1; k >= 0; k--) {
        double s = b[k];
        for (int i = k + 1; i < nc; i++)
            s -= A[i * nc + k] * b[i];
        b[k] = s / A[k * nc + k];
    }
    return 1;
}

/* Deviation 8: Gauss–Newton projection onto the active set (equalities,
 * active and violated inequalities) while the violation exceeds the
 * feasibility tolerance. Keeps a step only when it lowers the violation. */
static vs_status project(lfopc *c, lfop_work *w, vs_optim_point *pt, stop_kind *stop)
{
    const int n = c->n;
    int rows_max = c->r + c->mb;
    int *rows = malloc((size_t)rows_max * sizeof *rows);
    double *J = malloc((size_t)rows_max * n * sizeof *J), *val = malloc((size_t)rows_max * sizeof *val);
    double *A = malloc((size_t)rows_max * rows_max * sizeof *A), *x = malloc((size_t)n * sizeof *x);
    vs_status st = VS_OK;
    if (!rows || !J || !val || !A || !x) {
        st = vs_error_set(c->err, VS_ERR_MEMORY, "lfopc: out of memory");
        goto out;
    }
    for (int it = 0; it < 10 && *stop == STOP_NONE; it++) {
        double viol = vs_optim_point_violation(&c->ev, pt);
        if (viol <= c->o->feasibility * VS_OPTIM_AIM)
            break;
        int nc = 0;
        for (int j = 0; j < c->r; j++) {
            memcpy(J + (size_t)nc * n, pt->dh + (size_t)j * n, (size_t)n * sizeof *J);
            val[nc++] = pt->h[j];
        }
        for (int j = 0; j < c->mb; j++)
            if (c->active[j] || pt->g[j] > 0) {
                memcpy(J + (size_t)nc * n, pt->dg + (size_t)j * n, (size_t)n * sizeof *J);
                val[nc++] = pt->g[j];
            }
        if (nc == 0 || nc > n)
            break;
        for (int a = 0; a < nc; a++)
            for (int b = 0; b < nc; b++)
                A[a * nc + b] = vs_vec_dot(J + (size_t)a * n, J + (size_t)b * n, n);
        if (!solve_spd(nc, A, val))
            break;
        for (int i = 0; i < n; i++) {
            double s = 0;
            for (int a = 0; a < nc; a++)
                s += J[(size_t)a * n + i] * val[a];
            x[i] = pt->x[i] - s;
        }
        st = evaluate(c, x, &w->trial, stop);
        if (st != VS_OK || *stop != STOP_NONE)
            break;
        c->step++;
        c->phase_steps++;
        double *a = w->anew;
        double F = force(c, &w->trial, a);
        st = report(c, &w->trial, F, vs_vec_norm(a, n), 0, stop);
        if (st != VS_OK)
            break;
        if (!(vs_optim_point_violation(&c->ev, &w->trial) < viol))
            break;
        vs_optim_point_copy(pt, &w->trial, &c->ev);
    }
out:
    free(rows);
    free(J);
    free(val);
    free(A);
    free(x);
    return st;
}

/* One phase's LFOP from pt: its start reported, then the run with
 * deviation 5's restarts (not when the callback stopped at the start). */
static vs_status run_phase(lfopc *c, lfop_work *w, vs_optim_point *pt, double delta,
                           double eps_x, stop_kind *stop, int *restarts)
{
    *stop = STOP_NONE;
    reset_scales(c);
    fix_scales(c, pt);
    c->noise = 0;
    c->escapes = 0;
    vs_status st = phase_start(c, pt, stop);
    if (st == VS_OK && *stop == STOP_NONE)
        st = lfop_escaping(c, w, pt, delta, eps_x, stop, restarts);
    return st;
}

/* Phase 0: P(x, μ0) from x0. */
static vs_status phase0(lfopc *c, lfop_work *w, vs_optim_point *pt, const double *x0,
                        stop_kind *stop, int *restarts)
{
    c->phase = 0;
    c->mu = c->o->xmu;
    c->with_f = 1;
    vs_status st = evaluate(c, x0, pt, stop);
    if (st != VS_OK)
        return st;
    if (*stop == STOP_LIMIT)
        return vs_error_set(c->err, VS_ERR_INPUT, "lfopc: %s before the first gradient",
                            c->limit_message);
    if ((st = run_phase(c, w, pt, c->o->delta, c->o->eps_x, stop, restarts)) != VS_OK)
        return st;
    phase_summary(c, pt, c->o->delta, 0, *restarts, *stop);
    return VS_OK;
}

/* Phase 1: P(x, μ1) from x*(μ0), step limit *delta1 (deviation 2); marks
 * the inequalities violated at its end active (for phase 2). */
static vs_status phase1(lfopc *c, lfop_work *w, vs_optim_point *pt, stop_kind *stop,
                        int *restarts, double *delta1, int *n_active)
{
    c->phase = 1;
    c->mu = c->o->xmumax;
    c->phase_steps = 0;
    long evals0 = c->ev.evaluations;
    *delta1 = c->o->literal ? c->o->delta : c->o->delta / 10; /* deviation 2 */
    vs_status st = run_phase(c, w, pt, *delta1, c->o->eps_x, stop, restarts);
    if (st != VS_OK)
        return st;
    *n_active = 0;
    for (int j = 0; j < c->mb; j++)
        *n_active += c->active[j] = pt->g[j] > 0;
    phase_summary(c, pt, *delta1, evals0, *restarts, *stop);
    return VS_OK;
}

/* Deviation 3: phase 2's step limit from the distance to the active
 * constraints at pt, 2·max(|c_j|/‖∇c_j‖), at most delta1. */
static double phase2_delta(const lfopc *c, const vs_optim_point *pt, double delta1)
{
    double d = 0;
    for (int j = 0; j < c->r; j++) {
        double gn = vs_vec_norm(pt->dh + (size_t)j * c->n, c->n);
        if (gn > 0)
            d = fmax(d, fabs(pt->h[j]) / gn);
    }
    for (int j = 0; j < c->mb; j++) {
        double gn = vs_vec_norm(pt->dg + (size_t)j * c->n, c->n);
        if (c->active[j] && gn > 0)
            d = fmax(d, fabs(pt->g[j]) / gn);
    }
    return fmin(delta1, fmax(2 * d, 1e-12));
}

/* Phase 2: μ1·(Σ h² + Σ_active g²) from x*(μ1), then deviation 8's
 * projection onto the constraints. */
static vs_status phase2(lfopc *c, lfop_work *w, vs_optim_point *pt, stop_kind *stop,
                        int *restarts, double delta1)
{
    const vs_optim_options *o = c->o;
    c->phase = 2;
    c->with_f = 0;
    c->phase_steps = 0;
    long evals0 = c->ev.evaluations;
    double delta2 = delta1, eps_x2 = o->eps_x;
    if (!o->literal) { /* deviation 3 */
        delta2 = phase2_delta(c, pt, delta1);
        eps_x2 = o->eps_x * delta2 / o->delta;
    }
    vs_status st = run_phase(c, w, pt, delta2, eps_x2, stop, restarts);
    if (st != VS_OK)
        return st;
    if (!o->literal && *stop != STOP_LIMIT && *stop != STOP_USER) {
        stop_kind pstop = STOP_NONE;
        if ((st = project(c, w, pt, &pstop)) != VS_OK)
            return st;
        if (pstop != STOP_NONE)
            *stop = pstop;
    }
    phase_summary(c, pt, delta2, evals0, *restarts, *stop);
    return VS_OK;
}

/* The result: the answer and how the last phase stopped. */
static void finish(lfopc *c, const vs_optim_point *pt, stop_kind stop)
{
    char how[VS_ERROR_MSG_MAX];
    if (stop == STOP_LIMIT)
        snprintf(how, sizeof how, "phase %d: %.140s", c->phase, c->limit_message);
    else if (stop == STOP_NOISE)
        snprintf(how, sizeof how, "phase %d: %s (%.3g)", c->phase, stop_text(stop), c->noise);
    else
        snprintf(how, sizeof how, "phase %d: %s", c->phase, stop_text(stop));
    vs_optim_result_finish(c->res, &c->ev, pt,
                           stop == STOP_GRADIENT || stop == STOP_STEP || stop == STOP_NOISE, how);
}

vs_status vs_optim_lfopc(const vs_optim_problem *p, const double *x0, const vs_optim_options *o,
                         vs_optim_result *res, vs_error *err)
{
    lfopc c = {.p = p, .o = o, .res = res, .n = p->n, .r = p->r, .err = err};
    /* deviation 13: only where F is known to be noisy at the ΔX scale (an
     * absolute ΔX, differenced) or the user gave its noise */
    c.noise_on = !o->literal && o->noise >= 0 &&
                 (o->noise > 0 || (!p->gradient && p->fd_step > 0));
    vs_status st = vs_optim_eval_init(&c.ev, p, o, err);
    if (st != VS_OK)
        return st;
    c.mb = c.ev.mb;
    c.active = calloc((size_t)(c.mb ? c.mb : 1), sizeof *c.active);
    c.sg = calloc((size_t)(c.mb ? c.mb : 1), sizeof *c.sg);
    c.sh = calloc((size_t)(c.r ? c.r : 1), sizeof *c.sh);
    lfop_work w;
    vs_optim_point pt;
    memset(&pt, 0, sizeof pt);
    int have_work = 0;
    if (!c.active || !c.sg || !c.sh) {
        st = vs_error_set(err, VS_ERR_MEMORY, "lfopc: out of memory");
        goto out;
    }
    if ((st = work_alloc(&w, &c, err)) != VS_OK)
        goto out;
    have_work = 1;
    if ((st = vs_optim_point_alloc(&pt, &c.ev, err)) != VS_OK)
        goto out;

    stop_kind stop = STOP_NONE;
    int restarts = 0;
    if ((st = phase0(&c, &w, &pt, x0, &stop, &restarts)) != VS_OK)
        goto out;
    int violated = c.r > 0;
    for (int j = 0; j < c.mb; j++)
        violated |= pt.g[j] > 0;
    if (violated && stop != STOP_LIMIT && stop != STOP_USER) {
        double delta1 = 0;
        int n_active = 0;
        if ((st = phase1(&c, &w, &pt, &stop, &restarts, &delta1, &n_active)) != VS_OK)
            goto out;
        if ((n_active > 0 || c.r > 0) && stop != STOP_LIMIT && stop != STOP_USER &&
            (st = phase2(&c, &w, &pt, &stop, &restarts, delta1)) != VS_OK)
            goto out;
    }
    finish(&c, &pt, stop);
out:
    res->evaluations = c.ev.evaluations;
    res->gradients = c.ev.gradients;
    if (have_work)
        work_free(&w);
    vs_optim_point_free(&pt);
    free(c.active);
    free(c.sg);
    free(c.sh);
    vs_optim_eval_free(&c.ev);
    return st;
}
