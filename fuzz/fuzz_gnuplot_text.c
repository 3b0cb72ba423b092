/* fuzz_gnuplot_text.c — libFuzzer harness of the gnuplot quoting
 * (vs_gnuplot_quote, vs_gnuplot_path; gnuplot_text.h).
 *
 * The property: the quoted text, read the way gnuplot reads a string
 * expression (single-quoted literals that end at the next quote, double-
 * quoted literals of backslash escapes, joined by '.'), gives back exactly the
 * input bytes, with NUL as the documented U+FFFD; and it holds nothing gnuplot
 * would act on: no raw control byte (a line break would end the command), no
 * backquote or '@' outside a single-quoted literal, nothing between literals
 * but '.'. A file name reads back with "./" in front unless absolute, so it
 * never starts with '|' (a pipe) or '~' (home). Asking for less room gives a
 * terminated prefix and the same length, as snprintf does.
 *
 * The reader below models gnuplot 5.4's string parsing; the Lua test
 * test_plot_hostile.lua checks the same round trip against the real gnuplot.
 * Built as a fuzzer and as a replay program (see fuzz_road_text.c). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gnuplot_text.h"

static void require(int cond, const char *what)
{
    if (!cond) {
        fprintf(stderr, "fuzz_gnuplot_text: broken promise: %s\n", what);
        abort();
    }
}

/* Read q (length n) as a gnuplot string expression into out; returns the
 * length read, aborting on anything gnuplot would not read as plain text. */
static size_t read_expression(const char *q, size_t n, char *out)
{
    size_t i = 0, len = 0;
    for (int first = 1;; first = 0) {
        if (!first) {
            if (i == n)
                return len;
            require(q[i] == '.', "only '.' joins the literals");
            i++;
        }
        require(i < n, "a literal follows");
        if (q[i] == '\'') {
            for (i++;; i++) {
                require(i < n, "a single-quoted literal is closed");
                unsigned char c = (unsigned char)q[i];
                require(c >= 0x20 && c != 0x7f, "no raw control byte in a single-quoted literal");
                if (c == '\'') { /* the end: a doubled '' is never written */
                    i++;
                    break;
                }
                out[len++] = (char)c;
            }
        } else {
            require(q[i] == '"', "a literal starts with a quote");
            for (i++;; i++) {
                require(i < n, "a double-quoted literal is closed");
                unsigned char c = (unsigned char)q[i];
                if (c == '"') {
                    i++;
                    break;
                }
                /* in double quotes gnuplot would run `...` and expand escapes:
                 * the quoting puts nothing there but octal escapes */
                require(c == '\\' && i + 3 < n, "only escapes in a double-quoted literal");
                int v = 0;
                for (int d = 1; d <= 3; d++) {
                    char o = q[i + (size_t)d];
                    require(o >= '0' && o <= '7', "three octal digits");
                    v = v * 8 + (o - '0');
                }
                require(v > 0 && v < 256, "an octal escape is a non-NUL byte");
                out[len++] = (char)v;
                i += 3;
            }
        }
    }
}

/* The bytes the input should read back as (NUL -> U+FFFD). */
static size_t expected(const uint8_t *s, size_t n, char *out)
{
    size_t len = 0;
    for (size_t i = 0; i < n; i++) {
        if (s[i] == 0) {
            memcpy(out + len, "\xef\xbf\xbd", 3);
            len += 3;
        } else
            out[len++] = (char)s[i];
    }
    return len;
}

static void check_quoted(const char *q, size_t qlen, size_t cap_used)
{
    require(qlen + 1 <= cap_used, "the bound holds");
    require(strlen(q) == qlen, "the quoted text holds no NUL and is terminated");
    for (size_t i = 0; i < qlen; i++)
        require((unsigned char)q[i] >= 0x20 && q[i] != 0x7f, "one line: no raw control byte");
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *s = (const char *)data;
    size_t cap = VS_GNUPLOT_QUOTE_BOUND(size) + 1;
    char *q = malloc(cap), *back = malloc(3 * size + 3), *want = malloc(3 * size + 3);
    require(q && back && want, "memory");

    /* text */
    size_t qlen = vs_gnuplot_quote(s, size, q, cap);
    check_quoted(q, qlen, cap);
    size_t blen = read_expression(q, qlen, back);
    size_t wlen = expected(data, size, want);
    require(blen == wlen && memcmp(back, want, wlen) == 0, "reads back as the input");
    require(vs_gnuplot_quote(s, size, NULL, 0) == qlen, "measuring gives the length");
    size_t small = qlen / 2 + 1;
    char *part = malloc(small);
    require(part != NULL, "memory");
    require(vs_gnuplot_quote(s, size, part, small) == qlen, "a short buffer gives the length");
    require(strlen(part) == small - 1 && memcmp(part, q, small - 1) == 0, "and a terminated prefix");
    free(part);

    /* file names */
    vs_error err = {0};
    size_t plen = 0;
    vs_status st = vs_gnuplot_path(s, size, q, cap, &plen, &err);
    if (size == 0 || memchr(s, '\0', size)) {
        require(st == VS_ERR_INPUT && err.message[0] != '\0', "an empty or NUL name is refused");
    } else {
        require(st == VS_OK, "a name without NUL is quoted");
        check_quoted(q, plen, cap);
        blen = read_expression(q, plen, back);
        size_t off = s[0] == '/' ? 0 : 2;
        require(blen == size + off, "the name reads back");
        require(off == 0 || memcmp(back, "./", 2) == 0, "a relative name gets ./");
        require(memcmp(back + off, s, size) == 0, "the name reads back as given");
        require(back[0] != '|' && back[0] != '~', "never a pipe or the home directory");
    }
    free(q);
    free(back);
    free(want);
    return 0;
}

#include "replay_main.h"
