/* optim_eval.c — the evaluation layer every optimiser stands on
 * (optim_eval.h): counting evaluations, the box, bounds as exact inequality
 * constraints, forward-difference gradients through the batch callback, the
 * answer (best feasible point), result bookkeeping, and the problem's and
 * options' defaults. The methods (optim_lfopc.c, optim_dynq.c,
 * optim_nlopt.c) sit on it; the method table and vs_optim_minimize
 * (optim.c) sit on them. Nothing here calls upwards.
 *
 * The box. Every point is moved into [max(lower_k, floor), upper_k] before
 * it is evaluated: a suspension parameter beyond the user's range may not
 * even be simulable, and a study's history must not show points the user
 * excluded. (The thesis treats the bounds as penalty constraints, which
 * LFOPC's trajectory crosses by |∂f/∂x|/2μ; LFOPC here treats them as walls,
 * see optim_lfopc.c.)
 *
 * Forward differences. One gradient of f, every g_j and every h_j costs one
 * batch of n + 1 points: x itself and x + s_k·ΔX_k·e_k, k = 1..n. Each
 * function is differenced on its own (never the penalty function: its μ·g²
 * term has curvature ~μ, so differencing P would give an error ~μ·ΔX).
 * The direction s_k is +1 (forward) unless x_k + ΔX would leave the box;
 * then it is −1 (backward). When the box is narrower than ΔX on both
 * sides, the step goes to the wall with more room (shortened to it); a
 * variable with lower = upper gets a zero derivative. So no point of a
 * sweep is outside the box. The divisor is the step as represented,
 * (x_k + s·ΔX) − x_k, to keep rounding out of the quotient.
 * ΔX is problem.fd_step (absolute, thesis default 0.05), or when that is
 * <= 0, √ε·max(1, |x_k|): right for smooth analytic functions, where a
 * step of 0.05 would bias the gradient by ΔX/2·f'' (on HS35 that alone
 * moves the minimum by more than the pass tolerance).
 *
 * The answer. Every point a method evaluates through vs_optim_eval_point
 * (its iterates; the finite-difference probes are not candidates, so the
 * answer is always a point of the history) is a candidate: the answer is
 * the lowest f among the FEASIBLE ones (every g_j <= τ, every |h_j| <= τ,
 * τ = options.feasibility), or when none was feasible the one of least
 * violation. This is done once here rather than in each method: a penalty
 * method's last point is feasible only to O(1/μ), and a method that ends
 * on an infeasible point (LFOPC stopping on the step criterion in phase 2,
 * COBYLA whose improvements all broke a constraint) must not return it as
 * the optimum. */
#include "optim_eval.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


void vs_optim_problem_init(vs_optim_problem *p, int n, int m, int r)
{
    memset(p, 0, sizeof *p);
    p->n = n;
    p->m = m;
    p->r = r;
    p->fd_step = 0.05;
    p->floor = -INFINITY;
}

void vs_optim_options_default(vs_optim_options *o)
{
    memset(o, 0, sizeof *o);
    o->delta = 1.0;     /* Fig. 4.6 "Maximum step size"                       */
    o->xmu = 1e2;       /* "Penalty function parameter xmu"                   */
    o->xmumax = 1e4;    /* "Penalty function parameter xmumax"                */
    o->eps_x = 1e-3;    /* "Convergence criterion for step size"              */
    o->eps_g = 1e-5;    /* "... for norm of gradient vector of penalty function" */
    o->max_steps = 1000; /* "Maximum number of steps per phase"               */
    o->max_evaluations = 0;
    o->feasibility = 1e-4; /* the answer's tolerance: see optim.h */
    o->eps_f = 1e-5;       /* Dynamic-Q's f tolerance (it used eps_g's value) */
    o->literal = 0;
    o->saddle = 2;         /* LFOPC's escapes from a saddle per phase */
    o->keep_history = 1;
}

/* ---- formatting ------------------------------------------------------------ */

