/* main.c — the vehsim executable: Lua 5.4 with the engine preloaded.
 *
 *   vehsim FILE.lua [ARGS]   run a study script (global `arg` as in `lua`)
 *   vehsim -e CODE           run a chunk (may be repeated, runs before FILE)
 *   vehsim [-i]              the interactive prompt (line editing, history,
 *                            Tab completion, help())
 *
 * The options are lua5.4's (-e, -l, -i, -v, -E, -W, --, -), handled in its
 * order (lua.c): version, the libraries and `vs`, `arg`, LUA_INIT, then -e, -l
 * and -W from left to right, the script, the prompt. vehsim adds --help,
 * --version and --lua-path, and reads piped input at the prompt line by line
 * (lua5.4 would run it as one chunk; `vehsim -` does that).
 *
 * `require "vehsim"` and `require "lfs"` work without any environment variable:
 * the Lua modules are looked up beside the executable's install prefix and in
 * the source tree it was built from. Errors print one line, "file:line: what",
 * and exit with status 1; VEHSIM_TRACEBACK=1 adds the Lua traceback. */
#ifndef _XOPEN_SOURCE
#define _XOPEN_SOURCE 700 /* realpath */
#endif
#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <readline/history.h>
#include <readline/readline.h>

#include <lauxlib.h>
#include <lua.h>
#include <lualib.h>

#include "mpi_link.h"
#include "vehsim_config.h"
#include "vs_lua.h"

int luaopen_lfs(lua_State *L); /* LuaFileSystem (Debian lua-filesystem) */
int luaopen_vehsim_mpi_link(lua_State *L); /* src/mpi/l_mpi.c */

/* lua.c's names, which no header exports */
#define INIT_VAR "LUA_INIT"
#define INIT_VAR_VERSIONED "LUA_INIT" LUA_VERSUFFIX
#define LIBRARY_IGNORE_MARK "-" /* LUA_IGMARK: -l mod-v2 sets the global mod */

static const char *progname = "vehsim";

static void print_usage(FILE *out)
{
    fprintf(out,
            "usage: %s [options] [script.lua [args...]]\n"
            "Simulate and optimise road-vehicle suspensions; vehicles, roads and\n"
            "studies are Lua scripts with the engine preloaded (require \"vehsim\").\n"
            "The options are those of lua5.4, run from left to right:\n"
            "\n"
            "  script.lua [args]  run a script; its arguments are in the global 'arg'\n"
            "  -                  run the script read from standard input\n"
            "  -e CODE            run CODE (may be given several times)\n"
            "  -l MOD             require MOD into the global MOD (-l g=MOD: into g)\n"
            "  -i                 open the interactive prompt (after -e and the script)\n"
            "  -v, --version      print the version\n"
            "  -E                 ignore LUA_INIT, LUA_PATH and LUA_CPATH\n"
            "  -W                 turn Lua warnings on\n"
            "  -h, --help         print this help\n"
            "  --lua-path         print LUA_PATH and LUA_CPATH for a stock lua5.4 to\n"
            "                     require \"vehsim\" from this installation\n"
            "  --                 stop handling options; the next argument is the script\n"
            "\n"
            "The global 'vs' is require \"vehsim\"; 'lfs' (LuaFileSystem) can be required;\n"
            "help(name) prints a function's entry of the reference (help(vs.simulate)).\n"
            "With no script, no -e and no -v, the prompt opens. At the prompt an\n"
            "expression prints its value, a statement runs, an incomplete statement\n"
            "continues on the next line; errors are reported and the session goes on.\n"
            "Tab completes globals, fields and methods (vs.sim<Tab>, run:<Tab>). Piped\n"
            "input is read line by line as typed. History is kept in ~/.vehsim_history.\n"
            "Exit with Ctrl-D or os.exit().\n"
            "Errors print one line, file:line: message, and the exit status is 1\n"
            "(2 for a bad option).\n"
            "\n"
            "Environment:\n"
            "  LUA_INIT_5_4, LUA_INIT  Lua code, or @FILE, run before the options (not with -E)\n"
            "  VEHSIM_TRACEBACK=1  add the Lua traceback to error messages\n"
            "  VEHSIM_WORKERS=N    threads for simulations in parallel (default: one per CPU)\n"
            "  VEHSIM_GNUPLOT=PATH the gnuplot program used for plots (default: gnuplot)\n"
            "  VEHSIM_DATA_DIR=DIR where vehicles/, routes/ and data/roads/ are (vs.data_dir)\n"
            "  VEHSIM_MPI_QUIET=0  under mpirun, keep the output of ranks other than 0\n"
            "\n"
            "Under mpirun (built with MPI) every rank runs the script and studies share\n"
            "their points among the ranks; rank 0 alone writes and prints (docs/cluster.md).\n"
            "\n"
            "See man vehsim.\n",
            progname);
}

