/* gnuplot_text.h — text for a gnuplot script that gnuplot reads back as the
 * same bytes and never executes.
 *
 * gnuplot runs `...` (backquotes) inside double-quoted strings as a shell
 * command, expands @name macros outside strings and treats backslashes in
 * double quotes as escapes. Inside single quotes it does none of this: the
 * only special character is the quote itself. A single-quoted string cannot
 * hold a line break, though: a raw newline would end the command and turn
 * the rest of the text into the next command. So:
 *
 *   vs_gnuplot_quote writes a gnuplot string EXPRESSION, a concatenation of
 *   single-quoted pieces, which hold the printable bytes (and bytes >= 0x80)
 *   except the quote, and double-quoted pieces, which hold nothing but
 *   three-digit octal escapes: for the control bytes 0x01-0x1f and 0x7f and
 *   for the quote (gnuplot's doubled '' fails at the start of a literal):
 *   a'b<LF>c  ->  'a'."\047".'b'."\012".'c'.
 *   gnuplot evaluates it back to exactly the input bytes, except NUL (a
 *   gnuplot string is a C string and ends at a NUL): each NUL byte becomes
 *   U+FFFD (EF BF BD), the Unicode replacement character.
 *   The result never holds a backquote, '$', '@' or backslash outside a
 *   single-quoted piece, nor a raw control byte: it is one token of one line.
 *
 *   vs_gnuplot_path quotes a file name for `set output`: gnuplot takes a
 *   name starting with '|' as a shell command to pipe into and expands a
 *   leading '~' to $HOME, so a relative name gets "./" in front; a name
 *   with a NUL byte names no file and is refused.
 *
 * Both return the length of the whole quoted text (without the terminating
 * NUL) and write at most cap bytes of it, terminated, into out (as snprintf
 * does): call once with cap = 0 to learn the size. */
#ifndef VS_GNUPLOT_TEXT_H
#define VS_GNUPLOT_TEXT_H

#include <stddef.h>

#include "error.h"

/* The longest quoted text n bytes can give (a control byte after a printable
 * one costs 7 bytes: '."\ooo), plus room for vs_gnuplot_path's "./". */
#define VS_GNUPLOT_QUOTE_BOUND(n) (4 + 7 * (size_t)(n))

size_t vs_gnuplot_quote(const char *s, size_t n, char *out, size_t cap);

/* As vs_gnuplot_quote for a file name; *len receives the length. Fails
 * (VS_ERR_INPUT, naming the file) for an empty name or one holding NUL. */
vs_status vs_gnuplot_path(const char *path, size_t n, char *out, size_t cap, size_t *len,
                          vs_error *err);

#endif
