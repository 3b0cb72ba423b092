/* vs_lua.h — shared helpers of the Lua bindings.
 *
 * The bindings are thin: they check arguments with lauxlib, turn Lua tables
 * into core structs, call the core and raise its vs_error as a Lua error.
 * Nothing numerical happens here. Each userdata type is registered once under
 * its metatable name ("vehsim.route"), whose __name makes lauxlib's messages
 * say "vehsim.route expected, got table". */
#ifndef VS_LUA_H
#define VS_LUA_H

#include <lauxlib.h>
#include <lua.h>

#include "charac.h"
#include "error.h"
#include "route.h"
#include "vehicle.h"

#define VS_CHARAC_MT "vehsim.characteristic"
#define VS_ROUTE_MT "vehsim.route"

/* Push "file:line: " of the user's code that called into vehsim: the first
 * Lua frame outside vehsim's own Lua modules (lua/vehsim/NAME.lua), so that
 * an error raised inside vehsim names the user's script, the prompt's chunk
 * or the objective function the optimiser called. "" when there is none. */
void vs_lua_where(lua_State *L);

/* Push core.set_module_dir(dir): tells vs_lua_where the folder of vehsim's
 * own Lua modules ("/usr/share/vehsim/lua/vehsim/"; util.lua registers its
 * own folder when it loads). */
void vs_lua_push_set_module_dir(lua_State *L);

/* Push core.where(): vs_lua_where for the Lua layer (util.where). */
void vs_lua_push_where(lua_State *L);
/* Push the folder set by core.set_module_dir (or nil) and return it as a string. */
const char *vs_lua_module_dir(lua_State *L);

/* Errors reach Lua as error values: tables of metatable "vehsim.error" with
 *   class    "input", "io", "divergence", "interrupted", "memory", "internal"
 *   message  the text without position
 *   file, line  the user's position (vs_lua_where), when there is one
 *   field    the field or option refused, where known
 * tostring(e) (and e .. "text", e:find(...): string methods on that text)
 * gives the one line "file:line: message" that vehsim always printed. vs_lua_push_error pushes one at the user's line. */
#define VS_ERROR_MT "vehsim.error"
void vs_lua_push_error(lua_State *L, const char *cls, const char *message, const char *field);
/* err as an error value without a position (tostring is the bare message): a
 * failure returned as a value, not raised (simulate_many's errors[i]). */
void vs_lua_push_failure(lua_State *L, const vs_error *err);
/* The class of the error at `index`: an error value's, "interrupted" for a
 * plain string "...: interrupted" (a hook's), NULL for any other value. */
const char *vs_lua_error_class(lua_State *L, int index);
/* The vs_status of the error at `index` (vs_lua_error_class mapped back:
 * VS_ERR_INPUT for "input" and for anything without a class), for C code
 * that caught a Lua error and reports it as a vs_error. */
vs_status vs_lua_error_status(lua_State *L, int index);
/* Add core.raise(class, message [, field]), core.error_class(e) and
 * core.error_metatable to the table on the stack (the Lua layer's util.fail). */
void vs_lua_push_error_functions(lua_State *L);

/* Raise err as an error value of its status's class (vs_status_class) at the
 * user's line. Never returns. */
int vs_lua_raise(lua_State *L, const vs_error *err);

/* luaL_error with the user's position (see vs_lua_where), class "input". Never returns. */
int vs_lua_error(lua_State *L, const char *fmt, ...);
/* The same with a class and a field (NULL when none). Never returns. */
int vs_lua_error_as(lua_State *L, const char *cls, const char *field, const char *fmt, ...);

/* The argument errors of lauxlib ("bad argument #2 to 'simulate' (vehsim.route
 * expected, got string)") at the user's line: luaL_argerror names the frame
 * that called the C function, which is a wrapper in lua/vehsim when the Lua
 * layer passed the argument on. The bindings check arguments with these
 * instead of luaL_check*. vs_lua_argerror never returns. */
int vs_lua_argerror(lua_State *L, int arg, const char *extramsg);
/* The same wording for a function that names itself (a binding reached
 * through a Lua wrapper's tail call has no name in the frame): "bad argument
 * #arg to 'fname' (printf-style message)". The one argument-error path. */
int vs_lua_argerror_in(lua_State *L, int arg, const char *fname, const char *fmt, ...);
void *vs_lua_check_udata(lua_State *L, int arg, const char *tname);
void vs_lua_check_table(lua_State *L, int arg);
double vs_lua_check_number(lua_State *L, int arg);
double vs_lua_opt_number(lua_State *L, int arg, double dflt);
lua_Integer vs_lua_check_integer(lua_State *L, int arg);
const char *vs_lua_check_string(lua_State *L, int arg);
const char *vs_lua_check_lstring(lua_State *L, int arg, size_t *len);
lua_Integer vs_lua_opt_integer(lua_State *L, int arg, lua_Integer dflt);
/* The string at `index` for C (luaL_checklstring), refused when it holds a
 * NUL byte: C would silently cut "a.txt\0.crg" to "a.txt". Every name, path,
 * channel and keyword the bindings hand to the core goes through it;
 * vs_lua_nul_at is the same test as a value (position, or -1). */
const char *vs_lua_check_text(lua_State *L, int index, const char *what);
int vs_lua_nul_at(const char *s, size_t len);

