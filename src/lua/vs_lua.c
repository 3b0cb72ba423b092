/* vs_lua.c — argument helpers shared by the binding files (see vs_lua.h). */
#include "vs_lua.h"

#include <math.h>
#include <stdarg.h>
#include <string.h>

/* A frame of vehsim's own Lua layer (lua/vehsim/NAME.lua): errors are
 * reported at the user's line that called into it, not inside it. The
 * modules' folder is registered by util.lua from its own chunk name (so it
 * holds wherever the modules were found: the source tree, the vehsim
 * program's install, a stock Lua's package.path); until then, any
 * "vehsim/NAME.lua" counts. Vehicle and route files are data the user
 * wrote, never in that folder: their lines are reported. */
#define MODULE_DIR_KEY "vehsim.module_dir"

static int is_vehsim_module(lua_State *L, const char *source)
{
    if (source[0] != '@')
        return 0;
    const char *path = source + 1, *file;
    lua_getfield(L, LUA_REGISTRYINDEX, MODULE_DIR_KEY);
    const char *dir = lua_tostring(L, -1);
    if (dir) {
        size_t len = strlen(dir);
        file = strncmp(path, dir, len) == 0 ? path + len : NULL;
    } else {
        const char *p = strstr(path, "/vehsim/");
        file = p ? p + 8 : strncmp(path, "vehsim/", 7) == 0 ? path + 7 : NULL;
    }
    lua_pop(L, 1);
    return file && *file && strchr(file, '/') == NULL;
}

static int set_module_dir(lua_State *L)
{
    luaL_checkstring(L, 1);
    lua_pushvalue(L, 1);
    lua_setfield(L, LUA_REGISTRYINDEX, MODULE_DIR_KEY);
    return 0;
}

void vs_lua_push_set_module_dir(lua_State *L)
{
    lua_pushcfunction(L, set_module_dir);
}

const char *vs_lua_module_dir(lua_State *L)
{
    lua_getfield(L, LUA_REGISTRYINDEX, MODULE_DIR_KEY);
    return lua_tostring(L, -1);
}

/* The user's frame (see vs_lua_where): 1 and ar filled, or 0 when there is none. */
static int user_frame(lua_State *L, lua_Debug *ar)
{
    for (int level = 1; lua_getstack(L, level, ar); level++) {
        lua_getinfo(L, "Sl", ar);
        if (ar->currentline > 0 && !is_vehsim_module(L, ar->source))
            return 1;
    }
    return 0;
}

void vs_lua_where(lua_State *L)
{
    lua_Debug ar;
    if (user_frame(L, &ar))
        lua_pushfstring(L, "%s:%d: ", ar.short_src, ar.currentline);
    else
        lua_pushliteral(L, "");
}

static int where(lua_State *L)
{
    vs_lua_where(L);
    return 1;
}

void vs_lua_push_where(lua_State *L)
{
    lua_pushcfunction(L, where);
}

/* ---- error values ---------------------------------------------------------- */

static const char *const error_classes[] = {"input",  "io",       "divergence", "interrupted",
                                            "memory", "internal", NULL};

/* tostring(e): the one line vehsim's errors always printed, "file:line: message". */
static int error_tostring(lua_State *L)
{
    luaL_checktype(L, 1, LUA_TTABLE);
    lua_getfield(L, 1, "file");
    lua_getfield(L, 1, "line");
    lua_getfield(L, 1, "message");
    const char *msg = lua_tostring(L, -1);
    if (lua_type(L, -3) == LUA_TSTRING && lua_isinteger(L, -2))
        lua_pushfstring(L, "%s:%d: %s", lua_tostring(L, -3), (int)lua_tointeger(L, -2),
                        msg ? msg : "");
    else
        lua_pushstring(L, msg ? msg : "");
    return 1;
}

/* "context: " .. e and e .. "\n" give strings, as they did when errors were strings. */
static int error_concat(lua_State *L)
{
    luaL_tolstring(L, 1, NULL);
    luaL_tolstring(L, 2, NULL);
    lua_concat(L, 2);
    return 1;
}

