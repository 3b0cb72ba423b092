/* profile.h — a plain list of (x, height) road points.
 *
 * The common currency between everything that makes a road (file readers, the
 * OpenCRG reader, the generators) and the spline that a simulation queries
 * (route.h). A profile owns its two arrays; free it with vs_profile_free.
 * Text road files are read into one here (vs_profile_read_text). */
#ifndef VS_PROFILE_H
#define VS_PROFILE_H

#include <stddef.h>

#include "error.h"

typedef struct vs_profile {
    size_t n;    /* number of points                    */
    double *x;   /* longitudinal position, m            */
    double *y;   /* height, m (up +)                    */
    size_t *line; /* source line of each point (text files, for messages), or NULL */
} vs_profile;

/* Allocate n points (contents undefined). On failure p is left empty. */
vs_status vs_profile_alloc(vs_profile *p, size_t n, vs_error *err);

/* Release the arrays and zero the struct (safe on an empty profile). */
void vs_profile_free(vs_profile *p);

/* Read a two-column text file ("x y", "x,y", "x;y", an optional header):
 * vs_profile_read_text_opts (profile_text.h) with every option at its default. */
vs_status vs_profile_read_text(const char *path, vs_profile *out, vs_error *err);

/* The same parser over a buffer in memory; `name` is used in messages. */
vs_status vs_profile_parse_text(const char *buf, size_t len, const char *name,
                                vs_profile *out, vs_error *err);

#endif
