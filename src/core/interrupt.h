/* interrupt.h — a request to stop long work, set from a signal handler.
 *
 * The core never installs signal handlers: a program (or the Lua bindings,
 * for the time a simulation runs) calls vs_interrupt_request() from its
 * SIGINT/SIGTERM handler, and long loops (the RK4 stepping of vs_simulate, in
 * every worker thread of a batch) poll vs_interrupt_pending() and stop with
 * VS_ERR_INTERRUPTED, their message ending in ": interrupted" (what the Lua
 * layer recognises as an interruption). The flag stays set until
 * vs_interrupt_clear(): whoever reports the interruption clears it. */
#ifndef VS_INTERRUPT_H
#define VS_INTERRUPT_H

/* Async-signal-safe and thread-safe (a lock-free atomic store). */
void vs_interrupt_request(void);
void vs_interrupt_clear(void);
int vs_interrupt_pending(void);

#endif