/* e:find(...), e:match(...): string methods on tostring(e), so that scripts
 * written when errors were strings go on working. */
static int error_string_method(lua_State *L)
{
    luaL_tolstring(L, 1, NULL);
    lua_replace(L, 1);
    lua_pushvalue(L, lua_upvalueindex(1));
    lua_insert(L, 1);
    lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
    return lua_gettop(L);
}

static int error_index(lua_State *L)
{
    lua_pushliteral(L, "");
    if (luaL_getmetafield(L, -1, "__index") == LUA_TTABLE) {
        lua_pushvalue(L, 2);
        if (lua_gettable(L, -2) == LUA_TFUNCTION) {
            lua_pushcclosure(L, error_string_method, 1);
            return 1;
        }
    }
    lua_pushnil(L);
    return 1;
}

static void push_error_metatable(lua_State *L)
{
    if (luaL_newmetatable(L, VS_ERROR_MT)) {
        lua_pushcfunction(L, error_index);
        lua_setfield(L, -2, "__index");
        lua_pushcfunction(L, error_tostring);
        lua_setfield(L, -2, "__tostring");
        lua_pushcfunction(L, error_concat);
        lua_setfield(L, -2, "__concat");
    }
}

static void push_error(lua_State *L, const char *cls, const char *message, const char *field,
                       int positioned)
{
    lua_Debug ar;
    int found = positioned && user_frame(L, &ar);
    lua_createtable(L, 0, 5);
    lua_pushstring(L, cls);
    lua_setfield(L, -2, "class");
    lua_pushstring(L, message);
    lua_setfield(L, -2, "message");
    if (found) {
        lua_pushstring(L, ar.short_src);
        lua_setfield(L, -2, "file");
        lua_pushinteger(L, ar.currentline);
        lua_setfield(L, -2, "line");
    }
    if (field) {
        lua_pushstring(L, field);
        lua_setfield(L, -2, "field");
    }
    push_error_metatable(L);
    lua_setmetatable(L, -2);
}

void vs_lua_push_error(lua_State *L, const char *cls, const char *message, const char *field)
{
    push_error(L, cls, message, field, 1);
}

void vs_lua_push_failure(lua_State *L, const vs_error *err)
{
    push_error(L, vs_status_class(err->status), err->message, NULL, 0);
}

const char *vs_lua_error_class(lua_State *L, int index)
{
    if (lua_type(L, index) == LUA_TSTRING) { /* a hook's or a script's plain string */
        size_t len;
        const char *s = lua_tolstring(L, index, &len);
        const char *tail = ": interrupted";
        size_t tl = strlen(tail);
        if (strcmp(s, "interrupted") == 0 || (len >= tl && strcmp(s + len - tl, tail) == 0))
            return "interrupted";
        return NULL;
    }
    if (!lua_getmetatable(L, index))
        return NULL;
    luaL_getmetatable(L, VS_ERROR_MT);
    int is_error = lua_rawequal(L, -1, -2);
    lua_pop(L, 2);
    if (!is_error)
        return NULL;
    lua_getfield(L, index, "class");
    const char *cls = lua_tostring(L, -1);
    for (int i = 0; cls && error_classes[i]; i++)
        if (strcmp(cls, error_classes[i]) == 0) {
            lua_pop(L, 1);
            return error_classes[i]; /* static, outlives the value */
        }
    lua_pop(L, 1);
    return NULL;
}

/* Raise the message on top of the stack as an error value of class cls. */
vs_status vs_lua_error_status(lua_State *L, int index)
{
    const char *cls = vs_lua_error_class(L, index);
    static const struct { const char *cls; vs_status st; } map[] = {
        {"io", VS_ERR_IO},
        {"divergence", VS_ERR_DIVERGED},
        {"interrupted", VS_ERR_INTERRUPTED},
        {"memory", VS_ERR_MEMORY}};
    for (size_t k = 0; cls && k < sizeof map / sizeof *map; k++)
        if (strcmp(cls, map[k].cls) == 0)
            return map[k].st;
    return VS_ERR_INPUT;
}

