/* gnuplot_text.c — quoting text for gnuplot scripts (see gnuplot_text.h). */
#include "gnuplot_text.h"

#include <string.h>

/* The output so far: bytes past cap are counted, not written. */
typedef struct {
    char *out;
    size_t cap, len;
} sink;

static void put(sink *k, const char *s, size_t n)
{
    for (size_t i = 0; i < n; i++, k->len++)
        if (k->len + 1 < k->cap)
            k->out[k->len] = s[i];
}

static size_t finish(sink *k)
{
    if (k->cap > 0)
        k->out[k->len < k->cap ? k->len : k->cap - 1] = '\0';
    return k->len;
}

/* Bytes written as octal escapes: control bytes, and the single quote
 * (gnuplot 5.4 reads a doubled '' as a quote only after the first character
 * of a literal, so '''a' fails: the quote never goes in a single-quoted
 * piece). */
static int is_escaped(unsigned char c) { return (c >= 0x01 && c < 0x20) || c == 0x7f || c == '\''; }

/* Append the expression for s to k: single-quoted pieces for printable
 * bytes, double-quoted octal escapes for the others. */
static void quote_into(sink *k, const char *prefix, const char *s, size_t n)
{
    int in_double = 0;
    put(k, "'", 1);
    put(k, prefix, strlen(prefix));
    for (size_t i = 0; i < n; i++) {
        unsigned char c = (unsigned char)s[i];
        if (is_escaped(c)) {
            if (!in_double)
                put(k, "'.\"", 3);
            in_double = 1;
            char esc[5] = {'\\', (char)('0' + (c >> 6)), (char)('0' + ((c >> 3) & 7)),
                           (char)('0' + (c & 7)), '\0'};
            put(k, esc, 4);
            continue;
        }
        if (in_double)
            put(k, "\".'", 3);
        in_double = 0;
        if (c == '\0')
            put(k, "\xef\xbf\xbd", 3); /* U+FFFD: gnuplot strings end at NUL */
        else
            put(k, (const char *)&s[i], 1);
    }
    put(k, in_double ? "\"" : "'", 1);
}

size_t vs_gnuplot_quote(const char *s, size_t n, char *out, size_t cap)
{
    sink k = {out, cap, 0};
    quote_into(&k, "", s, n);
    return finish(&k);
}

vs_status vs_gnuplot_path(const char *path, size_t n, char *out, size_t cap, size_t *len,
                          vs_error *err)
{
    *len = 0;
    if (cap > 0)
        out[0] = '\0';
    if (n == 0)
        return vs_error_set(err, VS_ERR_INPUT, "output file name is empty");
    if (memchr(path, '\0', n))
        return vs_error_set(err, VS_ERR_INPUT, "output file name '%.*s' holds a NUL byte",
                            (int)strnlen(path, n), path);
    sink k = {out, cap, 0};
    /* './' first: not a '|command' pipe nor a '~' home directory for gnuplot */
    quote_into(&k, path[0] == '/' ? "" : "./", path, n);
    *len = finish(&k);
    return VS_OK;
}
