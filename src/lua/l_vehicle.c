/* l_vehicle.c — Lua binding of vehicles (userdata "vehsim.vehicle", a
 * vs_vehicle held by value).
 *
 * The user-facing constructor, vehicle files and the property proxies are in
 * lua/vehsim/vehicle.lua, which checks field names and types, fills in the
 * defaults and hands this file a *canonical* vehicle-file table (every field
 * present, characteristics as x/c arrays). Here that table becomes the struct
 * and the struct a table again (v:table()), both by walking the core's field table;
 * the core validates it (vs_vehicle_validate) and parameters are read and
 * written through the core's registry (paths and legacy numbers).
 *
 *   core.vehicle.new(canonical)     -> v | nil, message   (vehicle.lua raises)
 *   core.vehicle.assign(v, w)       copy w's data into v (an atomic edit)
 *   core.vehicle.metatable          so that vehicle.lua can add properties
 *   core.vehicle.fields             the field table (vehicle_schema.h) as Lua data
 *   v:get(path | number), v:set(path | number, value), v:legacy(path) -> n | nil,
 *   v:path(number), v:copy(), v:table(), v:weight(), v:n_axles(),
 *   v:wheel_positions(), v == w */
#include <math.h>
#include <string.h>

#include "vehicle_schema.h"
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

/* Push field `key` of table t, which must be a table. */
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

