/* l_run.c — Lua binding of simulation runs (vehsim.run) and equilibrium.
 *
 *   core.simulate(vehicle, route | nil, { speed = 30 (km/h), dt = 0.001,
 *       output_dt = 0.01, t_end = 25, tyre = "point", equilibrium = option,
 *       wheel_equation = "corrected" | "thesis", initial = { q = {...}, qd = {...} } })
 *   core.equilibrium(vehicle, option [, route]) -> report table
 *   run:channel(name) -> { ... }, run:channels() -> names, run:count()
 *   run:stats(name [, t0, t1]) -> { rms, min, max, mean, n }
 *   core.run.defaults -> { speed = 30 (km/h), dt, output_dt, t_end } (vs_sim_options_default)
 *   run:summary() -> table, run:equilibrium() -> report table,
 *   run:vehicle() -> the vehicle as simulated (preloads after equilibrium)
 * A diverging simulation raises its error (time, DOF, last state) unless
 * opts.partial is true, when the partial run and the message are returned.
 *   core.run.encode(run) -> bytes; core.run.decode(bytes, vehicle, route | false) -> run
 *   (run_bytes.h: a run sent between the ranks of an MPI job) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "batch.h"
#include "pool.h"
#include "run.h"
#include "run_bytes.h"
#include "stats.h"
#include "vs_lua.h"

#define VS_RUN_MT "vehsim.run"

typedef struct {
    vs_run *run;
} run_box;

static vs_run *check_run(lua_State *L, int index)
{
    run_box *b = vs_lua_check_udata(L, index, VS_RUN_MT);
    return b->run;
}

/* t.key = v for the table on top of the stack */
static void set_number(lua_State *L, const char *key, double v)
{
    lua_pushnumber(L, v);
    lua_setfield(L, -2, key);
}

static double number_field(lua_State *L, int index, const char *key, double dflt)
{
    double v = dflt;
    int t = lua_getfield(L, index, key);
    if (t != LUA_TNIL) {
        int isnum;
        v = lua_tonumberx(L, -1, &isnum);
        if (!isnum)
            vs_lua_error(L, "simulate: option '%s' must be a number, got %s", key,
                         luaL_typename(L, -1));
    }
    lua_pop(L, 1);
    return v;
}

/* opts.initial = { q = {...}, qd = {...} }: at most n_dof numbers each. */
static void read_initial(lua_State *L, int index, const char *key, double *out, int n_dof)
{
    if (lua_getfield(L, index, key) != LUA_TNIL) {
        if (!lua_istable(L, -1))
            vs_lua_error(L, "simulate: initial.%s must be a table of numbers", key);
        lua_Integer len = luaL_len(L, -1);
        if (len > n_dof)
            vs_lua_error(L, "simulate: initial.%s has %d values, the vehicle has %d DOF", key,
                         (int)len, n_dof);
        for (lua_Integer i = 1; i <= len; i++) {
            lua_rawgeti(L, -1, i);
            int isnum;
            out[i - 1] = lua_tonumberx(L, -1, &isnum);
            if (!isnum)
                vs_lua_error(L, "simulate: initial.%s[%d] is not a number", key, (int)i);
            lua_pop(L, 1);
        }
    }
    lua_pop(L, 1);
}

static const char *const sim_options[] = {"speed", "dt", "output_dt", "t_end", "tyre",
                                          "equilibrium", "wheel_equation", "initial", "partial",
                                          "max_memory_mb", NULL};

static vs_equilibrium_option check_equilibrium_option(lua_State *L, const char *name)
{
    vs_equilibrium_option opt;
    vs_error err;
    if (vs_equilibrium_option_parse(name, &opt, &err) != VS_OK)
        vs_lua_raise(L, &err);
    return opt;
}