/* ---- interruption (Ctrl-C) ------------------------------------------------- */

static lua_State *running_state = NULL; /* non-NULL while a chunk runs */
static volatile sig_atomic_t at_prompt = 0;
static volatile sig_atomic_t got_sigint = 0; /* a failed run then exits 128 + SIGINT, as shells expect */

static void interrupt_hook(lua_State *L, lua_Debug *ar)
{
    (void)ar;
    lua_sethook(L, NULL, 0, 0);
    vs_lua_error_as(L, "interrupted", NULL, "interrupted"); /* an error value at the user's line */
}

static void on_sigint(int sig)
{
    (void)sig;
    if (running_state) {
        got_sigint = 1;
        /* lua_sethook is the one Lua call that is safe from a signal handler */
        lua_sethook(running_state, interrupt_hook,
                    LUA_MASKCALL | LUA_MASKRET | LUA_MASKLINE | LUA_MASKCOUNT, 1);
    } else if (at_prompt) {
        /* abandon the line being typed, as a shell does */
        write(STDOUT_FILENO, "\n", 1);
        rl_on_new_line();
        rl_replace_line("", 0);
        rl_redisplay();
    } else {
        signal(SIGINT, SIG_DFL);
        raise(SIGINT);
    }
}

/* SIGTERM: stop the running chunk the same way (studies catch "interrupted",
 * write their checkpoint and exit); with nothing running, terminate. */
static void on_sigterm(int sig)
{
    if (running_state) {
        lua_sethook(running_state, interrupt_hook,
                    LUA_MASKCALL | LUA_MASKRET | LUA_MASKLINE | LUA_MASKCOUNT, 1);
    } else {
        signal(sig, SIG_DFL);
        raise(sig);
    }
}

/* ---- running chunks -------------------------------------------------------- */

static int message_handler(lua_State *L)
{
    const char *msg = lua_tostring(L, 1);
    if (!msg) { /* vehsim's error values print as their one line (tostring) */
        if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING)
            msg = lua_tostring(L, -1);
        else
            msg = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
    }
    const char *tb = getenv("VEHSIM_TRACEBACK");
    if (tb && *tb && strcmp(tb, "0") != 0)
        luaL_traceback(L, L, msg, 1);
    else
        lua_pushstring(L, msg);
    return 1;
}

/* Call the function below nargs arguments on the stack with a message
 * handler; on error leave the message on the stack. */
static int protected_call(lua_State *L, int nargs, int nresults)
{
    int base = lua_gettop(L) - nargs;
    lua_pushcfunction(L, message_handler);
    lua_insert(L, base);
    running_state = L;
    int status = lua_pcall(L, nargs, nresults, base);
    running_state = NULL;
    lua_remove(L, base);
    return status;
}

/* The last error printed: under MPI a worker rank's stderr is silenced and
 * this text goes to rank 0 instead (vs_mpi_finish). */
static char last_error[2048];

static int report(lua_State *L, int status)
{
    if (status != LUA_OK) {
        const char *msg = lua_tostring(L, -1); /* the message handler's string */
        snprintf(last_error, sizeof last_error, "%s", msg ? msg : "(error without a message)");
        fprintf(stderr, "%s\n", msg ? msg : "(error without a message)");
        fflush(stderr);
        lua_pop(L, 1);
    }
    return status;
}