static int raise_pushed(lua_State *L, const char *cls, const char *field)
{
    vs_lua_push_error(L, cls, lua_tostring(L, -1), field);
    return lua_error(L);
}

int vs_lua_raise(lua_State *L, const vs_error *err)
{
    vs_lua_push_error(L, vs_status_class(err->status), err->message, NULL);
    return lua_error(L);
}

int vs_lua_error(lua_State *L, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    lua_pushvfstring(L, fmt, ap);
    va_end(ap);
    return raise_pushed(L, "input", NULL);
}

int vs_lua_error_as(lua_State *L, const char *cls, const char *field, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    lua_pushvfstring(L, fmt, ap);
    va_end(ap);
    return raise_pushed(L, cls, field);
}

/* core.raise(class, message [, field]): the Lua layer's util.fail. */
static int l_raise(lua_State *L)
{
    const char *cls = vs_lua_check_string(L, 1);
    int k = 0;
    while (error_classes[k] && strcmp(error_classes[k], cls) != 0)
        k++;
    if (!error_classes[k])
        return vs_lua_argerror(L, 1, lua_pushfstring(L, "invalid option '%s'", cls));
    const char *msg = vs_lua_check_string(L, 2);
    const char *field = lua_isnoneornil(L, 3) ? NULL : vs_lua_check_string(L, 3);
    vs_lua_push_error(L, error_classes[k], msg, field);
    return lua_error(L);
}

/* core.error_class(e): the class of any error value, nil for a foreign one. */
static int l_error_class(lua_State *L)
{
    const char *cls = vs_lua_error_class(L, 1);
    if (cls)
        lua_pushstring(L, cls);
    else
        lua_pushnil(L);
    return 1;
}

void vs_lua_push_error_functions(lua_State *L)
{
    lua_pushcfunction(L, l_raise);
    lua_setfield(L, -2, "raise");
    lua_pushcfunction(L, l_error_class);
    lua_setfield(L, -2, "error_class");
    push_error_metatable(L);
    lua_setfield(L, -2, "error_metatable");
}

/* ---- argument checks (luaL_check* with the user's position) ---------------- */

/* luaL_argerror's wording, method calls included ("calling 'x' on bad self"). */
int vs_lua_argerror(lua_State *L, int arg, const char *extramsg)
{
    lua_Debug ar;
    const char *name = "?";
    if (lua_getstack(L, 0, &ar)) {
        lua_getinfo(L, "n", &ar);
        if (ar.name)
            name = ar.name;
        if (ar.namewhat && strcmp(ar.namewhat, "method") == 0) {
            arg--;
            if (arg == 0)
                return vs_lua_error(L, "calling '%s' on bad self (%s)", name, extramsg);
        }
    }
    return vs_lua_argerror_in(L, arg, name, "%s", extramsg);
}

int vs_lua_argerror_in(lua_State *L, int arg, const char *fname, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    const char *msg = lua_pushvfstring(L, fmt, ap);
    va_end(ap);
    return vs_lua_error(L, "bad argument #%d to '%s' (%s)", arg, fname, msg);
}

static int type_error(lua_State *L, int arg, const char *tname)
{
    const char *got;
    if (luaL_getmetafield(L, arg, "__name") == LUA_TSTRING)
        got = lua_tostring(L, -1);
    else if (lua_type(L, arg) == LUA_TLIGHTUSERDATA)
        got = "light userdata";
    else
        got = luaL_typename(L, arg);
    return vs_lua_argerror(L, arg, lua_pushfstring(L, "%s expected, got %s", tname, got));
}

void *vs_lua_check_udata(lua_State *L, int arg, const char *tname)
{
    void *p = luaL_testudata(L, arg, tname);
    if (!p)
        type_error(L, arg, tname);
    return p;
}