/* Refuse any key of the table at `index` that is not in `known` (NULL-
 * terminated), a typo must never fall back to a default: "fn: unknown
 * option 'sped' (options: speed, dt, ...)"; `what` is "option" or "field". */
/* A user's key as messages show it: whole up to VS_KEY_SHOWN_MAX characters,
 * else its start and its length. Keys longer than that are never compared for
 * a "did you mean" either (no field name is that long): the one cap on host
 * work over an unknown key. core.key_shown(s), core.key_compared_max expose
 * both to the Lua layer (vs_lua_push_key_functions adds them to a table). */
#define VS_KEY_SHOWN_MAX 64
void vs_lua_push_key(lua_State *L, const char *key, size_t len);
void vs_lua_push_key_functions(lua_State *L);

void vs_lua_check_keys(lua_State *L, int index, const char *fn, const char *what,
                       const char *const *known);

/* Read field `key` of the table at `index` as an array of exactly `count`
 * finite numbers into out; `what` names the owner in messages ("damper.x").
 * Raises a Lua error naming the field and the offending entry. */
void vs_lua_check_numbers(lua_State *L, int index, const char *key, double *out,
                          int count, const char *what);

/* Read the array at stack position `index` (any length >= 0) into a buffer
 * that is pushed on the stack as a userdata (so an error cannot leak it);
 * *n gets its length. Raises on non-numbers, naming `what` and the entry. */
double *vs_lua_check_array(lua_State *L, int index, size_t *n, const char *what);

/* Push an array of doubles as a new Lua sequence. */
void vs_lua_push_array(lua_State *L, const double *v, size_t n);

/* Optional field of the options table at `index`: a number (default when nil). */
double vs_lua_opt_number_field(lua_State *L, int index, const char *key, double dflt,
                               const char *what);

/* Register methods in a new metatable `name` with __index = the methods table. */
void vs_lua_new_type(lua_State *L, const char *name, const luaL_Reg *methods,
                     const luaL_Reg *metamethods);

/* Type registration + constructors, one per binding file. Each pushes a table of
 * the type's module-level functions. */
int vs_lua_open_charac(lua_State *L);
int vs_lua_open_route(lua_State *L);

/* Add the generator and OpenCRG constructors to the route table on the stack. */
void vs_lua_add_road_functions(lua_State *L);

/* Characteristics are used by other bindings (vehicles). */
vs_charac *vs_lua_check_charac(lua_State *L, int index);
vs_charac *vs_lua_push_charac(lua_State *L, const vs_charac *ch);
vs_route *vs_lua_check_route(lua_State *L, int index);
/* Wrap a route the caller owns no longer (the userdata frees it). */
void vs_lua_push_route(lua_State *L, vs_route *route);

/* Vehicles (l_vehicle.c): a vs_vehicle held by value in a userdata; the
 * Lua face (constructor, properties, files) is lua/vehsim/vehicle.lua. */
#define VS_VEHICLE_MT "vehsim.vehicle"
int vs_lua_open_vehicle(lua_State *L);
vs_vehicle *vs_lua_check_vehicle(lua_State *L, int index);
/* Push a copy of v as a new vehicle object. */
vs_vehicle *vs_lua_push_vehicle(lua_State *L, const vs_vehicle *v);

/* Simulation runs and equilibrium (l_run.c). */
int vs_lua_open_run(lua_State *L);

/* Ride comfort and spectra (l_comfort.c): tables of functions on plain arrays. */
int vs_lua_open_comfort(lua_State *L);
int vs_lua_open_spectrum(lua_State *L);

/* Optimisers (l_optim.c): core.optim.minimize{...}, core.optim.methods. */
int vs_lua_open_optim(lua_State *L);

/* Tyre contact models for rig tests and pictures (l_tyre.c): core.tyre.contact,
 * core.tyre.spokes. */
int vs_lua_open_tyre(lua_State *L);

/* Output helpers (l_output.c): core.gnuplot (quoting) and core.files (atomic outputs). */
int vs_lua_open_gnuplot(lua_State *L);
int vs_lua_open_files(lua_State *L);
/* Study checkpoints (l_checkpoint.c): core.checkpoint.hash/seal/read; output
 * directory locks (l_lock.c): core.lock.acquire. */
int vs_lua_open_checkpoint(lua_State *L);
int vs_lua_open_lock(lua_State *L);
/* The linearised vehicle (l_linear.c): core.linear.linearise, lin:modes, ... */
int vs_lua_open_linear(lua_State *L);

/* For the time of a long core call (vs_signals.c): SIGINT and SIGTERM set
 * the core's stop request (interrupt.h) instead of waiting for the call.
 * vs_lua_unwatch_signals puts the previous handlers back and returns 1 if a
 * signal came (the request is then consumed: the caller raises
 * "interrupted"). Calls nest; no Lua error may be raised in between. */
void vs_lua_watch_signals(void);
int vs_lua_unwatch_signals(void);
/* Whether a SIGINT arrived while signals were watched (the executable exits
 * 128 + SIGINT after a run it stopped, as after its own handler's). */
int vs_lua_saw_sigint(void);

/* Untrusted data files in a bounded Lua state of their own (l_sandbox.c). */
int vs_lua_open_sandbox(lua_State *L);

/* The C module "vehsim.core". */
int luaopen_vehsim_core(lua_State *L);

#endif
