/* optim.c — the top of the optimisers (optim.h): the method table, the
 * checks every method's input passes (vs_optim_check) and the dispatch
 * (vs_optim_minimize). Below it the methods (optim_lfopc.c, optim_dynq.c,
 * optim_nlopt.c), below them the evaluation layer they share
 * (optim_eval.c): the layers call downwards only. */
#include "optim.h"

#include <math.h>
#include <string.h>

#include "optim_dynq.h"
#include "optim_lfopc.h"
#include "optim_nlopt.h"

/* ---- the method table -------------------------------------------------------------- */

const char *const vs_optim_method_names[] = {"lfopc",        "nlopt.slsqp",  "nlopt.ccsaq",
                                             "nlopt.mma",    "nlopt.cobyla", "nlopt.bobyqa",
                                             "dynamic-q",    NULL};

const char *vs_optim_method_list(void)
{
    return "lfopc, nlopt.slsqp, nlopt.ccsaq, nlopt.mma, nlopt.cobyla, nlopt.bobyqa, dynamic-q";
}

/* Every option a finite number in its range, named with its value (an
 * infinite delta would hand NaN to the objective; see issue 13). */
static vs_status check_options(const vs_optim_options *o, vs_error *err)
{
    const struct {
        const char *name;
        double value, min;
        int open; /* 1: value > min; 0: value >= min */
    } rules[] = {
        {"delta", o->delta, 0, 1},         {"xmu", o->xmu, 0, 1},
        {"xmumax", o->xmumax, 0, 1},       {"eps_x", o->eps_x, 0, 0},
        {"eps_g", o->eps_g, 0, 0},         {"eps_f", o->eps_f, 0, 0},
        {"feasibility", o->feasibility, 0, 1},        {"noise", o->noise, -INFINITY, 1},
        {"max_steps", o->max_steps, 1, 0}, {"max_evaluations", (double)o->max_evaluations, 0, 0},
        {"saddle", o->saddle, 0, 0},
    };
    for (size_t i = 0; i < sizeof rules / sizeof *rules; i++) {
        const double v = rules[i].value, lo = rules[i].min;
        if (!isfinite(v) || (rules[i].open ? !(v > lo) : !(v >= lo)))
            return vs_error_set(err, VS_ERR_INPUT,
                                "optimiser option %s = %g must be a finite number %s %g",
                                rules[i].name, v, rules[i].open ? ">" : ">=", lo);
    }
    return VS_OK;
}

/* x0 outside the bounds is allowed here (HS21 starts outside its bounds):
 * every method starts from x0 moved into the box, as the evaluation layer
 * moves every point. The Lua binding, whose users give bounds as a design
 * range, refuses it. Below the floor is an error: the floor is never
 * crossed. */
static vs_status check_problem(const vs_optim_problem *p, const double *x0,
                               const vs_optim_options *o, vs_error *err)
{
    if (p->n < 1)
        return vs_error_set(err, VS_ERR_INPUT, "optimiser: %d variables (need at least 1)", p->n);
    if (p->m < 0 || p->r < 0)
        return vs_error_set(err, VS_ERR_INPUT, "optimiser: negative constraint count");
    if (!p->eval)
        return vs_error_set(err, VS_ERR_INPUT, "optimiser: no evaluation function");
    if (isnan(p->floor) || p->floor == INFINITY)
        return vs_error_set(err, VS_ERR_INPUT,
                            "optimiser: floor = %g must be a finite number (or -inf: none)", p->floor);
    if (!isfinite(p->fd_step))
        return vs_error_set(err, VS_ERR_INPUT,
                            "optimiser: fd_step = %g must be a finite number (<= 0: relative)",
                            p->fd_step);
    for (int k = 0; k < p->n; k++) {
        double lo = p->lower ? p->lower[k] : -INFINITY, hi = p->upper ? p->upper[k] : INFINITY;
        if (isnan(lo) || isnan(hi))
            return vs_error_set(err, VS_ERR_INPUT, "variables[%d]: bound is not a number", k + 1);
        if (lo > hi)
            return vs_error_set(err, VS_ERR_INPUT, "variables[%d]: lower %g > upper %g", k + 1, lo,
                                hi);
        if (!isfinite(x0[k]))
            return vs_error_set(err, VS_ERR_INPUT, "x0[%d] = %g is not a finite number", k + 1,
                                x0[k]);
        if (x0[k] < p->floor)
            return vs_error_set(err, VS_ERR_INPUT, "x0[%d] = %g is below the floor %g", k + 1,
                                x0[k], p->floor);
        if (hi < p->floor)
            return vs_error_set(err, VS_ERR_INPUT, "variables[%d]: upper %g is below the floor %g",
                                k + 1, hi, p->floor);
    }
    return check_options(o, err);
}

vs_status vs_optim_check(const char *method, const vs_optim_problem *p, const double *x0,
                         const vs_optim_options *o, vs_error *err)
{
    int known = 0;
    for (int i = 0; vs_optim_method_names[i]; i++)
        known |= strcmp(method, vs_optim_method_names[i]) == 0;
    if (!known)
        return vs_error_set(err, VS_ERR_INPUT, "method = \"%s\": expected one of %s", method,
                            vs_optim_method_list());
    return check_problem(p, x0, o, err);
}

vs_status vs_optim_minimize(const char *method, const vs_optim_problem *p, const double *x0,
                            const vs_optim_options *o, vs_optim_result *res, vs_error *err)
{
    vs_optim_options dflt;
    if (!o) {
        vs_optim_options_default(&dflt);
        o = &dflt;
    }
    vs_status st = vs_optim_result_init(res, p, method, err);
    if (st != VS_OK)
        return st;
    if (!method)
        method = "lfopc";
    st = vs_optim_check(method, p, x0, o, err);
    if (st != VS_OK)
        return st;
    if (strcmp(method, "lfopc") == 0)
        return vs_optim_lfopc(p, x0, o, res, err);
    if (strcmp(method, "dynamic-q") == 0)
        return vs_optim_dynq(p, x0, o, res, err);
    return vs_optim_nlopt(method, p, x0, o, res, err);
}
