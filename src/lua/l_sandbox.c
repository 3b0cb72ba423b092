/* l_sandbox.c — running an untrusted data file (a vehicle file, an outline).
 *
 *   core.sandbox.run(path, kind, limits) -> true, value | false, message, class
 *     kind: "vehicle file", "outline file" (for messages)
 *     limits: { instructions =, seconds =, memory = (bytes), bytes = (file size),
 *               c_steps = (work of one library call) }
 *
 * The file runs in a lua_State of its own, not in the caller's: nothing it does
 * (a changed string metatable, math.randomseed, a global) reaches the host,
 * and the state is bounded as a whole:
 *   memory    an allocator that counts bytes refuses past limits.memory
 *   time      a count hook every 1000 VM instructions checks the instruction
 *             budget, a wall-clock deadline and the stop request (Ctrl-C,
 *             SIGTERM: vs_signals.c routes them to it while the file runs)
 *   C calls   one library call is not interruptible by the hook, so those
 *             whose work is not bounded by memory are wrapped: the pattern
 *             functions (find, match, gmatch, gsub) refuse a subject/pattern
 *             whose backtracking bound is over limits.c_steps, string.rep
 *             refuses a result over the memory left, table.move and table.sort
 *             refuse counts over the same step bound
 *   input     only a regular file of at most limits.bytes, text chunks only
 * The file sees math, string, table, vs.characteristic and a few base
 * functions. Its result is copied into the host as plain data (tables, which
 * may be shared, strings, numbers, booleans, characteristics): no function,
 * metatable or other object crosses over. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include <lualib.h>

#include "interrupt.h"
#include "vs_lua.h"

#define SANDBOX_MT "vehsim.sandbox"
#define COPY_DEPTH_MAX 100 /* nesting of the data a file returns */

typedef enum { WHY_ERROR, WHY_INSTRUCTIONS, WHY_TIME, WHY_MEMORY, WHY_INTERRUPT } stop_reason;

typedef struct {
    lua_State *S;
    size_t used, memory_limit;
    int alloc_refused;
    int memory_refused; /* a guarded call refused a size over the memory left (class "memory") */
    double instructions, instruction_limit;
    double deadline, seconds;
    double c_steps;
    const void *charac_mt; /* the sandbox's characteristic metatable */
    stop_reason why;
} sandbox;

