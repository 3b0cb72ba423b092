/* profile_text.c — the text / CSV road reader (see profile_text.h).
 *
 * Phases: split a line into fields, read an optional header, resolve the
 * chosen columns and units against it, then parse the rows. */
#include "profile_text.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "route.h"

typedef struct {
    const char *s;
    size_t len;
} field;

typedef struct {
    char name[48]; /* the column's name without its unit ("left")   */
    char text[64]; /* the header field as written ("left [mm]")     */
    char unit[16]; /* the bracketed unit, or ""                     */
} column;

/* What the rows are read with: 0-based columns and factors to metres. */
typedef struct {
    int ncols, x, nz, z[2];
    double xs, zs[2];
} selection;

static int is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

static field trim(const char *p, const char *q)
{
    while (p < q && is_blank(*p))
        p++;
    while (q > p && is_blank(q[-1]))
        q--;
    if (q - p >= 2 && *p == '"' && q[-1] == '"') /* a spreadsheet's quoted field */
        p++, q--;
    return (field){p, (size_t)(q - p)};
}

/* Split [line, eol) into fields: up to a '#', on the first of ';' ',' tab
 * present, else on runs of blanks. Returns the count (0 for a blank or
 * comment line), or -1 beyond max. */
static int split_line(const char *line, const char *eol, field *f, int max)
{
    const char *end = memchr(line, '#', (size_t)(eol - line));
    if (!end)
        end = eol;
    char sep = 0;
    for (const char *s = ";,\t"; *s && !sep; s++)
        if (memchr(line, *s, (size_t)(end - line)))
            sep = *s;
    int n = 0;
    const char *p = line;
    if (sep) {
        for (;;) {
            const char *q = memchr(p, sep, (size_t)(end - p));
            if (!q)
                q = end;
            if (n == max)
                return -1;
            f[n++] = trim(p, q);
            if (q == end)
                break;
            p = q + 1;
        }
        return n == 1 && f[0].len == 0 ? 0 : n;
    }
    for (;;) {
        while (p < end && is_blank(*p))
            p++;
        if (p == end)
            return n;
        const char *q = p;
        while (q < end && !is_blank(*q))
            q++;
        if (n == max)
            return -1;
        f[n++] = trim(p, q);
        p = q;
    }
}

/* A field as messages show it: at most 40 printable characters. */
static void shown(char *dst, size_t size, const char *s, size_t len)
{
    size_t n = len < size - 1 ? len : size - 1;
    if (n > 40)
        n = 40;
    for (size_t i = 0; i < n; i++)
        dst[i] = (unsigned char)s[i] < 32 || (unsigned char)s[i] > 126 ? '?' : s[i];
    dst[n] = '\0';
}

static void line_shown(char *dst, size_t size, const char *line, const char *eol)
{
    const char *q = line;
    while (q < eol && *q != '\r')
        q++;
    shown(dst, size, line, (size_t)(q - line));
}

/* A finite number filling the whole field, or 0. */
static int parse_number(field f, double *value)
{
    char buf[64];
    if (f.len == 0 || f.len >= sizeof buf)
        return 0;
    memcpy(buf, f.s, f.len);
    buf[f.len] = '\0';
    char *stop;
    errno = 0;
    double v = strtod(buf, &stop);
    if (stop != buf + f.len || !isfinite(v) || errno == ERANGE)
        return 0;
    *value = v;
    return 1;
}

static int same_text(const char *a, const char *b)
{
    for (; *a && *b; a++, b++)
        if (tolower((unsigned char)*a) != tolower((unsigned char)*b))
            return 0;
    return *a == *b;
}

static int contains_text(const char *hay, const char *needle)
{
    size_t n = strlen(needle);
    for (; *hay; hay++) {
        size_t i = 0;
        while (i < n && hay[i] && tolower((unsigned char)hay[i]) == needle[i])
            i++;
        if (i == n)
            return 1;
    }
    return 0;
}

