/* l_output.c — Lua binding of the output helpers: gnuplot quoting
 * (gnuplot_text.h) and atomic output files (outfile.h).
 *
 *   core.gnuplot.quote(s)  -> the gnuplot string expression that reads back as s
 *   core.gnuplot.path(s)   -> the same for a file name given to `set output`
 *   core.files.begin(path) -> write, target, atomic   (or nil, message)
 *       write: where to write the bytes now; target: the file finally
 *       written (links resolved); atomic: write is a temporary file that
 *       commit renames onto target (false: a FIFO or device written directly)
 *   core.files.commit(write, target) -> true (or nil, message)
 * lua/vehsim/files.lua and plot.lua use these; see there. */
#include <stdlib.h>
#include <string.h>

#include "gnuplot_text.h"
#include "outfile.h"
#include "vs_lua.h"

static int l_quote(lua_State *L)
{
    size_t n;
    const char *s = vs_lua_check_lstring(L, 1, &n);
    luaL_Buffer b;
    size_t cap = VS_GNUPLOT_QUOTE_BOUND(n) + 1;
    char *out = luaL_buffinitsize(L, &b, cap);
    luaL_pushresultsize(&b, vs_gnuplot_quote(s, n, out, cap));
    return 1;
}

static int l_path(lua_State *L)
{
    size_t n, len;
    const char *s = vs_lua_check_lstring(L, 1, &n);
    luaL_Buffer b;
    size_t cap = VS_GNUPLOT_QUOTE_BOUND(n) + 1;
    char *out = luaL_buffinitsize(L, &b, cap);
    vs_error err = {0};
    if (vs_gnuplot_path(s, n, out, cap, &len, &err) != VS_OK)
        return vs_lua_raise(L, &err);
    luaL_pushresultsize(&b, len);
    return 1;
}

static int fail(lua_State *L, const vs_error *err)
{
    lua_pushnil(L);
    lua_pushstring(L, err->message);
    return 2;
}

static int l_begin(lua_State *L)
{
    size_t n;
    const char *path = vs_lua_check_lstring(L, 1, &n);
    vs_error err = {0};
    if (memchr(path, '\0', n)) {
        vs_error_set(&err, VS_ERR_INPUT, "cannot write '%s': the name holds a NUL byte", path);
        return fail(L, &err);
    }
    vs_outfile o;
    if (vs_outfile_begin(&o, path, &err) != VS_OK)
        return fail(L, &err);
    lua_pushstring(L, o.write);
    lua_pushstring(L, o.target);
    lua_pushboolean(L, o.atomic);
    o.atomic = 0; /* the names were copied to Lua: only free them */
    vs_outfile_abort(&o);
    return 3;
}

static int l_commit(lua_State *L)
{
    const char *write = vs_lua_check_string(L, 1), *target = vs_lua_check_string(L, 2);
    vs_outfile o = {strdup(target), strdup(write), 1};
    vs_error err = {0};
    vs_status s = o.target && o.write ? vs_outfile_commit(&o, &err)
                                      : vs_error_set(&err, VS_ERR_MEMORY, "out of memory");
    if (s != VS_OK) {
        free(o.target); /* NULL after a commit, which frees them */
        free(o.write);
        return fail(L, &err);
    }
    lua_pushboolean(L, 1);
    return 1;
}

int vs_lua_open_gnuplot(lua_State *L)
{
    static const luaL_Reg fns[] = {{"quote", l_quote}, {"path", l_path}, {NULL, NULL}};
    luaL_newlib(L, fns);
    return 1;
}

int vs_lua_open_files(lua_State *L)
{
    static const luaL_Reg fns[] = {{"begin", l_begin}, {"commit", l_commit}, {NULL, NULL}};
    luaL_newlib(L, fns);
    return 1;
}
