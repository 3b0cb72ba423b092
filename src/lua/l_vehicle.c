/* l_vehicle.c — Lua binding of vehicles (userdata "vehsim.vehicle", a
 * vs_vehicle held by value).
 *
 * The user-facing constructor, vehicle files and the property proxies are in
 * lua/vehsim/vehicle.lua, which checks field names and types, fills in the
 * defaults and hands this file a *canonical* vehicle-file table (every field
 * present, characteristics as x/c arrays). Here that table becomes the struct,
 * the core validates it (vs_vehicle_validate) and parameters are read and
 * written through the core's registry (paths and legacy numbers).
 *
 *   core.vehicle.new(canonical)     -> v | nil, message   (vehicle.lua raises)
 *   core.vehicle.assign(v, w)       copy w's data into v (an atomic edit)
 *   core.vehicle.metatable          so that vehicle.lua can add properties
 *   v:get(path | number), v:set(path | number, value), v:legacy(path) -> n | nil,
 *   v:path(number), v:copy(), v:table(), v:weight(), v:n_axles(),
 *   v:wheel_positions(), v == w */
#include <math.h>
#include <string.h>

#include "vs_lua.h"

vs_vehicle *vs_lua_check_vehicle(lua_State *L, int index)
{
    return vs_lua_check_udata(L, index, VS_VEHICLE_MT);
}

vs_vehicle *vs_lua_push_vehicle(lua_State *L, const vs_vehicle *v)
{
    vs_vehicle *u = lua_newuserdatauv(L, sizeof *u, 0);
    *u = *v;
    luaL_setmetatable(L, VS_VEHICLE_MT);
    return u;
}

/* ---- reading the canonical table ---------------------------------------------
 * Each reader leaves the stack as it found it and returns a status; on failure
 * err names the field by its path. vehicle.lua has already checked all of this
 * for the user; these checks keep core.vehicle.new safe when called directly. */

static vs_status read_number(lua_State *L, int t, const char *key, double *out,
                             const char *path, vs_error *err)
{
    int type = lua_getfield(L, t, key);
    int isnum = 0;
    *out = lua_tonumberx(L, -1, &isnum);
    lua_pop(L, 1);
    if (type != LUA_TNUMBER || !isnum)
        return vs_error_set(err, VS_ERR_INPUT, "%s%s: expected a number, got %s", path, key,
                            lua_typename(L, type));
    return VS_OK;
}

static vs_status read_count(lua_State *L, int t, const char *key, int *out, const char *path,
                            vs_error *err)
{
    double x;
    vs_status s = read_number(L, t, key, &x, path, err);
    if (s != VS_OK)
        return s;
    if (!(x >= 1 && x <= 1e6 && x == floor(x)))
        return vs_error_set(err, VS_ERR_INPUT, "%s%s = %g must be a positive integer", path, key, x);
    *out = (int)x;
    return VS_OK;
}

static vs_status read_string(lua_State *L, int t, const char *key, char *out, size_t size,
                             const char *path, vs_error *err)
{
    int type = lua_getfield(L, t, key);
    if (type != LUA_TSTRING) {
        lua_pop(L, 1);
        return vs_error_set(err, VS_ERR_INPUT, "%s%s: expected a string, got %s", path, key,
                            lua_typename(L, type));
    }
    size_t len;
    const char *s = lua_tolstring(L, -1, &len);
    int nul = vs_lua_nul_at(s, len);
    if (nul >= 0) {
        lua_pop(L, 1);
        return vs_error_set(err, VS_ERR_INPUT, "%s%s: the string holds a NUL byte at position %d "
                            "(names are text without NUL)", path, key, nul + 1);
    }
    if (len >= size) {
        lua_pop(L, 1);
        return vs_error_set(err, VS_ERR_INPUT, "%s%s = \"%.20s...\": at most %d characters", path,
                            key, s, (int)size - 1);
    }
    memcpy(out, s, len + 1);
    lua_pop(L, 1);
    return VS_OK;
}

