/* l_tyre.c — Lua binding of the tyre contact models (tyre.h), for rig tests
 * and pictures; the simulation calls the core directly.
 *
 *   core.tyre.contact(route | nil, { radius =, x =, y =, vx = 0, vy = 0,
 *                                    model = "sector" | "sector_exact" | "point",
 *                                    spokes = 40 })
 *     -> { deflection, rate, phi, area, area_factor, depth, airborne, road_height,
 *          road_slope, off_profile, force_direction = { sin_phi, cos_phi } }
 *     "sector" reads the route's shared contact map (as simulations do),
 *     "sector_exact" evaluates the contact anew; area is the factor on the
 *     force (1), area_factor the diagnostic of vs_tyre_area_factor.
 *   core.tyre.spokes(route | nil, { radius =, x =, y =, spokes = 40 })
 *     -> angles, lengths: spoke k (k = 1..N) points at angle
 *        α_k = −π/2 + (k − 1)·2π/N (radians from the +x axis, counter-clockwise,
 *        so spoke 1 points straight down) and its length ρ_k is the distance
 *        from the centre to the first road crossing along it (vs_route_ray),
 *        or the radius when the road is not met within it.
 * A nil route is level road at height 0. Units: m, m/s, rad. */
#include <math.h>
#include <string.h>

#include "tyre.h"
#include "tyre_map.h"
#include "vs_lua.h"

#define PI 3.14159265358979323846
#define SPOKES_MIN 8
#define SPOKES_MAX 510   /* what vs_tyre_sector honours without clamping */
#define PICTURE_SPOKES_MAX 100000

static const vs_route *opt_route(lua_State *L, int index)
{
    return lua_isnoneornil(L, index) ? NULL : vs_lua_check_route(L, index);
}

/* A finite number field; required when dflt is NAN. */
static double number_field(lua_State *L, int index, const char *key, double dflt, const char *fn)
{
    int t = lua_getfield(L, index, key);
    double v = dflt;
    if (t == LUA_TNIL) {
        if (isnan(dflt))
            vs_lua_error(L, "%s: option '%s' is required", fn, key);
    } else {
        int isnum;
        v = lua_tonumberx(L, -1, &isnum);
        if (!isnum)
            vs_lua_error(L, "%s: option '%s' must be a number, got %s", fn, key,
                         lua_typename(L, t));
        if (!isfinite(v))
            vs_lua_error(L, "%s: option '%s' = %f is not a finite number", fn, key, v);
    }
    lua_pop(L, 1);
    return v;
}

static int spokes_field(lua_State *L, int index, int lo, int hi, const char *fn)
{
    int t = lua_getfield(L, index, "spokes");
    int n = VS_TYRE_SPOKES;
    if (t != LUA_TNIL) {
        int isint;
        lua_Integer k = lua_tointegerx(L, -1, &isint);
        if (!isint || k < lo || k > hi)
            vs_lua_error(L, "%s: option 'spokes' must be an integer from %d to %d, got %s", fn,
                         lo, hi, luaL_tolstring(L, -1, NULL));
        n = (int)k;
    }
    lua_pop(L, 1);
    return n;
}

typedef struct {
    double r, x, y;
} centre;

static centre read_centre(lua_State *L, int index, const char *fn)
{
    centre c;
    c.r = number_field(L, index, "radius", NAN, fn);
    if (!(c.r > 0))
        vs_lua_error(L, "%s: option 'radius' = %f must be > 0", fn, c.r);
    c.x = number_field(L, index, "x", NAN, fn);
    c.y = number_field(L, index, "y", NAN, fn);
    return c;
}

static void set_number(lua_State *L, const char *key, double v)
{
    lua_pushnumber(L, v);
    lua_setfield(L, -2, key);
}

