/* main.c — the vehsim executable: Lua 5.4 with the engine preloaded.
 *
 *   vehsim FILE.lua [ARGS]   run a study script (global `arg` as in `lua`)
 *   vehsim -e CODE           run a chunk (may be repeated, runs before FILE)
 *   vehsim [-i]              the interactive prompt (line editing, history)
 *
 * `require "vehsim"` and `require "lfs"` work without any environment variable:
 * the Lua modules are looked up beside the executable's install prefix and in
 * the source tree it was built from. Errors print one line, "file:line: what",
 * and exit with status 1; VEHSIM_TRACEBACK=1 adds the Lua traceback. */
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

#include "vehsim_config.h"
#include "vs_lua.h"

int luaopen_lfs(lua_State *L); /* LuaFileSystem (Debian lua-filesystem) */

static const char *progname = "vehsim";

static void print_usage(FILE *out)
{
    fprintf(out,
            "usage: %s [options] [script.lua [args...]]\n"
            "Simulate and optimise road-vehicle suspensions; vehicles, roads and\n"
            "studies are Lua scripts with the engine preloaded (require \"vehsim\").\n"
            "\n"
            "  script.lua [args]  run a script; its arguments are in the global 'arg'\n"
            "  -                  run the script read from standard input\n"
            "  -e CODE            run CODE (may be given several times)\n"
            "  -i                 open the interactive prompt (after -e and the script)\n"
            "  -v, --version      print the version\n"
            "  -h, --help         print this help\n"
            "  --                 stop handling options; the next argument is the script\n"
            "\n"
            "The global 'vs' is require \"vehsim\"; 'lfs' (LuaFileSystem) can be required.\n"
            "With no script and no -e, the prompt opens. At the prompt an expression\n"
            "prints its value, a statement runs, an incomplete statement continues on\n"
            "the next line; errors are reported and the session goes on. History is\n"
            "kept in ~/.vehsim_history. Exit with Ctrl-D or os.exit().\n"
            "Errors print one line, file:line: message, and the exit status is 1\n"
            "(2 for a bad option).\n"
            "\n"
            "Environment:\n"
            "  VEHSIM_TRACEBACK=1  add the Lua traceback to error messages\n"
            "  VEHSIM_WORKERS=N    threads for simulations in parallel (default: one per CPU)\n"
            "  VEHSIM_GNUPLOT=PATH the gnuplot program used for plots (default: gnuplot)\n"
            "  VEHSIM_DATA_DIR=DIR where vehicles/, routes/ and data/roads/ are (vs.data_dir)\n"
            "\n"
            "See man vehsim.\n",
            progname);
}

/* ---- interruption (Ctrl-C) ------------------------------------------------- */

static lua_State *running_state = NULL; /* non-NULL while a chunk runs */
static volatile sig_atomic_t at_prompt = 0;

static void interrupt_hook(lua_State *L, lua_Debug *ar)
{
    (void)ar;
    lua_sethook(L, NULL, 0, 0);
    vs_lua_error(L, "interrupted"); /* at the user's line, as vehsim's own errors */
}

