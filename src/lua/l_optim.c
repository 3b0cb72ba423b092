/* l_optim.c — Lua binding of the optimisers (core.optim.minimize).
 *
 *   core.optim.minimize{ f = function(x) return number end, x0 = {...},
 *       lower = {...}, upper = {...},
 *       inequality = { function(x) return g end, ... },   -- g(x) <= 0
 *       equality = { function(x) return h end, ... },     -- h(x) == 0
 *       gradient = nil | function(x) return {df/dx1, ...} end,
 *       method = "lfopc" | "nlopt.slsqp" | ..., options = { ... },
 *       progress = nil | function(info) return true to stop end,
 *       batch = nil | function(points) return { {f =, g = {...}, h = {...}}, ... } end,
 *       constraints = { inequality = m, equality = r } (with batch and no f) }
 *   -> { x, f, evaluations, gradients, constraints, inequality, equality,
 *        max_violation, feasible, converged, stopped, reason, method, history, phases }
 * x is the best feasible point evaluated (feasible = true), or when none was
 * the least infeasible one (feasible = false, reason "no feasible point
 * found"). The progress table also carries best_x, best_f, best_violation,
 * best_feasible: the answer so far.
 *
 * The Lua functions run on the main thread: this binding's batch callback
 * is the core's default, one point after another. Lua errors inside the
 * callbacks are caught (lua_pcall), the core stops cleanly, its memory is
 * freed, and only then is the error raised. A `gradient` gives ∇f; the
 * core then differences the constraint functions alone (no f evaluations;
 * vs_optim_problem.constraints). fd_step defaults to the relative
 * √ε·max(1, |x|) (smooth Lua functions); the vehicle layer passes the
 * thesis's 0.05 and its floor. */
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "optim.h"
#include "vs_lua.h"

typedef struct lua_problem {
    lua_State *L;
    int f, grad, ineq, eq, progress, batch; /* stack indices (0: absent) */
    int n, m, r;
    int failed;                      /* a Lua error is on the registry */
} lua_problem;

#define ERR_KEY "vehsim.optim.error"

static const char *format_x(const double *x, int n, char *buf, size_t size)
{
    size_t len = (size_t)snprintf(buf, size, "{");
    for (int k = 0; k < n && len + 24 < size; k++)
        len += (size_t)snprintf(buf + len, size - len, "%s%.10g", k ? ", " : "", x[k]);
    if (len + 4 < size)
        snprintf(buf + len, size - len, "}");
    return buf;
}

static void push_x(lua_State *L, const double *x, int n)
{
    vs_lua_push_array(L, x, (size_t)n);
}

/* Call the function at stack index fn with x; the number it returns goes to
 * *out. On failure, a message is left in err. */
static vs_status call_number(lua_problem *lp, int fn, const double *x, double *out,
                             const char *what, vs_error *err)
{
    lua_State *L = lp->L;
    char buf[256];
    lua_pushvalue(L, fn);
    push_x(L, x, lp->n);
    if (lua_pcall(L, 1, 1, 0) != LUA_OK) {
        vs_status st = vs_lua_error_status(L, -1);
        const char *msg = luaL_tolstring(L, -1, NULL);
        vs_error_set(err, st, "%s failed at x = %s: %s", what,
                     format_x(x, lp->n, buf, sizeof buf), msg);
        lua_pop(L, 2);
        return st;
    }
    int isnum;
    double v = lua_tonumberx(L, -1, &isnum);
    if (lua_type(L, -1) != LUA_TNUMBER || !isnum || isnan(v)) {
        const char *got = lua_type(L, -1) == LUA_TNUMBER ? "nan" : luaL_typename(L, -1);
        vs_error_set(err, VS_ERR_INPUT, "%s returned %s at x = %s", what, got,
                     format_x(x, lp->n, buf, sizeof buf));
        lua_pop(L, 1);
        return VS_ERR_INPUT;
    }
    lua_pop(L, 1);
    *out = v;
    return VS_OK;
}

