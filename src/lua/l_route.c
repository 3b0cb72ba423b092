/* l_route.c — Lua binding of road profiles (vehsim.route).
 *
 *   core.route_new{ x = {...}, y = {...}, duplicates = "nudge" | "error" }
 *   core.route_load(path [, { x =, z =, track =, unit =, x_unit =, z_unit =,
 *                             duplicates = }])   text / CSV (profile_text.h)
 *   rt:height(x | {x...}), rt:slope(x), rt:eval(x) -> height, slope, inside
 *   rt:contains(x), rt:start(), rt:finish(), rt:length(), #rt, rt:points()
 * Generators and the OpenCRG reader live in l_roads.c. */
#include <string.h>

#include <stdio.h>

#include "profile_text.h"
#include "vs_lua.h"

typedef struct {
    vs_route *route;
} route_box;

vs_route *vs_lua_check_route(lua_State *L, int index)
{
    route_box *b = vs_lua_check_udata(L, index, VS_ROUTE_MT);
    if (!b->route)
        vs_lua_error(L, "route has been freed");
    return b->route;
}

void vs_lua_push_route(lua_State *L, vs_route *route)
{
    route_box *b = lua_newuserdatauv(L, sizeof *b, 0);
    b->route = route;
    luaL_setmetatable(L, VS_ROUTE_MT);
}

/* duplicates = "error" (the default: a repeated x with another height is
 * refused naming both, a repeat with the same height merged) or "nudge" (an
 * explicit choice, warned about with what it did to the spline). */
static vs_route_duplicates check_duplicates_option(lua_State *L, int index)
{
    if (lua_isnoneornil(L, index))
        return VS_ROUTE_REFUSE;
    lua_getfield(L, index, "duplicates");
    const char *name = lua_isnil(L, -1) ? "error" : lua_tostring(L, -1);
    int which = name && strcmp(name, "error") == 0 ? 0 : name && strcmp(name, "nudge") == 0 ? 1 : -1;
    if (which < 0)
        vs_lua_error(L, "route: invalid option '%s' for duplicates (use \"error\" or \"nudge\")",
                     name ? name : luaL_typename(L, -1));
    lua_pop(L, 1);
    return which == 1 ? VS_ROUTE_NUDGE : VS_ROUTE_REFUSE;
}

/* The warning an explicit "nudge" earns: how many repeats moved, and how far
 * the spline now leaves the data (the numbers, not a hint). */
static void warn_nudged(lua_State *L, const vs_route *r, const char *what)
{
    if (r->nudged == 0 && !vs_route_wild(r))
        return;
    vs_lua_where(L);
    fprintf(stderr, "vehsim: warning: %s%s: %zu repeated x moved 1 µm forward (duplicates = "
            "\"nudge\"); the spline reaches y = %.4g m at x = %.6g, %.3g m beyond the data's "
            "heights [%.4g, %.4g] m\n", lua_tostring(L, -1), what, r->nudged, r->overshoot_y,
            r->overshoot_x, r->overshoot, r->range_min, r->range_max);
    lua_pop(L, 1);
}

/* Build a route from a profile, consuming the profile, and push it. */
static int push_profile_as_route(lua_State *L, vs_profile *p, vs_route_duplicates dup,
                                 const char *what)
{
    vs_route *r;
    vs_error err;
    vs_status s = vs_route_from_profile(&r, p, dup, what, &err);
    vs_profile_free(p);
    if (s != VS_OK)
        return vs_lua_raise(L, &err);
    warn_nudged(L, r, what);
    vs_lua_push_route(L, r);
    return 1;
}

static int route_new(lua_State *L)
{
    static const char *const known[] = {"x", "y", "duplicates", NULL};
    vs_lua_check_table(L, 1);
    vs_lua_check_keys(L, 1, "route", "field", known);
    vs_route_duplicates dup = check_duplicates_option(L, 1);
    size_t nx, ny;
    lua_getfield(L, 1, "x");
    const double *x = vs_lua_check_array(L, -1, &nx, "route.x");
    lua_getfield(L, 1, "y");
    const double *y = vs_lua_check_array(L, -1, &ny, "route.y");
    if (nx != ny)
        return vs_lua_error(L, "route: x has %d points but y has %d", (int)nx, (int)ny);
    vs_route *r;
    vs_error err;
    if (vs_route_new(&r, x, y, nx, dup, "route", &err) != VS_OK)
        return vs_lua_raise(L, &err);
    warn_nudged(L, r, "route");
    vs_lua_push_route(L, r);
    return 1;
}