static int run_chunk(lua_State *L, const char *code, const char *name)
{
    int status = luaL_loadbuffer(L, code, strlen(code), name);
    if (status == LUA_OK)
        status = protected_call(L, 0, 0);
    return report(L, status);
}

/* The global `arg`, as lua.c makes it: arg[0] the script, arg[1..] what
 * follows it, negative indices the program and its options. Without a script
 * arg[0] is the program and the options are arg[1..] (script == 0). */
static void create_arg_table(lua_State *L, char **argv, int argc, int script)
{
    lua_createtable(L, argc - (script + 1), script + 1);
    for (int i = 0; i < argc; i++) {
        lua_pushstring(L, argv[i]);
        lua_rawseti(L, -2, i - script);
    }
    lua_setglobal(L, "arg");
}

/* Run the script argv[script] with arg[1..#arg] as `...`. "-" is standard
 * input, unless it comes after "--" (then it is a file named "-"). */
static int run_script(lua_State *L, char **argv, int script)
{
    const char *fname = argv[script];
    if (strcmp(fname, "-") == 0 && strcmp(argv[script - 1], "--") != 0)
        fname = NULL; /* standard input */
    int status = luaL_loadfile(L, fname);
    if (status == LUA_OK) {
        if (lua_getglobal(L, "arg") != LUA_TTABLE) {
            lua_pop(L, 1);
            lua_pushliteral(L, "'arg' is not a table");
            return report(L, LUA_ERRRUN);
        }
        int nargs = (int)luaL_len(L, -1);
        luaL_checkstack(L, nargs + 3, "too many arguments to script");
        for (int i = 1; i <= nargs; i++)
            lua_rawgeti(L, -i, i);
        lua_remove(L, -nargs - 1); /* the arg table */
        status = protected_call(L, nargs, 0);
    }
    return report(L, status);
}

/* -l MOD: MOD = require "MOD"; -l G=MOD: G = require "MOD". As lua.c, a
 * module name with a '-' (LUA_IGMARK) sets the global named before it. */
static int run_library(lua_State *L, const char *spec)
{
    char global[256];
    const char *eq = strchr(spec, '=');
    const char *modname = eq ? eq + 1 : spec;
    size_t glen = eq ? (size_t)(eq - spec) : strcspn(spec, LIBRARY_IGNORE_MARK);
    if (glen >= sizeof global) {
        lua_pushfstring(L, "-l %s: the global name is too long", spec);
        return report(L, LUA_ERRRUN);
    }
    memcpy(global, spec, glen);
    global[glen] = '\0';
    lua_getglobal(L, "require");
    lua_pushstring(L, modname);
    int status = protected_call(L, 1, 1);
    if (status == LUA_OK)
        lua_setglobal(L, global);
    return report(L, status);
}

/* LUA_INIT_5_4, else LUA_INIT: a chunk, or "@FILE" to run a file. */
static int run_lua_init(lua_State *L)
{
    const char *name = "=" INIT_VAR_VERSIONED;
    const char *init = getenv(name + 1);
    if (!init) {
        name = "=" INIT_VAR;
        init = getenv(name + 1);
    }
    if (!init)
        return LUA_OK;
    if (init[0] == '@') {
        int status = luaL_loadfile(L, init + 1);
        if (status == LUA_OK)
            status = protected_call(L, 0, 0);
        return report(L, status);
    }
    return run_chunk(L, init, name);
}

/* ---- the prompt ------------------------------------------------------------ */

static int interactive_input; /* stdin is a terminal: use readline */