/* "{1, 2.5, -3}" into buf (cut with "..." when long). */
static const char *format_x(const double *x, int n, char *buf, size_t size)
{
    size_t len = 0;
    buf[0] = '\0';
    len += (size_t)snprintf(buf, size, "{");
    for (int k = 0; k < n && len < size; k++) {
        if (len > size - 24) {
            snprintf(buf + len, size - len, "...");
            len = strlen(buf);
            break;
        }
        len += (size_t)snprintf(buf + len, size - len, "%s%.10g", k ? ", " : "", x[k]);
    }
    if (len < size - 1)
        snprintf(buf + len, size - len, "}");
    return buf;
}

/* ---- the evaluation layer -------------------------------------------------- */

vs_status vs_optim_eval_init(vs_optim_eval *e, const vs_optim_problem *p,
                             const vs_optim_options *o, vs_error *err)
{
    vs_optim_options dflt;
    if (!o) {
        vs_optim_options_default(&dflt);
        o = &dflt;
    }
    memset(e, 0, sizeof *e);
    e->p = p;
    e->n = p->n;
    e->m = p->m;
    e->r = p->r;
    e->max_evaluations = o->max_evaluations;
    e->tol = o->feasibility;
    e->end_point = o->end_point;
    e->f_infeasible = e->f_infeasible_violation = INFINITY;
    int nb = 0;
    for (int k = 0; k < p->n; k++)
        nb += (p->lower && isfinite(p->lower[k])) + (p->upper && isfinite(p->upper[k]));
    e->mb = p->m + nb;
    const size_t n = (size_t)p->n, pts = n + 1;
    e->bound_var = malloc((size_t)(nb ? nb : 1) * sizeof *e->bound_var);
    e->bound_sign = malloc((size_t)(nb ? nb : 1) * sizeof *e->bound_sign);
    e->bound_value = malloc((size_t)(nb ? nb : 1) * sizeof *e->bound_value);
    e->xs = malloc(pts * n * sizeof *e->xs);
    e->fs = malloc(pts * sizeof *e->fs);
    e->gs = malloc(pts * (size_t)(p->m ? p->m : 1) * sizeof *e->gs);
    e->hs = malloc(pts * (size_t)(p->r ? p->r : 1) * sizeof *e->hs);
    e->xc = malloc(n * sizeof *e->xc);
    e->lo = malloc(n * sizeof *e->lo);
    e->hi = malloc(n * sizeof *e->hi);
    e->best = calloc(1, sizeof *e->best);
    e->least = calloc(1, sizeof *e->least);
    if (!e->bound_var || !e->bound_sign || !e->bound_value || !e->xs || !e->fs || !e->gs ||
        !e->hs || !e->xc || !e->lo || !e->hi || !e->best || !e->least ||
        vs_optim_point_alloc(e->best, e, err) != VS_OK ||
        vs_optim_point_alloc(e->least, e, err) != VS_OK) {
        vs_optim_eval_free(e);
        return vs_error_set(err, VS_ERR_MEMORY, "optimiser: out of memory for %d variables",
                            p->n);
    }
    for (int k = 0; k < p->n; k++) {
        e->lo[k] = fmax(p->lower ? p->lower[k] : -INFINITY, p->floor);
        e->hi[k] = p->upper ? p->upper[k] : INFINITY;
    }
    int b = 0;
    for (int k = 0; k < p->n; k++)
        if (p->lower && isfinite(p->lower[k])) {
            e->bound_var[b] = k;
            e->bound_sign[b] = -1;
            e->bound_value[b++] = p->lower[k];
        }
    for (int k = 0; k < p->n; k++)
        if (p->upper && isfinite(p->upper[k])) {
            e->bound_var[b] = k;
            e->bound_sign[b] = 1;
            e->bound_value[b++] = p->upper[k];
        }
    return VS_OK;
}

void vs_optim_eval_free(vs_optim_eval *e)
{
    free(e->bound_var);
    free(e->bound_sign);
    free(e->bound_value);
    free(e->xs);
    free(e->fs);
    free(e->gs);
    free(e->hs);
    free(e->xc);
    free(e->lo);
    free(e->hi);
    if (e->best)
        vs_optim_point_free(e->best);
    if (e->least)
        vs_optim_point_free(e->least);
    free(e->best);
    free(e->least);
    e->bound_var = NULL;
    e->bound_sign = e->bound_value = e->xs = e->fs = e->gs = e->hs = e->xc = NULL;
    e->lo = e->hi = NULL;
    e->best = e->least = NULL;
}