static int tyre_contact(lua_State *L)
{
    static const char *const fn = "tyre.contact";
    static const char *const known[] = {"radius", "x", "y", "vx", "vy", "model", "spokes", NULL};
    const vs_route *route = opt_route(L, 1);
    vs_lua_check_table(L, 2);
    vs_lua_check_keys(L, 2, fn, "option", known);
    centre c = read_centre(L, 2, fn);
    double vx = number_field(L, 2, "vx", 0.0, fn), vy = number_field(L, 2, "vy", 0.0, fn);
    int t = lua_getfield(L, 2, "model");
    int sector = 1; /* 0 point, 1 sector (map), 2 sector exact */
    if (t != LUA_TNIL) {
        const char *name = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : NULL;
        if (name && strcmp(name, "point") == 0)
            sector = 0;
        else if (name && strcmp(name, "sector_exact") == 0)
            sector = 2;
        else if (!name || strcmp(name, "sector") != 0)
            vs_lua_error(L, "%s: option 'model' must be \"sector\", \"sector_exact\" or \"point\", "
                         "got %s", fn, luaL_tolstring(L, -1, NULL));
    }
    lua_pop(L, 1);
    int n = spokes_field(L, 2, SPOKES_MIN, SPOKES_MAX, fn);

    vs_route_cursor cursor = {0};
    vs_tyre_contact out;
    vs_tyre_map *map = NULL;
    if (sector == 1 && route) {
        vs_error err;
        if (!(map = vs_tyre_map_get(route, c.r, n, &err)))
            vs_lua_error(L, "%s: %s", fn, err.message);
    }
    if (map)
        vs_tyre_map_contact(map, &cursor, c.x, c.y, vx, vy, &out);
    else if (sector)
        vs_tyre_sector(route, &cursor, c.r, n, c.x, c.y, vx, vy, &out);
    else
        vs_tyre_point(route, &cursor, c.r, c.x, c.y, vx, vy, &out);

    lua_createtable(L, 0, 12);
    set_number(L, "depth", out.depth);
    set_number(L, "area_factor", vs_tyre_area_factor(c.r, out.deflection, out.depth));
    set_number(L, "deflection", out.deflection);
    set_number(L, "rate", out.rate);
    set_number(L, "phi", out.phi);
    set_number(L, "area", out.area);
    lua_pushboolean(L, out.airborne);
    lua_setfield(L, -2, "airborne");
    set_number(L, "road_height", out.road_height);
    set_number(L, "road_slope", out.road_slope);
    lua_pushinteger(L, out.off_profile);
    lua_setfield(L, -2, "off_profile");
    lua_createtable(L, 2, 0);
    lua_pushnumber(L, out.sin_phi);
    lua_rawseti(L, -2, 1);
    lua_pushnumber(L, out.cos_phi);
    lua_rawseti(L, -2, 2);
    lua_setfield(L, -2, "force_direction");
    return 1;
}

/* Length of one spoke over level ground at height 0. */
static double level_spoke(double y, double uy, double r)
{
    if (y <= 0)
        return 0;
    if (uy >= 0)
        return r;
    double s = y / -uy;
    return s < r ? s : r;
}

static int tyre_spokes(lua_State *L)
{
    static const char *const fn = "tyre.spokes";
    static const char *const known[] = {"radius", "x", "y", "spokes", NULL};
    const vs_route *route = opt_route(L, 1);
    vs_lua_check_table(L, 2);
    vs_lua_check_keys(L, 2, fn, "option", known);
    centre c = read_centre(L, 2, fn);
    int n = spokes_field(L, 2, 1, PICTURE_SPOKES_MAX, fn);

    vs_route_cursor cursor = {0};
    lua_createtable(L, n, 0); /* angles */
    lua_createtable(L, n, 0); /* lengths */
    for (int k = 0; k < n; k++) {
        double a = -0.5 * PI + 2 * PI * k / n;
        double ux = cos(a), uy = sin(a), s;
        if (k == 0) { /* exactly down, whatever the rounding of cos(−π/2) */
            ux = 0;
            uy = -1;
        }
        if (!route)
            s = level_spoke(c.y, uy, c.r);
        else if (!vs_route_ray(route, &cursor, c.x, c.y, ux, uy, c.r, &s) || s > c.r)
            s = c.r;
        lua_pushnumber(L, a);
        lua_rawseti(L, -3, k + 1);
        lua_pushnumber(L, s);
        lua_rawseti(L, -2, k + 1);
    }
    return 2;
}

int vs_lua_open_tyre(lua_State *L)
{
    static const luaL_Reg functions[] = {
        {"contact", tyre_contact}, {"spokes", tyre_spokes}, {NULL, NULL}};
    luaL_newlib(L, functions);
    lua_pushinteger(L, VS_TYRE_SPOKES);
    lua_setfield(L, -2, "default_spokes");
    return 1;
}