static char *read_line(const char *prompt)
{
    if (interactive_input) {
        at_prompt = 1;
        char *line = readline(prompt);
        at_prompt = 0;
        return line;
    }
    /* piped input (tests, editors): plain lines, prompts still shown */
    fputs(prompt, stdout);
    fflush(stdout);
    size_t cap = 256, len = 0;
    char *buf = malloc(cap);
    int c;
    while (buf && (c = getchar()) != EOF && c != '\n') {
        if (len + 1 == cap) {
            char *nb = realloc(buf, cap *= 2);
            if (!nb) {
                free(buf);
                return NULL;
            }
            buf = nb;
        }
        buf[len++] = (char)c;
    }
    if (!buf || (len == 0 && c == EOF)) {
        free(buf);
        return NULL;
    }
    buf[len] = '\0';
    return buf;
}

/* An incomplete chunk: the parser stopped at the end of the input. */
static int is_incomplete(lua_State *L, int status)
{
    if (status != LUA_ERRSYNTAX)
        return 0;
    size_t len;
    const char *msg = lua_tolstring(L, -1, &len);
    static const char eof_mark[] = "<eof>";
    size_t mark = sizeof eof_mark - 1;
    return len >= mark && strcmp(msg + len - mark, eof_mark) == 0;
}

/* Compile what was typed: first as an expression to print ("return LINE"),
 * then as statements, reading continuation lines while the chunk is
 * incomplete. Leaves the function (or an error message) on the stack, and the
 * whole text in *text for the history. Returns -1 at end of input. */
static int load_entry(lua_State *L, char **text)
{
    char *line = read_line("vehsim> ");
    if (!line)
        return -1;
    const char *first = line[0] == '=' ? line + 1 : line; /* "=x" as in Lua 5.1 */
    /* not "return LINE": that makes a call on the line a tail call, which
     * drops the prompt's frame, and an error raised inside vehsim could then
     * not name "stdin:1". The values pass through a vararg function instead;
     * the newline keeps a trailing comment from swallowing the ")". */
    static const char head[] = "return (function(...) return ... end)(", tail[] = "\n)";
    char *expr = malloc(strlen(first) + sizeof head + sizeof tail);
    if (!expr) {
        free(line);
        return -1;
    }
    sprintf(expr, "%s%s%s", head, first, tail);
    int status = luaL_loadbuffer(L, expr, strlen(expr), "=stdin");
    free(expr);
    if (status == LUA_OK) {
        *text = line;
        return LUA_OK;
    }
    lua_pop(L, 1);
    size_t len = strlen(line);
    for (;;) {
        status = luaL_loadbuffer(L, line, len, "=stdin");
        if (!is_incomplete(L, status))
            break;
        lua_pop(L, 1);
        char *more = read_line("   ...> ");
        if (!more)
            break; /* end of input inside a statement: report the syntax error */
        size_t mlen = strlen(more);
        char *joined = realloc(line, len + mlen + 2);
        if (!joined) {
            free(more);
            break;
        }
        line = joined;
        line[len] = '\n';
        memcpy(line + len + 1, more, mlen + 1);
        len += mlen + 1;
        free(more);
    }
    *text = line;
    return status;
}

/* Print the values a prompt entry returned, through vehsim's pretty printer
 * (vs.show, which knows reports and tables) when there is one. */
static void print_results(lua_State *L, int n)
{
    if (n == 0)
        return;
    lua_getglobal(L, "__vehsim_show");
    if (lua_isfunction(L, -1)) {
        lua_insert(L, -(n + 1));
        if (protected_call(L, n, 0) != LUA_OK)
            report(L, LUA_ERRRUN);
        return;
    }
    lua_pop(L, 1);
    for (int i = n; i >= 1; i--) {
        const char *s = luaL_tolstring(L, -i, NULL);
        fputs(s, stdout);
        fputs(i > 1 ? "\t" : "\n", stdout);
        lua_pop(L, 1);
    }
    lua_pop(L, n);
}

/* ---- Tab completion ------------------------------------------------------
 * readline asks for the completions of the word before the cursor; the Lua
 * function vehsim.prompt.complete (global __vehsim_complete) lists them, and
 * only reads tables, so Tab runs none of the user's code. */

