/* vehicle_file.c — vehsim_load_vehicle_file (see vehicle_file.h). */
#include "vehicle_file.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

#include <lauxlib.h>
#include <lua.h>
#include <lualib.h>

#include "lua_dir.h"
#include "vs_lua.h"

#ifndef VEHSIM_LMOD_FROM_LIBDIR
#error "VEHSIM_LMOD_FROM_LIBDIR must be defined (cmake/library.cmake)"
#endif

/* In the private state: (dir, path, out) -> copies the loaded vehicle to out. */
static int load(lua_State *L)
{
    const char *dir = lua_tostring(L, 1);
    const char *path = lua_tostring(L, 2);
    vs_vehicle *out = lua_touserdata(L, 3);

    lua_getglobal(L, "package");
    lua_pushfstring(L, "%s/?.lua;%s/?/init.lua", dir, dir); /* ours only */
    lua_setfield(L, -2, "path");
    lua_pushliteral(L, "");
    lua_setfield(L, -2, "cpath");
    lua_pop(L, 1);

    luaL_requiref(L, "vehsim.core", luaopen_vehsim_core, 0);
    lua_getfield(L, -1, "set_module_dir"); /* messages point at the file, not at us */
    lua_pushstring(L, dir);
    lua_call(L, 1, 0);
    lua_pop(L, 1);

    lua_getglobal(L, "require");
    lua_pushliteral(L, "vehsim.vehicle");
    lua_call(L, 1, 1);
    lua_getfield(L, -1, "load");
    lua_pushstring(L, path);
    lua_call(L, 1, 1);
    *out = *vs_lua_check_vehicle(L, -1);
    return 0;
}

vs_status vehsim_load_vehicle_file(const char *path, vs_vehicle *out, vs_error *err)
{
    if (!path || !out)
        return vs_error_set(err, VS_ERR_INPUT, "vehsim_load_vehicle_file: path and out are required");
    FILE *f = fopen(path, "r");
    if (!f)
        return vs_error_set(err, VS_ERR_IO, "cannot open vehicle file '%s': %s", path,
                            strerror(errno));
    fclose(f);

    char dir[4096];
    if (!vsl_find_lua_dir(VEHSIM_LMOD_FROM_LIBDIR, dir, sizeof dir))
        return vs_error_set(err, VS_ERR_IO,
                            "cannot find vehsim's Lua modules (vehsim/vehicle.lua) beside "
                            "libvehsim_lua, in %s or in %s",
                            VEHSIM_SOURCE_LUA_DIR, VEHSIM_LMOD_FULL);
    lua_State *L = luaL_newstate();
    if (!L)
        return vs_error_set(err, VS_ERR_MEMORY, "vehicle file '%s': cannot create a Lua state", path);
    luaL_openlibs(L);

    vs_vehicle v;
    lua_pushcfunction(L, load);
    lua_pushstring(L, dir);
    lua_pushstring(L, path);
    lua_pushlightuserdata(L, &v);
    int status = lua_pcall(L, 3, 0, 0);
    vs_status result = VS_OK;
    if (status == LUA_ERRMEM) {
        result = vs_error_set(err, VS_ERR_MEMORY, "vehicle file '%s': out of memory", path);
    } else if (status != LUA_OK) {
        vs_status st = vs_lua_error_status(L, -1); /* an error value's class, as a status */
        result = vs_error_set(err, st, "%s", luaL_tolstring(L, -1, NULL));
    } else {
        *out = v;
    }
    lua_close(L);
    return result;
}