static void read_sim_options(lua_State *L, int index, const vs_vehicle *v, vs_sim_options *o)
{
    vs_sim_options_default(o);
    if (lua_isnoneornil(L, index))
        return;
    vs_lua_check_table(L, index);
    vs_lua_check_keys(L, index, "simulate", "option", sim_options);
    o->speed = number_field(L, index, "speed", o->speed * 3.6) / 3.6;
    o->dt = number_field(L, index, "dt", o->dt);
    o->output_dt = number_field(L, index, "output_dt", o->output_dt);
    o->t_end = number_field(L, index, "t_end", o->t_end);
    o->max_memory_mb = number_field(L, index, "max_memory_mb", o->max_memory_mb);
    if (lua_getfield(L, index, "tyre") != LUA_TNIL) {
        const char *tyre = lua_type(L, -1) == LUA_TSTRING ? vs_lua_check_text(L, -1, "simulate: tyre") : NULL;
        if (tyre && strcmp(tyre, "point") == 0)
            o->tyre = VS_TYRE_POINT;
        else if (tyre && strcmp(tyre, "sector") == 0)
            o->tyre = VS_TYRE_SECTOR;
        else if (tyre && strcmp(tyre, "sector_exact") == 0)
            o->tyre = VS_TYRE_SECTOR_EXACT;
        else
            vs_lua_error(L, "simulate: tyre = %s: expected \"point\", \"sector\" or \"sector_exact\"",
                         tyre ? tyre : luaL_typename(L, -1));
    }
    lua_pop(L, 1);
    if (lua_getfield(L, index, "equilibrium") != LUA_TNIL)
        o->equilibrium = check_equilibrium_option(L, vs_lua_check_text(L, -1, "simulate: equilibrium"));
    lua_pop(L, 1);
    if (lua_getfield(L, index, "wheel_equation") != LUA_TNIL) {
        const char *w = lua_type(L, -1) == LUA_TSTRING ? vs_lua_check_text(L, -1, "simulate: wheel_equation") : NULL;
        if (w && strcmp(w, "corrected") == 0)
            o->wheel_equation = VS_WHEEL_CORRECTED;
        else if (w && strcmp(w, "thesis") == 0)
            o->wheel_equation = VS_WHEEL_THESIS;
        else
            vs_lua_error(L, "simulate: wheel_equation = %s: expected \"corrected\" or \"thesis\"",
                         w ? w : luaL_typename(L, -1));
    }
    lua_pop(L, 1);
    if (lua_getfield(L, index, "initial") != LUA_TNIL) {
        if (!lua_istable(L, -1))
            vs_lua_error(L, "simulate: initial must be a table { q = {...}, qd = {...} }");
        int t = lua_gettop(L);
        read_initial(L, t, "q", o->q0, 2 + v->n_axles);
        read_initial(L, t, "qd", o->qd0, 2 + v->n_axles);
    }
    lua_pop(L, 1);
}