double vs_length_unit(const char *unit)
{
    static const struct {
        const char *name;
        double factor;
    } units[] = {{"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"um", 1e-6}, {"µm", 1e-6}, {"km", 1000.0}};
    for (size_t i = 0; unit && i < sizeof units / sizeof *units; i++)
        if (strcmp(unit, units[i].name) == 0)
            return units[i].factor;
    return 0.0;
}

/* ---- the header ------------------------------------------------------------ */

static void copy_text(char *dst, size_t size, const char *s, size_t len)
{
    if (len >= size)
        len = size - 1;
    memcpy(dst, s, len);
    dst[len] = '\0';
}

/* "left [mm]" or "left (mm)": name "left", unit "mm". */
static void read_column(column *c, field f)
{
    shown(c->text, sizeof c->text, f.s, f.len);
    c->unit[0] = '\0';
    size_t len = f.len;
    char close = len ? f.s[len - 1] : 0, open = close == ']' ? '[' : close == ')' ? '(' : 0;
    const char *o = NULL;
    for (size_t i = len; open && i-- > 0;)
        if (f.s[i] == open) {
            o = f.s + i;
            break;
        }
    if (o) {
        field u = trim(o + 1, f.s + len - 1);
        copy_text(c->unit, sizeof c->unit, u.s, u.len);
        len = (size_t)(o - f.s);
    }
    field nm = trim(f.s, f.s + len);
    copy_text(c->name, sizeof c->name, nm.s, nm.len);
}

/* With blanks as separators "x [m] z [mm]" splits into four: a field that
 * starts with '[' or '(' is the previous column's unit. */
static int merge_units(field *f, int n)
{
    int m = 0;
    for (int i = 0; i < n; i++) {
        if (m > 0 && f[i].len && (f[i].s[0] == '[' || f[i].s[0] == '('))
            f[m - 1].len = (size_t)(f[i].s + f[i].len - f[m - 1].s);
        else
            f[m++] = f[i];
    }
    return m;
}

/* "x [m], left [mm], right [mm]" for messages (or "3 unnamed columns"). */
static void column_list(char *dst, size_t size, const column *h, int ncols)
{
    if (!h) {
        snprintf(dst, size, "%d unnamed column%s", ncols, ncols == 1 ? "" : "s");
        return;
    }
    size_t used = 0;
    dst[0] = '\0';
    for (int i = 0; i < ncols && used + 1 < size; i++) {
        int w = snprintf(dst + used, size - used, "%s%s", i ? ", " : "", h[i].text);
        if (w < 0 || (size_t)w >= size - used) {
            snprintf(dst + (size > 4 ? size - 4 : 0), size > 4 ? 4 : size, "...");
            return;
        }
        used += (size_t)w;
    }
}

/* ---- choosing the columns ---------------------------------------------------- */

typedef struct {
    const char *file;
    const column *header; /* NULL without a header line */
    int ncols;
    size_t line;          /* the header's line, or the first data line's */
    vs_error *err;
} layout;

static vs_status find_column(const layout *lo, const char *option, const char *name, int no,
                             int *out)
{
    char list[256];
    column_list(list, sizeof list, lo->header, lo->ncols);
    if (name) {
        for (int i = 0; lo->header && i < lo->ncols; i++)
            if (same_text(lo->header[i].name, name) || same_text(lo->header[i].text, name)) {
                *out = i;
                return VS_OK;
            }
        return vs_error_set(lo->err, VS_ERR_INPUT, "%s: %s = \"%s\": no such column (%s%s)",
                            lo->file, option, name, lo->header ? "columns: " : "the file has ",
                            list);
    }
    if (no < 1 || no > lo->ncols)
        return vs_error_set(lo->err, VS_ERR_INPUT, "%s: %s = %d: no such column (the file has %d: %s)",
                            lo->file, option, no, lo->ncols, list);
    *out = no - 1;
    return VS_OK;
}

/* track = "left" | "right": the one column whose name contains the word, or
 * without a header column 2 (left) and 3 (right) of a three-column file. */
static vs_status find_track(const layout *lo, const char *word, int no_header_col, int *out)
{
    char list[256];
    column_list(list, sizeof list, lo->header, lo->ncols);
    if (!lo->header) {
        if (lo->ncols != 3)
            return vs_error_set(lo->err, VS_ERR_INPUT,
                                "%s: track = \"%s\" needs a header naming the tracks, or three "
                                "columns (x, left, right); the file has %s: choose z = <number>",
                                lo->file, word, list);
        *out = no_header_col - 1;
        return VS_OK;
    }
    int found = -1;
    for (int i = 0; i < lo->ncols; i++)
        if (contains_text(lo->header[i].name, word)) {
            if (found >= 0)
                return vs_error_set(lo->err, VS_ERR_INPUT,
                                    "%s: track = \"%s\": two columns name it (%s, %s): choose z = "
                                    "<name>", lo->file, word, lo->header[found].text,
                                    lo->header[i].text);
            found = i;
        }
    if (found < 0)
        return vs_error_set(lo->err, VS_ERR_INPUT, "%s: track = \"%s\": no column named so "
                            "(columns: %s): choose z = <name or number>", lo->file, word, list);
    *out = found;
    return VS_OK;
}

static vs_status choose_heights(const layout *lo, const vs_profile_text_opts *o, selection *sel)
{
    vs_status s = VS_OK;
    if (o->track && o->nz > 0)
        return vs_error_set(lo->err, VS_ERR_INPUT, "%s: give z or track, not both", lo->file);
    if (o->track) {
        int left = strcmp(o->track, "left") == 0, right = strcmp(o->track, "right") == 0,
            mean = strcmp(o->track, "mean") == 0;
        if (!left && !right && !mean)
            return vs_error_set(lo->err, VS_ERR_INPUT, "%s: track = \"%s\" (use \"left\", "
                                "\"right\" or \"mean\")", lo->file, o->track);
        sel->nz = mean ? 2 : 1;
        if (left || mean)
            s = find_track(lo, "left", 2, &sel->z[0]);
        if (s == VS_OK && (right || mean))
            s = find_track(lo, "right", 3, &sel->z[mean ? 1 : 0]);
        return s;
    }
    if (o->nz > 0) {
        sel->nz = o->nz;
        for (int k = 0; k < o->nz && s == VS_OK; k++)
            s = find_column(lo, "z", o->z_name[k], o->z_no[k], &sel->z[k]);
        return s;
    }
    if (lo->ncols != 2) {
        char list[256];
        column_list(list, sizeof list, lo->header, lo->ncols);
        return vs_error_set(lo->err, VS_ERR_FORMAT, /* not the two columns asked for */
                            "%s:%zu: %d column%s (%s): choose the height with z = <name or "
                            "number>, or track = \"left\" | \"right\" | \"mean\"", lo->file,
                            lo->line, lo->ncols, lo->ncols == 1 ? "" : "s", list);
    }
    sel->nz = 1;
    sel->z[0] = sel->x == 0 ? 1 : 0;
    return VS_OK;
}

/* The factor to metres of column c: the option's unit, the header's, or m;
 * an option contradicting the header is refused. */
static vs_status column_unit(const layout *lo, int c, const char *option, const char *given,
                             double *factor)
{
    const char *said = lo->header ? lo->header[c].unit : "";
    if (given) {
        *factor = vs_length_unit(given);
        if (*factor == 0)
            return vs_error_set(lo->err, VS_ERR_INPUT, "%s: %s = \"%s\" is not a length unit "
                                "(use m, cm, mm, um or km)", lo->file, option, given);
        if (said[0] && vs_length_unit(said) != *factor)
            return vs_error_set(lo->err, VS_ERR_INPUT, "%s: %s = \"%s\" but the header says "
                                "\"%s\" (line %zu)", lo->file, option, given, lo->header[c].text,
                                lo->line);
        return VS_OK;
    }
    *factor = said[0] ? vs_length_unit(said) : 1.0;
    if (*factor == 0)
        return vs_error_set(lo->err, VS_ERR_INPUT, "%s:%zu: column %d \"%s\": \"%s\" is not a "
                            "length unit (m, cm, mm, um, km); give %s", lo->file, lo->line, c + 1,
                            lo->header[c].text, said, option);
    return VS_OK;
}

static vs_status choose_columns(const layout *lo, const vs_profile_text_opts *o, selection *sel)
{
    vs_status s = VS_OK;
    sel->ncols = lo->ncols;
    sel->x = 0;
    if (o->x_name || o->x_no)
        s = find_column(lo, "x", o->x_name, o->x_no, &sel->x);
    if (s == VS_OK)
        s = choose_heights(lo, o, sel);
    for (int k = 0; s == VS_OK && k < sel->nz; k++)
        if (sel->z[k] == sel->x)
            s = vs_error_set(lo->err, VS_ERR_INPUT, "%s: the height column %d is the x column",
                             lo->file, sel->x + 1);
    if (s == VS_OK)
        s = column_unit(lo, sel->x, "x_unit", o->x_unit, &sel->xs);
    for (int k = 0; s == VS_OK && k < sel->nz; k++)
        s = column_unit(lo, sel->z[k], "z_unit", o->z_unit, &sel->zs[k]);
    return s;
}

/* ---- the rows ---------------------------------------------------------------- */

typedef struct {
    size_t n, cap;
    double *x, *y;
    size_t *line;
} rows;

static void rows_free(rows *r)
{
    free(r->x);
    free(r->y);
    free(r->line);
}

static int rows_push(rows *r, double x, double y, size_t line)
{
    if (r->n == r->cap) {
        size_t ncap = r->cap ? 2 * r->cap : 256;
        double *nx = realloc(r->x, ncap * sizeof *nx);
        if (nx)
            r->x = nx;
        double *ny = nx ? realloc(r->y, ncap * sizeof *ny) : NULL;
        if (ny)
            r->y = ny;
        size_t *nl = ny ? realloc(r->line, ncap * sizeof *nl) : NULL;
        if (nl)
            r->line = nl;
        if (!nl)
            return 0;
        r->cap = ncap;
    }
    r->x[r->n] = x;
    r->y[r->n] = y;
    r->line[r->n] = line;
    r->n++;
    return 1;
}

static vs_status bad_value(const layout *lo, size_t line_no, int c, field f, const char *line,
                           const char *eol)
{
    char v[48], text[48];
    shown(v, sizeof v, f.s, f.len);
    line_shown(text, sizeof text, line, eol);
    return vs_error_set(lo->err, VS_ERR_FORMAT, "%s:%zu: column %d%s%s%s: expected a number, got "
                        "\"%s\" in \"%s\"", lo->file, line_no, c + 1, lo->header ? " (" : "",
                        lo->header ? lo->header[c].text : "", lo->header ? ")" : "", v, text);
}

static vs_status read_row(const layout *lo, const selection *sel, const field *f, int n,
                          const char *line, const char *eol, size_t line_no, rows *out)
{
    if (n != sel->ncols) {
        char text[48];
        line_shown(text, sizeof text, line, eol);
        return vs_error_set(lo->err, VS_ERR_FORMAT, "%s:%zu: %d field%s where line %zu has %d "
                            "(\"x y\", \"x,y\" or \"x;y\"...): \"%s\"", lo->file, line_no, n,
                            n == 1 ? "" : "s", lo->line, sel->ncols, text);
    }
    double x, z[2];
    if (!parse_number(f[sel->x], &x))
        return bad_value(lo, line_no, sel->x, f[sel->x], line, eol);
    for (int k = 0; k < sel->nz; k++)
        if (!parse_number(f[sel->z[k]], &z[k]))
            return bad_value(lo, line_no, sel->z[k], f[sel->z[k]], line, eol);
    /* halves first: the mean of two finite heights stays finite */
    double y = sel->nz == 2 ? 0.5 * z[0] * sel->zs[0] + 0.5 * z[1] * sel->zs[1] : z[0] * sel->zs[0];
    x *= sel->xs;
    if (!isfinite(x) || !isfinite(y)) { /* a finite number times a unit (1e308 km) */
        char text[48];
        line_shown(text, sizeof text, line, eol);
        return vs_error_set(lo->err, VS_ERR_FORMAT, "%s:%zu: \"%s\" in metres is beyond the "
                            "largest number (%s overflows)", lo->file, line_no, text,
                            isfinite(x) ? "the height" : "the distance");
    }
    if (!rows_push(out, x, y, line_no))
        return vs_error_set(lo->err, VS_ERR_MEMORY, "%s:%zu: out of memory", lo->file, line_no);
    return VS_OK;
}

static const char *next_line(const char *p, const char *end, const char **eol)
{
    *eol = memchr(p, '\n', (size_t)(end - p));
    if (!*eol)
        *eol = end;
    return p;
}

vs_status vs_profile_parse_text_opts(const char *buf, size_t len, const char *name,
                                     const vs_profile_text_opts *opts, vs_profile *out,
                                     vs_error *err)
{
    static const vs_profile_text_opts defaults = {0};
    const vs_profile_text_opts *o = opts ? opts : &defaults;
    out->n = 0;
    out->x = out->y = NULL;
    out->line = NULL;
    column header[VS_TEXT_MAX_COLUMNS];
    field f[VS_TEXT_MAX_COLUMNS];
    layout lo = {name, NULL, 0, 0, err};
    selection sel = {0};
    rows r = {0};
    size_t line_no = 0;
    const char *p = buf, *end = buf + len, *eol;
    vs_status s = VS_OK;
    for (; p < end && s == VS_OK; p = eol + 1) {
        const char *line = next_line(p, end, &eol);
        line_no++;
        int n = split_line(line, eol, f, VS_TEXT_MAX_COLUMNS);
        if (n < 0) {
            s = vs_error_set(err, VS_ERR_FORMAT, "%s:%zu: more than %d columns", name, line_no,
                             VS_TEXT_MAX_COLUMNS);
            break;
        }
        if (n == 0)
            continue;
        if (lo.ncols == 0) { /* the first content line: a header, or the first row */
            double v;
            lo.line = line_no;
            if (!parse_number(f[0], &v)) {
                n = merge_units(f, n);
                for (int i = 0; i < n; i++)
                    read_column(&header[i], f[i]);
                lo.header = header;
            }
            lo.ncols = n;
            s = choose_columns(&lo, o, &sel);
            if (s != VS_OK || lo.header)
                continue;
        }
        s = read_row(&lo, &sel, f, n, line, eol, line_no, &r);
    }
    if (s == VS_OK && r.n == 0)
        s = vs_error_set(err, VS_ERR_FORMAT, "%s: no road points found (expected \"x y\" lines)",
                         name);
    if (s != VS_OK) {
        rows_free(&r);
        return s;
    }
    out->n = r.n;
    out->x = r.x;
    out->y = r.y;
    out->line = r.line;
    return VS_OK;
}

vs_status vs_profile_parse_text(const char *buf, size_t len, const char *name, vs_profile *out,
                                vs_error *err)
{
    return vs_profile_parse_text_opts(buf, len, name, NULL, out, err);
}

vs_status vs_profile_read_text_opts(const char *path, const vs_profile_text_opts *opts,
                                    vs_profile *out, vs_error *err)
{
    out->n = 0;
    out->x = out->y = NULL;
    out->line = NULL;
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return vs_error_set(err, VS_ERR_IO, "cannot open road file '%s': %s", path, strerror(errno));
    size_t cap = 1 << 16, len = 0;
    char *buf = malloc(cap);
    while (buf) {
        size_t got = fread(buf + len, 1, cap - len, fp);
        len += got;
        if (len < cap)
            break;
        char *nb = realloc(buf, cap * 2);
        if (!nb) {
            free(buf);
            buf = NULL;
            break;
        }
        buf = nb;
        cap *= 2;
    }
    int read_error = ferror(fp);
    fclose(fp);
    if (!buf)
        return vs_error_set(err, VS_ERR_MEMORY, "out of memory reading road file '%s'", path);
    if (read_error) {
        free(buf);
        return vs_error_set(err, VS_ERR_IO, "error reading road file '%s'", path);
    }
    vs_status s = vs_profile_parse_text_opts(buf, len, path, opts, out, err);
    free(buf);
    return s;
}

vs_status vs_profile_read_text(const char *path, vs_profile *out, vs_error *err)
{
    return vs_profile_read_text_opts(path, NULL, out, err);
}