/* Field `key` of table t: a table of 6 numbers. */
static vs_status read_six(lua_State *L, int t, const char *key, double out[6], const char *path,
                          vs_error *err)
{
    vs_status s = VS_OK;
    int type = lua_getfield(L, t, key);
    if (type != LUA_TTABLE || lua_rawlen(L, -1) != 6)
        s = vs_error_set(err, VS_ERR_INPUT, "%s%s: expected a table of 6 numbers", path, key);
    for (int i = 0; i < 6 && s == VS_OK; i++) {
        int isnum;
        lua_rawgeti(L, -1, i + 1);
        out[i] = lua_tonumberx(L, -1, &isnum);
        if (lua_type(L, -1) != LUA_TNUMBER)
            s = vs_error_set(err, VS_ERR_INPUT, "%s%s[%d]: expected a number", path, key, i + 1);
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
    return s;
}

/* One row of the field table from the table at t, whose path is `prefix`
 * ("axle2."): "tyre.stiffness.x" opens t.tyre, then .stiffness, reads .x. The
 * c of a characteristic completes it: its break-point forces are computed. */
static vs_status read_field(lua_State *L, int t, const vs_field *f, const char *prefix,
                            vs_vehicle *v, int axle, int point, vs_error *err)
{
    char path[96], key[32];
    vs_status s = VS_OK;
    int top = lua_gettop(L), at = t;
    const char *rest = f->path, *dot;
    snprintf(path, sizeof path, "%s", prefix);
    while (s == VS_OK && (dot = strchr(rest, '.')) != NULL) {
        snprintf(key, sizeof key, "%.*s", (int)(dot - rest), rest);
        if ((s = open_table(L, at, key, path, err)) == VS_OK) {
            at = lua_gettop(L);
            snprintf(path + strlen(path), sizeof path - strlen(path), "%s.", key);
            rest = dot + 1;
        }
    }
    void *out = vs_field_at(v, f, axle, point);
    if (s == VS_OK) {
        switch (f->kind) {
        case VS_FIELD_REAL: s = read_number(L, at, rest, out, path, err); break;
        case VS_FIELD_COUNT: s = read_count(L, at, rest, out, path, err); break;
        case VS_FIELD_TEXT: s = read_string(L, at, rest, out, VS_NAME_MAX, path, err); break;
        case VS_FIELD_SIX: s = read_six(L, at, rest, out, path, err); break;
        }
    }
    lua_settop(L, top);
    if (s == VS_OK && f->kind == VS_FIELD_SIX && f->offset == f->charac + offsetof(vs_charac, c)) {
        vs_charac *ch = (vs_charac *)((char *)out - offsetof(vs_charac, c));
        path[strlen(path) - 1] = '\0'; /* "axle2.damper" */
        s = vs_charac_init(ch, ch->x, ch->c, path, err);
    }
    return s;
}

/* Every row of `scope` (that this axle has) from the table at t. */
static vs_status read_scope(lua_State *L, int t, vs_field_scope scope, const char *prefix,
                            vs_vehicle *v, int axle, int point, vs_error *err)
{
    for (int i = 0; i < vs_vehicle_n_fields; i++) {
        const vs_field *f = &vs_vehicle_fields[i];
        if (f->scope != scope || (scope == VS_SCOPE_AXLE && axle + 1 < f->first_axle))
            continue;
        vs_status s = read_field(L, t, f, prefix, v, axle, point, err);
        if (s != VS_OK)
            return s;
    }
    return VS_OK;
}

/* The list `key` of table t (axles, points) with at most `max` entries, each
 * read by read_scope; leaves nothing on the stack. */
static vs_status read_list(lua_State *L, int t, const char *key, vs_field_scope scope,
                           vs_vehicle *v, int *count, int min, int max, vs_error *err)
{
    vs_status s = open_table(L, t, key, "", err);
    if (s != VS_OK)
        return s;
    int n = (int)lua_rawlen(L, -1);
    if (n < min || n > max) {
        lua_pop(L, 1);
        if (scope == VS_SCOPE_AXLE)
            return vs_error_set(err, VS_ERR_INPUT, "axles: %d axles, a vehicle has %d to %d", n,
                                min, max);
        return vs_error_set(err, VS_ERR_INPUT, "points: %d measuring points, at most %d", n, max);
    }
    *count = n;
    for (int i = 0; i < n && s == VS_OK; i++) {
        char prefix[32];
        if (scope == VS_SCOPE_AXLE)
            snprintf(prefix, sizeof prefix, "axle%d", i + 1);
        else
            snprintf(prefix, sizeof prefix, "points[%d]", i + 1);
        if (lua_rawgeti(L, -1, i + 1) != LUA_TTABLE) {
            s = vs_error_set(err, VS_ERR_INPUT, "%s: expected a table", prefix);
        } else {
            strcat(prefix, ".");
            s = read_scope(L, lua_gettop(L), scope, prefix, v, i, i, err);
        }
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
    return s;
}

/* Read the whole canonical table at index t into v (zeroed first). */
static vs_status read_vehicle(lua_State *L, int t, vs_vehicle *v, vs_error *err)
{
    memset(v, 0, sizeof *v);
    vs_status s;
    if ((s = read_scope(L, t, VS_SCOPE_VEHICLE, "", v, 0, 0, err)) != VS_OK ||
        (s = read_list(L, t, "axles", VS_SCOPE_AXLE, v, &v->n_axles, VS_MIN_AXLES,
                       VS_MAX_AXLES, err)) != VS_OK ||
        (s = read_list(L, t, "points", VS_SCOPE_POINT, v, &v->n_points, 0, VS_MAX_POINTS,
                       err)) != VS_OK)
        return s;
    return vs_vehicle_validate(v, err);
}

static int vehicle_new(lua_State *L)
{
    vs_lua_check_table(L, 1);
    vs_vehicle v;
    vs_error err;
    if (read_vehicle(L, 1, &v, &err) != VS_OK) {
        lua_pushnil(L);
        lua_pushstring(L, err.message);
        if (!err.field[0])
            return 2;
        lua_pushstring(L, err.field);
        return 3;
    }
    vs_lua_push_vehicle(L, &v);
    return 1;
}

/* ---- v:table(): the vehicle-file table ----------------------------------------- */

static int at_default(const vs_field *f, const void *at)
{
    if (f->required)
        return 0;
    switch (f->kind) {
    case VS_FIELD_REAL: return *(const double *)at == f->deflt;
    case VS_FIELD_COUNT: return *(const int *)at == (int)f->deflt;
    case VS_FIELD_TEXT: return f->deflt_text && strcmp(at, f->deflt_text) == 0;
    case VS_FIELD_SIX: {
        /* exactly vs_charac_zero's, so leaving it out loads back the same vehicle */
        vs_charac z;
        vs_charac_zero(&z);
        const double *zero = (const double *)((const char *)&z + (f->offset - f->charac));
        return memcmp(zero, at, 6 * sizeof(double)) == 0;
    }
    }
    return 0;
}

/* A component (damper, bumpstop, tyre.damping) is left out of the table when
 * all its fields are optional and at their defaults: an absent component. */
static int group_absent(vs_vehicle *v, const vs_field *f, int axle, int point)
{
    size_t len = vs_field_group_length(f);
    if (len == 0)
        return 0;
    for (int i = 0; i < vs_vehicle_n_fields; i++) {
        const vs_field *g = &vs_vehicle_fields[i];
        if (g->scope == f->scope && vs_field_group_length(g) == len &&
            strncmp(g->path, f->path, len) == 0 && !at_default(g, vs_field_at(v, g, axle, point)))
            return 0;
    }
    return 1;
}

/* Push subtable `key` of the table on top, creating it when missing. */
static void push_subtable(lua_State *L, const char *key)
{
    if (lua_getfield(L, -1, key) == LUA_TTABLE)
        return;
    lua_pop(L, 1);
    lua_newtable(L);
    lua_pushvalue(L, -1);
    lua_setfield(L, -3, key);
}

/* Every row of `scope` into the table on top of the stack. */
static void write_scope(lua_State *L, vs_vehicle *v, vs_field_scope scope, int axle, int point)
{
    for (int i = 0; i < vs_vehicle_n_fields; i++) {
        const vs_field *f = &vs_vehicle_fields[i];
        if (f->scope != scope || (scope == VS_SCOPE_AXLE && axle + 1 < f->first_axle) ||
            group_absent(v, f, axle, point))
            continue;
        int top = lua_gettop(L);
        const char *rest = f->path, *dot;
        while ((dot = strchr(rest, '.')) != NULL) {
            char key[32];
            snprintf(key, sizeof key, "%.*s", (int)(dot - rest), rest);
            push_subtable(L, key);
            rest = dot + 1;
        }
        const void *at = vs_field_at(v, f, axle, point);
        switch (f->kind) {
        case VS_FIELD_REAL: lua_pushnumber(L, *(const double *)at); break;
        case VS_FIELD_COUNT: lua_pushinteger(L, *(const int *)at); break;
        case VS_FIELD_TEXT: lua_pushstring(L, at); break;
        case VS_FIELD_SIX: vs_lua_push_array(L, at, 6); break;
        }
        lua_setfield(L, -2, rest);
        lua_settop(L, top);
    }
}

static int vehicle_table(lua_State *L)
{
    vs_vehicle *v = vs_lua_check_vehicle(L, 1);
    lua_createtable(L, 0, 4);
    write_scope(L, v, VS_SCOPE_VEHICLE, 0, 0);
    if (v->n_points > 0) {
        lua_createtable(L, v->n_points, 0);
        for (int i = 0; i < v->n_points; i++) {
            lua_createtable(L, 0, 3);
            write_scope(L, v, VS_SCOPE_POINT, 0, i);
            lua_rawseti(L, -2, i + 1);
        }
        lua_setfield(L, -2, "points");
    }
    lua_createtable(L, v->n_axles, 0);
    for (int i = 0; i < v->n_axles; i++) {
        lua_createtable(L, 0, 8);
        write_scope(L, v, VS_SCOPE_AXLE, i, 0);
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "axles");
    return 1;
}

/* ---- vs.vehicle.fields: the field table for Lua -------------------------------- */

static const char *scope_name(vs_field_scope s)
{
    return s == VS_SCOPE_VEHICLE ? "vehicle" : s == VS_SCOPE_AXLE ? "axle" : "point";
}

static const char *kind_name(vs_field_kind k)
{
    return k == VS_FIELD_REAL ? "real" : k == VS_FIELD_COUNT ? "count" : k == VS_FIELD_SIX ? "six"
                                                                                          : "text";
}

/* { path = "axle*.damper.c", field = "damper.c", scope = "axle", kind = "six",
 *   unit = "N·s/m", legacy = { 24, 87, 150, 213 }, default = {6} | x | "…" | nil,
 *   required = bool, first_axle = 1, description = "…" } */
static void push_field(lua_State *L, const vs_field *f)
{
    lua_createtable(L, 0, 10);
    if (f->scope == VS_SCOPE_VEHICLE)
        lua_pushstring(L, f->path);
    else
        lua_pushfstring(L, f->scope == VS_SCOPE_AXLE ? "axle*.%s" : "points.*.%s", f->path);
    lua_setfield(L, -2, "path");
    lua_pushstring(L, f->path);
    lua_setfield(L, -2, "field");
    lua_pushstring(L, scope_name(f->scope));
    lua_setfield(L, -2, "scope");
    lua_pushstring(L, kind_name(f->kind));
    lua_setfield(L, -2, "kind");
    lua_pushstring(L, f->unit);
    lua_setfield(L, -2, "unit");
    lua_pushstring(L, f->description);
    lua_setfield(L, -2, "description");
    lua_pushboolean(L, f->required);
    lua_setfield(L, -2, "required");
    if (f->scope == VS_SCOPE_AXLE) {
        lua_pushinteger(L, f->first_axle);
        lua_setfield(L, -2, "first_axle");
    }
    if (f->legacy && f->scope == VS_SCOPE_VEHICLE) {
        lua_pushinteger(L, vs_field_legacy_number(f, 0, 0));
        lua_setfield(L, -2, "legacy");
    } else if (f->legacy && f->scope == VS_SCOPE_AXLE) {
        lua_createtable(L, VS_MAX_AXLES, 0); /* per axle; of entry 1 for a six */
        for (int a = 0; a < VS_MAX_AXLES; a++) {
            int n = vs_field_legacy_number(f, a, 0);
            if (n > 0) {
                lua_pushinteger(L, n);
                lua_rawseti(L, -2, a + 1);
            }
        }
        lua_setfield(L, -2, "legacy");
    }
    if (!f->required) {
        if (f->kind == VS_FIELD_SIX) {
            vs_charac z;
            vs_charac_zero(&z);
            vs_lua_push_array(L, (const double *)((const char *)&z + (f->offset - f->charac)), 6);
        } else if (f->kind == VS_FIELD_TEXT) {
            lua_pushstring(L, f->deflt_text);
        } else if (f->kind == VS_FIELD_COUNT) {
            lua_pushinteger(L, (lua_Integer)f->deflt);
        } else {
            lua_pushnumber(L, f->deflt);
        }
        lua_setfield(L, -2, "default");
    }
}

static void push_fields(lua_State *L)
{
    lua_createtable(L, vs_vehicle_n_fields, 0);
    for (int i = 0; i < vs_vehicle_n_fields; i++) {
        push_field(L, &vs_vehicle_fields[i]);
        lua_rawseti(L, -2, i + 1);
    }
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

static int vehicle_eq(lua_State *L)
{
    lua_pushboolean(L, vs_vehicle_equal(vs_lua_check_vehicle(L, 1), vs_lua_check_vehicle(L, 2)));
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
    push_fields(L);
    lua_setfield(L, -2, "fields");
    lua_insert(L, -2);
    lua_setfield(L, -2, "metatable");
    return 1;
}