/* A column option at the top of the stack: a header name or a number >= 1. */
static void check_column(lua_State *L, const char *option, const char **name, int *no)
{
    int isnum;
    lua_Integer i = lua_tointegerx(L, -1, &isnum);
    if (lua_type(L, -1) == LUA_TSTRING) {
        *name = vs_lua_check_text(L, -1, option);
    } else if (isnum && i >= 1 && i <= VS_TEXT_MAX_COLUMNS) {
        *no = (int)i;
    } else {
        luaL_tolstring(L, -1, NULL);
        vs_lua_error(L, "route.load: %s = %s: give a column name (\"left\") or number (1 to %d)",
                     option, lua_tostring(L, -1), VS_TEXT_MAX_COLUMNS);
    }
}

static const char *opt_string(lua_State *L, int index, const char *key)
{
    int t = lua_getfield(L, index, key);
    const char *v = NULL;
    if (t == LUA_TSTRING)
        v = vs_lua_check_text(L, -1, key);
    else if (t != LUA_TNIL)
        vs_lua_error(L, "route.load: %s must be a string, got %s", key, luaL_typename(L, -1));
    lua_pop(L, 1); /* the string stays alive in the options table */
    return v;
}

/* The options of route.load (index 2) into o; unknown keys are refused. */
static void check_load_options(lua_State *L, vs_profile_text_opts *o)
{
    static const char *const known[] = {"x", "z", "track", "unit", "x_unit", "z_unit",
                                        "duplicates", NULL};
    memset(o, 0, sizeof *o);
    if (lua_isnoneornil(L, 2))
        return;
    vs_lua_check_table(L, 2);
    vs_lua_check_keys(L, 2, "route.load", "option", known);
    if (lua_getfield(L, 2, "x") != LUA_TNIL)
        check_column(L, "x", &o->x_name, &o->x_no);
    lua_pop(L, 1);
    int t = lua_getfield(L, 2, "z");
    if (t == LUA_TTABLE) { /* z = {a, b}: two tracks averaged */
        if (luaL_len(L, -1) != 2)
            vs_lua_error(L, "route.load: z = {a, b} averages exactly two columns, got %d",
                         (int)luaL_len(L, -1));
        for (int k = 0; k < 2; k++) {
            lua_rawgeti(L, -1, k + 1);
            check_column(L, "z", &o->z_name[k], &o->z_no[k]);
            lua_pop(L, 1);
        }
        o->nz = 2;
    } else if (t != LUA_TNIL) {
        check_column(L, "z", &o->z_name[0], &o->z_no[0]);
        o->nz = 1;
    }
    lua_pop(L, 1);
    o->track = opt_string(L, 2, "track");
    const char *unit = opt_string(L, 2, "unit");
    o->x_unit = opt_string(L, 2, "x_unit");
    o->z_unit = opt_string(L, 2, "z_unit");
    if (unit && (o->x_unit || o->z_unit))
        vs_lua_error(L, "route.load: give unit (both columns) or x_unit / z_unit, not both");
    if (unit && vs_length_unit(unit) == 0)
        vs_lua_error(L, "route.load: unit = \"%s\" is not a length unit (use m, cm, mm, um or km)",
                     unit);
    if (unit)
        o->x_unit = o->z_unit = unit;
}

static int route_load(lua_State *L)
{
    const char *path = vs_lua_check_text(L, 1, "route.load: path");
    vs_profile_text_opts opts;
    check_load_options(L, &opts);
    vs_route_duplicates dup = check_duplicates_option(L, 2);
    vs_profile p;
    vs_error err;
    if (vs_profile_read_text_opts(path, &opts, &p, &err) != VS_OK)
        return vs_lua_raise(L, &err);
    return push_profile_as_route(L, &p, dup, path);
}

typedef enum { WANT_HEIGHT, WANT_SLOPE } route_want;

