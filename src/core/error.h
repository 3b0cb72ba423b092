/* error.h — how the vehsim core reports failure.
 *
 * Core functions never print, exit or abort: they return a vs_status and, on
 * failure, fill a caller-provided vs_error with one line that names the object,
 * the field and the offending value ("road file 'a.txt' line 12: ...").
 * Bindings raise it as a Lua error; C callers print it. */
#ifndef VS_ERROR_H
#define VS_ERROR_H

#include <stddef.h>

typedef enum vs_status {
    VS_OK = 0,
    VS_ERR_INPUT,     /* a value or table given by the user is invalid   */
    VS_ERR_IO,        /* a file could not be opened, read or written     */
    VS_ERR_FORMAT,    /* a file was read but its content is malformed    */
    VS_ERR_MEMORY,    /* allocation failed                               */
    VS_ERR_DIVERGED,  /* a simulation state became non-finite            */
    VS_ERR_NOCONVERGE, /* an iterative method did not converge           */
    VS_ERR_INTERRUPTED /* stopped on request (Ctrl-C, SIGTERM)           */
} vs_status;

#define VS_ERROR_MSG_MAX 512
#define VS_ERROR_FIELD_MAX 96

typedef struct vs_error {
    vs_status status;
    char message[VS_ERROR_MSG_MAX];
    char field[VS_ERROR_FIELD_MAX]; /* the field refused ("axle2.damper"), "" if none */
} vs_error;

/* Fill err (which may be NULL) with a printf-style message; returns status so
 * that a failing function can end with `return vs_error_set(err, ...)`. */
vs_status vs_error_set(vs_error *err, vs_status status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Name the field an error refers to (vs_error_set clears it); returns err's status. */
vs_status vs_error_field(vs_error *err, const char *field);

/* Put a context in front of an existing message: "spring of axle 2: " + msg. */
vs_status vs_error_prefix(vs_error *err, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* A short name for a status ("input", "io", "format", ...), used as the error
 * class in messages that reach the user. */
const char *vs_status_name(vs_status status);

/* The class of error a status is to a script (the Lua error value's e.class):
 * "input" (INPUT, FORMAT: what the user gave or wrote is refused), "io",
 * "divergence" (DIVERGED, NOCONVERGE: the numerics gave up), "interrupted",
 * "memory", and "internal" for anything else. */
const char *vs_status_class(vs_status status);

#endif