void vs_lua_check_table(lua_State *L, int arg)
{
    if (lua_type(L, arg) != LUA_TTABLE)
        type_error(L, arg, "table");
}

double vs_lua_check_number(lua_State *L, int arg)
{
    int isnum;
    double v = lua_tonumberx(L, arg, &isnum);
    if (!isnum)
        type_error(L, arg, "number");
    return v;
}

double vs_lua_opt_number(lua_State *L, int arg, double dflt)
{
    return lua_isnoneornil(L, arg) ? dflt : vs_lua_check_number(L, arg);
}

lua_Integer vs_lua_check_integer(lua_State *L, int arg)
{
    int isnum;
    lua_Integer v = lua_tointegerx(L, arg, &isnum);
    if (!isnum) {
        if (lua_isnumber(L, arg))
            vs_lua_argerror(L, arg, "number has no integer representation");
        type_error(L, arg, "number");
    }
    return v;
}

lua_Integer vs_lua_opt_integer(lua_State *L, int arg, lua_Integer dflt)
{
    return lua_isnoneornil(L, arg) ? dflt : vs_lua_check_integer(L, arg);
}

const char *vs_lua_check_lstring(lua_State *L, int arg, size_t *len)
{
    const char *s = lua_tolstring(L, arg, len);
    if (!s)
        type_error(L, arg, "string");
    return s;
}

const char *vs_lua_check_string(lua_State *L, int arg)
{
    return vs_lua_check_lstring(L, arg, NULL);
}

void vs_lua_push_key(lua_State *L, const char *key, size_t len)
{
    if (len <= VS_KEY_SHOWN_MAX) {
        lua_pushlstring(L, key, len);
        return;
    }
    lua_pushlstring(L, key, VS_KEY_SHOWN_MAX - 24);
    lua_pushfstring(L, "... (%I characters)", (lua_Integer)len);
    lua_concat(L, 2);
}

static int l_key_shown(lua_State *L)
{
    size_t len;
    const char *key = luaL_checklstring(L, 1, &len);
    vs_lua_push_key(L, key, len);
    return 1;
}

void vs_lua_push_key_functions(lua_State *L)
{
    lua_pushcfunction(L, l_key_shown);
    lua_setfield(L, -2, "key_shown");
    lua_pushinteger(L, VS_KEY_SHOWN_MAX);
    lua_setfield(L, -2, "key_compared_max");
}

int vs_lua_nul_at(const char *s, size_t len)
{
    const char *nul = memchr(s, '\0', len);
    return nul ? (int)(nul - s) : -1;
}

const char *vs_lua_check_text(lua_State *L, int index, const char *what)
{
    size_t len;
    vs_lua_check_string(L, index); /* a type error at the user's line */
    const char *s = lua_tolstring(L, index, &len);
    int at = vs_lua_nul_at(s, len);
    if (at >= 0)
        vs_lua_error(L, "%s: the string holds a NUL byte at position %d of %d (C would cut it "
                     "there; names, paths and channels are text without NUL)", what, at + 1,
                     (int)len);
    return s;
}

void vs_lua_check_keys(lua_State *L, int index, const char *fn, const char *what,
                       const char *const *known)
{
    index = lua_absindex(L, index);
    lua_pushnil(L);
    while (lua_next(L, index)) {
        size_t key_len = 0;
        const char *key = lua_type(L, -2) == LUA_TSTRING ? lua_tolstring(L, -2, &key_len) : NULL;
        int ok = 0;
        for (int i = 0; key && known[i] && !ok; i++)
            ok = strcmp(key, known[i]) == 0;
        if (!ok) {
            luaL_Buffer b;
            luaL_buffinit(L, &b);
            for (int i = 0; known[i]; i++) {
                luaL_addstring(&b, i ? ", " : "");
                luaL_addstring(&b, known[i]);
            }
            luaL_pushresult(&b);
            if (key)
                vs_lua_push_key(L, key, key_len);
            else
                lua_pushstring(L, luaL_typename(L, -3));
            vs_lua_error_as(L, "input", lua_tostring(L, -1), "%s: unknown %s '%s' (%ss: %s)", fn,
                            what, lua_tostring(L, -1), what, lua_tostring(L, -2));
        }
        lua_pop(L, 1);
    }
}

