/* error.c — filling vs_error records (see error.h). */
#include "error.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

vs_status vs_error_set(vs_error *err, vs_status status, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err->message, sizeof err->message, fmt, ap);
        va_end(ap);
        err->status = status;
        err->field[0] = '\0';
    }
    return status;
}

vs_status vs_error_field(vs_error *err, const char *field)
{
    if (!err)
        return VS_ERR_INPUT;
    snprintf(err->field, sizeof err->field, "%s", field);
    return err->status;
}

vs_status vs_error_prefix(vs_error *err, const char *fmt, ...)
{
    if (!err)
        return VS_ERR_INPUT;
    char prefix[VS_ERROR_MSG_MAX];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(prefix, sizeof prefix, fmt, ap);
    va_end(ap);
    size_t plen = n < 0 ? 0 : (size_t)n;
    if (plen > sizeof err->message - 1)
        plen = sizeof err->message - 1;
    /* shift the old message right (cut at the end if needed), then copy in front */
    size_t keep = strnlen(err->message, sizeof err->message - 1);
    if (plen + keep > sizeof err->message - 1)
        keep = sizeof err->message - 1 - plen;
    memmove(err->message + plen, err->message, keep);
    memcpy(err->message, prefix, plen);
    err->message[plen + keep] = '\0';
    return err->status;
}

const char *vs_status_name(vs_status status)
{
    switch (status) {
    case VS_OK: return "ok";
    case VS_ERR_INPUT: return "input";
    case VS_ERR_IO: return "io";
    case VS_ERR_FORMAT: return "format";
    case VS_ERR_MEMORY: return "memory";
    case VS_ERR_DIVERGED: return "diverged";
    case VS_ERR_NOCONVERGE: return "no-convergence";
    case VS_ERR_INTERRUPTED: return "interrupted";
    }
    return "unknown";
}

const char *vs_status_class(vs_status status)
{
    switch (status) {
    case VS_ERR_INPUT:
    case VS_ERR_FORMAT: return "input";
    case VS_ERR_IO: return "io";
    case VS_ERR_MEMORY: return "memory";
    case VS_ERR_DIVERGED:
    case VS_ERR_NOCONVERGE: return "divergence";
    case VS_ERR_INTERRUPTED: return "interrupted";
    case VS_OK: break;
    }
    return "internal";
}