vs_status vs_optim_point_alloc(vs_optim_point *pt, const vs_optim_eval *e, vs_error *err)
{
    const size_t n = (size_t)e->n, mb = (size_t)e->mb, r = (size_t)e->r;
    memset(pt, 0, sizeof *pt);
    pt->x = calloc(n, sizeof *pt->x);
    pt->g = calloc(mb ? mb : 1, sizeof *pt->g);
    pt->h = calloc(r ? r : 1, sizeof *pt->h);
    pt->df = calloc(n, sizeof *pt->df);
    pt->dg = calloc((mb ? mb : 1) * n, sizeof *pt->dg);
    pt->dh = calloc((r ? r : 1) * n, sizeof *pt->dh);
    if (!pt->x || !pt->g || !pt->h || !pt->df || !pt->dg || !pt->dh) {
        vs_optim_point_free(pt);
        return vs_error_set(err, VS_ERR_MEMORY, "optimiser: out of memory");
    }
    return VS_OK;
}

void vs_optim_point_free(vs_optim_point *pt)
{
    free(pt->x);
    free(pt->g);
    free(pt->h);
    free(pt->df);
    free(pt->dg);
    free(pt->dh);
    memset(pt, 0, sizeof *pt);
}

void vs_optim_point_copy(vs_optim_point *dst, const vs_optim_point *src, const vs_optim_eval *e)
{
    const size_t n = (size_t)e->n, mb = (size_t)e->mb, r = (size_t)e->r;
    memcpy(dst->x, src->x, n * sizeof *dst->x);
    dst->f = src->f;
    memcpy(dst->g, src->g, mb * sizeof *dst->g);
    memcpy(dst->h, src->h, r * sizeof *dst->h);
    memcpy(dst->df, src->df, n * sizeof *dst->df);
    memcpy(dst->dg, src->dg, mb * n * sizeof *dst->dg);
    memcpy(dst->dh, src->dh, r * n * sizeof *dst->dh);
    dst->has_gradient = src->has_gradient;
}

void vs_optim_clip(const vs_optim_eval *e, double *x)
{
    for (int k = 0; k < e->n; k++)
        x[k] = fmin(fmax(x[k], e->lo[k]), e->hi[k]);
}

/* The answer's bookkeeping (see the header comment): pt is a candidate. */
static void consider(vs_optim_eval *e, const vs_optim_point *pt)
{
    const double v = vs_optim_point_violation(e, pt);
    if (v <= e->tol) {
        if (!e->have_best || pt->f < e->best->f) {
            vs_optim_point_copy(e->best, pt, e);
            e->have_best = 1;
        }
        return;
    }
    if (pt->f < e->f_infeasible) {
        e->f_infeasible = pt->f;
        e->f_infeasible_violation = v;
    }
    if (!e->have_least || v < e->least_violation) {
        vs_optim_point_copy(e->least, pt, e);
        e->least_violation = v;
        e->have_least = 1;
    }
}

/* Evaluate `count` points xs through the batch callback (or one by one),
 * checking the evaluation budget and that every value is a number. */
