/* vs_signals.c — Ctrl-C and SIGTERM while the bindings are inside the core.
 *
 * A Lua hook (the vehsim executable's, lua5.4's) cannot run while a C call
 * runs: a simulation of t_end = 1e6 s or a sandboxed file stuck in one
 * library call would make the user wait for its end. For the time of such a
 * call the bindings put in a handler that sets the core's stop request
 * (interrupt.h), which the RK4 loop and the sandbox's hook poll; the
 * previous handlers come back afterwards and the binding raises
 * "interrupted" itself (the request is consumed: nothing fires twice). */
#include <signal.h>
#include <string.h>

#include "interrupt.h"
#include "vs_lua.h"

static struct sigaction saved_int, saved_term;
static int depth = 0; /* nested watches (a sandbox inside a simulation callback...) */

static volatile sig_atomic_t saw_sigint = 0; /* for the executable's exit status (130) */

static void on_signal(int sig)
{
    if (sig == SIGINT)
        saw_sigint = 1;
    vs_interrupt_request();
}

int vs_lua_saw_sigint(void)
{
    return saw_sigint;
}

void vs_lua_watch_signals(void)
{
    if (depth++ > 0)
        return;
    vs_interrupt_clear(); /* a request is about this call, not an older one */
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &saved_int);
    sigaction(SIGTERM, &sa, &saved_term);
}

int vs_lua_unwatch_signals(void)
{
    if (depth == 0 || --depth > 0)
        return vs_interrupt_pending();
    sigaction(SIGINT, &saved_int, NULL);
    sigaction(SIGTERM, &saved_term, NULL);
    int came = vs_interrupt_pending();
    vs_interrupt_clear();
    return came;
}