static vs_status constraint_values(lua_problem *lp, const double *x, double *g, double *h,
                                   vs_error *err)
{
    lua_State *L = lp->L;
    char what[48];
    for (int j = 0; j < lp->m; j++) {
        lua_rawgeti(L, lp->ineq, j + 1);
        snprintf(what, sizeof what, "inequality[%d]", j + 1);
        vs_status st = call_number(lp, lua_gettop(L), x, &g[j], what, err);
        lua_pop(L, 1);
        if (st != VS_OK)
            return st;
    }
    for (int j = 0; j < lp->r; j++) {
        lua_rawgeti(L, lp->eq, j + 1);
        snprintf(what, sizeof what, "equality[%d]", j + 1);
        vs_status st = call_number(lp, lua_gettop(L), x, &h[j], what, err);
        lua_pop(L, 1);
        if (st != VS_OK)
            return st;
    }
    return VS_OK;
}

/* Read entry i of a batch function's result: { f = n, g = {...}, h = {...} }. */
static vs_status batch_entry(lua_problem *lp, int results, int i, const double *x, double *f,
                             double *g, double *h, vs_error *err)
{
    lua_State *L = lp->L;
    char buf[256];
    format_x(x, lp->n, buf, sizeof buf);
    if (lua_rawgeti(L, results, i + 1) != LUA_TTABLE) {
        lua_pop(L, 1);
        return vs_error_set(err, VS_ERR_INPUT, "batch result %d (x = %s) is not a table {f =, g =, h =}",
                            i + 1, buf);
    }
    int e = lua_gettop(L), isnum;
    lua_getfield(L, e, "f");
    *f = lua_tonumberx(L, -1, &isnum);
    lua_pop(L, 1);
    if (!isnum || isnan(*f)) {
        lua_pop(L, 1);
        return vs_error_set(err, VS_ERR_INPUT, "batch result %d: f is not a number at x = %s",
                            i + 1, buf);
    }
    const char *keys[2] = {"g", "h"};
    int counts[2] = {lp->m, lp->r};
    double *out[2] = {g, h};
    for (int k = 0; k < 2; k++) {
        if (counts[k] == 0)
            continue;
        if (lua_getfield(L, e, keys[k]) != LUA_TTABLE || luaL_len(L, -1) != counts[k]) {
            lua_pop(L, 2);
            return vs_error_set(err, VS_ERR_INPUT, "batch result %d: %s must hold %d numbers at x = %s",
                                i + 1, keys[k], counts[k], buf);
        }
        for (int j = 0; j < counts[k]; j++) {
            lua_rawgeti(L, -1, j + 1);
            out[k][j] = lua_tonumberx(L, -1, &isnum);
            lua_pop(L, 1);
            if (!isnum || isnan(out[k][j])) {
                lua_pop(L, 2);
                return vs_error_set(err, VS_ERR_INPUT, "batch result %d: %s[%d] is not a number at x = %s",
                                    i + 1, keys[k], j + 1, buf);
            }
        }
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
    return VS_OK;
}

/* batch = function(points) return { {f =, g = {...}, h = {...}}, ... } end:
 * all points of a finite-difference gradient in one call, so the caller can
 * evaluate them in parallel (vs.optimise runs their simulations at once). */
static vs_status lua_batch(void *user, int count, const double *x, double *f, double *g,
                           double *h, vs_error *err)
{
    lua_problem *lp = user;
    lua_State *L = lp->L;
    lua_pushvalue(L, lp->batch);
    lua_createtable(L, count, 0);
    for (int i = 0; i < count; i++) {
        push_x(L, x + (size_t)i * lp->n, lp->n);
        lua_rawseti(L, -2, i + 1);
    }
    if (lua_pcall(L, 1, 1, 0) != LUA_OK) {
        /* keep the error object itself (an interruption, a study's message) */
        lua_setfield(L, LUA_REGISTRYINDEX, ERR_KEY);
        lp->failed = 1;
        return vs_error_set(err, VS_ERR_INPUT, "batch function failed");
    }
    int results = lua_gettop(L);
    if (!lua_istable(L, results) || luaL_len(L, results) != count) {
        lua_pop(L, 1);
        return vs_error_set(err, VS_ERR_INPUT, "batch must return a table of %d results", count);
    }
    vs_status st = VS_OK;
    for (int i = 0; i < count && st == VS_OK; i++)
        st = batch_entry(lp, results, i, x + (size_t)i * lp->n, &f[i], g + (size_t)i * lp->m,
                         h + (size_t)i * lp->r, err);
    lua_pop(L, 1);
    return st;
}

static vs_status lua_eval(void *user, const double *x, double *f, double *g, double *h,
                          vs_error *err)
{
    lua_problem *lp = user;
    if (!lp->f)
        return lua_batch(user, 1, x, f, g, h, err);
    vs_status st = call_number(lp, lp->f, x, f, "f", err);
    if (st == VS_OK)
        st = constraint_values(lp, x, g, h, err);
    return st;
}

static vs_status lua_gradient(void *user, const double *x, double *df, double *dg, double *dh,
                              vs_error *err)
{
    lua_problem *lp = user;
    lua_State *L = lp->L;
    const int n = lp->n;
    char buf[256];
    lua_pushvalue(L, lp->grad);
    push_x(L, x, n);
    if (lua_pcall(L, 1, 1, 0) != LUA_OK) {
        vs_status st = vs_lua_error_status(L, -1);
        const char *msg = luaL_tolstring(L, -1, NULL);
        vs_error_set(err, st, "gradient failed at x = %s: %s", format_x(x, n, buf, sizeof buf),
                     msg);
        lua_pop(L, 2);
        return st;
    }
    if (!lua_istable(L, -1) || luaL_len(L, -1) != n) {
        vs_error_set(err, VS_ERR_INPUT, "gradient returned %s at x = %s (expected %d numbers)",
                     lua_istable(L, -1) ? "a table of the wrong length" : luaL_typename(L, -1),
                     format_x(x, n, buf, sizeof buf), n);
        lua_pop(L, 1);
        return VS_ERR_INPUT;
    }
    for (int k = 0; k < n; k++) {
        lua_rawgeti(L, -1, k + 1);
        int isnum;
        df[k] = lua_tonumberx(L, -1, &isnum);
        lua_pop(L, 1);
        if (!isnum || !isfinite(df[k])) {
            lua_pop(L, 1);
            return vs_error_set(err, VS_ERR_INPUT, "gradient[%d] is not a finite number at x = %s",
                                k + 1, format_x(x, n, buf, sizeof buf));
        }
    }
    lua_pop(L, 1);
    (void)dg, (void)dh; /* differenced by the core through lua_constraints */
    return VS_OK;
}

static vs_status lua_constraints(void *user, const double *x, double *g, double *h, vs_error *err)
{
    return constraint_values(user, x, g, h, err);
}

/* One optimiser step as a Lua table (progress callbacks and result.history). */
static void push_step(lua_State *L, const vs_optim_step *s, int n)
{
    lua_createtable(L, 0, 10);
    lua_pushinteger(L, s->phase);
    lua_setfield(L, -2, "phase");
    lua_pushinteger(L, s->step);
    lua_setfield(L, -2, "step");
    push_x(L, s->x, n);
    lua_setfield(L, -2, "x");
    const struct { const char *key; double value; } numbers[] = {
        {"f", s->f}, {"F", s->F}, {"grad_norm", s->grad_norm}, {"dt", s->dt},
        {"max_violation", s->max_violation}};
    for (size_t k = 0; k < sizeof numbers / sizeof *numbers; k++) {
        lua_pushnumber(L, numbers[k].value);
        lua_setfield(L, -2, numbers[k].key);
    }
    lua_pushinteger(L, s->evaluations);
    lua_setfield(L, -2, "evaluations");
}

static int lua_progress(void *user, const vs_optim_progress_info *info)
{
    lua_problem *lp = user;
    lua_State *L = lp->L;
    lua_pushvalue(L, lp->progress);
    vs_optim_step step = {info->phase, info->step, info->f, info->F, info->grad_norm, info->dt,
                          info->max_violation, info->evaluations, (double *)info->x};
    push_step(L, &step, info->n);
    lua_pushstring(L, info->method);
    lua_setfield(L, -2, "method");
    if (info->best_x) { /* the answer so far (optim.h) */
        push_x(L, info->best_x, info->n);
        lua_setfield(L, -2, "best_x");
        const struct { const char *key; double value; } numbers[] = {
            {"best_f", info->best_f}, {"best_violation", info->best_violation}};
        for (size_t k = 0; k < sizeof numbers / sizeof *numbers; k++) {
            lua_pushnumber(L, numbers[k].value);
            lua_setfield(L, -2, numbers[k].key);
        }
        lua_pushboolean(L, info->best_feasible);
        lua_setfield(L, -2, "best_feasible");
    }
    if (lua_pcall(L, 1, 1, 0) != LUA_OK) {
        lua_setfield(L, LUA_REGISTRYINDEX, ERR_KEY);
        lp->failed = 1;
        return 1;
    }
    int stop = lua_toboolean(L, -1);
    lua_pop(L, 1);
    return stop;
}

/* ---- argument checks ---------------------------------------------------------- */

static const char *const known_keys[] = {"f", "x0", "lower", "upper", "inequality", "equality",
                                         "gradient", "method", "options", "progress", "batch",
                                         "constraints", "check", NULL};
static const char *const known_options[] = {
    "delta", "xmu", "xmumax", "eps_x", "eps_g", "max_steps", "max_evaluations", "fd_step",
    "floor", "feasibility", "literal", "history", "noise", "eps_f", "curvature", "saddle", NULL};

/* Optional array field of numbers with exactly n entries (NULL if nil). */
static double *bounds_field(lua_State *L, int t, const char *key, int n)
{
    if (lua_getfield(L, t, key) == LUA_TNIL) {
        lua_pop(L, 1);
        return NULL;
    }
    size_t len;
    double *v = vs_lua_check_array(L, -1, &len, key);
    if ((int)len != n)
        vs_lua_error(L, "minimize: %s has %d values but x0 has %d", key, (int)len, n);
    lua_replace(L, -2); /* keep the buffer userdata on the stack */
    return v;
}

/* Optional array of functions: pushes it (or nothing), returns its length. */
static int functions_field(lua_State *L, int t, const char *key, int *index)
{
    *index = 0;
    int ty = lua_getfield(L, t, key);
    if (ty == LUA_TNIL) {
        lua_pop(L, 1);
        return 0;
    }
    if (ty == LUA_TFUNCTION) { /* a single function is a list of one */
        lua_createtable(L, 1, 0);
        lua_insert(L, -2);
        lua_rawseti(L, -2, 1);
    } else if (ty != LUA_TTABLE)
        vs_lua_error(L, "minimize: %s must be a table of functions, got %s", key,
                     lua_typename(L, ty));
    int len = (int)luaL_len(L, -1);
    for (int j = 1; j <= len; j++) {
        int tj = lua_rawgeti(L, -1, j);
        if (tj != LUA_TFUNCTION)
            vs_lua_error(L, "minimize: %s[%d] must be a function, got %s", key, j,
                         lua_typename(L, tj));
        lua_pop(L, 1);
    }
    *index = lua_gettop(L);
    return len;
}

static double option(lua_State *L, int opts, const char *key, double dflt)
{
    return opts ? vs_lua_opt_number_field(L, opts, key, dflt, "minimize") : dflt;
}

/* An integer option in [lo, hi], checked before the C cast (max_steps =
 * 1e300 became -2147483648); the core checks the rest of every option. */
static double integer_option(lua_State *L, int opts, const char *key, double dflt, double lo,
                             double hi)
{
    double v = option(L, opts, key, dflt);
    if (!(v >= lo && v <= hi) || v != floor(v)) {
        char msg[200]; /* lua_pushfstring has no %g */
        snprintf(msg, sizeof msg, "minimize: options.%s = %g must be an integer from %.0f to %.0f",
                 key, v, lo, hi);
        vs_lua_error(L, "%s", msg);
    }
    return v;
}

static void push_result(lua_State *L, const vs_optim_result *res)
{
    lua_createtable(L, 0, 16);
    push_x(L, res->x, res->n);
    lua_setfield(L, -2, "x");
    lua_pushnumber(L, res->f);
    lua_setfield(L, -2, "f");
    lua_pushinteger(L, res->evaluations);
    lua_setfield(L, -2, "evaluations");
    lua_pushinteger(L, res->gradients);
    lua_setfield(L, -2, "gradients");
    vs_lua_push_array(L, res->g, (size_t)res->m);
    lua_setfield(L, -2, "inequality");
    vs_lua_push_array(L, res->h, (size_t)res->r);
    lua_setfield(L, -2, "equality");
    lua_createtable(L, res->m + res->r, 0); /* g's then h's */
    for (int j = 0; j < res->m; j++) {
        lua_pushnumber(L, res->g[j]);
        lua_rawseti(L, -2, j + 1);
    }
    for (int j = 0; j < res->r; j++) {
        lua_pushnumber(L, res->h[j]);
        lua_rawseti(L, -2, res->m + j + 1);
    }
    lua_setfield(L, -2, "constraints");
    lua_pushnumber(L, res->max_violation);
    lua_setfield(L, -2, "max_violation");
    lua_pushboolean(L, res->converged);
    lua_setfield(L, -2, "converged");
    lua_pushboolean(L, res->feasible);
    lua_setfield(L, -2, "feasible");
    lua_pushboolean(L, res->stopped);
    lua_setfield(L, -2, "stopped");
    lua_pushstring(L, res->reason);
    lua_setfield(L, -2, "reason");
    lua_pushstring(L, res->method);
    lua_setfield(L, -2, "method");
    lua_createtable(L, res->n_history, 0);
    for (int i = 0; i < res->n_history; i++) {
        push_step(L, &res->history[i], res->n);
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "history");
    lua_createtable(L, res->n_phases, 0);
    for (int i = 0; i < res->n_phases; i++) {
        const vs_optim_phase *ph = &res->phases[i];
        lua_createtable(L, 0, 11);
        lua_pushinteger(L, ph->phase);
        lua_setfield(L, -2, "phase");
        lua_pushinteger(L, ph->steps);
        lua_setfield(L, -2, "steps");
        lua_pushinteger(L, ph->restarts);
        lua_setfield(L, -2, "restarts");
        lua_pushinteger(L, ph->evaluations);
        lua_setfield(L, -2, "evaluations");
        lua_pushnumber(L, ph->mu);
        lua_setfield(L, -2, "mu");
        lua_pushnumber(L, ph->delta);
        lua_setfield(L, -2, "delta");
        lua_pushnumber(L, ph->F);
        lua_setfield(L, -2, "F");
        lua_pushnumber(L, ph->f);
        lua_setfield(L, -2, "f");
        lua_pushnumber(L, ph->grad_norm);
        lua_setfield(L, -2, "grad_norm");
        lua_pushnumber(L, ph->max_violation);
        lua_setfield(L, -2, "max_violation");
        lua_pushinteger(L, ph->active);
        lua_setfield(L, -2, "active");
        lua_pushstring(L, ph->stop);
        lua_setfield(L, -2, "stop");
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "phases");
}

static int l_minimize(lua_State *L)
{
    vs_lua_check_table(L, 1);
    lua_settop(L, 1);
    vs_lua_check_keys(L, 1, "minimize", "field", known_keys);
    lua_problem lp = {.L = L};
    int tb = lua_getfield(L, 1, "batch");
    if (tb == LUA_TFUNCTION)
        lp.batch = lua_gettop(L);
    else if (tb != LUA_TNIL)
        vs_lua_error(L, "minimize: batch must be a function, got %s", luaL_typename(L, -1));
    int tf = lua_getfield(L, 1, "f");
    if (tf == LUA_TFUNCTION)
        lp.f = lua_gettop(L);
    else if (tf != LUA_TNIL || !lp.batch)
        vs_lua_error(L, "minimize: f must be a function, got %s", luaL_typename(L, -1));
    if (lua_getfield(L, 1, "x0") != LUA_TTABLE)
        vs_lua_error(L, "minimize: x0 must be a table of numbers, got %s", luaL_typename(L, -1));
    size_t n;
    double *x0 = vs_lua_check_array(L, -1, &n, "x0");
    if (n < 1)
        vs_lua_error(L, "minimize: x0 is empty (need at least one variable)");
    lp.n = (int)n;
    for (int k = 0; k < lp.n; k++)
        if (!isfinite(x0[k]))
            vs_lua_error(L, "minimize: x0[%d] = %f is not a finite number", k + 1, x0[k]);
    double *lower = bounds_field(L, 1, "lower", lp.n);
    double *upper = bounds_field(L, 1, "upper", lp.n);
    for (int k = 0; k < lp.n; k++) {
        double lo = lower ? lower[k] : -INFINITY, hi = upper ? upper[k] : INFINITY;
        if (isnan(lo) || isnan(hi))
            vs_lua_error(L, "minimize: variables[%d]: bound is nan", k + 1);
        char msg[200]; /* lua_pushfstring has no %g */
        if (lo > hi) {
            snprintf(msg, sizeof msg, "minimize: variables[%d]: lower %g > upper %g", k + 1, lo, hi);
            vs_lua_error(L, "%s", msg);
        }
        if (x0[k] < lo || x0[k] > hi) {
            snprintf(msg, sizeof msg, "minimize: x0[%d] = %g is outside [lower %g, upper %g]",
                     k + 1, x0[k], lo, hi);
            vs_lua_error(L, "%s", msg);
        }
    }
    if (lp.batch && !lp.f) {
        /* with batch alone, constraints = { inequality = m, equality = r }
         * gives how many values each result carries */
        if (lua_getfield(L, 1, "constraints") == LUA_TTABLE) {
            lp.m = (int)vs_lua_opt_number_field(L, lua_gettop(L), "inequality", 0, "minimize");
            lp.r = (int)vs_lua_opt_number_field(L, lua_gettop(L), "equality", 0, "minimize");
        }
        lua_pop(L, 1);
    } else {
        lp.m = functions_field(L, 1, "inequality", &lp.ineq);
        lp.r = functions_field(L, 1, "equality", &lp.eq);
    }
    int t = lua_getfield(L, 1, "gradient");
    if (t == LUA_TFUNCTION)
        lp.grad = lua_gettop(L);
    else if (t != LUA_TNIL)
        vs_lua_error(L, "minimize: gradient must be a function or nil, got %s", lua_typename(L, t));
    t = lua_getfield(L, 1, "progress");
    if (t == LUA_TFUNCTION)
        lp.progress = lua_gettop(L);
    else if (t != LUA_TNIL)
        vs_lua_error(L, "minimize: progress must be a function or nil, got %s", lua_typename(L, t));
    const char *method = "lfopc";
    t = lua_getfield(L, 1, "method");
    if (t == LUA_TSTRING)
        method = lua_tostring(L, -1);
    else if (t != LUA_TNIL)
        vs_lua_error(L, "minimize: method must be a string (one of %s), got %s",
                     vs_optim_method_list(), lua_typename(L, t));
    int opts = 0;
    t = lua_getfield(L, 1, "options");
    if (t == LUA_TTABLE) {
        opts = lua_gettop(L);
        vs_lua_check_keys(L, opts, "minimize", "option", known_options);
    } else if (t != LUA_TNIL)
        vs_lua_error(L, "minimize: options must be a table, got %s", lua_typename(L, t));

    vs_optim_options o;
    vs_optim_options_default(&o);
    o.delta = option(L, opts, "delta", o.delta);
    o.xmu = option(L, opts, "xmu", o.xmu);
    o.xmumax = option(L, opts, "xmumax", o.xmumax);
    o.eps_x = option(L, opts, "eps_x", o.eps_x);
    o.eps_g = option(L, opts, "eps_g", o.eps_g);
    o.max_steps = (int)integer_option(L, opts, "max_steps", o.max_steps, 1, INT_MAX);
    o.max_evaluations = (long)integer_option(L, opts, "max_evaluations", 0, 0, 9007199254740992.0);
    o.feasibility = option(L, opts, "feasibility", o.feasibility);
    o.noise = option(L, opts, "noise", o.noise);
    o.eps_f = option(L, opts, "eps_f", o.eps_f);
    o.saddle = (int)integer_option(L, opts, "saddle", o.saddle, 0, 1000);
    if (opts) { /* Dynamic-Q's model of f: "diagonal" (default) or "spherical" */
        int ct = lua_getfield(L, opts, "curvature");
        const char *cv = ct == LUA_TSTRING ? lua_tostring(L, -1) : NULL;
        if (ct != LUA_TNIL && (!cv || (strcmp(cv, "diagonal") && strcmp(cv, "spherical"))))
            vs_lua_error(L, "minimize: options.curvature = %s: \"diagonal\" or \"spherical\"",
                         cv ? cv : luaL_typename(L, -1));
        o.spherical = cv && strcmp(cv, "spherical") == 0;
        lua_pop(L, 1);
    }
    if (opts) {
        lua_getfield(L, opts, "literal");
        o.literal = lua_toboolean(L, -1);
        lua_getfield(L, opts, "history");
        o.keep_history = lua_isnil(L, -1) || lua_toboolean(L, -1);
        lua_pop(L, 2);
    }
    vs_optim_problem p;
    vs_optim_problem_init(&p, lp.n, lp.m, lp.r);
    p.fd_step = option(L, opts, "fd_step", 0); /* relative step: see the header */
    p.floor = option(L, opts, "floor", -INFINITY);
    p.lower = lower;
    p.upper = upper;
    p.eval = lua_eval;
    p.batch = lp.batch ? lua_batch : NULL;
    p.gradient = lp.grad ? lua_gradient : NULL;
    p.constraints = lp.grad ? lua_constraints : NULL;
    p.user = &lp;
    if (lp.progress) {
        p.progress = lua_progress;
        p.progress_user = &lp;
    }

    vs_error err = {0};
    lua_getfield(L, 1, "check");
    if (lua_toboolean(L, -1)) { /* check = true: the checks alone, nothing evaluated */
        if (vs_optim_check(method, &p, x0, &o, &err) != VS_OK) {
            vs_error_prefix(&err, "minimize: ");
            return vs_lua_raise(L, &err);
        }
        lua_pushboolean(L, 1);
        return 1;
    }
    vs_optim_result res;
    vs_status st = vs_optim_minimize(method, &p, x0, &o, &res, &err);
    if (lp.failed) {
        vs_optim_result_free(&res);
        lua_getfield(L, LUA_REGISTRYINDEX, ERR_KEY);
        return lua_error(L); /* the progress or batch function's own error */
    }
    if (st != VS_OK) {
        vs_optim_result_free(&res);
        vs_error_prefix(&err, "minimize: ");
        return vs_lua_raise(L, &err);
    }
    push_result(L, &res);
    vs_optim_result_free(&res);
    return 1;
}

int vs_lua_open_optim(lua_State *L)
{
    lua_createtable(L, 0, 2);
    lua_pushcfunction(L, l_minimize);
    lua_setfield(L, -2, "minimize");
    lua_createtable(L, 0, 0);
    for (int i = 0; vs_optim_method_names[i]; i++) {
        lua_pushstring(L, vs_optim_method_names[i]);
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "methods");
    return 1;
}