static vs_status eval_points(vs_optim_eval *e, int count, const double *xs, double *fs,
                             double *gs, double *hs, vs_error *err)
{
    const vs_optim_problem *p = e->p;
    const int n = e->n, m = e->m, r = e->r;
    if (e->max_evaluations > 0 && e->evaluations + count > e->max_evaluations) {
        e->limit_hit = 1;
        return vs_error_set(err, VS_ERR_NOCONVERGE,
                            "evaluation limit: max_evaluations = %ld reached", e->max_evaluations);
    }
    vs_status st = VS_OK;
    if (p->batch && count > 1) {
        st = p->batch(p->user, count, xs, fs, gs, hs, err);
    } else {
        for (int i = 0; i < count && st == VS_OK; i++)
            st = p->eval(p->user, xs + (size_t)i * n, fs + i, gs + (size_t)i * m,
                         hs + (size_t)i * r, err);
    }
    e->evaluations += count;
    if (st != VS_OK)
        return st;
    char buf[200];
    for (int i = 0; i < count; i++) {
        const double *x = xs + (size_t)i * n;
        if (!isfinite(fs[i]))
            return vs_error_set(err, VS_ERR_INPUT, "f returned %g at x = %s", fs[i],
                                format_x(x, n, buf, sizeof buf));
        for (int j = 0; j < m; j++)
            if (isnan(gs[(size_t)i * m + j]))
                return vs_error_set(err, VS_ERR_INPUT, "inequality[%d] returned nan at x = %s",
                                    j + 1, format_x(x, n, buf, sizeof buf));
        for (int j = 0; j < r; j++)
            if (!isfinite(hs[(size_t)i * r + j]))
                return vs_error_set(err, VS_ERR_INPUT, "equality[%d] returned %g at x = %s",
                                    j + 1, hs[(size_t)i * r + j], format_x(x, n, buf, sizeof buf));
    }
    return VS_OK;
}

/* The bound rows of g (values, and exact gradients when asked). */
static void bound_rows(const vs_optim_eval *e, vs_optim_point *pt, int gradient)
{
    for (int b = 0; b < e->mb - e->m; b++) {
        const int k = e->bound_var[b];
        const double s = e->bound_sign[b];
        pt->g[e->m + b] = s * (pt->x[k] - e->bound_value[b]);
        if (gradient) {
            double *row = pt->dg + (size_t)(e->m + b) * e->n;
            memset(row, 0, (size_t)e->n * sizeof *row);
            row[k] = s;
        }
    }
}

/* With an analytic df and a constraints callback: dg and dh by forward
 * differences of the constraints alone, from the values at pt->x just
 * evaluated (n calls, no f). Always forward and not held in the box: the
 * constraints of an analytic problem are defined beyond its bounds (the
 * behaviour of the Lua binding, which did this before the core did). */
static vs_status constraint_gradients(vs_optim_eval *e, vs_optim_point *pt, vs_error *err)
{
    const vs_optim_problem *p = e->p;
    const int n = e->n, m = e->m, r = e->r;
    double *xs = e->xs, *g1 = e->gs, *h1 = e->hs; /* the FD batch's scratch: unused here */
    for (int k = 0; k < n; k++) {
        memcpy(xs, pt->x, (size_t)n * sizeof *xs);
        double step = p->fd_step > 0 ? p->fd_step : sqrt(DBL_EPSILON) * fmax(1.0, fabs(pt->x[k]));
        volatile double moved = pt->x[k] + step; /* the step as represented */
        xs[k] = moved;
        step = moved - pt->x[k];
        vs_status st = p->constraints(p->user, xs, g1, h1, err);
        if (st != VS_OK)
            return st;
        for (int j = 0; j < m; j++)
            pt->dg[(size_t)j * n + k] = (g1[j] - pt->g[j]) / step;
        for (int j = 0; j < r; j++)
            pt->dh[(size_t)j * n + k] = (h1[j] - pt->h[j]) / step;
    }
    return VS_OK;
}

