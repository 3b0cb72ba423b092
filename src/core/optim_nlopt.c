/* optim_nlopt.c — NLopt algorithms behind the shared problem struct (see
 * optim_nlopt.h).
 *
 * NLopt asks for f and for each constraint group separately, usually at the
 * same x: one cached point (x, values, gradients) serves them all, so one
 * point costs one evaluation (or one FD batch) however many callbacks ask.
 * Bounds go to NLopt as bounds, raised to the problem's floor; the box is
 * applied again in the evaluation layer, so no point is ever evaluated
 * outside it. The result is the evaluation layer's answer (the best
 * feasible point seen, optim_eval.c), which is NLopt's own answer whenever
 * NLopt returns normally and its answer is feasible. Stopping: xtol_abs = eps_x·1e-3 (NLopt's
 * x tolerance is on the step, which is much finer than LFOP's εx on its
 * leap-frog step), ftol_rel = 1e-12, constraint tolerance 1e-8, and the
 * evaluation limit. */
#include "optim_nlopt.h"

#include <math.h>
#include <nlopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct nl_ctx {
    const vs_optim_problem *p;
    const vs_optim_options *o;
    vs_optim_result *res;
    const char *method;
    vs_optim_eval ev;
    vs_optim_point cache;
    int have_cache;
    nlopt_opt opt;
    vs_status st;
    vs_error err;
    int limit, user_stop, step;
} nl_ctx;

static double violation_of(nl_ctx *c, const vs_optim_point *pt)
{
    return vs_optim_point_violation(&c->ev, pt);
}

/* The point x in the cache, with gradients when asked; 0 on success. */
static int ensure(nl_ctx *c, const double *x, int gradient)
{
    if (c->st != VS_OK)
        return -1;
    const int n = c->p->n;
    double *xf = c->ev.xc;
    memcpy(xf, x, (size_t)n * sizeof *xf);
    vs_optim_clip(&c->ev, xf);
    if (c->have_cache && memcmp(xf, c->cache.x, (size_t)n * sizeof *xf) == 0 &&
        (c->cache.has_gradient || !gradient))
        return 0;
    vs_status st = vs_optim_eval_point(&c->ev, xf, gradient, &c->cache, &c->err);
    if (st != VS_OK) {
        c->have_cache = 0;
        if (c->ev.limit_hit)
            c->limit = 1;
        else
            c->st = st;
        nlopt_force_stop(c->opt);
        return -1;
    }
    c->have_cache = 1;
    /* one progress step per gradient (gradient methods) or per point */
    int gradient_method = strcmp(c->method, "nlopt.cobyla") != 0 &&
                          strcmp(c->method, "nlopt.bobyqa") != 0;
    if (gradient || !gradient_method) {
        double gn = 0;
        if (c->cache.has_gradient) {
            for (int k = 0; k < n; k++)
                gn += c->cache.df[k] * c->cache.df[k];
            gn = sqrt(gn);
        }
        vs_optim_progress_info info = {.method = c->method, .phase = 0, .step = c->step++,
                                       .n = n, .x = c->cache.x, .f = c->cache.f,
                                       .F = c->cache.f, .grad_norm = gn, .dt = 0,
                                       .max_violation = violation_of(c, &c->cache),
                                       .evaluations = c->ev.evaluations};
        vs_optim_progress_best(&c->ev, &info);
        if (c->o->keep_history) {
            vs_status s2 = vs_optim_result_add_step(c->res, &info, &c->err);
            if (s2 != VS_OK) {
                c->st = s2;
                nlopt_force_stop(c->opt);
                return -1;
            }
        }
        if (c->p->progress && c->p->progress(c->p->progress_user, &info) != 0) {
            c->user_stop = 1;
            nlopt_force_stop(c->opt);
        }
    }
    return 0;
}

static double objective(unsigned n, const double *x, double *grad, void *data)
{
    nl_ctx *c = data;
    if (ensure(c, x, grad != NULL) != 0)
        return HUGE_VAL;
    if (grad)
        memcpy(grad, c->cache.df, n * sizeof *grad);
    return c->cache.f;
}

