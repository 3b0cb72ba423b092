/* l_charac.c — Lua binding of characteristics (vehsim.characteristic).
 *
 *   vs.characteristic{ x = {x1..x6}, c = {c1..c6}, name = "damper" }
 *   vs.characteristic.linear(k, span), vs.characteristic.zero()
 *   ch:eval(x | {x...}), ch:slope(x), ch:scaled{ x = f | {6}, c = f | {6} }
 *   ch.x, ch.c (copies), ch:is_zero(), tostring(ch), ch1 == ch2 */
#include <string.h>

#include "vs_lua.h"

vs_charac *vs_lua_check_charac(lua_State *L, int index)
{
    return vs_lua_check_udata(L, index, VS_CHARAC_MT);
}

vs_charac *vs_lua_push_charac(lua_State *L, const vs_charac *ch)
{
    vs_charac *u = lua_newuserdatauv(L, sizeof *u, 0);
    *u = *ch;
    luaL_setmetatable(L, VS_CHARAC_MT);
    return u;
}

static int charac_new(lua_State *L)
{
    vs_lua_check_table(L, 1);
    const char *what = "characteristic";
    if (lua_getfield(L, 1, "name") == LUA_TSTRING)
        what = vs_lua_check_text(L, -1, "characteristic.name"); /* kept alive on the stack */
    double x[6], c[6];
    vs_lua_check_numbers(L, 1, "x", x, 6, what);
    vs_lua_check_numbers(L, 1, "c", c, 6, what);
    vs_charac ch;
    vs_error err;
    if (vs_charac_init(&ch, x, c, what, &err) != VS_OK)
        return vs_lua_raise(L, &err);
    vs_lua_push_charac(L, &ch);
    return 1;
}

static int charac_linear(lua_State *L)
{
    double k = vs_lua_check_number(L, 1), span = vs_lua_opt_number(L, 2, 1.0);
    vs_charac ch;
    vs_error err;
    if (vs_charac_linear(&ch, k, span, &err) != VS_OK)
        return vs_lua_raise(L, &err);
    vs_lua_push_charac(L, &ch);
    return 1;
}

static int charac_zero(lua_State *L)
{
    vs_charac ch;
    vs_charac_zero(&ch);
    vs_lua_push_charac(L, &ch);
    return 1;
}

/* Apply fn to a number, or to every entry of a table (returning a new table). */
static int map_number_or_table(lua_State *L, const vs_charac *ch,
                               double (*fn)(const vs_charac *, double))
{
    if (lua_type(L, 2) == LUA_TTABLE) {
        lua_Integer n = luaL_len(L, 2);
        lua_createtable(L, (int)n, 0);
        for (lua_Integer i = 1; i <= n; i++) {
            lua_rawgeti(L, 2, i);
            int isnum;
            double x = lua_tonumberx(L, -1, &isnum);
            if (!isnum)
                return vs_lua_argerror_in(L, 1, "eval", "entry %d is not a number", (int)i);
            lua_pop(L, 1);
            lua_pushnumber(L, fn(ch, x));
            lua_rawseti(L, -2, i);
        }
        return 1;
    }
    lua_pushnumber(L, fn(ch, vs_lua_check_number(L, 2)));
    return 1;
}

static double eval_fn(const vs_charac *ch, double x) { return vs_charac_eval(ch, x); }

static int charac_eval(lua_State *L)
{
    return map_number_or_table(L, vs_lua_check_charac(L, 1), eval_fn);
}

static int charac_slope(lua_State *L)
{
    return map_number_or_table(L, vs_lua_check_charac(L, 1), vs_charac_slope);
}

