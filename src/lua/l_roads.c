/* l_roads.c — Lua constructors of routes from the road generators
 * (road_gen.h) and from OpenCRG files (crg.h). Each takes one options table;
 * required fields must be present, unknown fields are refused (a typo must
 * not silently fall back to a default), and the result is a vehsim.route.
 *
 *   route.level{ length =, dx = 0.05 }
 *   route.ramp{ lead_in =, length =, rise =, run_out = }
 *   route.step{ lead_in =, height =, transition = 0.005, run_out = }
 *   route.sine{ lead_in =, amplitude =, wavelength =, cycles =, run_out = }
 *   route.half_round{ lead_in =, radius =, run_out =, dx = 0.001 }
 *   route.trapezoid{ lead_in =, height =, ramp_up =, top =, ramp_down =, run_out = }
 *   route.ditch_bump{ lead_in =, ditch_depth = 0.3, ditch_width = 1.5, gap = 0.5,
 *                     bump_height = 0.3, bump_width = 0.6, run_out = }
 *   route.iso8608{ class = "C" | gd =, length =, dx = 0.05, seed = 1, n_min = 0.01,
 *                  n_max = 4, fade = 5, lead_in = 10, run_out = 20 }
 *   route.concat(r1, r2, ...)
 *   route.crg(path, { v = 0 | {v1, v2}, absolute = false }) */
#include <math.h>
#include <string.h>

#include "crg.h"
#include "road_gen.h"
#include "vs_lua.h"

#define REQUIRED NAN /* marks an option without a default */

typedef struct {
    const char *name;
    double dflt;
} option_spec;

/* Read the numeric options of generator `fn` from the table at index 1 into
 * values[], in the order of specs; string options listed in `extra` are
 * allowed but not read here. */
static void read_options(lua_State *L, const char *fn, const option_spec *specs, int n,
                         double *values, const char *const *extra)
{
    const char *known[16]; /* the numeric options, then the string ones, NULL-ended */
    int k = 0;
    for (int i = 0; i < n && k < 15; i++)
        known[k++] = specs[i].name;
    for (int i = 0; extra && extra[i] && k < 15; i++)
        known[k++] = extra[i];
    known[k] = NULL;
    vs_lua_check_table(L, 1);
    vs_lua_check_keys(L, 1, fn, "option", known);
    for (int i = 0; i < n; i++) {
        int t = lua_getfield(L, 1, specs[i].name);
        if (t == LUA_TNIL) {
            if (isnan(specs[i].dflt))
                vs_lua_error(L, "%s: option '%s' is required", fn, specs[i].name);
            values[i] = specs[i].dflt;
        } else {
            int isnum;
            values[i] = lua_tonumberx(L, -1, &isnum);
            if (!isnum)
                vs_lua_error(L, "%s: option '%s' must be a number, got %s", fn, specs[i].name,
                             luaL_typename(L, -1));
        }
        lua_pop(L, 1);
    }
}

/* Turn a generator's result into a route (the profile is consumed). */
static int push_generated(lua_State *L, vs_status s, vs_profile *p, const vs_error *gen_err,
                          const char *what)
{
    if (s != VS_OK)
        return vs_lua_raise(L, gen_err);
    vs_route *r;
    vs_error err;
    s = vs_route_from_profile(&r, p, VS_ROUTE_REFUSE, what, &err);
    vs_profile_free(p);
    if (s != VS_OK)
        return vs_lua_raise(L, &err);
    vs_lua_push_route(L, r);
    return 1;
}

static int road_level(lua_State *L)
{
    static const option_spec o[] = {{"length", REQUIRED}, {"dx", VS_ROAD_FLAT_DX}};
    double v[2];
    read_options(L, "level", o, 2, v, NULL);
    vs_profile p;
    vs_error err;
    vs_status s = vs_road_level(v[0], v[1], &p, &err);
    return push_generated(L, s, &p, &err, "level road");
}

static int road_ramp(lua_State *L)
{
    static const option_spec o[] = {
        {"lead_in", REQUIRED}, {"length", REQUIRED}, {"rise", REQUIRED}, {"run_out", REQUIRED}};
    double v[4];
    read_options(L, "ramp", o, 4, v, NULL);
    vs_profile p;
    vs_error err;
    vs_status s = vs_road_ramp(v[0], v[1], v[2], v[3], &p, &err);
    return push_generated(L, s, &p, &err, "ramp");
}