static double monotonic(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ---- bounds ---------------------------------------------------------------------- */

static void *limited_alloc(void *ud, void *ptr, size_t osize, size_t nsize)
{
    sandbox *sb = ud;
    size_t old = ptr ? osize : 0;
    if (nsize == 0) {
        free(ptr);
        sb->used -= old;
        return NULL;
    }
    if (nsize > old && nsize - old > sb->memory_limit - sb->used) {
        sb->alloc_refused = 1;
        return NULL;
    }
    void *p = realloc(ptr, nsize);
    if (p)
        sb->used = sb->used - old + nsize;
    return p;
}

static sandbox *of(lua_State *S)
{
    void *ud;
    lua_getallocf(S, &ud);
    return ud;
}

static void count_hook(lua_State *S, lua_Debug *ar)
{
    (void)ar;
    sandbox *sb = of(S);
    sb->instructions += 1000;
    if (sb->instructions > sb->instruction_limit)
        sb->why = WHY_INSTRUCTIONS;
    else if (vs_interrupt_pending())
        sb->why = WHY_INTERRUPT;
    else if (monotonic() > sb->deadline)
        sb->why = WHY_TIME;
    else
        return;
    lua_pushliteral(S, "stopped"); /* the message is made by the host from `why` */
    lua_error(S);
}

/* One library call doing `steps` units of work (a bound, not an estimate). */
static void check_steps(lua_State *S, double steps, const char *fn, const char *what)
{
    sandbox *sb = of(S);
    if (steps > sb->c_steps) {
        char msg[256];
        snprintf(msg, sizeof msg, "%s: %s could take %.3g steps, over the sandbox's limit of "
                 "%.3g (a file of data needs no such work)", fn, what, steps, sb->c_steps);
        luaL_error(S, "%s", msg);
    }
}

/* A bound on the work of Lua's backtracking matcher for pattern p on a
 * subject of n characters: each start position (one if anchored) times, per
 * repetition item (* + -), up to n+1 lengths tried, per optional item (?) two,
 * times what one attempt costs (the pattern's length, plus n for each %b, %f
 * or back-reference %1-%9, which scan the subject). Without special
 * characters the search is a plain substring search, n × m. */
static double pattern_bound(const char *p, size_t m, size_t n, int anchorable, int plain)
{
    if (plain || strpbrk(p, "^$*+?.([%-") == NULL)
        return (double)(n + 1) * (double)(m + 1);
    double reps = 0, optional = 0, scans = 0;
    size_t i = 0;
    int anchored = anchorable && m > 0 && p[0] == '^';
    while (i < m) {
        char ch = p[i++];
        if (ch == '%' && i < m) {
            char e = p[i++];
            if (e == 'b' || e == 'f' || (e >= '0' && e <= '9'))
                scans++;
        } else if (ch == '[') { /* a set: skip to its end */
            if (i < m && p[i] == '^')
                i++;
            if (i < m)
                i++; /* a leading ']' is literal */
            while (i < m && p[i] != ']')
                i += p[i] == '%' ? 2 : 1;
            i++;
        } else if (ch == '*' || ch == '+' || ch == '-') {
            reps++;
        } else if (ch == '?') {
            optional++;
        }
    }
    double starts = anchored ? 1.0 : (double)n + 1;
    return starts * pow((double)n + 1, reps) * pow(2.0, optional) *
           ((double)m + (double)n * scans + 1);
}

static int guarded_pattern(lua_State *S)
{
    const char *fn = lua_tostring(S, lua_upvalueindex(2));
    size_t n, m;
    luaL_checklstring(S, 1, &n);
    const char *p = luaL_checklstring(S, 2, &m);
    int is_find = strcmp(fn, "string.find") == 0;
    int plain = is_find && lua_toboolean(S, 4);
    int anchorable = strcmp(fn, "string.gmatch") != 0;
    char what[96];
    snprintf(what, sizeof what, "a subject of %zu characters with a pattern of %zu characters", n, m);
    check_steps(S, pattern_bound(p, m, n, anchorable, plain), fn, what);
    lua_pushvalue(S, lua_upvalueindex(1));
    lua_insert(S, 1);
    lua_call(S, lua_gettop(S) - 1, LUA_MULTRET);
    return lua_gettop(S);
}

static int guarded_rep(lua_State *S)
{
    size_t len, lsep = 0;
    luaL_checklstring(S, 1, &len);
    lua_Integer n = luaL_checkinteger(S, 2);
    luaL_optlstring(S, 3, "", &lsep);
    sandbox *sb = of(S);
    double bytes = n > 0 ? (double)n * (double)len + (double)(n - 1) * (double)lsep : 0;
    if (bytes > (double)(sb->memory_limit - sb->used)) {
        char msg[160];
        snprintf(msg, sizeof msg, "string.rep: %.3g bytes asked for, over the %.4g MB left to "
                 "this file", bytes, (double)(sb->memory_limit - sb->used) / 1048576.0);
        sb->memory_refused = 1;
        luaL_error(S, "%s", msg);
    }
    lua_pushvalue(S, lua_upvalueindex(1));
    lua_insert(S, 1);
    lua_call(S, lua_gettop(S) - 1, 1);
    return 1;
}

static int guarded_move(lua_State *S)
{
    lua_Integer f = luaL_checkinteger(S, 2), e = luaL_checkinteger(S, 3);
    if (e >= f) {
        char what[64];
        snprintf(what, sizeof what, "moving %.0f elements", (double)e - (double)f + 1);
        check_steps(S, 10.0 * ((double)e - (double)f + 1), "table.move", what);
    }
    lua_pushvalue(S, lua_upvalueindex(1));
    lua_insert(S, 1);
    lua_call(S, lua_gettop(S) - 1, 1);
    return 1;
}

static int guarded_sort(lua_State *S)
{
    luaL_checktype(S, 1, LUA_TTABLE);
    double n = (double)luaL_len(S, 1);
    if (n > 1) {
        char what[64];
        snprintf(what, sizeof what, "sorting %.0f elements", n);
        check_steps(S, 10.0 * n * log2(n), "table.sort", what);
    }
    lua_pushvalue(S, lua_upvalueindex(1));
    lua_insert(S, 1);
    lua_call(S, lua_gettop(S) - 1, 0);
    return 0;
}

/* Replace lib[name] (the library table on top) by guard(original, "lib.name"). */
static void guard(lua_State *S, const char *lib, const char *name, lua_CFunction fn)
{
    lua_getfield(S, -1, name);
    lua_pushfstring(S, "%s.%s", lib, name);
    lua_pushcclosure(S, fn, 2);
    lua_setfield(S, -2, name);
}

/* ---- the sandbox's world ------------------------------------------------------------ */

static int characteristic_call(lua_State *S) /* vs.characteristic{...} = .new{...} */
{
    lua_getfield(S, 1, "new");
    lua_replace(S, 1);
    lua_call(S, lua_gettop(S) - 1, 1);
    return 1;
}

/* Runs protected in S: opens the libraries, builds the environment, loads the
 * chunk from the buffer (upvalue-free arguments: buffer, length, chunk name,
 * module dir or nil) and leaves the function ready to call. */
static int setup(lua_State *S)
{
    const char *buf = lua_touserdata(S, 1);
    size_t len = (size_t)lua_tointeger(S, 2);
    const char *chunkname = lua_touserdata(S, 3);
    const char *module_dir = lua_touserdata(S, 4);
    if (module_dir) { /* errors of vs.characteristic name the file's line */
        vs_lua_push_set_module_dir(S);
        lua_pushstring(S, module_dir);
        lua_call(S, 1, 0);
    }
    luaL_requiref(S, LUA_GNAME, luaopen_base, 0);
    int base = lua_gettop(S);
    luaL_requiref(S, LUA_STRLIBNAME, luaopen_string, 0); /* also the strings' metatable */
    guard(S, "string", "find", guarded_pattern);
    guard(S, "string", "match", guarded_pattern);
    guard(S, "string", "gmatch", guarded_pattern);
    guard(S, "string", "gsub", guarded_pattern);
    guard(S, "string", "rep", guarded_rep);
    int str = lua_gettop(S);
    luaL_requiref(S, LUA_TABLIBNAME, luaopen_table, 0);
    guard(S, "table", "move", guarded_move);
    guard(S, "table", "sort", guarded_sort);
    int tab = lua_gettop(S);
    luaL_requiref(S, LUA_MATHLIBNAME, luaopen_math, 0); /* its own random generator */
    int math = lua_gettop(S);

    lua_newtable(S); /* the environment */
    static const char *const basics[] = {"pairs",    "ipairs", "next",  "select", "type",
                                         "tostring", "tonumber", "error", "assert", NULL};
    for (int i = 0; basics[i]; i++) {
        lua_getfield(S, base, basics[i]);
        lua_setfield(S, -2, basics[i]);
    }
    lua_pushvalue(S, str);
    lua_setfield(S, -2, "string");
    lua_pushvalue(S, tab);
    lua_setfield(S, -2, "table");
    lua_pushvalue(S, math);
    lua_setfield(S, -2, "math");
    lua_newtable(S); /* vs */
    vs_lua_open_charac(S);
    lua_createtable(S, 0, 1);
    lua_pushcfunction(S, characteristic_call);
    lua_setfield(S, -2, "__call");
    lua_setmetatable(S, -2);
    lua_setfield(S, -2, "characteristic");
    lua_setfield(S, -2, "vs");
    int env = lua_gettop(S);
    luaL_getmetatable(S, VS_CHARAC_MT);
    of(S)->charac_mt = lua_topointer(S, -1);
    lua_pop(S, 1);

    if (luaL_loadbufferx(S, buf, len, chunkname, "t") != LUA_OK)
        return lua_error(S);
    lua_pushvalue(S, env);
    lua_setupvalue(S, -2, 1); /* _ENV */
    return 1;
}

/* ---- reading the file ---------------------------------------------------------------- */

/* The file's text in a host userdata (pushed), or a message (pushed) and NULL
 * with *cls its error class ("io" unreadable, "input" not a file of data). */
static const char *read_source(lua_State *L, const char *path, const char *kind, size_t max,
                               size_t *len, const char **cls)
{
    *cls = "io";
    FILE *f = fopen(path, "rb");
    if (!f) {
        lua_pushfstring(L, "cannot open %s (%s)", path, strerror(errno));
        return NULL;
    }
    struct stat st;
    if (fstat(fileno(f), &st) != 0 || !S_ISREG(st.st_mode)) {
        fclose(f);
        *cls = "input";
        lua_pushfstring(L, "%s: a %s must be a regular file", path, kind);
        return NULL;
    }
    if ((double)st.st_size > (double)max) {
        fclose(f);
        *cls = "input";
        lua_pushfstring(L, "%s: %I bytes, over the limit of %I for a %s", path,
                        (lua_Integer)st.st_size, (lua_Integer)max, kind);
        return NULL;
    }
    char *buf = lua_newuserdatauv(L, (size_t)st.st_size + 1, 0);
    size_t n = fread(buf, 1, (size_t)st.st_size + 1, f); /* +1: it grew meanwhile */
    int bad = ferror(f);
    fclose(f);
    if (bad || n > (size_t)st.st_size) {
        lua_pop(L, 1);
        lua_pushfstring(L, "%s: cannot read the %s", path, kind);
        return NULL;
    }
    *len = n;
    return buf;
}

/* ---- copying the result to the host -------------------------------------------------- */

typedef struct {
    lua_State *L, *S;
    sandbox *sb;
    int memo; /* host table: sandbox table pointer -> host copy */
    const char *kind;
} copier;

static void copy_value(copier *c, int depth, char *where, size_t wlen);

static void describe_key(copier *c, char *where, size_t wlen, size_t at)
{
    lua_State *S = c->S;
    if (lua_type(S, -2) == LUA_TSTRING)
        snprintf(where + at, wlen - at, "%s%.40s", at ? "." : "", lua_tostring(S, -2));
    else if (lua_isinteger(S, -2))
        snprintf(where + at, wlen - at, "[%lld]", (long long)lua_tointeger(S, -2));
    else
        snprintf(where + at, wlen - at, "[?]");
}

/* The value on top of S, pushed onto L. */
static void copy_value(copier *c, int depth, char *where, size_t wlen)
{
    lua_State *L = c->L, *S = c->S;
    switch (lua_type(S, -1)) {
    case LUA_TNIL: lua_pushnil(L); return;
    case LUA_TBOOLEAN: lua_pushboolean(L, lua_toboolean(S, -1)); return;
    case LUA_TNUMBER:
        if (lua_isinteger(S, -1))
            lua_pushinteger(L, lua_tointeger(S, -1));
        else
            lua_pushnumber(L, lua_tonumber(S, -1));
        return;
    case LUA_TSTRING: {
        size_t n;
        const char *s = lua_tolstring(S, -1, &n);
        lua_pushlstring(L, s, n);
        return;
    }
    case LUA_TUSERDATA:
        if (lua_getmetatable(S, -1)) {
            int is_charac = lua_topointer(S, -1) == c->sb->charac_mt;
            lua_pop(S, 1);
            if (is_charac) {
                vs_lua_push_charac(L, lua_touserdata(S, -1));
                return;
            }
        }
        break;
    case LUA_TTABLE: {
        const void *id = lua_topointer(S, -1);
        if (lua_rawgetp(L, c->memo, id) == LUA_TTABLE)
            return; /* shared, or a cycle: the same host table */
        lua_pop(L, 1);
        if (depth >= COPY_DEPTH_MAX)
            luaL_error(L, "the %s returns data nested more than %d deep (at %s)", c->kind,
                       COPY_DEPTH_MAX, where[0] ? where : "the top");
        if (!lua_checkstack(S, 4))
            luaL_error(L, "the %s returns data too deep to copy", c->kind);
        luaL_checkstack(L, 6, "copying a data file's result");
        lua_newtable(L);
        lua_pushvalue(L, -1);
        lua_rawsetp(L, c->memo, id);
        size_t at = strlen(where);
        lua_pushnil(S);
        while (lua_next(S, -2)) {
            describe_key(c, where, wlen, at);
            int kt = lua_type(S, -2);
            if (kt != LUA_TSTRING && kt != LUA_TNUMBER && kt != LUA_TBOOLEAN)
                luaL_error(L, "the %s returns a %s as a table key (at %s): data keys are "
                           "names and numbers", c->kind, lua_typename(S, kt), where);
            lua_pushvalue(S, -2);
            copy_value(c, depth + 1, where, wlen); /* the key */
            lua_pop(S, 1);
            copy_value(c, depth + 1, where, wlen); /* the value */
            lua_pop(S, 1);
            lua_rawset(L, -3);
            where[at] = '\0';
        }
        return;
    }
    default: break;
    }
    luaL_error(L, "the %s returns a %s (at %s): a %s holds data only (tables, numbers, strings, "
               "booleans, characteristics)", c->kind, luaL_typename(S, -1),
               where[0] ? where : "the top", c->kind);
}

/* Host side, protected: the value on top of S, copied onto L. */
static int copy_protected(lua_State *L)
{
    copier *c = lua_touserdata(L, 1);
    lua_newtable(L);
    c->memo = lua_gettop(L);
    char where[256] = "";
    copy_value(c, 0, where, sizeof where);
    return 1;
}

/* ---- running ---------------------------------------------------------------------------- */

static int sandbox_gc(lua_State *L)
{
    sandbox *sb = lua_touserdata(L, 1);
    if (sb->S)
        lua_close(sb->S);
    sb->S = NULL;
    return 0;
}

static double limit_field(lua_State *L, int t, const char *key, double lo, double hi)
{
    lua_getfield(L, t, key);
    int isnum;
    double v = lua_tonumberx(L, -1, &isnum);
    lua_pop(L, 1);
    if (!isnum || !(v >= lo && v <= hi))
        vs_lua_error(L, "vs.sandbox.limits.%s: give a number in [%f, %f]", key, lo, hi);
    return v;
}

/* false, message, class: the message for a stopped or failed file and its
 * error class ("memory" past the memory limit, "interrupted" on Ctrl-C,
 * "input" for a file that failed or ran past its time) */
static int failed(lua_State *L, sandbox *sb, int status, const char *path, const char *kind)
{
    lua_pushboolean(L, 0);
    int stopped = sb->why == WHY_INSTRUCTIONS || sb->why == WHY_TIME;
    const char *cls = sb->why == WHY_INTERRUPT ? "interrupted"
                      : !stopped && (status == LUA_ERRMEM || sb->alloc_refused ||
                                     sb->memory_refused) ? "memory"
                                                                                : "input";
    char limit[32];
    if (sb->why == WHY_INSTRUCTIONS) {
        snprintf(limit, sizeof limit, "%.3g", sb->instruction_limit);
        lua_pushfstring(L, "%s: the %s ran for more than %s Lua instructions (an endless "
                        "loop?); a %s is data", path, kind, limit, kind);
    } else if (sb->why == WHY_TIME) {
        snprintf(limit, sizeof limit, "%.3g", sb->seconds);
        lua_pushfstring(L, "%s: the %s ran for more than %s s of wall-clock time; a %s is data",
                        path, kind, limit, kind);
    } else if (sb->why == WHY_INTERRUPT) {
        lua_pushfstring(L, "%s: reading the %s stopped: interrupted", path, kind);
    } else if (status == LUA_ERRMEM || sb->alloc_refused) {
        snprintf(limit, sizeof limit, "%.4g", (double)sb->memory_limit / 1048576.0);
        lua_pushfstring(L, "%s: the %s needs more than %s MB of memory; a %s is data", path, kind,
                        limit, kind);
    } else if (lua_type(sb->S, -1) == LUA_TSTRING) {
        size_t n;
        const char *msg = lua_tolstring(sb->S, -1, &n);
        if (!strstr(msg, path)) /* a binary chunk refused, an error(...) without position */
            lua_pushfstring(L, "%s: ", path);
        lua_pushlstring(L, msg, n > 2000 ? 2000 : n); /* "path:line: ..." of the file */
        if (lua_type(L, -2) == LUA_TSTRING)
            lua_concat(L, 2);
    } else {
        lua_pushfstring(L, "%s: the %s raised a %s value", path, kind, luaL_typename(sb->S, -1));
    }
    lua_pushstring(L, cls);
    return 3;
}

static int l_run(lua_State *L)
{
    const char *path = vs_lua_check_text(L, 1, "sandbox: path");
    const char *kind = vs_lua_check_text(L, 2, "sandbox: kind");
    vs_lua_check_table(L, 3);
    double instructions = limit_field(L, 3, "instructions", 1e3, 1e15);
    double seconds = limit_field(L, 3, "seconds", 1e-3, 1e6);
    double memory = limit_field(L, 3, "memory", 1 << 20, 1e15);
    double bytes = limit_field(L, 3, "bytes", 0, 1e12);
    double c_steps = limit_field(L, 3, "c_steps", 1e3, 1e15);

    size_t len = 0;
    const char *cls;
    const char *buf = read_source(L, path, kind, (size_t)bytes, &len, &cls);
    if (!buf) {
        lua_pushboolean(L, 0);
        lua_insert(L, -2);
        lua_pushstring(L, cls);
        return 3;
    }
    int source = lua_gettop(L);
    sandbox *sb = lua_newuserdatauv(L, sizeof *sb, 0); /* closes S even after a host error */
    memset(sb, 0, sizeof *sb);
    lua_createtable(L, 0, 1);
    lua_pushcfunction(L, sandbox_gc);
    lua_setfield(L, -2, "__gc");
    lua_setmetatable(L, -2);
    int box = lua_gettop(L);
    sb->memory_limit = (size_t)memory;
    sb->instruction_limit = instructions;
    sb->seconds = seconds;
    sb->c_steps = c_steps;
    sb->S = lua_newstate(limited_alloc, sb);
    if (!sb->S)
        return luaL_error(L, "cannot create a sandbox for %s (out of memory)", path);
    lua_State *S = sb->S;

    const char *module_dir = vs_lua_module_dir(L); /* pushed */
    char chunkname[1024];
    snprintf(chunkname, sizeof chunkname, "@%s", path);
    lua_pushcfunction(S, setup); /* a light C function: no allocation */
    lua_pushlightuserdata(S, (void *)buf);
    lua_pushinteger(S, (lua_Integer)len);
    lua_pushlightuserdata(S, chunkname); /* nothing allocated outside a protected call */
    lua_pushlightuserdata(S, (void *)module_dir);
    sb->deadline = monotonic() + seconds;
    lua_sethook(S, count_hook, LUA_MASKCOUNT, 1000);
    vs_lua_watch_signals();
    int status = lua_pcall(S, 4, 1, 0);
    if (status == LUA_OK)
        status = lua_pcall(S, 0, 1, 0);
    if (vs_lua_unwatch_signals() && sb->why == WHY_ERROR)
        sb->why = WHY_INTERRUPT;
    lua_pop(L, 1); /* module dir */
    if (status != LUA_OK || sb->why != WHY_ERROR)
        return failed(L, sb, status, path, kind);

    copier c = {L, S, sb, 0, kind};
    lua_pushcfunction(L, copy_protected);
    lua_pushlightuserdata(L, &c);
    status = lua_pcall(L, 1, 1, 0);
    lua_close(S);
    sb->S = NULL;
    if (status != LUA_OK) {
        lua_pushboolean(L, 0);
        lua_pushfstring(L, "%s: %s", path, lua_tostring(L, -2));
        lua_pushstring(L, status == LUA_ERRMEM ? "memory" : "input");
        return 3;
    }
    lua_pushboolean(L, 1);
    lua_insert(L, -2);
    (void)box;
    (void)source;
    return 2;
}

int vs_lua_open_sandbox(lua_State *L)
{
    lua_createtable(L, 0, 1);
    lua_pushcfunction(L, l_run);
    lua_setfield(L, -2, "run");
    return 1;
}