static void inequalities(unsigned m, double *result, unsigned n, const double *x, double *grad,
                         void *data)
{
    nl_ctx *c = data;
    if (ensure(c, x, grad != NULL) != 0) {
        for (unsigned j = 0; j < m; j++)
            result[j] = HUGE_VAL;
        return;
    }
    for (unsigned j = 0; j < m; j++) /* an infinite g would upset the QP */
        result[j] = fmin(c->cache.g[j], 1e300);
    if (grad)
        memcpy(grad, c->cache.dg, (size_t)m * n * sizeof *grad);
}

static void equalities(unsigned r, double *result, unsigned n, const double *x, double *grad,
                       void *data)
{
    nl_ctx *c = data;
    if (ensure(c, x, grad != NULL) != 0) {
        for (unsigned j = 0; j < r; j++)
            result[j] = HUGE_VAL;
        return;
    }
    memcpy(result, c->cache.h, r * sizeof *result);
    if (grad)
        memcpy(grad, c->cache.dh, (size_t)r * n * sizeof *grad);
}

static nlopt_opt make_opt(nlopt_algorithm alg, const vs_optim_problem *p,
                          const vs_optim_options *o, const double *lo, const double *hi)
{
    nlopt_opt opt = nlopt_create(alg, (unsigned)p->n);
    if (!opt)
        return NULL;
    nlopt_set_lower_bounds(opt, lo);
    nlopt_set_upper_bounds(opt, hi);
    nlopt_set_xtol_abs1(opt, o->eps_x * 1e-3);
    nlopt_set_ftol_rel(opt, 1e-12);
    return opt;
}

/* The NLopt algorithm behind a method name (and whether the equalities
 * need the augmented Lagrangian around it); bobyqa refuses constraints. */
static vs_status pick_algorithm(const char *method, const vs_optim_problem *p,
                                nlopt_algorithm *alg_out, int *needs_auglag, vs_error *err)
{
    nlopt_algorithm alg;
    *needs_auglag = 0;
    if (strcmp(method, "nlopt.slsqp") == 0)
        alg = NLOPT_LD_SLSQP;
    else if (strcmp(method, "nlopt.ccsaq") == 0)
        alg = NLOPT_LD_CCSAQ, *needs_auglag = p->r > 0;
    else if (strcmp(method, "nlopt.mma") == 0)
        alg = NLOPT_LD_MMA, *needs_auglag = p->r > 0;
    else if (strcmp(method, "nlopt.cobyla") == 0)
        alg = NLOPT_LN_COBYLA;
    else if (strcmp(method, "nlopt.bobyqa") == 0) {
        alg = NLOPT_LN_BOBYQA;
        if (p->m > 0 || p->r > 0)
            return vs_error_set(err, VS_ERR_INPUT,
                                "method = \"nlopt.bobyqa\" handles bounds only, and this problem "
                                "has %d inequality and %d equality constraints (use "
                                "\"nlopt.cobyla\", \"nlopt.slsqp\" or \"lfopc\")",
                                p->m, p->r);
    } else
        return vs_error_set(err, VS_ERR_INPUT, "method = \"%s\": expected one of %s", method,
                            vs_optim_method_list());
    *alg_out = alg;
    return VS_OK;
}

/* After nlopt_optimize returned r: the answer (the evaluation layer's),
 * why it ended, and the one phase's record. */
static vs_status report(nl_ctx *c, nlopt_result r, vs_error *err)
{
    vs_optim_result *res = c->res;
    if (c->st != VS_OK) {
        *err = c->err;
        return c->st;
    }
    if (!c->ev.have_best && !c->ev.have_least)
        return vs_error_set(err, VS_ERR_NOCONVERGE, "%s: %s before any evaluation", c->method,
                            c->limit ? c->err.message : nlopt_result_to_string(r));
    res->stopped = c->user_stop;
    char how[VS_ERROR_MSG_MAX];
    if (c->limit)
        snprintf(how, sizeof how, "%.150s", c->err.message);
    else if (c->user_stop)
        snprintf(how, sizeof how, "stopped by the progress callback");
    else
        snprintf(how, sizeof how, "NLopt: %s", nlopt_result_to_string(r));
    vs_optim_result_finish(res, &c->ev, NULL,
                           r > 0 && r != NLOPT_MAXEVAL_REACHED && r != NLOPT_MAXTIME_REACHED &&
                               !c->limit && !c->user_stop,
                           how);
    res->n_phases = 1;
    vs_optim_phase *ph = &res->phases[0];
    memset(ph, 0, sizeof *ph);
    ph->steps = c->step;
    ph->evaluations = c->ev.evaluations;
    ph->F = ph->f = res->f;
    ph->max_violation = res->max_violation;
    snprintf(ph->stop, sizeof ph->stop, "%s", nlopt_result_to_string(r));
    return VS_OK;
}