static int route_query(lua_State *L, route_want want)
{
    const vs_route *r = vs_lua_check_route(L, 1);
    vs_route_cursor cursor = {0};
    double h, s;
    if (lua_type(L, 2) == LUA_TTABLE) {
        lua_Integer n = luaL_len(L, 2);
        lua_createtable(L, (int)n, 0);
        for (lua_Integer i = 1; i <= n; i++) {
            lua_rawgeti(L, 2, i);
            int isnum;
            double x = lua_tonumberx(L, -1, &isnum);
            if (!isnum)
                return vs_lua_error(L, "bad argument #1 (entry %d is not a number)", (int)i);
            lua_pop(L, 1);
            vs_route_eval(r, &cursor, x, &h, &s);
            lua_pushnumber(L, want == WANT_HEIGHT ? h : s);
            lua_rawseti(L, -2, i);
        }
        return 1;
    }
    vs_route_eval(r, &cursor, vs_lua_check_number(L, 2), &h, &s);
    lua_pushnumber(L, want == WANT_HEIGHT ? h : s);
    return 1;
}

static int route_height(lua_State *L) { return route_query(L, WANT_HEIGHT); }
static int route_slope(lua_State *L) { return route_query(L, WANT_SLOPE); }

static int route_eval(lua_State *L)
{
    const vs_route *r = vs_lua_check_route(L, 1);
    double h, s;
    int where = vs_route_eval(r, NULL, vs_lua_check_number(L, 2), &h, &s);
    lua_pushnumber(L, h);
    lua_pushnumber(L, s);
    lua_pushboolean(L, where == 0);
    return 3;
}

static int route_contains(lua_State *L)
{
    const vs_route *r = vs_lua_check_route(L, 1);
    double x = vs_lua_check_number(L, 2);
    lua_pushboolean(L, x >= vs_route_start(r) && x <= vs_route_end(r));
    return 1;
}

static int route_start(lua_State *L)
{
    lua_pushnumber(L, vs_route_start(vs_lua_check_route(L, 1)));
    return 1;
}

static int route_finish(lua_State *L)
{
    lua_pushnumber(L, vs_route_end(vs_lua_check_route(L, 1)));
    return 1;
}

static int route_length(lua_State *L)
{
    const vs_route *r = vs_lua_check_route(L, 1);
    lua_pushnumber(L, vs_route_end(r) - vs_route_start(r));
    return 1;
}

static int route_len(lua_State *L)
{
    lua_pushinteger(L, (lua_Integer)vs_lua_check_route(L, 1)->n);
    return 1;
}

static int route_nudged(lua_State *L)
{
    lua_pushinteger(L, (lua_Integer)vs_lua_check_route(L, 1)->nudged);
    return 1;
}

static int route_points(lua_State *L)
{
    const vs_route *r = vs_lua_check_route(L, 1);
    vs_lua_push_array(L, r->x, r->n);
    vs_lua_push_array(L, r->y, r->n);
    return 2;
}

static int route_tostring(lua_State *L)
{
    const vs_route *r = vs_lua_check_route(L, 1);
    lua_pushfstring(L, "route: %d points, x %f .. %f m (%f m)", (int)r->n, vs_route_start(r),
                    vs_route_end(r), vs_route_end(r) - vs_route_start(r));
    return 1;
}

static int route_gc(lua_State *L)
{
    route_box *b = luaL_checkudata(L, 1, VS_ROUTE_MT);
    vs_route_free(b->route);
    b->route = NULL;
    return 0;
}

int vs_lua_open_route(lua_State *L)
{
    static const luaL_Reg methods[] = {
        {"height", route_height},   {"slope", route_slope},   {"eval", route_eval},
        {"contains", route_contains}, {"start", route_start}, {"finish", route_finish},
        {"length", route_length},   {"points", route_points}, {"nudged", route_nudged},
        {NULL, NULL}};
    static const luaL_Reg meta[] = {{"__gc", route_gc},
                                    {"__tostring", route_tostring},
                                    {"__len", route_len},
                                    {NULL, NULL}};
    vs_lua_new_type(L, VS_ROUTE_MT, methods, meta);

    static const luaL_Reg functions[] = {{"new", route_new}, {"load", route_load}, {NULL, NULL}};
    lua_newtable(L);
    luaL_setfuncs(L, functions, 0);
    vs_lua_add_road_functions(L);
    return 1;
}