/* The equilibrium report as a Lua table (docs/reference.md). */
static void push_equilibrium(lua_State *L, const vs_equilibrium_result *e, const vs_vehicle *v)
{
    lua_createtable(L, 0, 10);
    lua_pushstring(L, vs_equilibrium_option_name(e->option));
    lua_setfield(L, -2, "option");
    static const char *const methods[] = {"none", "newton", "settling"};
    lua_pushstring(L, methods[e->method]);
    lua_setfield(L, -2, "method");
    lua_pushinteger(L, e->iterations);
    lua_setfield(L, -2, "iterations");
    lua_pushinteger(L, e->reset_passes);
    lua_setfield(L, -2, "reset_passes");
    lua_pushnumber(L, e->residual);
    lua_setfield(L, -2, "residual");
    lua_pushnumber(L, e->settling_time);
    lua_setfield(L, -2, "settling_time");
    vs_lua_push_array(L, e->q, (size_t)(2 + v->n_axles));
    lua_setfield(L, -2, "q");
    double total = 0;
    lua_createtable(L, v->n_axles, 0);
    for (int i = 0; i < v->n_axles; i++) {
        const vs_axle *a = &v->axle[i];
        const vs_axle_state *s = &e->eval.axle[i];
        lua_createtable(L, 0, 12);
#define FIELD(name, value) (lua_pushnumber(L, (value)), lua_setfield(L, -2, name))
        FIELD("deflection", s->deflection);
        FIELD("spring_initial", a->spring.initial);
        FIELD("spring_deflection", a->spring.ratio * s->deflection + a->spring.initial);
        FIELD("spring_force", s->spring_force);
        FIELD("bumpstop_deflection", a->bumpstop.ratio * s->deflection + a->bumpstop.initial);
        FIELD("bumpstop_force", s->bumpstop_force);
        FIELD("tyre_deflection", s->tyre_deflection);
        FIELD("wheel_force", s->wheel_force);
        FIELD("wheel_load", -s->wheel_force);
        FIELD("arm_angle", atan2(s->sin_beta, s->cos_beta));
#undef FIELD
        total += -s->wheel_force;
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "axles");
    lua_pushnumber(L, total);
    lua_setfield(L, -2, "total_wheel_load");
    lua_pushnumber(L, vs_vehicle_weight(v));
    lua_setfield(L, -2, "total_weight");
}

static int l_simulate(lua_State *L)
{
    const vs_vehicle *v = vs_lua_check_vehicle(L, 1);
    const vs_route *route = lua_isnoneornil(L, 2) ? NULL : vs_lua_check_route(L, 2);
    vs_sim_options o;
    read_sim_options(L, 3, v, &o);
    int partial = 0;
    if (lua_istable(L, 3)) {
        lua_getfield(L, 3, "partial");
        partial = lua_toboolean(L, -1);
        lua_pop(L, 1);
    }
    run_box *b = lua_newuserdatauv(L, sizeof *b, 1);
    b->run = NULL;
    luaL_setmetatable(L, VS_RUN_MT);
    if (route) { /* the run keeps its route alive (for plots, the sector tyre...) */
        lua_pushvalue(L, 2);
        lua_setiuservalue(L, -2, 1);
    }
    vs_error err;
    vs_lua_watch_signals();
    vs_status s = vs_simulate(v, route, &o, &b->run, &err);
    if (vs_lua_unwatch_signals() && s != VS_ERR_INTERRUPTED) { /* came as the run ended */
        vs_run_free(b->run);
        b->run = NULL;
        s = vs_error_set(&err, VS_ERR_INTERRUPTED, "simulation stopped at its end: interrupted");
    }
    if (s == VS_OK)
        return 1;
    if (s == VS_ERR_DIVERGED && partial && b->run) {
        vs_lua_where(L);
        lua_pushstring(L, err.message);
        lua_concat(L, 2);
        return 2;
    }
    return vs_lua_raise(L, &err);
}

/* ---- many runs at once, on the worker pool ---------------------------------- */

#define POOL_KEY "vehsim.pool"

typedef struct {
    vs_pool *pool;
} pool_box;

static int pool_gc(lua_State *L)
{
    pool_box *b = lua_touserdata(L, 1);
    vs_pool_free(b->pool);
    b->pool = NULL;
    return 0;
}

/* VEHSIM_WORKERS, under the limits of vs.workers (0..VS_POOL_MAX_WORKERS). */
static int env_workers(lua_State *L)
{
    int n;
    vs_error err;
    if (vs_pool_workers_parse("VEHSIM_WORKERS", getenv("VEHSIM_WORKERS"), &n, &err) != VS_OK)
        vs_lua_raise(L, &err);
    return n;
}

/* The process's pool, created on first use with VEHSIM_WORKERS threads
 * (default: one per processor), or replaced by core.run.set_workers(n). */
