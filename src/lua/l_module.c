/* l_module.c — the C module "vehsim.core": one table per object type.
 * lua/vehsim/init.lua builds the friendly `vs` namespace on top of it. */
#include <sys/ioctl.h>
#include <time.h>
#include <unistd.h>

#include "fft_plans.h"
#include "route.h"
#include "vs_lua.h"

/* core.is_terminal(fd): progress goes to stderr only when someone watches. */
static int is_terminal(lua_State *L)
{
    lua_pushboolean(L, isatty((int)vs_lua_opt_integer(L, 1, 2)));
    return 1;
}

/* core.terminal_width(fd): the columns of the terminal on fd (2 = stderr), or nil when
 * it is not a terminal or does not say: the progress line is cut to it so it never wraps. */
static int terminal_width(lua_State *L)
{
#ifdef TIOCGWINSZ
    struct winsize ws;
    if (ioctl((int)vs_lua_opt_integer(L, 1, 2), TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0) {
        lua_pushinteger(L, ws.ws_col);
        return 1;
    }
#endif
    lua_pushnil(L);
    return 1;
}

/* core.wall_clock(): monotonic seconds, for timing studies on several
 * threads (os.clock adds up every thread's CPU time). */
static int wall_clock(lua_State *L)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    lua_pushnumber(L, (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec);
    return 1;
}

/* core.counters(): { splines = routes set up, fft_plans = FFTW plans made }
 * since the process started, for tests that a study sets each up once. */
static int counters(lua_State *L)
{
    lua_createtable(L, 0, 2);
    lua_pushinteger(L, (lua_Integer)vs_route_splines_built());
    lua_setfield(L, -2, "splines");
    lua_pushinteger(L, (lua_Integer)vs_fft_plans_made());
    lua_setfield(L, -2, "fft_plans");
    return 1;
}

int luaopen_vehsim_core(lua_State *L)
{
    lua_newtable(L);
    lua_pushstring(L, VEHSIM_VERSION);
    lua_setfield(L, -2, "version");
    lua_pushcfunction(L, wall_clock);
    lua_setfield(L, -2, "wall_clock");
    lua_pushcfunction(L, counters);
    lua_setfield(L, -2, "counters");
    lua_pushcfunction(L, is_terminal);
    lua_setfield(L, -2, "is_terminal");
    lua_pushcfunction(L, terminal_width);
    lua_setfield(L, -2, "terminal_width");
    vs_lua_push_set_module_dir(L);
    lua_setfield(L, -2, "set_module_dir");
    vs_lua_push_where(L);
    lua_setfield(L, -2, "where");
    vs_lua_push_key_functions(L);
    vs_lua_push_error_functions(L);
    /* one table per object type, each from its binding file */
    static const struct {
        const char *name;
        int (*open)(lua_State *L);
    } parts[] = {{"characteristic", vs_lua_open_charac}, {"route", vs_lua_open_route},
                 {"vehicle", vs_lua_open_vehicle},       {"run", vs_lua_open_run},
                 {"comfort", vs_lua_open_comfort},       {"spectrum", vs_lua_open_spectrum},
                 {"optim", vs_lua_open_optim},           {"tyre", vs_lua_open_tyre},
                 {"gnuplot", vs_lua_open_gnuplot},       {"files", vs_lua_open_files},
                 {"checkpoint", vs_lua_open_checkpoint}, {"lock", vs_lua_open_lock},
                 {"linear", vs_lua_open_linear},         {"sandbox", vs_lua_open_sandbox}};

    for (size_t i = 0; i < sizeof parts / sizeof *parts; i++) {
        parts[i].open(L);
        lua_setfield(L, -2, parts[i].name);
    }
    return 1;
}
