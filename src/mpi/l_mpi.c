/* l_mpi.c — the Lua binding of the MPI transport (mpi_link.h): the module
 * "vehsim.mpi_link", preloaded by the vehsim executable only. Thin: bytes in,
 * bytes out; the protocol and the work queue are lua/vehsim/distribute.lua's.
 *
 *   link.rank(), link.size(), link.host(), link.available(), link.thread_level()
 *   link.send(dest, tag, bytes)
 *   link.recv([source [, timeout]]) -> from, tag, bytes | nil (timed out)
 *   link.said_bye(rank) -> text | nil;  link.set_quiet(bool) */
#include <stdlib.h>

#include <lauxlib.h>
#include <lua.h>

#include "mpi_link.h"
#include "vs_lua.h"

static int l_rank(lua_State *L)
{
    lua_pushinteger(L, vs_mpi_rank());
    return 1;
}

static int l_size(lua_State *L)
{
    lua_pushinteger(L, vs_mpi_size());
    return 1;
}

static int l_host(lua_State *L)
{
    lua_pushstring(L, vs_mpi_host());
    return 1;
}

static int l_available(lua_State *L)
{
    lua_pushboolean(L, vs_mpi_available());
    return 1;
}

static int l_thread_level(lua_State *L)
{
    lua_pushinteger(L, vs_mpi_thread_level());
    return 1;
}

static int l_send(lua_State *L)
{
    int dest = (int)luaL_checkinteger(L, 1);
    int tag = (int)luaL_checkinteger(L, 2);
    size_t len;
    const char *bytes = luaL_checklstring(L, 3, &len);
    char why[256];
    if (vs_mpi_send(dest, tag, bytes, len, why, sizeof why) != 0)
        return luaL_error(L, "mpi: send to rank %d: %s", dest, why);
    return 0;
}

static int l_recv(lua_State *L)
{
    int source = (int)luaL_optinteger(L, 1, -1);
    double timeout = luaL_optnumber(L, 2, -1);
    int from = 0, tag = 0;
    char *bytes = NULL;
    size_t len = 0;
    char why[256];
    /* Ctrl-C, or mpirun's SIGTERM when another rank died, while waiting: an
     * interruption, so that rank 0 leaves the checkpoint and its manifest
     * saying "interrupted" within mpirun's 1 s before SIGKILL */
    vs_lua_watch_signals();
    int got = vs_mpi_recv(source, timeout, &from, &tag, &bytes, &len, why, sizeof why);
    if (vs_lua_unwatch_signals() || got == -2) {
        free(bytes);
        return vs_lua_error_as(L, "interrupted", NULL, "mpi: waiting for %s: interrupted",
                               source < 0 ? "the other ranks" : "rank 0");
    }
    if (got < 0)
        return luaL_error(L, "mpi: receive: %s", why);
    if (got == 0)
        return 0;
    lua_pushinteger(L, from);
    lua_pushinteger(L, tag);
    lua_pushlstring(L, bytes, len);
    free(bytes);
    return 3;
}

static int l_said_bye(lua_State *L)
{
    const char *text = vs_mpi_said_bye((int)luaL_checkinteger(L, 1));
    if (!text)
        return 0;
    lua_pushstring(L, text);
    return 1;
}

static int l_set_quiet(lua_State *L)
{
    vs_mpi_set_quiet(lua_toboolean(L, 1));
    return 0;
}

int luaopen_vehsim_mpi_link(lua_State *L)
{
    static const luaL_Reg fns[] = {{"rank", l_rank},           {"size", l_size},
                                   {"host", l_host},           {"available", l_available},
                                   {"thread_level", l_thread_level}, {"send", l_send},
                                   {"recv", l_recv},           {"said_bye", l_said_bye},
                                   {"set_quiet", l_set_quiet}, {NULL, NULL}};
    luaL_newlib(L, fns);
    return 1;
}