static lua_State *completion_state;
static int completion_ref = LUA_NOREF; /* the list being handed out */
static lua_Integer completion_next;

static char *completion_generator(const char *text, int state)
{
    lua_State *L = completion_state;
    if (state == 0) {
        luaL_unref(L, LUA_REGISTRYINDEX, completion_ref);
        completion_ref = LUA_NOREF;
        completion_next = 1;
        lua_getglobal(L, "__vehsim_complete");
        lua_pushstring(L, text);
        if (lua_pcall(L, 1, 1, 0) != LUA_OK || !lua_istable(L, -1)) {
            lua_pop(L, 1); /* no completions rather than a message inside the line */
            return NULL;
        }
        completion_ref = luaL_ref(L, LUA_REGISTRYINDEX);
    }
    if (completion_ref == LUA_NOREF)
        return NULL;
    lua_rawgeti(L, LUA_REGISTRYINDEX, completion_ref);
    lua_rawgeti(L, -1, completion_next++);
    const char *s = lua_tostring(L, -1);
    char *match = s ? strdup(s) : NULL; /* readline frees it */
    lua_pop(L, 2);
    if (!match) {
        luaL_unref(L, LUA_REGISTRYINDEX, completion_ref);
        completion_ref = LUA_NOREF;
    }
    return match;
}

static char **attempt_completion(const char *text, int start, int end)
{
    (void)start;
    (void)end;
    rl_attempted_completion_over = 1; /* names, never file names */
    rl_completion_append_character = '\0';
    return rl_completion_matches(text, completion_generator);
}

static void setup_completion(lua_State *L)
{
    completion_state = L;
    rl_readline_name = "vehsim"; /* $if vehsim in ~/.inputrc */
    /* '.' and ':' belong to the word: vs.route.na<Tab>, run:ch<Tab> */
    rl_basic_word_break_characters = " \t\n\"'`@$><=;|&{}()[],+-*/%^~#";
    rl_attempted_completion_function = attempt_completion;
}

static char history_path[PATH_MAX];

/* The prompt; on a terminal with readline, a version line (unless -v or -i
 * printed it), history and completion. */
static void run_prompt(lua_State *L, int version_printed)
{
    interactive_input = isatty(STDIN_FILENO);
    if (interactive_input) {
        if (!version_printed)
            printf("vehsim %s (%s)\n", VEHSIM_VERSION, LUA_RELEASE);
        printf("vs = require \"vehsim\" is loaded; help(vs.simulate) explains a function, "
               "Tab completes, Ctrl-D leaves.\n");
        setup_completion(L);
        const char *home = getenv("HOME");
        if (home && snprintf(history_path, sizeof history_path, "%s/.vehsim_history", home) <
                        (int)sizeof history_path) {
            using_history();
            if (read_history(history_path) != 0)
                write_history(history_path); /* create it, so appends work */
        } else {
            history_path[0] = '\0';
        }
    }
    for (;;) {
        char *text = NULL;
        int base = lua_gettop(L);
        int status = load_entry(L, &text);
        if (status == -1)
            break;
        if (interactive_input && text && *text) {
            add_history(text);
            if (history_path[0])
                append_history(1, history_path);
        }
        free(text);
        if (status == LUA_OK)
            status = protected_call(L, 0, LUA_MULTRET);
        if (status == LUA_OK)
            print_results(L, lua_gettop(L) - base);
        else
            report(L, status);
        lua_settop(L, base);
    }
    if (interactive_input) {
        if (history_path[0])
            history_truncate_file(history_path, 1000);
        putchar('\n');
    }
}


/* ---- setting up the Lua state -------------------------------------------- */

static int file_exists(const char *path)
{
    return access(path, R_OK) == 0;
}

/* The folder holding this program, in buf (no trailing slash). */
static int exe_dir(char *buf, size_t size)
{
    ssize_t n = readlink("/proc/self/exe", buf, size - 1);
    if (n <= 0)
        return 0;
    buf[n] = '\0';
    char *slash = strrchr(buf, '/');
    if (!slash)
        return 0;
    *slash = '\0';
    return 1;
}