static int road_step(lua_State *L)
{
    static const option_spec o[] = {{"lead_in", REQUIRED}, {"height", REQUIRED},
                                    {"transition", VS_ROAD_STEP_TRANSITION}, {"run_out", REQUIRED}};
    double v[4];
    read_options(L, "step", o, 4, v, NULL);
    vs_profile p;
    vs_error err;
    vs_status s = vs_road_step(v[0], v[1], v[2], v[3], &p, &err);
    return push_generated(L, s, &p, &err, "step");
}

static int road_sine(lua_State *L)
{
    static const option_spec o[] = {{"lead_in", REQUIRED}, {"amplitude", REQUIRED},
                                    {"wavelength", REQUIRED}, {"cycles", REQUIRED},
                                    {"run_out", REQUIRED}};
    double v[5];
    read_options(L, "sine", o, 5, v, NULL);
    vs_profile p;
    vs_error err;
    vs_status s = vs_road_sine(v[0], v[1], v[2], v[3], v[4], &p, &err);
    return push_generated(L, s, &p, &err, "sine road");
}

static int road_half_round(lua_State *L)
{
    static const option_spec o[] = {
        {"lead_in", REQUIRED}, {"radius", REQUIRED}, {"run_out", REQUIRED}, {"dx", 0.001}};
    double v[4];
    read_options(L, "half_round", o, 4, v, NULL);
    vs_profile p;
    vs_error err;
    vs_status s = vs_road_half_round(v[0], v[1], v[2], v[3], &p, &err);
    return push_generated(L, s, &p, &err, "half-round bump");
}

static int road_trapezoid(lua_State *L)
{
    static const option_spec o[] = {{"lead_in", REQUIRED}, {"height", REQUIRED},
                                    {"ramp_up", REQUIRED},  {"top", REQUIRED},
                                    {"ramp_down", REQUIRED}, {"run_out", REQUIRED}};
    double v[6];
    read_options(L, "trapezoid", o, 6, v, NULL);
    vs_profile p;
    vs_error err;
    vs_status s = vs_road_trapezoid(v[0], v[1], v[2], v[3], v[4], v[5], &p, &err);
    return push_generated(L, s, &p, &err, "trapezoidal bump");
}

static int road_ditch_bump(lua_State *L)
{
    static const option_spec o[] = {{"lead_in", REQUIRED},   {"ditch_depth", 0.3},
                                    {"ditch_width", 1.5},    {"gap", 0.5},
                                    {"bump_height", 0.3},    {"bump_width", 0.6},
                                    {"run_out", REQUIRED}};
    double v[7];
    read_options(L, "ditch_bump", o, 7, v, NULL);
    vs_profile p;
    vs_error err;
    vs_status s = vs_road_ditch_bump(v[0], v[1], v[2], v[3], v[4], v[5], v[6], &p, &err);
    return push_generated(L, s, &p, &err, "ditch and bump");
}

static int road_iso8608(lua_State *L)
{
    static const option_spec o[] = {{"gd", 0.0},     {"length", REQUIRED}, {"dx", 0.05},
                                    {"seed", 1},     {"n_min", 0.01},      {"n_max", 4.0},
                                    {"fade", 5.0},   {"lead_in", 10.0},    {"run_out", 20.0}};
    static const char *const extra[] = {"class", NULL};
    double v[9];
    read_options(L, "iso8608", o, 9, v, extra);
    vs_iso8608 prm = {.gd_n0 = v[0], .length = v[1], .dx = v[2], .n_min = v[4],
                      .n_max = v[5], .fade = v[6], .lead_in = v[7], .run_out = v[8]};
    if (v[3] < 0 || v[3] != floor(v[3]) || v[3] > 9007199254740992.0)
        return vs_lua_error(L, "iso8608: seed = %f must be a non-negative integer", v[3]);
    prm.seed = (uint64_t)v[3];
    vs_error err;
    lua_getfield(L, 1, "class");
    int has_class = !lua_isnil(L, -1);
    if (has_class == (v[0] != 0.0))
        return vs_lua_error(L, "iso8608: give either class = \"A\"..\"H\" or gd = G_d(n0) in m^3");
    if (has_class && vs_iso8608_class_gd(vs_lua_check_text(L, -1, "iso8608: class"), &prm.gd_n0, &err) != VS_OK)
        return vs_lua_raise(L, &err);
    lua_pop(L, 1);
    vs_profile p;
    vs_status s = vs_road_iso8608(&prm, &p, &err);
    return push_generated(L, s, &p, &err, "ISO 8608 road");
}