/* Push field `key` of table t, which must be a table; returns its index. */
static vs_status open_table(lua_State *L, int t, const char *key, const char *path, vs_error *err)
{
    int type = lua_getfield(L, t, key);
    if (type != LUA_TTABLE) {
        lua_pop(L, 1);
        return vs_error_set(err, VS_ERR_INPUT, "%s%s: expected a table, got %s", path, key,
                            lua_typename(L, type));
    }
    return VS_OK;
}

/* Field `key` of table t: { x = {6}, c = {6} } -> a validated characteristic. */
static vs_status read_charac(lua_State *L, int t, const char *key, vs_charac *ch,
                             const char *path, vs_error *err)
{
    char sub[96];
    snprintf(sub, sizeof sub, "%s%s.", path, key);
    vs_status s = open_table(L, t, key, path, err);
    if (s != VS_OK)
        return s;
    double xc[2][6];
    for (int k = 0; k < 2 && s == VS_OK; k++) {
        const char *name = k == 0 ? "x" : "c";
        int type = lua_getfield(L, -1, name);
        if (type != LUA_TTABLE || lua_rawlen(L, -1) != 6)
            s = vs_error_set(err, VS_ERR_INPUT, "%s%s: expected a table of 6 numbers", sub, name);
        for (int i = 0; i < 6 && s == VS_OK; i++) {
            int isnum;
            lua_rawgeti(L, -1, i + 1);
            xc[k][i] = lua_tonumberx(L, -1, &isnum);
            if (lua_type(L, -1) != LUA_TNUMBER)
                s = vs_error_set(err, VS_ERR_INPUT, "%s%s[%d]: expected a number", sub, name, i + 1);
            lua_pop(L, 1);
        }
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
    if (s != VS_OK)
        return s;
    snprintf(sub, sizeof sub, "%s%s", path, key); /* "axle2.damper" */
    return vs_charac_init(ch, xc[0], xc[1], sub, err);
}

/* A spring, damper or bump stop: { ratio, count, [initial,] x, c }. */
static vs_status read_element(lua_State *L, int t, const char *key, vs_element *e,
                              int has_initial, const char *path, vs_error *err)
{
    char sub[96];
    snprintf(sub, sizeof sub, "%s%s.", path, key);
    vs_status s = open_table(L, t, key, path, err);
    if (s != VS_OK)
        return s;
    int et = lua_gettop(L);
    e->initial = 0;
    if ((s = read_number(L, et, "ratio", &e->ratio, sub, err)) == VS_OK &&
        (s = read_count(L, et, "count", &e->count, sub, err)) == VS_OK &&
        (!has_initial || (s = read_number(L, et, "initial", &e->initial, sub, err)) == VS_OK))
        s = read_charac(L, t, key, &e->ch, path, err); /* x, c of the element table */
    lua_pop(L, 1);
    return s;
}

static vs_status read_axle(lua_State *L, int t, int i, vs_axle *a, vs_error *err)
{
    char path[32];
    snprintf(path, sizeof path, "axle%d.", i + 1);
    vs_status s;
    if ((s = read_number(L, t, "unsprung_mass", &a->unsprung_mass, path, err)) != VS_OK)
        return s;
    a->spacing = 0;
    if (i > 0 && (s = read_number(L, t, "spacing", &a->spacing, path, err)) != VS_OK)
        return s;
    if ((s = open_table(L, t, "arm", path, err)) != VS_OK)
        return s;
    char sub[48];
    snprintf(sub, sizeof sub, "%sarm.", path);
    if ((s = read_number(L, -1, "d", &a->arm_d, sub, err)) == VS_OK)
        s = read_number(L, -1, "e", &a->arm_e, sub, err);
    lua_pop(L, 1);
    if (s != VS_OK ||
        (s = read_element(L, t, "spring", &a->spring, 1, path, err)) != VS_OK ||
        (s = read_element(L, t, "damper", &a->damper, 0, path, err)) != VS_OK ||
        (s = read_element(L, t, "bumpstop", &a->bumpstop, 1, path, err)) != VS_OK ||
        (s = open_table(L, t, "tyre", path, err)) != VS_OK)
        return s;
    int tt = lua_gettop(L);
    snprintf(sub, sizeof sub, "%styre.", path);
    if ((s = read_number(L, tt, "radius", &a->tyre.radius, sub, err)) == VS_OK &&
        (s = read_number(L, tt, "initial", &a->tyre.initial, sub, err)) == VS_OK &&
        (s = read_count(L, tt, "count", &a->tyre.count, sub, err)) == VS_OK &&
        (s = read_charac(L, tt, "stiffness", &a->tyre.stiffness, sub, err)) == VS_OK)
        s = read_charac(L, tt, "damping", &a->tyre.damping, sub, err);
    lua_pop(L, 1);
    return s;
}

/* Read the whole canonical table at index t into v (zeroed first). */
static vs_status read_vehicle(lua_State *L, int t, vs_vehicle *v, vs_error *err)
{
    memset(v, 0, sizeof *v);
    vs_status s;
    if ((s = read_string(L, t, "name", v->name, sizeof v->name, "", err)) != VS_OK ||
        (s = open_table(L, t, "body", "", err)) != VS_OK)
        return s;
    int bt = lua_gettop(L);
    if ((s = read_number(L, bt, "mass", &v->mass, "body.", err)) == VS_OK &&
        (s = read_number(L, bt, "pitch_inertia", &v->pitch_inertia, "body.", err)) == VS_OK &&
        (s = open_table(L, bt, "cg", "body.", err)) == VS_OK) {
        if ((s = read_number(L, -1, "x", &v->cg_x, "body.cg.", err)) == VS_OK)
            s = read_number(L, -1, "h", &v->cg_h, "body.cg.", err);
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
    if (s != VS_OK || (s = open_table(L, t, "axles", "", err)) != VS_OK)
        return s;
    int n = (int)lua_rawlen(L, -1);
    if (n < VS_MIN_AXLES || n > VS_MAX_AXLES) {
        lua_pop(L, 1);
        return vs_error_set(err, VS_ERR_INPUT, "axles: %d axles, a vehicle has %d to %d", n,
                            VS_MIN_AXLES, VS_MAX_AXLES);
    }
    v->n_axles = n;
    for (int i = 0; i < n && s == VS_OK; i++) {
        if (lua_rawgeti(L, -1, i + 1) != LUA_TTABLE)
            s = vs_error_set(err, VS_ERR_INPUT, "axle%d: expected a table", i + 1);
        else
            s = read_axle(L, lua_gettop(L), i, &v->axle[i], err);
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
    if (s != VS_OK || (s = open_table(L, t, "points", "", err)) != VS_OK)
        return s;
    n = (int)lua_rawlen(L, -1);
    if (n > VS_MAX_POINTS) {
        lua_pop(L, 1);
        return vs_error_set(err, VS_ERR_INPUT, "points: %d measuring points, at most %d", n,
                            VS_MAX_POINTS);
    }
    v->n_points = n;
    for (int i = 0; i < n && s == VS_OK; i++) {
        char path[32];
        snprintf(path, sizeof path, "points[%d].", i + 1);
        vs_point *p = &v->point[i];
        if (lua_rawgeti(L, -1, i + 1) != LUA_TTABLE)
            s = vs_error_set(err, VS_ERR_INPUT, "points[%d]: expected a table", i + 1);
        else if ((s = read_string(L, -1, "name", p->name, sizeof p->name, path, err)) == VS_OK &&
                 (s = read_number(L, -1, "x", &p->x, path, err)) == VS_OK)
            s = read_number(L, -1, "h", &p->h, path, err);
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
    return s != VS_OK ? s : vs_vehicle_validate(v, err);
}

static int vehicle_new(lua_State *L)
{
    vs_lua_check_table(L, 1);
    vs_vehicle v;
    vs_error err;
    if (read_vehicle(L, 1, &v, &err) != VS_OK) {
        lua_pushnil(L);
        lua_pushstring(L, err.message);
        return 2;
    }
    vs_lua_push_vehicle(L, &v);
    return 1;
}

/* ---- v:table(): the vehicle-file table ----------------------------------------- */

static void set_number(lua_State *L, const char *key, double x)
{
    lua_pushnumber(L, x);
    lua_setfield(L, -2, key);
}

static void set_integer(lua_State *L, const char *key, int n)
{
    lua_pushinteger(L, n);
    lua_setfield(L, -2, key);
}

static void set_xc(lua_State *L, const vs_charac *ch)
{
    vs_lua_push_array(L, ch->x, 6);
    lua_setfield(L, -2, "x");
    vs_lua_push_array(L, ch->c, 6);
    lua_setfield(L, -2, "c");
}

/* Exactly vs_charac_zero: what a missing component becomes, so leaving it out
 * of the table loads back the same vehicle. */
static int is_default_zero(const vs_charac *ch)
{
    vs_charac z;
    vs_charac_zero(&z);
    return memcmp(z.x, ch->x, sizeof z.x) == 0 && memcmp(z.c, ch->c, sizeof z.c) == 0;
}

static int is_absent(const vs_element *e)
{
    return e->ratio == 1 && e->count == 1 && e->initial == 0 && is_default_zero(&e->ch);
}

/* optional: a damper or bump stop, left out when absent */
static void set_element(lua_State *L, const char *key, const vs_element *e, int has_initial,
                        int optional)
{
    if (optional && is_absent(e))
        return;
    lua_createtable(L, 0, 5);
    set_number(L, "ratio", e->ratio);
    set_integer(L, "count", e->count);
    if (has_initial)
        set_number(L, "initial", e->initial);
    set_xc(L, &e->ch);
    lua_setfield(L, -2, key);
}

static int vehicle_table(lua_State *L)
{
    const vs_vehicle *v = vs_lua_check_vehicle(L, 1);
    lua_createtable(L, 0, 4);
    lua_pushstring(L, v->name);
    lua_setfield(L, -2, "name");

    lua_createtable(L, 0, 3);
    set_number(L, "mass", v->mass);
    set_number(L, "pitch_inertia", v->pitch_inertia);
    lua_createtable(L, 0, 2);
    set_number(L, "x", v->cg_x);
    set_number(L, "h", v->cg_h);
    lua_setfield(L, -2, "cg");
    lua_setfield(L, -2, "body");

    if (v->n_points > 0) {
        lua_createtable(L, v->n_points, 0);
        for (int i = 0; i < v->n_points; i++) {
            lua_createtable(L, 0, 3);
            lua_pushstring(L, v->point[i].name);
            lua_setfield(L, -2, "name");
            set_number(L, "x", v->point[i].x);
            set_number(L, "h", v->point[i].h);
            lua_rawseti(L, -2, i + 1);
        }
        lua_setfield(L, -2, "points");
    }

    lua_createtable(L, v->n_axles, 0);
    for (int i = 0; i < v->n_axles; i++) {
        const vs_axle *a = &v->axle[i];
        lua_createtable(L, 0, 8);
        set_number(L, "unsprung_mass", a->unsprung_mass);
        if (i > 0)
            set_number(L, "spacing", a->spacing);
        lua_createtable(L, 0, 2);
        set_number(L, "d", a->arm_d);
        set_number(L, "e", a->arm_e);
        lua_setfield(L, -2, "arm");
        set_element(L, "spring", &a->spring, 1, 0);
        set_element(L, "damper", &a->damper, 0, 1);
        set_element(L, "bumpstop", &a->bumpstop, 1, 1);
        lua_createtable(L, 0, 5);
        set_number(L, "radius", a->tyre.radius);
        set_number(L, "initial", a->tyre.initial);
        set_integer(L, "count", a->tyre.count);
        lua_createtable(L, 0, 2);
        set_xc(L, &a->tyre.stiffness);
        lua_setfield(L, -2, "stiffness");
        if (!is_default_zero(&a->tyre.damping)) {
            lua_createtable(L, 0, 2);
            set_xc(L, &a->tyre.damping);
            lua_setfield(L, -2, "damping");
        }
        lua_setfield(L, -2, "tyre");
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "axles");
    return 1;
}

/* ---- parameters ------------------------------------------------------------- */

/* Argument `index`: a path string or a legacy number (an integer 1-255). */
static vs_param check_param(lua_State *L, const vs_vehicle *v, int index)
{
    vs_param p = {0};
    vs_error err;
    vs_status s;
    if (lua_type(L, index) == LUA_TNUMBER) {
        lua_Number x = lua_tonumber(L, index);
        if (x != floor(x) || !(fabs(x) < 1e9))
            vs_lua_error(L, "legacy parameter %f: the numbers are integers 1 to 255", x);
        s = vs_vehicle_param_legacy(v, (int)x, &p, &err);
    } else if (lua_type(L, index) == LUA_TSTRING) {
        s = vs_vehicle_param_find(v, vs_lua_check_text(L, index, "vehicle parameter"), &p, &err);
    } else {
        vs_lua_error(L, "vehicle parameter: expected a path or a legacy number, got %s",
                     luaL_typename(L, index));
        return p; /* not reached */
    }
    if (s != VS_OK)
        vs_lua_raise(L, &err);
    return p;
}

static int vehicle_get(lua_State *L)
{
    const vs_vehicle *v = vs_lua_check_vehicle(L, 1);
    vs_param p = check_param(L, v, 2);
    if (p.kind == VS_PARAM_COUNT)
        lua_pushinteger(L, (lua_Integer)vs_vehicle_param_get(v, &p));
    else
        lua_pushnumber(L, vs_vehicle_param_get(v, &p));
    return 1;
}

static int vehicle_set(lua_State *L)
{
    vs_vehicle *v = vs_lua_check_vehicle(L, 1);
    vs_param p = check_param(L, v, 2);
    if (lua_type(L, 3) != LUA_TNUMBER) {
        char path[96];
        vs_vehicle_param_path(v, &p, path, sizeof path);
        return vs_lua_error(L, "%s: expected a number, got %s", path, luaL_typename(L, 3));
    }
    vs_error err;
    if (vs_vehicle_param_set(v, &p, lua_tonumber(L, 3), &err) != VS_OK)
        return vs_lua_raise(L, &err);
    return 0;
}

/* v:legacy(path) -> the legacy number, or nil when the parameter has none. */
static int vehicle_legacy(lua_State *L)
{
    const vs_vehicle *v = vs_lua_check_vehicle(L, 1);
    vs_lua_check_string(L, 2);
    vs_param p = check_param(L, v, 2);
    int n = vs_vehicle_param_legacy_number(&p);
    if (n > 0)
        lua_pushinteger(L, n);
    else
        lua_pushnil(L);
    return 1;
}

/* v:path(number | path) -> the canonical path. */
static int vehicle_path(lua_State *L)
{
    const vs_vehicle *v = vs_lua_check_vehicle(L, 1);
    vs_param p = check_param(L, v, 2);
    char path[96];
    vs_vehicle_param_path(v, &p, path, sizeof path);
    lua_pushstring(L, path);
    return 1;
}

/* ---- the rest ------------------------------------------------------------------ */

static int vehicle_copy(lua_State *L)
{
    vs_lua_push_vehicle(L, vs_lua_check_vehicle(L, 1));
    return 1;
}

static int vehicle_assign(lua_State *L)
{
    vs_vehicle *v = vs_lua_check_vehicle(L, 1);
    *v = *vs_lua_check_vehicle(L, 2);
    return 0;
}

static int vehicle_weight(lua_State *L)
{
    lua_pushnumber(L, vs_vehicle_weight(vs_lua_check_vehicle(L, 1)));
    return 1;
}

static int vehicle_n_axles(lua_State *L)
{
    lua_pushinteger(L, vs_lua_check_vehicle(L, 1)->n_axles);
    return 1;
}

/* x of each axle behind the front axle (the front axle is at 0). */
static int vehicle_wheel_positions(lua_State *L)
{
    const vs_vehicle *v = vs_lua_check_vehicle(L, 1);
    double x[VS_MAX_AXLES];
    for (int i = 0; i < v->n_axles; i++)
        x[i] = v->cg_x - vs_vehicle_wheel_ahead(v, i);
    vs_lua_push_array(L, x, (size_t)v->n_axles);
    return 1;
}

static int same_charac(const vs_charac *a, const vs_charac *b)
{
    return memcmp(a->x, b->x, sizeof a->x) == 0 && memcmp(a->c, b->c, sizeof a->c) == 0;
}

static int same_element(const vs_element *a, const vs_element *b)
{
    return a->ratio == b->ratio && a->count == b->count && a->initial == b->initial &&
           same_charac(&a->ch, &b->ch);
}

/* Field by field (not memcmp of the struct: padding and unused slots differ). */
static int vehicle_eq(lua_State *L)
{
    const vs_vehicle *a = vs_lua_check_vehicle(L, 1), *b = vs_lua_check_vehicle(L, 2);
    int same = strcmp(a->name, b->name) == 0 && a->mass == b->mass &&
               a->pitch_inertia == b->pitch_inertia && a->cg_x == b->cg_x &&
               a->cg_h == b->cg_h && a->n_axles == b->n_axles && a->n_points == b->n_points;
    for (int i = 0; same && i < a->n_axles; i++) {
        const vs_axle *p = &a->axle[i], *q = &b->axle[i];
        same = p->unsprung_mass == q->unsprung_mass && p->spacing == q->spacing &&
               p->arm_d == q->arm_d && p->arm_e == q->arm_e &&
               same_element(&p->spring, &q->spring) && same_element(&p->damper, &q->damper) &&
               same_element(&p->bumpstop, &q->bumpstop) && p->tyre.radius == q->tyre.radius &&
               p->tyre.initial == q->tyre.initial && p->tyre.count == q->tyre.count &&
               same_charac(&p->tyre.stiffness, &q->tyre.stiffness) &&
               same_charac(&p->tyre.damping, &q->tyre.damping);
    }
    for (int i = 0; same && i < a->n_points; i++)
        same = strcmp(a->point[i].name, b->point[i].name) == 0 &&
               a->point[i].x == b->point[i].x && a->point[i].h == b->point[i].h;
    lua_pushboolean(L, same);
    return 1;
}

static int vehicle_tostring(lua_State *L)
{
    const vs_vehicle *v = vs_lua_check_vehicle(L, 1);
    lua_pushfstring(L, "vehicle \"%s\" (%d axles)", v->name, v->n_axles);
    return 1;
}

int vs_lua_open_vehicle(lua_State *L)
{
    static const luaL_Reg methods[] = {
        {"get", vehicle_get},         {"set", vehicle_set},       {"legacy", vehicle_legacy},
        {"path", vehicle_path},       {"copy", vehicle_copy},     {"table", vehicle_table},
        {"weight", vehicle_weight},   {"n_axles", vehicle_n_axles},
        {"wheel_positions", vehicle_wheel_positions},             {NULL, NULL}};
    static const luaL_Reg meta[] = {
        {"__eq", vehicle_eq}, {"__tostring", vehicle_tostring}, {NULL, NULL}};
    /* __index is the methods table until vehicle.lua adds the properties */
    luaL_newmetatable(L, VS_VEHICLE_MT);
    luaL_setfuncs(L, meta, 0);
    lua_newtable(L);
    luaL_setfuncs(L, methods, 0);
    lua_pushvalue(L, -1);
    lua_setfield(L, -3, "methods");
    lua_setfield(L, -2, "__index");

    static const luaL_Reg functions[] = {
        {"new", vehicle_new}, {"assign", vehicle_assign}, {NULL, NULL}};
    lua_newtable(L);
    luaL_setfuncs(L, functions, 0);
    lua_insert(L, -2);
    lua_setfield(L, -2, "metatable");
    return 1;
}
