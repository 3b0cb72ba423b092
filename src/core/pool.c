/* pool.c — worker threads for independent jobs (see pool.h). */
#include "pool.h"

#include <errno.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

struct vs_pool {
    int n_workers;       /* including the calling thread */
    pthread_t *threads;  /* n_workers - 1 helpers        */
    pthread_mutex_t lock;
    pthread_cond_t work, done;
    /* the batch in progress */
    void (*job)(void *ctx, int i);
    void *ctx;
    int n, next, finished;
    unsigned long generation; /* bumped per batch, so helpers see new work */
    int quit;
};

/* Take indices until none are left; returns how many this thread ran. */
static int take_jobs(vs_pool *p)
{
    int ran = 0;
    for (;;) {
        pthread_mutex_lock(&p->lock);
        int i = p->next < p->n ? p->next++ : -1;
        pthread_mutex_unlock(&p->lock);
        if (i < 0)
            return ran;
        p->job(p->ctx, i);
        ran++;
        pthread_mutex_lock(&p->lock);
        if (++p->finished == p->n)
            pthread_cond_broadcast(&p->done);
        pthread_mutex_unlock(&p->lock);
    }
}

static void *worker(void *arg)
{
    vs_pool *p = arg;
    unsigned long seen = 0;
    pthread_mutex_lock(&p->lock);
    for (;;) {
        while (!p->quit && p->generation == seen)
            pthread_cond_wait(&p->work, &p->lock);
        if (p->quit)
            break;
        seen = p->generation;
        pthread_mutex_unlock(&p->lock);
        take_jobs(p);
        pthread_mutex_lock(&p->lock);
    }
    pthread_mutex_unlock(&p->lock);
    return NULL;
}

int vs_pool_cpu_count(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n > 0 ? (int)n : 1;
}

vs_pool *vs_pool_new(int n_workers)
{
    if (n_workers > VS_POOL_MAX_WORKERS)
        return NULL;
    if (n_workers <= 0)
        n_workers = vs_pool_cpu_count();
    if (n_workers > VS_POOL_MAX_WORKERS) /* a machine with more processors */
        n_workers = VS_POOL_MAX_WORKERS;
    vs_pool *p = calloc(1, sizeof *p);
    if (!p)
        return NULL;
    p->n_workers = n_workers;
    pthread_mutex_init(&p->lock, NULL);
    pthread_cond_init(&p->work, NULL);
    pthread_cond_init(&p->done, NULL);
    p->threads = calloc((size_t)n_workers, sizeof *p->threads);
    if (!p->threads) {
        free(p);
        return NULL;
    }
    for (int i = 0; i < n_workers - 1; i++)
        if (pthread_create(&p->threads[i], NULL, worker, p) != 0) {
            p->n_workers = i + 1; /* keep the ones we have */
            break;
        }
    return p;
}

void vs_pool_free(vs_pool *p)
{
    if (!p)
        return;
    pthread_mutex_lock(&p->lock);
    p->quit = 1;
    pthread_cond_broadcast(&p->work);
    pthread_mutex_unlock(&p->lock);
    for (int i = 0; i < p->n_workers - 1; i++)
        pthread_join(p->threads[i], NULL);
    pthread_mutex_destroy(&p->lock);
    pthread_cond_destroy(&p->work);
    pthread_cond_destroy(&p->done);
    free(p->threads);
    free(p);
}

int vs_pool_workers(const vs_pool *p)
{
    return p->n_workers;
}

void vs_pool_run(vs_pool *p, int n, void (*job)(void *ctx, int i), void *ctx)
{
    if (n <= 0)
        return;
    pthread_mutex_lock(&p->lock);
    p->job = job;
    p->ctx = ctx;
    p->n = n;
    p->next = 0;
    p->finished = 0;
    p->generation++;
    pthread_cond_broadcast(&p->work);
    pthread_mutex_unlock(&p->lock);
    take_jobs(p); /* the caller works too */
    pthread_mutex_lock(&p->lock);
    while (p->finished < p->n)
        pthread_cond_wait(&p->done, &p->lock);
    p->n = 0;
    pthread_mutex_unlock(&p->lock);
}

vs_status vs_pool_workers_parse(const char *what, const char *text, int *n, vs_error *err)
{
    *n = 0;
    if (!text || !*text)
        return VS_OK;
    char *end;
    errno = 0;
    long v = strtol(text, &end, 10);
    if (errno || *end || end == text || v < 0 || v > VS_POOL_MAX_WORKERS) {
        char shown[48];
        snprintf(shown, sizeof shown, "%.40s%s", text, strlen(text) > 40 ? "..." : "");
        return vs_error_set(err, VS_ERR_INPUT,
                            "%s = '%s': give 1..%d worker threads, or 0 for one per processor "
                            "(refused, not clamped)", what, shown, VS_POOL_MAX_WORKERS);
    }
    *n = (int)v;
    return VS_OK;
}