/* Is this the program in the build tree (not an installed copy)? */
static int in_build_tree(const char *dir)
{
#ifdef VEHSIM_BUILD_EXE_DIR
    char real[PATH_MAX], built[PATH_MAX];
    return realpath(dir, real) && realpath(VEHSIM_BUILD_EXE_DIR, built) &&
           strcmp(real, built) == 0;
#else
    (void)dir;
    return 1;
#endif
}

/* buf = "DIR/SUB" when DIR/SUB/FILE exists (SUB absolute: SUB alone). */
static int probe_dir(char *buf, size_t size, const char *dir, const char *sub, const char *file)
{
    char probe[2 * PATH_MAX + 64];
    int n = sub[0] == '/'            ? snprintf(buf, size, "%s", sub)
            : strcmp(sub, ".") == 0 ? snprintf(buf, size, "%s", dir)
                                    : snprintf(buf, size, "%s/%s", dir, sub);
    if (n <= 0 || (size_t)n >= size)
        return 0;
    n = snprintf(probe, sizeof probe, "%s/%s", buf, file);
    return n > 0 && (size_t)n < sizeof probe && file_exists(probe);
}

/* Directory holding vehsim/init.lua: <exe>/../share/vehsim/lua (an install
 * tree, wherever it was moved); then, for the program of the build tree, the
 * source tree it was built from; then the configured install prefix (also where
 * a luarocks tree's copy of the program, in the tree's bin/, finds its rock). */
static const char *find_lua_dir(char *buf, size_t size)
{
    char dir[PATH_MAX], up[PATH_MAX + 4];
    int have_dir = exe_dir(dir, sizeof dir);
    snprintf(up, sizeof up, "%s/..", have_dir ? dir : ".");
    if (have_dir && probe_dir(buf, size, up, VEHSIM_LUA_INSTALL_DIR, "vehsim/init.lua"))
        return buf;
    int build = have_dir && in_build_tree(dir);
    if (build && probe_dir(buf, size, VEHSIM_SOURCE_LUA_DIR, ".", "vehsim/init.lua"))
        return buf;
    if (probe_dir(buf, size, VEHSIM_INSTALL_PREFIX, VEHSIM_LUA_INSTALL_DIR, "vehsim/init.lua"))
        return buf;
    if (!build && probe_dir(buf, size, VEHSIM_SOURCE_LUA_DIR, ".", "vehsim/init.lua"))
        return buf;
    return NULL;
}

/* The folders a stock lua5.4 needs for `require "vehsim"` (--lua-path): the
 * install this program is part of (<exe>/.., the configured layout or the
 * stock one, share/lua/5.4 and lib/lua/5.4, as in a luarocks tree), or the
 * build tree this program is in. */
static int find_stock_lua_dirs(char *lmod, char *cmod, size_t size)
{
#if defined(VEHSIM_LMOD) && defined(VEHSIM_CMOD) && defined(VEHSIM_BUILD_CMOD_DIR)
    char dir[PATH_MAX], up[PATH_MAX + 4], prefix[PATH_MAX];
    if (!exe_dir(dir, sizeof dir))
        return 0;
    snprintf(up, sizeof up, "%s/..", dir);
    if (!realpath(up, prefix))
        return 0;
    static const char *const layouts[][2] = {
        {VEHSIM_LMOD, VEHSIM_CMOD},
        {"share/lua/" LUA_VERSION_MAJOR "." LUA_VERSION_MINOR,
         "lib/lua/" LUA_VERSION_MAJOR "." LUA_VERSION_MINOR},
    };
    for (size_t i = 0; i < sizeof layouts / sizeof *layouts; i++) {
        if (probe_dir(lmod, size, prefix, layouts[i][0], "vehsim/init.lua") &&
            probe_dir(cmod, size, prefix, layouts[i][1], "vehsim.so"))
            return 1;
    }
    return in_build_tree(dir) && probe_dir(lmod, size, VEHSIM_SOURCE_LUA_DIR, ".", "vehsim/init.lua") &&
           probe_dir(cmod, size, VEHSIM_BUILD_CMOD_DIR, ".", "vehsim.so");
#else
    (void)lmod;
    (void)cmod;
    (void)size;
    return 0; /* built without cmake/library.cmake: no vehsim.so */
#endif
}

