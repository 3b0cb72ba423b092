/* profile.c — allocation of road point lists (see profile.h). */
#include "profile.h"

#include <stdlib.h>

vs_status vs_profile_alloc(vs_profile *p, size_t n, vs_error *err)
{
    p->n = 0;
    p->x = NULL;
    p->y = NULL;
    p->line = NULL;
    if (n == 0)
        return VS_OK;
    double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y);
    if (!x || !y) {
        free(x);
        free(y);
        return vs_error_set(err, VS_ERR_MEMORY, "out of memory for a road of %zu points", n);
    }
    p->n = n;
    p->x = x;
    p->y = y;
    return VS_OK;
}

void vs_profile_free(vs_profile *p)
{
    if (!p)
        return;
    free(p->x);
    free(p->y);
    free(p->line);
    p->n = 0;
    p->x = p->y = NULL;
    p->line = NULL;
}