static void on_sigint(int sig)
{
    (void)sig;
    if (running_state) {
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
    if (!msg) {
        if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING)
            return 1;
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

static int report(lua_State *L, int status)
{
    if (status != LUA_OK) {
        const char *msg = lua_tostring(L, -1);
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

/* Run a script file with the arguments after it, as lua.c does: the global
 * `arg` holds them (arg[0] the script), and the chunk receives them as `...`. */
static int run_script(lua_State *L, char **argv, int argc, int script_index)
{
    lua_createtable(L, argc - script_index - 1, script_index + 1);
    for (int i = 0; i < argc; i++) {
        lua_pushstring(L, argv[i]);
        lua_rawseti(L, -2, i - script_index);
    }
    lua_setglobal(L, "arg");

    const char *fname = argv[script_index];
    if (strcmp(fname, "-") == 0)
        fname = NULL; /* standard input */
    int status = luaL_loadfile(L, fname);
    if (status == LUA_OK) {
        int nargs = argc - script_index - 1;
        luaL_checkstack(L, nargs, "too many script arguments");
        for (int i = script_index + 1; i < argc; i++)
            lua_pushstring(L, argv[i]);
        status = protected_call(L, nargs, 0);
    }
    return report(L, status);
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

static char history_path[PATH_MAX];

static void run_prompt(lua_State *L)
{
    interactive_input = isatty(STDIN_FILENO);
    if (interactive_input) {
        printf("vehsim %s — Lua %s.%s. vs = require \"vehsim\" is loaded; "
               "Ctrl-D leaves.\n",
               VEHSIM_VERSION, LUA_VERSION_MAJOR, LUA_VERSION_MINOR);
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

/* Directory holding vehsim/init.lua: <exe>/../share/vehsim/lua (an install
 * tree, wherever it was moved), then the source tree this binary was built
 * from, then the configured install prefix. */
static const char *find_lua_dir(char *buf, size_t size)
{
    char exe[PATH_MAX], probe[PATH_MAX + 64];
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n > 0) {
        exe[n] = '\0';
        char *slash = strrchr(exe, '/');
        if (slash) {
            *slash = '\0';
            int n1 = snprintf(buf, size, "%s/../%s", exe, VEHSIM_LUA_INSTALL_DIR);
            int n2 = snprintf(probe, sizeof probe, "%s/vehsim/init.lua", buf);
            if (n1 > 0 && (size_t)n1 < size && n2 > 0 && (size_t)n2 < sizeof probe &&
                file_exists(probe))
                return buf;
        }
    }
    const char *candidates[] = {VEHSIM_SOURCE_LUA_DIR,
                                VEHSIM_INSTALL_PREFIX "/" VEHSIM_LUA_INSTALL_DIR};
    for (size_t i = 0; i < sizeof candidates / sizeof *candidates; i++) {
        snprintf(probe, sizeof probe, "%s/vehsim/init.lua", candidates[i]);
        if (file_exists(probe)) {
            snprintf(buf, size, "%s", candidates[i]);
            return buf;
        }
    }
    return NULL;
}

static int setup_state(lua_State *L)
{
    luaL_openlibs(L);
    luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_PRELOAD_TABLE);
    lua_pushcfunction(L, luaopen_lfs);
    lua_setfield(L, -2, "lfs");
    lua_pushcfunction(L, luaopen_vehsim_core);
    lua_setfield(L, -2, "vehsim.core");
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
    static const char boot[] = "vs = require 'vehsim'; __vehsim_show = vs.show";
    return run_chunk(L, boot, "=(vehsim startup)") == LUA_OK;
}

int main(int argc, char **argv)
{
    int want_prompt = 0, ran_code = 0, script = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
            print_usage(stdout);
            return 0;
        } else if (strcmp(a, "-v") == 0 || strcmp(a, "--version") == 0) {
            printf("vehsim %s (%s)\n", VEHSIM_VERSION, LUA_RELEASE);
            return 0;
        } else if (strcmp(a, "-i") == 0) {
            want_prompt = 1;
        } else if (strcmp(a, "-e") == 0) {
            if (++i >= argc) {
                fprintf(stderr, "%s: -e needs an argument\n", progname);
                return 2;
            }
        } else if (strcmp(a, "--") == 0) {
            if (i + 1 < argc)
                script = i + 1;
            break;
        } else if (a[0] == '-' && a[1] != '\0') {
            fprintf(stderr, "%s: unknown option '%s' (see %s --help)\n", progname, a, progname);
            return 2;
        } else {
            script = i;
            break;
        }
    }

    lua_State *L = luaL_newstate();
    if (!L) {
        fprintf(stderr, "%s: cannot create the Lua state (out of memory)\n", progname);
        return 1;
    }
    signal(SIGINT, on_sigint);
    signal(SIGTERM, on_sigterm);
    int ok = setup_state(L);
    int last = script ? script : argc;
    for (int i = 1; ok && i < last; i++) {
        if (strcmp(argv[i], "-e") == 0) {
            ok = run_chunk(L, argv[++i], "=(command line)") == LUA_OK;
            ran_code = 1;
        }
    }
    if (ok && script)
        ok = run_script(L, argv, argc, script) == LUA_OK;
    if (ok && (want_prompt || (!script && !ran_code)))
        run_prompt(L);
    lua_close(L);
    return ok ? 0 : 1;
}