vs_status vs_optim_nlopt(const char *method, const vs_optim_problem *p, const double *x0,
                         const vs_optim_options *o, vs_optim_result *res, vs_error *err)
{
    nlopt_algorithm alg = NLOPT_LD_SLSQP;
    int needs_auglag = 0;
    vs_status st = pick_algorithm(method, p, &alg, &needs_auglag, err);
    if (st != VS_OK)
        return st;

    nl_ctx c;
    memset(&c, 0, sizeof c);
    c.p = p;
    c.o = o;
    c.res = res;
    c.method = method;
    c.st = VS_OK;
    st = vs_optim_eval_init(&c.ev, p, o, err);
    if (st != VS_OK)
        return st;
    const int n = p->n;
    double *lo = malloc((size_t)n * sizeof *lo), *hi = malloc((size_t)n * sizeof *hi);
    double *x = malloc((size_t)n * sizeof *x);
    double *tol_g = malloc((size_t)(p->m ? p->m : 1) * sizeof *tol_g);
    double *tol_h = malloc((size_t)(p->r ? p->r : 1) * sizeof *tol_h);
    nlopt_opt local = NULL;
    if (!lo || !hi || !x || !tol_g || !tol_h ||
        vs_optim_point_alloc(&c.cache, &c.ev, err) != VS_OK) {
        st = vs_error_set(err, VS_ERR_MEMORY, "%s: out of memory", method);
        goto out;
    }
    for (int k = 0; k < n; k++) {
        lo[k] = p->lower ? p->lower[k] : -HUGE_VAL;
        hi[k] = p->upper ? p->upper[k] : HUGE_VAL;
        if (lo[k] < p->floor)
            lo[k] = p->floor;
        x[k] = fmin(fmax(x0[k], lo[k]), hi[k]); /* NLopt starts inside its bounds */
    }
    for (int j = 0; j < p->m; j++)
        tol_g[j] = 1e-8;
    for (int j = 0; j < p->r; j++)
        tol_h[j] = 1e-8;
    if (needs_auglag) {
        c.opt = make_opt(NLOPT_AUGLAG_EQ, p, o, lo, hi);
        local = make_opt(alg, p, o, lo, hi);
        if (c.opt && local)
            nlopt_set_local_optimizer(c.opt, local);
    } else {
        c.opt = make_opt(alg, p, o, lo, hi);
    }
    if (!c.opt || (needs_auglag && !local)) {
        st = vs_error_set(err, VS_ERR_MEMORY, "%s: NLopt could not create the optimiser", method);
        goto out;
    }
    nlopt_set_min_objective(c.opt, objective, &c);
    if (p->m > 0)
        nlopt_add_inequality_mconstraint(c.opt, (unsigned)p->m, inequalities, &c, tol_g);
    if (p->r > 0)
        nlopt_add_equality_mconstraint(c.opt, (unsigned)p->r, equalities, &c, tol_h);
    /* NLopt's own call limit: generous; vehsim's evaluation limit is exact */
    nlopt_set_maxeval(c.opt, o->max_steps > 0 ? 50 * o->max_steps : 50000);

    double fmin = 0;
    nlopt_result r = nlopt_optimize(c.opt, x, &fmin);
    st = report(&c, r, err);
out:
    res->evaluations = c.ev.evaluations;
    res->gradients = c.ev.gradients;
    if (c.opt)
        nlopt_destroy(c.opt);
    if (local)
        nlopt_destroy(local);
    vs_optim_point_free(&c.cache);
    vs_optim_eval_free(&c.ev);
    free(lo);
    free(hi);
    free(x);
    free(tol_g);
    free(tol_h);
    return st;
}