void vs_lua_check_numbers(lua_State *L, int index, const char *key, double *out,
                          int count, const char *what)
{
    index = lua_absindex(L, index);
    const char *field = lua_pushfstring(L, "%s.%s", what, key); /* named in the error value */
    int t = lua_getfield(L, index, key);
    if (t != LUA_TTABLE)
        vs_lua_error_as(L, "input", field, "%s: expected a table of %d numbers, got %s", field,
                        count, lua_typename(L, t));
    lua_Integer len = luaL_len(L, -1);
    if (len != count)
        vs_lua_error_as(L, "input", field, "%s: expected %d numbers, got %d", field, count,
                        (int)len);
    for (int i = 0; i < count; i++) {
        int ti = lua_rawgeti(L, -1, i + 1);
        int isnum;
        double v = lua_tonumberx(L, -1, &isnum);
        if (ti != LUA_TNUMBER || !isnum)
            vs_lua_error_as(L, "input", field, "%s[%d]: expected a number, got %s", field, i + 1,
                            ti == LUA_TSTRING ? lua_tostring(L, -1) : lua_typename(L, ti));
        if (!isfinite(v))
            vs_lua_error_as(L, "input", field, "%s[%d] = %f is not a finite number", field, i + 1,
                            v);
        out[i] = v;
        lua_pop(L, 1);
    }
    lua_pop(L, 2);
}

double *vs_lua_check_array(lua_State *L, int index, size_t *n, const char *what)
{
    index = lua_absindex(L, index);
    if (!lua_istable(L, index))
        vs_lua_error(L, "%s: expected a table of numbers, got %s", what, luaL_typename(L, index));
    lua_Integer len = luaL_len(L, index);
    double *v = lua_newuserdatauv(L, (size_t)(len > 0 ? len : 1) * sizeof *v, 0);
    for (lua_Integer i = 1; i <= len; i++) {
        int t = lua_rawgeti(L, index, i);
        int isnum;
        v[i - 1] = lua_tonumberx(L, -1, &isnum);
        if (t != LUA_TNUMBER || !isnum)
            vs_lua_error(L, "%s[%d]: expected a number, got %s", what, (int)i,
                       t == LUA_TSTRING ? lua_tostring(L, -1) : lua_typename(L, t));
        lua_pop(L, 1);
    }
    *n = (size_t)len;
    return v;
}

void vs_lua_push_array(lua_State *L, const double *v, size_t n)
{
    lua_createtable(L, (int)n, 0);
    for (size_t i = 0; i < n; i++) {
        lua_pushnumber(L, v[i]);
        lua_rawseti(L, -2, (lua_Integer)i + 1);
    }
}

double vs_lua_opt_number_field(lua_State *L, int index, const char *key, double dflt,
                               const char *what)
{
    if (lua_isnoneornil(L, index))
        return dflt;
    int t = lua_getfield(L, index, key);
    double v = dflt;
    if (t != LUA_TNIL) {
        int isnum;
        v = lua_tonumberx(L, -1, &isnum);
        if (!isnum)
            vs_lua_error(L, "%s: option '%s' must be a number, got %s", what, key,
                       lua_typename(L, t));
    }
    lua_pop(L, 1);
    return v;
}

void vs_lua_new_type(lua_State *L, const char *name, const luaL_Reg *methods,
                     const luaL_Reg *metamethods)
{
    luaL_newmetatable(L, name);
    luaL_setfuncs(L, metamethods, 0);
    lua_newtable(L);
    luaL_setfuncs(L, methods, 0);
    lua_setfield(L, -2, "__index");
    lua_pop(L, 1);
}
