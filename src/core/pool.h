/* pool.h — a small pool of worker threads for independent jobs.
 *
 * The n+1 simulations of a finite-difference gradient, the scenarios of a
 * study and the points of a sweep are independent: vs_pool_run hands the
 * indices 0..n-1 to the workers and returns when all are done. Jobs must not
 * touch shared mutable state; each writes only its own result slot, so the
 * results do not depend on the number of workers or on scheduling. */
#ifndef VS_POOL_H
#define VS_POOL_H

#include "error.h"

typedef struct vs_pool vs_pool;

/* The most threads a pool takes (vs.workers and VEHSIM_WORKERS refuse more). */
#define VS_POOL_MAX_WORKERS 1024

/* A pool of n_workers threads (0: one per online processor). The calling
 * thread also works during vs_pool_run, so n_workers = 1 means no extra
 * thread. Returns NULL when threads cannot be created or n_workers is over
 * VS_POOL_MAX_WORKERS (never a silent clamp). */
vs_pool *vs_pool_new(int n_workers);

void vs_pool_free(vs_pool *pool);

int vs_pool_workers(const vs_pool *pool);

/* The worker count a setting asks for, as VEHSIM_WORKERS gives it: a whole
 * number 0..VS_POOL_MAX_WORKERS (0: one per processor; NULL or "" is 0).
 * Anything else is VS_ERR_INPUT naming `what` and the text (refused, not
 * clamped). A C program reads getenv("VEHSIM_WORKERS") through this to
 * size its pool as the vehsim program does. */
vs_status vs_pool_workers_parse(const char *what, const char *text, int *n, vs_error *err);

/* Number of online processors (at least 1). */
int vs_pool_cpu_count(void);

/* Call job(ctx, i) for every i in [0, n), spread over the workers; returns
 * when every call has returned. Not reentrant: one vs_pool_run at a time. */
void vs_pool_run(vs_pool *pool, int n, void (*job)(void *ctx, int i), void *ctx);

#endif