static vs_pool *get_pool(lua_State *L, int workers)
{
    lua_getfield(L, LUA_REGISTRYINDEX, POOL_KEY);
    pool_box *b = lua_touserdata(L, -1);
    lua_pop(L, 1);
    if (b && b->pool && (workers == 0 || vs_pool_workers(b->pool) == workers))
        return b->pool;
    if (workers == 0)
        workers = env_workers(L);
    if (b) {
        vs_pool_free(b->pool);
    } else {
        b = lua_newuserdatauv(L, sizeof *b, 0);
        lua_createtable(L, 0, 1);
        lua_pushcfunction(L, pool_gc);
        lua_setfield(L, -2, "__gc");
        lua_setmetatable(L, -2);
        lua_setfield(L, LUA_REGISTRYINDEX, POOL_KEY);
    }
    b->pool = vs_pool_new(workers);
    if (!b->pool)
        vs_lua_error(L, "cannot start %d worker threads", workers);
    return b->pool;
}

static int l_set_workers(lua_State *L)
{
    lua_Integer n = vs_lua_check_integer(L, 1);
    if (n < 0 || n > VS_POOL_MAX_WORKERS)
        return vs_lua_error(L, "workers = %I: give 1..%d, or 0 for one per processor", n,
                            VS_POOL_MAX_WORKERS);
    lua_pushinteger(L, vs_pool_workers(get_pool(L, n == 0 ? vs_pool_cpu_count() : (int)n)));
    return 1;
}

static int l_workers(lua_State *L)
{
    lua_pushinteger(L, vs_pool_workers(get_pool(L, 0)));
    return 1;
}

/* core.run.simulate_many{ {vehicle, route, opts}, ... } -> runs, errors:
 * the simulations run in parallel on the worker pool (vs_simulate_many,
 * batch.h; no Lua while they run); runs[i] is a run, or false with
 * errors[i] its error value (class and message, no position: tostring gives
 * the message). Options are all checked before any simulation starts. */
/* Read the n jobs of the table at index 1 into jobs (refusing a malformed
 * one: every option is checked before any simulation starts); keep holds
 * the job tables, so that their vehicles and routes stay alive. */
static void read_jobs(lua_State *L, vs_sim_job *jobs, int n, int keep)
{
    for (int i = 0; i < n; i++) {
        vs_sim_job *job = &jobs[i];
        memset(job, 0, sizeof *job);
        if (lua_rawgeti(L, 1, i + 1) != LUA_TTABLE)
            vs_lua_error(L, "simulate_many: job %d must be a table {vehicle, route, opts}", i + 1);
        int t = lua_gettop(L);
        lua_rawgeti(L, t, 1);
        job->vehicle = vs_lua_check_vehicle(L, -1);
        lua_rawgeti(L, t, 2);
        job->route = lua_toboolean(L, -1) ? vs_lua_check_route(L, -1) : NULL;
        lua_rawgeti(L, t, 3);
        read_sim_options(L, lua_gettop(L), job->vehicle, &job->options);
        lua_pop(L, 1);
        lua_pushvalue(L, t);
        lua_rawseti(L, keep, i + 1);
        lua_pop(L, 3);
    }
}

/* core.run.check_jobs(jobs): simulate_many's checks of its jobs, raising the
 * same error, without simulating (the ranks of an MPI job each check the
 * whole list before the jobs are shared out) */
static int l_check_jobs(lua_State *L)
{
    vs_lua_check_table(L, 1);
    int n = (int)luaL_len(L, 1);
    vs_sim_job *jobs = lua_newuserdatauv(L, (size_t)(n > 0 ? n : 1) * sizeof *jobs, 0);
    lua_createtable(L, n, 0);
    read_jobs(L, jobs, n, lua_gettop(L));
    return 0;
}