static int setup_state(lua_State *L)
{
    luaL_openlibs(L);
    luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_PRELOAD_TABLE);
    lua_pushcfunction(L, luaopen_lfs);
    lua_setfield(L, -2, "lfs");
    lua_pushcfunction(L, luaopen_vehsim_core);
    lua_setfield(L, -2, "vehsim.core");
    lua_pushcfunction(L, luaopen_vehsim_mpi_link); /* vs.mpi (lua/vehsim/distribute.lua) */
    lua_setfield(L, -2, "vehsim.mpi_link");
    lua_pop(L, 1);

    char dir[PATH_MAX];
    if (!find_lua_dir(dir, sizeof dir)) {
        fprintf(stderr, "%s: cannot find the vehsim Lua modules (vehsim/init.lua) "
                        "beside the executable, in %s or in %s/%s\n",
                progname, VEHSIM_SOURCE_LUA_DIR, VEHSIM_INSTALL_PREFIX, VEHSIM_LUA_INSTALL_DIR);
        return 0;
    }
    lua_getglobal(L, "package");
    lua_getfield(L, -1, "path");
    lua_pushfstring(L, "%s/?.lua;%s/?/init.lua;%s", dir, dir, lua_tostring(L, -1));
    lua_setfield(L, -3, "path");
    lua_pop(L, 2);

    /* vs is loaded in scripts and at the prompt, as the design promises */
    static const char boot[] = "vs = require 'vehsim'; __vehsim_show = vs.show\n"
                               "local prompt = require 'vehsim.prompt'\n"
                               "help, __vehsim_complete = prompt.help, prompt.complete";
    return run_chunk(L, boot, "=(vehsim startup)") == LUA_OK;
}

/* ---- the command line ---------------------------------------------------- */

struct options {
    int prompt;   /* -i */
    int version;  /* -v, --version, and -i */
    int code;     /* some -e */
    int no_env;   /* -E */
    int script;   /* argv index of the script; 0: none */
    int bad;      /* argv index of a bad option; 0: none */
    int help;     /* -h, --help */
    int lua_path; /* --lua-path */
};

/* Scan the options as lua.c's collectargs does: they end at the first
 * argument that is not one ("-" included, the script read from stdin) or
 * after "--". -e and -l take the next argument or the rest of their own
 * ("-eprint(1)"), which must not look like another option. */
static struct options collect_options(int argc, char **argv)
{
    struct options o = {0};
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (a[0] != '-' || a[1] == '\0') {
            o.script = i;
            return o;
        }
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            o.help = 1;
            return o;
        }
        if (strcmp(a, "--lua-path") == 0) {
            o.lua_path = 1;
            return o;
        }
        if (strcmp(a, "--version") == 0) {
            o.version = 1;
            continue;
        }
        int has_extra = a[2] != '\0';
        switch (a[1]) {
        case '-':
            if (has_extra)
                break; /* "--something" */
            o.script = i + 1 < argc ? i + 1 : 0;
            return o;
        case 'E':
            if (has_extra)
                break;
            o.no_env = 1;
            continue;
        case 'W':
            if (has_extra)
                break;
            continue;
        case 'i':
        case 'v':
            if (has_extra)
                break;
            o.prompt |= a[1] == 'i';
            o.version = 1; /* -i implies -v, as in lua5.4 */
            continue;
        case 'e':
        case 'l':
            o.code |= a[1] == 'e';
            if (!has_extra) {
                if (i + 1 >= argc || argv[i + 1][0] == '-') {
                    o.bad = i; /* no argument, or another option */
                    return o;
                }
                i++;
            }
            continue;
        default:
            break;
        }
        o.bad = i;
        return o;
    }
    return o;
}

