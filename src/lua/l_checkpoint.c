/* l_checkpoint.c — core.checkpoint: the sealed rows of study checkpoints
 * (src/core/checkpoint.h) for lua/vehsim/checkpoint.lua.
 *
 *   core.checkpoint.hash(s)          -> 16 hex digits, FNV-1a 64 of s
 *   core.checkpoint.seal(body)       -> body .. "," .. hash(body)  (one sealed row)
 *   core.checkpoint.read(text, name, { header =, counter =, x_cell =, n_x =, f_cell =,
 *                                      g_cell =, n_g = })
 *     -> { n =, x = { {...}, ... }, f = {...}, g = { {...}, ... }, keep = bytes, cut = bool }
 *      | nil, message (naming the file and line) when a row does not verify */
#include "checkpoint.h"
#include "vs_lua.h"

static int l_hash(lua_State *L)
{
    size_t len;
    const char *s = vs_lua_check_lstring(L, 1, &len);
    char out[VS_CHECKPOINT_SEAL_LEN + 1];
    vs_checkpoint_seal(s, len, out);
    lua_pushstring(L, out);
    return 1;
}

static int l_seal(lua_State *L)
{
    size_t len;
    const char *s = vs_lua_check_lstring(L, 1, &len);
    char out[VS_CHECKPOINT_SEAL_LEN + 1];
    vs_checkpoint_seal(s, len, out);
    lua_pushvalue(L, 1);
    lua_pushliteral(L, ",");
    lua_pushstring(L, out);
    lua_concat(L, 3);
    return 1;
}

static int int_field(lua_State *L, int t, const char *key)
{
    lua_getfield(L, t, key);
    int isnum = 0;
    lua_Integer v = lua_tointegerx(L, -1, &isnum);
    if (!isnum && !lua_isnil(L, -1))
        vs_lua_error(L, "checkpoint.read: layout.%s must be an integer", key);
    lua_pop(L, 1);
    return isnum && v >= 0 && v <= 100000 ? (int)v : (isnum ? -1 : 0);
}

static void push_rows(lua_State *L, const double *v, size_t n, int width)
{
    lua_createtable(L, (int)n, 0);
    for (size_t r = 0; r < n; r++) {
        vs_lua_push_array(L, v ? v + r * (size_t)width : NULL, (size_t)width);
        lua_rawseti(L, -2, (lua_Integer)r + 1);
    }
}

static int l_read(lua_State *L)
{
    size_t len;
    const char *text = vs_lua_check_lstring(L, 1, &len);
    const char *name = vs_lua_check_string(L, 2);
    vs_lua_check_table(L, 3);
    vs_checkpoint_layout lay = {0};
    lua_getfield(L, 3, "header");
    lay.header = lua_tostring(L, -1);
    if (!lay.header)
        vs_lua_error(L, "checkpoint.read: layout.header must be a string");
    lua_getfield(L, 3, "counter");
    lay.counter = lua_toboolean(L, -1);
    lua_pop(L, 1);
    lay.x_cell = int_field(L, 3, "x_cell");
    lay.n_x = int_field(L, 3, "n_x");
    lay.f_cell = int_field(L, 3, "f_cell");
    lay.g_cell = int_field(L, 3, "g_cell");
    lay.n_g = int_field(L, 3, "n_g");
    vs_checkpoint cp;
    vs_error err = {0};
    vs_status s = vs_checkpoint_read(text, len, name, &lay, &cp, &err);
    if (s == VS_ERR_INPUT || s == VS_ERR_MEMORY)
        return vs_lua_raise(L, &err);
    if (s != VS_OK) {
        lua_pushnil(L);
        lua_pushstring(L, err.message);
        return 2;
    }
    lua_createtable(L, 0, 6);
    lua_pushinteger(L, (lua_Integer)cp.n);
    lua_setfield(L, -2, "n");
    push_rows(L, cp.x, cp.n, lay.n_x);
    lua_setfield(L, -2, "x");
    vs_lua_push_array(L, cp.f, cp.n);
    lua_setfield(L, -2, "f");
    push_rows(L, cp.g, cp.n, lay.n_g);
    lua_setfield(L, -2, "g");
    lua_pushinteger(L, (lua_Integer)cp.keep);
    lua_setfield(L, -2, "keep");
    lua_pushboolean(L, cp.cut);
    lua_setfield(L, -2, "cut");
    vs_checkpoint_free(&cp);
    return 1;
}

int vs_lua_open_checkpoint(lua_State *L)
{
    static const luaL_Reg fns[] = {{"hash", l_hash}, {"seal", l_seal}, {"read", l_read}, {NULL, NULL}};
    luaL_newlib(L, fns);
    return 1;
}