static int l_simulate_many(lua_State *L)
{
    vs_lua_check_table(L, 1);
    int n = (int)luaL_len(L, 1);
    size_t slots = (size_t)(n > 0 ? n : 1);
    vs_sim_job *jobs = lua_newuserdatauv(L, slots * sizeof *jobs, 0);
    vs_sim_result *results = lua_newuserdatauv(L, slots * sizeof *results, 0);
    lua_createtable(L, n, 0); /* keeps vehicles and routes alive meanwhile */
    int keep = lua_gettop(L);
    read_jobs(L, jobs, n, keep);
    vs_pool *pool = get_pool(L, 0);
    vs_error err;
    vs_lua_watch_signals();
    vs_simulate_many(jobs, n, pool, results, &err); /* per-job errors: below */
    if (vs_lua_unwatch_signals()) {
        vs_sim_results_free(results, n);
        return vs_lua_error_as(L, "interrupted", NULL, "simulate_many: %d simulations stopped: interrupted", n);
    }
    lua_createtable(L, n, 0);
    lua_createtable(L, n, 0);
    for (int i = 0; i < n; i++) {
        vs_sim_result *res = &results[i];
        if (res->status == VS_OK) {
            run_box *b = lua_newuserdatauv(L, sizeof *b, 1);
            b->run = res->run;
            res->run = NULL;
            luaL_setmetatable(L, VS_RUN_MT);
            lua_rawgeti(L, keep, i + 1);
            lua_rawgeti(L, -1, 2);
            lua_setiuservalue(L, -3, 1);
            lua_pop(L, 1);
        } else {
            vs_run_free(res->run);
            res->run = NULL;
            lua_pushboolean(L, 0);
            vs_lua_push_failure(L, &res->err); /* an error value of the job's class */
            lua_rawseti(L, -3, i + 1);
        }
        lua_rawseti(L, -3, i + 1);
    }
    return 2;
}

/* ---- a run as bytes (run_bytes.h) ------------------------------------------- */

static int l_encode(lua_State *L)
{
    const vs_run *r = check_run(L, 1);
    unsigned char *bytes = NULL;
    size_t len = 0;
    vs_error err;
    if (vs_run_encode(r, &bytes, &len, &err) != VS_OK)
        return vs_lua_raise(L, &err);
    lua_pushlstring(L, (const char *)bytes, len);
    free(bytes);
    return 1;
}

/* decode(bytes, vehicle, route | false | nil): the run keeps its route, as a
 * simulated one does */
static int l_decode(lua_State *L)
{
    size_t len;
    const char *bytes = luaL_checklstring(L, 1, &len);
    const vs_vehicle *v = vs_lua_check_vehicle(L, 2);
    int has_route = lua_toboolean(L, 3);
    if (has_route)
        vs_lua_check_route(L, 3);
    run_box *b = lua_newuserdatauv(L, sizeof *b, 1);
    b->run = NULL;
    luaL_setmetatable(L, VS_RUN_MT);
    if (has_route) {
        lua_pushvalue(L, 3);
        lua_setiuservalue(L, -2, 1);
    }
    vs_error err;
    if (vs_run_decode((const unsigned char *)bytes, len, v, &b->run, &err) != VS_OK)
        return vs_lua_raise(L, &err);
    return 1;
}

static int l_equilibrium(lua_State *L)
{
    const vs_vehicle *v = vs_lua_check_vehicle(L, 1);
    vs_equilibrium_option opt = VS_EQ_EQUAL_SPRINGS_RESET;
    if (!lua_isnoneornil(L, 2))
        opt = check_equilibrium_option(L, vs_lua_check_text(L, 2, "equilibrium: option"));
    const vs_route *route = lua_isnoneornil(L, 3) ? NULL : vs_lua_check_route(L, 3);
    vs_model m;
    vs_equilibrium_result res;
    vs_error err;
    if (vs_model_init(&m, v, route, 0.0, VS_TYRE_POINT, &err) != VS_OK ||
        vs_equilibrium(&m, opt, &res, &err) != VS_OK)
        return vs_lua_raise(L, &err);
    push_equilibrium(L, &res, &m.veh);
    return 1;
}