/* Scale factors for x or c: nil (ones), one number (all six), or six numbers. */
static const double *scale_factors(lua_State *L, const char *key, double f[6])
{
    int t = lua_getfield(L, 2, key);
    if (t == LUA_TNIL) {
        lua_pop(L, 1);
        return NULL;
    }
    if (t == LUA_TNUMBER) {
        double v = lua_tonumber(L, -1);
        for (int i = 0; i < 6; i++)
            f[i] = v;
        lua_pop(L, 1);
        return f;
    }
    lua_pop(L, 1);
    vs_lua_check_numbers(L, 2, key, f, 6, "scaled");
    return f;
}

static int charac_scaled(lua_State *L)
{
    const vs_charac *ch = vs_lua_check_charac(L, 1);
    vs_lua_check_table(L, 2);
    double fx[6], fc[6];
    const double *px = scale_factors(L, "x", fx), *pc = scale_factors(L, "c", fc);
    vs_charac out;
    vs_error err;
    if (vs_charac_scale(ch, px, pc, "scaled characteristic", &out, &err) != VS_OK)
        return vs_lua_raise(L, &err);
    vs_lua_push_charac(L, &out);
    return 1;
}

static int charac_is_zero(lua_State *L)
{
    lua_pushboolean(L, vs_charac_is_zero(vs_lua_check_charac(L, 1)));
    return 1;
}

static int charac_table(lua_State *L)
{
    const vs_charac *ch = vs_lua_check_charac(L, 1);
    lua_createtable(L, 0, 2);
    vs_lua_push_array(L, ch->x, 6);
    lua_setfield(L, -2, "x");
    vs_lua_push_array(L, ch->c, 6);
    lua_setfield(L, -2, "c");
    return 1;
}

static int charac_index(lua_State *L)
{
    const vs_charac *ch = vs_lua_check_charac(L, 1);
    const char *key = lua_tostring(L, 2);
    if (key && strcmp(key, "x") == 0) {
        vs_lua_push_array(L, ch->x, 6);
        return 1;
    }
    if (key && strcmp(key, "c") == 0) {
        vs_lua_push_array(L, ch->c, 6);
        return 1;
    }
    luaL_getmetafield(L, 1, "methods");
    lua_pushvalue(L, 2);
    lua_rawget(L, -2);
    return 1;
}

static int charac_tostring(lua_State *L)
{
    const vs_charac *ch = vs_lua_check_charac(L, 1);
    lua_pushfstring(L, "characteristic{ x = {%f, %f, %f, %f, %f, %f}, c = {%f, %f, %f, %f, %f, %f} }",
                    ch->x[0], ch->x[1], ch->x[2], ch->x[3], ch->x[4], ch->x[5], ch->c[0],
                    ch->c[1], ch->c[2], ch->c[3], ch->c[4], ch->c[5]);
    return 1;
}

static int charac_eq(lua_State *L)
{
    lua_pushboolean(L, vs_charac_equal(vs_lua_check_charac(L, 1), vs_lua_check_charac(L, 2)));
    return 1;
}

int vs_lua_open_charac(lua_State *L)
{
    static const luaL_Reg methods[] = {
        {"eval", charac_eval},       {"slope", charac_slope}, {"scaled", charac_scaled},
        {"is_zero", charac_is_zero}, {"table", charac_table}, {NULL, NULL}};
    static const luaL_Reg meta[] = {{"__tostring", charac_tostring},
                                    {"__eq", charac_eq},
                                    {"__call", charac_eval},
                                    {NULL, NULL}};
    luaL_newmetatable(L, VS_CHARAC_MT);
    luaL_setfuncs(L, meta, 0);
    lua_newtable(L);
    luaL_setfuncs(L, methods, 0);
    lua_setfield(L, -2, "methods");
    lua_pushcfunction(L, charac_index);
    lua_setfield(L, -2, "__index");
    lua_pop(L, 1);

    static const luaL_Reg functions[] = {
        {"new", charac_new}, {"linear", charac_linear}, {"zero", charac_zero}, {NULL, NULL}};
    lua_newtable(L);
    luaL_setfuncs(L, functions, 0);
    return 1;
}