static void print_bad_option(const char *option)
{
    if (option[1] == 'e' || option[1] == 'l')
        fprintf(stderr, "%s: '%s' needs argument\n", progname, option);
    else
        fprintf(stderr, "%s: unrecognized option '%s'\n", progname, option);
    fprintf(stderr, "usage: %s [options] [script.lua [args...]]; %s --help lists the options\n",
            progname, progname);
}

/* --lua-path: what a stock lua5.4 needs to find this vehsim: the Lua layer and
 * vehsim.so of the install this program belongs to, or of the build tree. */
static int print_lua_path(void)
{
    char lmod[PATH_MAX], cmod[PATH_MAX];
    if (!find_stock_lua_dirs(lmod, cmod, sizeof lmod)) {
        fprintf(stderr, "%s: no vehsim/init.lua and vehsim.so for lua5.4 beside this program\n",
                progname);
        return 1;
    }
    printf("export LUA_PATH='%s/?.lua;%s/?/init.lua;;'\n", lmod, lmod);
    printf("export LUA_CPATH='%s/?.so;;'\n", cmod);
    return 0;
}

/* -e, -l and -W from left to right (lua.c's runargs). */
static int run_options(lua_State *L, char **argv, int last)
{
    for (int i = 1; i < last; i++) {
        char option = argv[i][1];
        if (option == 'e' || option == 'l') {
            const char *value = argv[i][2] ? argv[i] + 2 : argv[++i];
            int status = option == 'e' ? run_chunk(L, value, "=(command line)")
                                       : run_library(L, value);
            if (status != LUA_OK)
                return 0;
        } else if (option == 'W') {
            lua_warning(L, "@on", 0);
        }
    }
    return 1;
}

int main(int argc, char **argv)
{
    struct options o = collect_options(argc, argv);
    if (o.bad) {
        print_bad_option(argv[o.bad]);
        return 2;
    }
    if (o.help) {
        print_usage(stdout);
        return 0;
    }
    if (o.lua_path)
        return print_lua_path();
    /* Under mpirun/srun every rank runs the script (SPMD); MPI starts here
     * with MPI_THREAD_FUNNELED (only this thread communicates; the worker
     * pool's threads only simulate) and ends in vs_mpi_finish below. A plain
     * run never touches MPI (src/mpi/mpi_link.h). */
    char mpi_why[256];
    if (vs_mpi_start(&argc, &argv, mpi_why, sizeof mpi_why) != 0) {
        fprintf(stderr, "%s: MPI: %s\n", progname, mpi_why);
        return 1;
    }
    if (o.version && vs_mpi_rank() == 0)
        printf("vehsim %s (%s)\n", VEHSIM_VERSION, LUA_RELEASE);

    lua_State *L = luaL_newstate();
    if (!L) {
        fprintf(stderr, "%s: cannot create the Lua state (out of memory)\n", progname);
        return vs_mpi_finish("cannot create the Lua state (out of memory)", 1);
    }
    signal(SIGINT, on_sigint);
    signal(SIGTERM, on_sigterm);
    if (o.no_env) { /* the package library then ignores LUA_PATH and LUA_CPATH */
        lua_pushboolean(L, 1);
        lua_setfield(L, LUA_REGISTRYINDEX, "LUA_NOENV");
    }
    create_arg_table(L, argv, argc, o.script);
    int ok = setup_state(L);
    if (ok && !o.no_env)
        ok = run_lua_init(L) == LUA_OK;
    if (ok)
        ok = run_options(L, argv, o.script ? o.script : argc);
    if (ok && o.script)
        ok = run_script(L, argv, o.script) == LUA_OK;
    if (ok && (o.prompt || (!o.script && !o.code && !o.version)))
        run_prompt(L, o.version);
    lua_close(L);
    int status = ok ? 0 : got_sigint || vs_lua_saw_sigint() ? 128 + SIGINT : 1;
    return vs_mpi_finish(ok ? NULL : last_error, status);
}