/* Channel k's samples (laid out on first use: run.h), or a Lua error. */
static const double *channel_data(lua_State *L, const vs_run *r, int k)
{
    const double *x = vs_run_channel(r, k);
    if (!x)
        vs_lua_error(L, "out of memory laying out channel '%s' (%zu samples)", r->names[k], r->n_out);
    return x;
}

static int channel_or_error(lua_State *L, const vs_run *r, int arg)
{
    const char *name = vs_lua_check_text(L, arg, "channel");
    int k = vs_run_channel_index(r, name);
    if (k < 0)
        vs_lua_error(L, "no channel '%s' in this run (see run:channels())", name);
    return k;
}

static int run_channel(lua_State *L)
{
    const vs_run *r = check_run(L, 1);
    int k = channel_or_error(L, r, 2);
    vs_lua_push_array(L, channel_data(L, r, k), r->n_out);
    return 1;
}

static int run_channels(lua_State *L)
{
    const vs_run *r = check_run(L, 1);
    lua_createtable(L, r->n_channels, 0);
    for (int k = 0; k < r->n_channels; k++) {
        lua_pushstring(L, r->names[k]);
        lua_rawseti(L, -2, k + 1);
    }
    return 1;
}

static int run_count(lua_State *L)
{
    lua_pushinteger(L, (lua_Integer)check_run(L, 1)->n_out);
    return 1;
}

static int run_stats(lua_State *L)
{
    const vs_run *r = check_run(L, 1);
    int k = channel_or_error(L, r, 2);
    const double *t = channel_data(L, r, 0);
    size_t first = 0, last = r->n_out;
    if (!lua_isnoneornil(L, 3) || !lua_isnoneornil(L, 4)) {
        double t0 = vs_lua_opt_number(L, 3, -INFINITY), t1 = vs_lua_opt_number(L, 4, INFINITY);
        if (!(t0 <= t1))
            return vs_lua_error(L, "stats: window [%f, %f] is empty", t0, t1);
        vs_stats_window(t, r->n_out, t0, t1, &first, &last);
        if (first >= last)
            return vs_lua_error(L, "stats: no output instant in [%f, %f]", t0, t1);
    }
    vs_stats s = vs_stats_of(channel_data(L, r, k) + first, last - first);
    lua_createtable(L, 0, 5);
    set_number(L, "rms", s.rms);
    set_number(L, "min", s.min);
    set_number(L, "max", s.max);
    set_number(L, "mean", s.mean);
    lua_pushinteger(L, (lua_Integer)s.n);
    lua_setfield(L, -2, "n");
    return 1;
}

static int run_summary(lua_State *L)
{
    const vs_run *r = check_run(L, 1);
    lua_createtable(L, 0, 12);
    lua_pushinteger(L, (lua_Integer)r->steps);
    lua_setfield(L, -2, "steps");
    lua_pushinteger(L, (lua_Integer)r->n_out);
    lua_setfield(L, -2, "outputs");
    lua_pushnumber(L, r->t_stopped);
    lua_setfield(L, -2, "t_end");
    lua_pushboolean(L, r->diverged);
    lua_setfield(L, -2, "diverged");
    lua_pushnumber(L, r->options.speed * 3.6);
    lua_setfield(L, -2, "speed");
    lua_pushnumber(L, r->options.dt);
    lua_setfield(L, -2, "dt");
    lua_pushnumber(L, r->options.output_dt);
    lua_setfield(L, -2, "output_dt");
    lua_pushstring(L, r->options.tyre == VS_TYRE_SECTOR         ? "sector"
                      : r->options.tyre == VS_TYRE_SECTOR_EXACT ? "sector_exact"
                                                                : "point");
    lua_setfield(L, -2, "tyre");
    lua_pushstring(L, r->options.wheel_equation == VS_WHEEL_THESIS ? "thesis" : "corrected");
    lua_setfield(L, -2, "wheel_equation");
    lua_createtable(L, r->n_axles, 0);
    lua_createtable(L, r->n_axles, 0);
    int left = 0;
    for (int i = 0; i < r->n_axles; i++) {
        if (r->t_past_end[i] >= 0) {
            lua_pushnumber(L, r->t_past_end[i]);
            left = 1;
        } else {
            lua_pushboolean(L, 0);
        }
        lua_rawseti(L, -3, i + 1);
        lua_pushnumber(L, r->t_airborne[i]);
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -3, "airborne_time");
    lua_setfield(L, -2, "past_road_end");
    lua_pushboolean(L, left);
    lua_setfield(L, -2, "left_profile");
    /* how far the run went: the front wheel starts at x = 0 (docs/roads.md) */
    set_number(L, "distance", r->options.speed * r->t_stopped);
    if (lua_getiuservalue(L, 1, 1) == LUA_TUSERDATA) {
        lua_pushnumber(L, vs_route_end(vs_lua_check_route(L, -1)));
        lua_setfield(L, -3, "road_end");
    }
    lua_pop(L, 1);
    return 1;
}

