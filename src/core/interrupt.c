/* interrupt.c — the process's stop request (see interrupt.h). */
#include "interrupt.h"

#include <stdatomic.h>

/* lock-free on every platform we build for, hence safe in a signal handler */
static atomic_int requested = 0;

void vs_interrupt_request(void) { atomic_store_explicit(&requested, 1, memory_order_relaxed); }

void vs_interrupt_clear(void) { atomic_store_explicit(&requested, 0, memory_order_relaxed); }

int vs_interrupt_pending(void) { return atomic_load_explicit(&requested, memory_order_relaxed); }