static int road_concat(lua_State *L)
{
    int n = lua_gettop(L);
    if (n < 2)
        return vs_lua_error(L, "concat: give at least two routes");
    vs_route *first = vs_lua_check_route(L, 1);
    vs_profile acc = {first->n, first->x, first->y, NULL}, joined;
    int owned = 0; /* acc points into the first route until the first join */
    vs_error err;
    for (int i = 2; i <= n; i++) {
        vs_route *r = vs_lua_check_route(L, i);
        vs_profile next = {r->n, r->x, r->y, NULL};
        vs_status s = vs_road_concat(&acc, &next, &joined, &err);
        if (owned)
            vs_profile_free(&acc);
        if (s != VS_OK)
            return vs_lua_raise(L, &err);
        acc = joined;
        owned = 1;
    }
    vs_route *r;
    vs_status s = vs_route_from_profile(&r, &acc, VS_ROUTE_REFUSE, "concatenated route", &err);
    vs_profile_free(&acc);
    if (s != VS_OK)
        return vs_lua_raise(L, &err);
    vs_lua_push_route(L, r);
    return 1;
}

/* route.crg(path, { v = 0 | {v1, v2}, absolute = false }): a longitudinal
 * section (or the mean of two). By default heights are shifted as OpenCRG's
 * default modifiers do (the road's start on its right edge at z = 0), so
 * results equal crgEvaluv2z's; absolute = true keeps the file's elevation. */
static int road_crg(lua_State *L)
{
    const char *path = vs_lua_check_text(L, 1, "crg: path");
    double v1 = 0, v2 = 0;
    int mean = 0, absolute = 0;
    if (!lua_isnoneornil(L, 2)) {
        static const char *const known[] = {"v", "absolute", NULL};
        vs_lua_check_table(L, 2);
        vs_lua_check_keys(L, 2, "crg", "option", known);
        int t = lua_getfield(L, 2, "v");
        if (t == LUA_TNUMBER) {
            v1 = lua_tonumber(L, -1);
        } else if (t == LUA_TTABLE) {
            if (luaL_len(L, -1) != 2)
                return vs_lua_error(L, "crg: v = {v1, v2} needs exactly two offsets");
            lua_rawgeti(L, -1, 1);
            lua_rawgeti(L, -2, 2);
            if (!lua_isnumber(L, -2) || !lua_isnumber(L, -1))
                return vs_lua_error(L, "crg: v = {v1, v2} must hold two numbers");
            v1 = lua_tonumber(L, -2);
            v2 = lua_tonumber(L, -1);
            lua_pop(L, 2);
            mean = 1;
        } else if (t != LUA_TNIL) {
            return vs_lua_error(L, "crg: v must be a number or {v1, v2}, got %s",
                                luaL_typename(L, -1));
        }
        lua_pop(L, 1);
        lua_getfield(L, 2, "absolute");
        absolute = lua_toboolean(L, -1);
        lua_pop(L, 1);
    }
    vs_crg *crg;
    vs_error err;
    if (vs_crg_load(path, &crg, &err) != VS_OK)
        return vs_lua_raise(L, &err);
    vs_profile p;
    vs_status s = mean ? vs_crg_section_mean(crg, v1, v2, &p, &err)
                       : vs_crg_section(crg, v1, &p, &err);
    double offset = absolute ? 0.0 : vs_crg_opencrg_offset(crg);
    vs_crg_free(crg);
    if (s != VS_OK)
        return vs_lua_raise(L, &err);
    for (size_t i = 0; i < p.n; i++)
        p.y[i] += offset;
    vs_route *r;
    s = vs_route_from_profile(&r, &p, VS_ROUTE_REFUSE, path, &err);
    vs_profile_free(&p);
    if (s != VS_OK)
        return vs_lua_raise(L, &err);
    vs_lua_push_route(L, r);
    return 1;
}

void vs_lua_add_road_functions(lua_State *L)
{
    static const luaL_Reg functions[] = {
        {"level", road_level},         {"ramp", road_ramp},
        {"step", road_step},           {"sine", road_sine},
        {"half_round", road_half_round}, {"trapezoid", road_trapezoid},
        {"ditch_bump", road_ditch_bump}, {"iso8608", road_iso8608},
        {"concat", road_concat},       {"crg", road_crg},
        {NULL, NULL}};
    luaL_setfuncs(L, functions, 0);
}