static int run_equilibrium(lua_State *L)
{
    const vs_run *r = check_run(L, 1);
    push_equilibrium(L, &r->equilibrium, &r->vehicle);
    return 1;
}

static int run_vehicle(lua_State *L)
{
    vs_lua_push_vehicle(L, &check_run(L, 1)->vehicle);
    return 1;
}

static int run_gc(lua_State *L)
{
    run_box *b = luaL_checkudata(L, 1, VS_RUN_MT);
    vs_run_free(b->run);
    b->run = NULL;
    return 0;
}

static int run_tostring(lua_State *L)
{
    const vs_run *r = check_run(L, 1);
    const double *t = channel_data(L, r, 0);
    lua_pushfstring(L, "run: %s, %d km/h, t = 0 .. %f s, %d outputs, %d channels%s",
                    r->vehicle.name, (int)lround(r->options.speed * 3.6),
                    r->n_out ? t[r->n_out - 1] : 0.0, (int)r->n_out, r->n_channels,
                    r->diverged ? " (stopped early)" : "");
    return 1;
}

int vs_lua_open_run(lua_State *L)
{
    static const luaL_Reg methods[] = {{"channel", run_channel},
                                       {"channels", run_channels},
                                       {"count", run_count},
                                       {"stats", run_stats},
                                       {"summary", run_summary},
                                       {"equilibrium", run_equilibrium},
                                       {"vehicle", run_vehicle},
                                       {NULL, NULL}};
    static const luaL_Reg meta[] = {{"__gc", run_gc}, {"__tostring", run_tostring}, {NULL, NULL}};
    vs_lua_new_type(L, VS_RUN_MT, methods, meta);
    static const luaL_Reg functions[] = {
        {"simulate", l_simulate}, {"simulate_many", l_simulate_many},
        {"equilibrium", l_equilibrium}, {"workers", l_workers},
        {"set_workers", l_set_workers}, {"encode", l_encode}, {"decode", l_decode},
        {"check_jobs", l_check_jobs},
        {NULL, NULL}};
    lua_newtable(L);
    luaL_setfuncs(L, functions, 0);
    vs_sim_options o;
    vs_sim_options_default(&o);
    lua_createtable(L, 0, 4);
    set_number(L, "speed", o.speed * 3.6);
    set_number(L, "dt", o.dt);
    set_number(L, "output_dt", o.output_dt);
    set_number(L, "t_end", o.t_end);
    lua_setfield(L, -2, "defaults");
    /* the method table, so that the Lua layer can add methods written in Lua */
    luaL_getmetatable(L, VS_RUN_MT);
    lua_getfield(L, -1, "__index");
    lua_setfield(L, -3, "methods");
    lua_pop(L, 1);
    return 1;
}