vs_status vs_optim_eval_point(vs_optim_eval *e, const double *x, int gradient,
                              vs_optim_point *pt, vs_error *err)
{
    const vs_optim_problem *p = e->p;
    const int n = e->n, m = e->m, r = e->r;
    memcpy(pt->x, x, (size_t)n * sizeof *pt->x);
    vs_optim_clip(e, pt->x);
    pt->has_gradient = 0;
    vs_status st;
    if (!gradient || p->gradient) {
        st = eval_points(e, 1, pt->x, &pt->f, pt->g, pt->h, err);
        if (st != VS_OK)
            return st;
        if (gradient) {
            st = p->gradient(p->user, pt->x, pt->df, pt->dg, pt->dh, err);
            if (st == VS_OK && p->constraints && m + r > 0)
                st = constraint_gradients(e, pt, err);
            e->gradients++;
            if (st != VS_OK)
                return st;
            pt->has_gradient = 1;
        }
        bound_rows(e, pt, gradient);
        consider(e, pt);
        return VS_OK;
    }
    /* one batch: x, then x + s_k ΔX_k e_k */
    double *xs = e->xs, step[64], *steps = n <= 64 ? step : malloc((size_t)n * sizeof *steps);
    if (!steps)
        return vs_error_set(err, VS_ERR_MEMORY, "optimiser: out of memory");
    memcpy(xs, pt->x, (size_t)n * sizeof *xs);
    for (int k = 0; k < n; k++) {
        double *xk = xs + (size_t)(k + 1) * n;
        memcpy(xk, pt->x, (size_t)n * sizeof *xk);
        const double xv = pt->x[k], lo = e->lo[k], hi = e->hi[k];
        double h = p->fd_step > 0 ? p->fd_step : sqrt(DBL_EPSILON) * fmax(1.0, fabs(xv));
        double s = 1.0;
        if (xv + h > hi) {
            if (xv - h >= lo)
                s = -1.0; /* backward: forward would leave the box */
            else if (hi - xv >= xv - lo)
                h = hi - xv; /* narrower than ΔX both ways: the roomier side */
            else
                s = -1.0, h = xv - lo;
        }
        volatile double moved = fmin(fmax(xv + s * h, lo), hi); /* the step as represented */
        xk[k] = moved;
        steps[k] = moved - xv;
    }
    st = eval_points(e, n + 1, xs, e->fs, e->gs, e->hs, err);
    if (st == VS_OK) {
        e->gradients++;
        pt->f = e->fs[0];
        memcpy(pt->g, e->gs, (size_t)m * sizeof *pt->g);
        memcpy(pt->h, e->hs, (size_t)r * sizeof *pt->h);
        for (int k = 0; k < n; k++) {
            const double inv = steps[k] != 0 ? 1.0 / steps[k] : 0; /* lower = upper: fixed */
            pt->df[k] = (e->fs[k + 1] - e->fs[0]) * inv;
            for (int j = 0; j < m; j++)
                pt->dg[(size_t)j * n + k] = (e->gs[(size_t)(k + 1) * m + j] - e->gs[j]) * inv;
            for (int j = 0; j < r; j++)
                pt->dh[(size_t)j * n + k] = (e->hs[(size_t)(k + 1) * r + j] - e->hs[j]) * inv;
        }
        /* an infinite g (allowed: "far outside") must not poison a gradient */
        for (int j = 0; j < m * n; j++)
            if (!isfinite(pt->dg[j]))
                pt->dg[j] = 0;
        pt->has_gradient = 1;
        bound_rows(e, pt, 1);
        consider(e, pt);
    }
    if (steps != step)
        free(steps);
    return st;
}

double vs_optim_point_violation(const vs_optim_eval *e, const vs_optim_point *pt)
{
    double v = 0;
    for (int j = 0; j < e->mb; j++)
        v = fmax(v, pt->g[j]);
    for (int j = 0; j < e->r; j++)
        v = fmax(v, fabs(pt->h[j]));
    return v;
}

void vs_optim_progress_best(const vs_optim_eval *e, vs_optim_progress_info *info)
{
    const vs_optim_point *b = e->have_best ? e->best : e->have_least ? e->least : NULL;
    info->best_feasible = e->have_best;
    info->best_x = b ? b->x : NULL;
    info->best_f = b ? b->f : NAN;
    info->best_violation = e->have_best ? vs_optim_point_violation(e, e->best)
                                        : e->have_least ? e->least_violation : NAN;
}

/* ---- results --------------------------------------------------------------- */

vs_status vs_optim_result_init(vs_optim_result *res, const vs_optim_problem *p,
                               const char *method, vs_error *err)
{
    memset(res, 0, sizeof *res);
    res->n = p->n;
    res->m = p->m;
    res->r = p->r;
    res->f = NAN;
    snprintf(res->method, sizeof res->method, "%s", method ? method : "?");
    res->x = calloc((size_t)(p->n > 0 ? p->n : 1), sizeof *res->x);
    res->g = calloc((size_t)(p->m > 0 ? p->m : 1), sizeof *res->g);
    res->h = calloc((size_t)(p->r > 0 ? p->r : 1), sizeof *res->h);
    if (!res->x || !res->g || !res->h) {
        vs_optim_result_free(res);
        return vs_error_set(err, VS_ERR_MEMORY, "optimiser: out of memory");
    }
    return VS_OK;
}

void vs_optim_result_free(vs_optim_result *res)
{
    free(res->x);
    free(res->g);
    free(res->h);
    for (int i = 0; i < res->n_history; i++)
        free(res->history[i].x);
    free(res->history);
    res->x = res->g = res->h = NULL;
    res->history = NULL;
    res->n_history = res->cap_history = 0;
}

vs_status vs_optim_result_add_step(vs_optim_result *res, const vs_optim_progress_info *info,
                                   vs_error *err)
{
    if (res->n_history == res->cap_history) {
        int cap = res->cap_history ? 2 * res->cap_history : 64;
        vs_optim_step *h = realloc(res->history, (size_t)cap * sizeof *h);
        if (!h)
            return vs_error_set(err, VS_ERR_MEMORY, "optimiser: out of memory for the history");
        res->history = h;
        res->cap_history = cap;
    }
    vs_optim_step *s = &res->history[res->n_history];
    s->x = malloc((size_t)info->n * sizeof *s->x);
    if (!s->x)
        return vs_error_set(err, VS_ERR_MEMORY, "optimiser: out of memory for the history");
    memcpy(s->x, info->x, (size_t)info->n * sizeof *s->x);
    s->phase = info->phase;
    s->step = info->step;
    s->f = info->f;
    s->F = info->F;
    s->grad_norm = info->grad_norm;
    s->dt = info->dt;
    s->max_violation = info->max_violation;
    s->evaluations = info->evaluations;
    res->n_history++;
    return VS_OK;
}

void vs_optim_result_set_point(vs_optim_result *res, const vs_optim_eval *e,
                               const vs_optim_point *pt)
{
    memcpy(res->x, pt->x, (size_t)e->n * sizeof *res->x);
    res->f = pt->f;
    memcpy(res->g, pt->g, (size_t)e->m * sizeof *res->g);
    memcpy(res->h, pt->h, (size_t)e->r * sizeof *res->h);
    res->max_violation = vs_optim_point_violation(e, pt);
}

void vs_optim_result_finish(vs_optim_result *res, const vs_optim_eval *e,
                            const vs_optim_point *last, int converged, const char *how)
{
    size_t len = 0;
    const size_t size = sizeof res->reason;
    if (e->end_point && last) {
        vs_optim_result_set_point(res, e, last);
        res->feasible = res->max_violation <= e->tol;
        res->converged = converged && res->feasible;
        snprintf(res->reason, size, "%s", how);
        return;
    }
    res->feasible = e->have_best;
    if (!e->have_best) {
        if (e->have_least)
            vs_optim_result_set_point(res, e, e->least);
        res->converged = 0;
        snprintf(res->reason, size,
                 "no feasible point found (tolerance %g): the least infeasible point is "
                 "returned, a constraint violated by %.3g; %s",
                 e->tol, res->max_violation, how);
        return;
    }
    vs_optim_result_set_point(res, e, e->best);
    const double vlast = last ? vs_optim_point_violation(e, last) : 0;
    res->converged = converged && vlast <= e->tol;
    len = (size_t)snprintf(res->reason, size, "%s", how);
    if (vlast > e->tol && len < size)
        len += (size_t)snprintf(res->reason + len, size - len,
                                ", but there a constraint is violated by %.3g: the best feasible "
                                "point seen is returned", vlast);
    if (e->f_infeasible < res->f && len < size)
        snprintf(res->reason + len, size - len,
                 "; points with f down to %.6g were evaluated but violated a constraint "
                 "(by %.3g there)", e->f_infeasible, e->f_infeasible_violation);
}
