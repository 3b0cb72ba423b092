/* crg.c — ASAM OpenCRG file reader (see crg.h).
 *
 * Conventions follow the OpenCRG C library (crgLoader.c, crgEvalz.c) and,
 * where the C library has no answer, the OpenCRG MATLAB crg_read.m:
 *  - header keys are case-insensitive, '!' starts an inline comment, '*' as
 *    first non-blank character makes a comment line, a line starting with '$'
 *    opens a block ($CT, $ROAD_CRG, $KD_DEFINITION, ...) or ends one, and
 *    the line starting with "$$$$" separates the header from the data;
 *  - the number of u rows is round((end_u - start_u) / increment) + 1 when
 *    reference_line_end_u is given, else the number of data rows;
 *  - "D:long section N,m" channels (N = 1..n) lie at v = v_right + (N-1) *
 *    v_increment, v_right defaulting to -(n-1)/2 * v_increment (MATLAB
 *    crg_read; increments default to 0.01 m); "D:long section at v = X,m"
 *    channels lie at X; channels are sorted by v whatever their file order;
 *  - NaN cells: the default modifier grid_nan_mode = keep last
 *    (crgLoaderHandleNaNs): a NaN takes the value of its right neighbour
 *    (next lower v) after that one is filled, NaNs at the right edge take
 *    the first valid value; an all-NaN cross section is refused;
 *  - reference line z: start_z constant, or integrated from a
 *    "D:reference line slope,m/m" channel / constant start_s (calcRefLineZ,
 *    including its backward/forward blend when reference_line_end_z is
 *    given); banking from a "D:reference line banking,m/m" channel or
 *    constant start_b adds bank * v;
 *  - heights keep the file's absolute elevation: the C library's default
 *    re-positioning modifiers (which put (u_start, v_right) at z = 0) are not
 *    applied, but vs_crg_opencrg_offset() gives the constant they would add.
 */
#include "crg.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define LINE_MAX_LEN 1024
#define BORDER_TOL 1e-8 /* m, like dMaxBorderError in crgEvalz.c */

struct vs_crg {
    size_t nu, nv;
    double u_start, u_inc;
    double *v;    /* nv, increasing */
    double *z;    /* nv * nu, section-major: z[iv * nu + iu] */
    double *refz; /* nu */
    double *bank; /* nu, or NULL when there is no banking */
    size_t nan_count;
};

/* ---------------------------------------------------------------- helpers */

enum ch_kind { CH_SECTION, CH_PHI, CH_SLOPE, CH_BANK };

typedef struct channel {
    enum ch_kind kind;
    double key;    /* section number or v position */
    size_t line;   /* header line of its definition */
    size_t column; /* position among the D: channels = column in the data */
} channel;

typedef struct hdr_value {
    int set;
    double value;
    size_t line;
} hdr_value;

typedef struct parser {
    const char *buf;
    size_t len;
    const char *name;
    vs_error *err;
    /* header */
    hdr_value u_start, u_end, u_inc, v_right, v_left, v_inc;
    hdr_value z_start, z_end, s_start, b_start;
    int have_u_line;
    double u_line_start, u_line_inc;
    int seen_road, seen_kd, seen_sep, seen_format;
    char format[5];
    int is_long, is_double, is_text;
    channel *ch;
    size_t nch, cap;
    int has_pos_def, has_index_def;
    size_t data_off;  /* byte offset of the first data byte */
    size_t data_line; /* line number of the first data line */
} parser;

static int starts_nocase(const char *s, const char *prefix)
{
    for (; *prefix; s++, prefix++)
        if (tolower((unsigned char)*s) != tolower((unsigned char)*prefix))
            return 0;
    return 1;
}

static char *trim(char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    size_t n = strlen(s);
    while (n && (s[n - 1] == ' ' || s[n - 1] == '\t' || s[n - 1] == '\r'))
        s[--n] = '\0';
    return s;
}

static void strip_comment(char *s)
{
    char *bang = strchr(s, '!');
    if (bang)
        *bang = '\0';
}

static void lower(char *s)
{
    for (; *s; s++)
        *s = (char)tolower((unsigned char)*s);
}

/* Strict number: the whole (trimmed) text must be one finite number;
 * Fortran exponents (1.0D+02) are accepted. */
static int parse_number(const char *text, double *out)
{
    char tmp[64];
    size_t n = strlen(text);
    if (n == 0 || n >= sizeof tmp)
        return 0;
    for (size_t i = 0; i <= n; i++)
        tmp[i] = (text[i] == 'd' || text[i] == 'D') ? 'e' : text[i];
    char *end;
    errno = 0;
    double x = strtod(tmp, &end);
    if (end == tmp || errno == ERANGE || !isfinite(x))
        return 0;
    while (*end == ' ' || *end == '\t')
        end++;
    if (*end != '\0')
        return 0;
    *out = x;
    return 1;
}

static vs_status fail_line(parser *p, vs_status st, size_t line, const char *fmt, const char *a,
                           const char *b)
{
    char what[VS_ERROR_MSG_MAX];
    snprintf(what, sizeof what, fmt, a ? a : "", b ? b : "");
    return vs_error_set(p->err, st, "OpenCRG file '%s' line %zu: %s", p->name, line, what);
}

/* ----------------------------------------------------------------- header */

typedef struct key_def {
    const char *key;
    size_t offset; /* offsetof(parser, field), or 0 for validated-but-unused */
} key_def;

#define KEY(k, f) { k, offsetof(parser, f) }
static const key_def road_keys[] = {
    KEY("reference_line_start_u", u_start),
    KEY("reference_line_end_u", u_end),
    KEY("reference_line_increment", u_inc),
    KEY("long_section_v_right", v_right),
    KEY("long_section_v_left", v_left),
    KEY("long_section_v_increment", v_inc),
    KEY("reference_line_start_z", z_start),
    KEY("reference_line_end_z", z_end),
    KEY("reference_line_start_s", s_start),
    KEY("reference_line_start_b", b_start),
    { "reference_line_end_s", 0 },
    { "reference_line_end_b", 0 },
    { "reference_line_start_x", 0 },
    { "reference_line_start_y", 0 },
    { "reference_line_start_phi", 0 },
    { "reference_line_end_x", 0 },
    { "reference_line_end_y", 0 },
    { "reference_line_end_phi", 0 },
    { "reference_line_offset_x", 0 },
    { "reference_line_offset_y", 0 },
    { "reference_line_offset_z", 0 },
    { "reference_line_offset_phi", 0 },
    { "reference_line_start_lon", 0 },
    { "reference_line_start_lat", 0 },
    { "reference_line_start_alt", 0 },
    { "reference_line_end_lon", 0 },
    { "reference_line_end_lat", 0 },
    { "reference_line_end_alt", 0 },
};
#undef KEY

static vs_status road_line(parser *p, char *s, size_t line)
{
    strip_comment(s);
    s = trim(s);
    if (!*s)
        return VS_OK;
    char *eq = strchr(s, '=');
    if (!eq)
        return fail_line(p, VS_ERR_FORMAT, line,
                         "$ROAD_CRG: expected 'key = value', found '%s'", s, NULL);
    *eq = '\0';
    char *key = trim(s), *val = trim(eq + 1);
    lower(key);
    for (size_t i = 0; i < sizeof road_keys / sizeof road_keys[0]; i++) {
        if (strcmp(key, road_keys[i].key) != 0)
            continue;
        double x;
        if (!parse_number(val, &x))
            return fail_line(p, VS_ERR_FORMAT, line, "key '%s': cannot parse value '%s'", key,
                             val);
        if (road_keys[i].offset) {
            hdr_value *h = (hdr_value *)((char *)p + road_keys[i].offset);
            h->set = 1;
            h->value = x;
            h->line = line;
        }
        return VS_OK;
    }
    return VS_OK; /* unknown keys are ignored, as OpenCRG does */
}

static vs_status add_channel(parser *p, enum ch_kind kind, double key, size_t line)
{
    if (p->nch == p->cap) {
        size_t cap = p->cap ? 2 * p->cap : 16;
        channel *c = realloc(p->ch, cap * sizeof *c);
        if (!c)
            return vs_error_set(p->err, VS_ERR_MEMORY, "OpenCRG file '%s': out of memory",
                                p->name);
        p->ch = c;
        p->cap = cap;
    }
    channel *c = &p->ch[p->nch];
    c->kind = kind;
    c->key = key;
    c->line = line;
    c->column = p->nch;
    p->nch++;
    return VS_OK;
}

static vs_status d_line(parser *p, char *s, size_t line)
{
    char *comma = strchr(s, ',');
    if (!comma)
        return fail_line(p, VS_ERR_FORMAT, line,
                         "channel definition 'D:%s' has no ',unit'", trim(s), NULL);
    *comma = '\0';
    char *name = trim(s), *unit = trim(comma + 1);
    lower(name);
    if (starts_nocase(name, "long section")) {
        char *rest = trim(name + strlen("long section"));
        double key;
        int pos = 0;
        if (starts_nocase(rest, "at v")) {
            char *eq = strchr(rest, '=');
            if (!eq || !parse_number(trim(eq + 1), &key))
                return fail_line(p, VS_ERR_FORMAT, line,
                                 "channel 'D:%s': cannot parse the v position", name, NULL);
            pos = 1;
        } else if (!parse_number(rest, &key)) {
            return fail_line(p, VS_ERR_FORMAT, line,
                             "channel 'D:%s': cannot parse the section number '%s'", name, rest);
        }
        if (strcmp(unit, "m") != 0)
            return fail_line(p, VS_ERR_FORMAT, line, "channel 'D:%s': unit '%s', expected 'm'",
                             name, unit);
        if (pos)
            p->has_pos_def = 1;
        else
            p->has_index_def = 1;
        if (p->has_pos_def && p->has_index_def)
            return fail_line(p, VS_ERR_FORMAT, line,
                             "channel 'D:%s' mixes 'long section at v =' and numbered long "
                             "sections%s", name, NULL);
        return add_channel(p, CH_SECTION, key, line);
    }
    static const struct { const char *name, *unit; enum ch_kind kind; } refs[] = {
        { "reference line phi", "rad", CH_PHI },
        { "reference line slope", "m/m", CH_SLOPE },
        { "reference line banking", "m/m", CH_BANK },
    };
    for (size_t i = 0; i < sizeof refs / sizeof refs[0]; i++) {
        if (strcmp(name, refs[i].name) != 0)
            continue;
        if (strcmp(unit, refs[i].unit) != 0)
            return fail_line(p, VS_ERR_FORMAT, line, "channel 'D:%s': unit '%s' is wrong", name,
                             unit);
        for (size_t j = 0; j < p->nch; j++)
            if (p->ch[j].kind == refs[i].kind)
                return fail_line(p, VS_ERR_FORMAT, line, "channel 'D:%s' defined twice%s", name,
                                 NULL);
        return add_channel(p, refs[i].kind, 0.0, line);
    }
    if (!strcmp(name, "reference line x") || !strcmp(name, "reference line y") ||
        !strcmp(name, "reference line u"))
        return fail_line(p, VS_ERR_FORMAT, line,
                         "channel 'D:%s': explicit reference line x/y/u channels are not "
                         "supported%s", name, NULL);
    return fail_line(p, VS_ERR_FORMAT, line, "unknown channel 'D:%s,%s'", name, unit);
}

/* "U:reference line u,m,START,INC" — a virtual channel; its start and
 * increment are used when the $ROAD_CRG keys are absent. */
static vs_status u_line(parser *p, char *s, size_t line)
{
    char *f[4] = { 0 };
    int n = 0;
    f[n++] = s;
    for (char *c = s; *c && n < 4; c++)
        if (*c == ',') {
            *c = '\0';
            f[n++] = c + 1;
        }
    char *name = trim(f[0]);
    if (!starts_nocase(name, "reference line u"))
        return VS_OK; /* other virtual channels carry no information for us */
    double a, b;
    if (n >= 3 && *trim(f[2])) {
        if (!parse_number(trim(f[2]), &a))
            return fail_line(p, VS_ERR_FORMAT, line, "'U:%s': cannot parse start '%s'", name,
                             trim(f[2]));
        p->u_line_start = a;
        p->have_u_line |= 1;
    }
    if (n >= 4 && *trim(f[3])) {
        if (!parse_number(trim(f[3]), &b))
            return fail_line(p, VS_ERR_FORMAT, line, "'U:%s': cannot parse increment '%s'",
                             name, trim(f[3]));
        p->u_line_inc = b;
        p->have_u_line |= 2;
    }
    return VS_OK;
}

static vs_status kd_line(parser *p, char *s, size_t line)
{
    strip_comment(s);
    s = trim(s);
    if (!*s)
        return VS_OK;
    if (s[0] == '#' && s[1] == ':') {
        char *f = trim(s + 2);
        static const char *ok[] = { "LRFI", "LDFI", "KRFI", "KDFI",
                                    "KRBI", "KDBI", "LRBI", "LDBI", "KRBD" };
        char up[5] = { 0 };
        for (int i = 0; i < 4 && f[i]; i++)
            up[i] = (char)toupper((unsigned char)f[i]);
        int found = 0;
        for (size_t i = 0; i < sizeof ok / sizeof ok[0]; i++)
            if (strlen(f) == 4 && !strcmp(up, ok[i]))
                found = 1;
        if (!found)
            return fail_line(p, VS_ERR_FORMAT, line,
                             "unknown data format '#:%s' (expected LRFI, LDFI, KRBI or KDBI)", f,
                             NULL);
        memcpy(p->format, up, 5);
        p->is_long = up[0] == 'L';
        p->is_double = up[1] == 'D' || !strcmp(up, "KRBD");
        p->is_text = up[2] == 'F';
        p->seen_format = 1;
        return VS_OK;
    }
    if (starts_nocase(s, "D:"))
        return d_line(p, s + 2, line);
    if (starts_nocase(s, "U:"))
        return u_line(p, s + 2, line);
    return fail_line(p, VS_ERR_FORMAT, line,
                     "$KD_DEFINITION: unexpected line '%s' (expected #:, U: or D:; is the "
                     "'$$$$' separator missing?)", s, NULL);
}

enum section { SEC_NONE, SEC_CT, SEC_ROAD, SEC_KD, SEC_OPTS, SEC_MODS, SEC_FILE, SEC_MPRO };

static vs_status parse_header(parser *p)
{
    size_t pos = 0, line = 0;
    enum section sec = SEC_NONE;
    char buf[LINE_MAX_LEN];
    while (pos < p->len) {
        const char *start = p->buf + pos;
        const char *nl = memchr(start, '\n', p->len - pos);
        size_t n = nl ? (size_t)(nl - start) : p->len - pos;
        pos += n + (nl ? 1 : 0);
        line++;
        if (n && start[n - 1] == '\r')
            n--;
        int too_long = n >= LINE_MAX_LEN;
        size_t m = too_long ? LINE_MAX_LEN - 1 : n;
        memcpy(buf, start, m);
        buf[m] = '\0';
        for (size_t i = 0; i < m; i++)
            if (buf[i] == '\0')
                buf[i] = ' ';

        char *s = buf;
        if (sec == SEC_CT && s[0] != '$')
            continue; /* free comment text until a '$' in column 1 */
        while (*s == ' ')
            s++;
        if (*s == '*')
            continue; /* comment line */
        if (*s == '$') {
            if (!strncmp(s, "$$$$", 4)) {
                p->seen_sep = 1;
                p->data_off = pos;
                p->data_line = line + 1;
                return VS_OK;
            }
            if (starts_nocase(s, "$ROAD_CRG_MODS"))
                sec = SEC_MODS;
            else if (starts_nocase(s, "$ROAD_CRG_OPTS"))
                sec = SEC_OPTS;
            else if (starts_nocase(s, "$ROAD_CRG_FILE"))
                sec = SEC_FILE;
            else if (starts_nocase(s, "$ROAD_CRG_MPRO"))
                sec = SEC_MPRO;
            else if (starts_nocase(s, "$ROAD_CRG"))
                sec = SEC_ROAD, p->seen_road = 1;
            else if (starts_nocase(s, "$CT"))
                sec = SEC_CT;
            else if (starts_nocase(s, "$KD_DEFINITION"))
                sec = SEC_KD, p->seen_kd = 1;
            else
                sec = SEC_NONE;
            continue;
        }
        if (sec == SEC_NONE || sec == SEC_OPTS || sec == SEC_MPRO)
            continue; /* stray text, evaluation options, map projection: not needed */
        if (too_long)
            return fail_line(p, VS_ERR_FORMAT, line, "line longer than %s characters%s", "1023",
                             NULL);
        if (sec == SEC_FILE || sec == SEC_MODS) {
            strip_comment(s);
            s = trim(s);
            if (!*s)
                continue;
            return fail_line(p, VS_ERR_FORMAT, line, "%s is not supported ('%s')",
                             sec == SEC_FILE ? "$ROAD_CRG_FILE (include file)"
                                             : "$ROAD_CRG_MODS (modifier)",
                             s);
        }
        vs_status st = sec == SEC_ROAD ? road_line(p, s, line) : kd_line(p, s, line);
        if (st)
            return st;
    }
    return VS_OK;
}

/* ------------------------------------------------------------------- data */

static double be_f32(const unsigned char *b)
{
    uint32_t u = (uint32_t)b[0] << 24 | (uint32_t)b[1] << 16 | (uint32_t)b[2] << 8 | b[3];
    float f;
    memcpy(&f, &u, sizeof f);
    return (double)f;
}

static double be_f64(const unsigned char *b)
{
    uint64_t u = 0;
    for (int i = 0; i < 8; i++)
        u = u << 8 | b[i];
    double d;
    memcpy(&d, &u, sizeof d);
    return d;
}

/* One fixed-width text field: '*'-led placeholders are NaN ("**unused**" is
 * 0, as in crgLoader.c); otherwise one number filling the field. */
static vs_status text_field(parser *p, const char *f, size_t w, size_t line, size_t col,
                            double *out)
{
    char tmp[32];
    memcpy(tmp, f, w);
    tmp[w] = '\0';
    char *s = trim(tmp);
    if (*s == '*') {
        *out = strcmp(s, "**unused**") ? NAN : 0.0;
        return VS_OK;
    }
    int ok = *s != '\0';
    for (const char *c = s; *c && ok; c++)
        ok = strchr("0123456789+-.eEdD", *c) != NULL;
    if (!ok || !parse_number(s, out)) {
        char where[64];
        snprintf(where, sizeof where, "columns %zu-%zu", col + 1, col + w);
        return fail_line(p, VS_ERR_FORMAT, line, "data field (%s): cannot parse '%s'", where,
                         s);
    }
    return VS_OK;
}

/* Next non-blank data line: start, trimmed length, line number. */
static int next_data_line(parser *p, size_t *pos, size_t *line, const char **s, size_t *n)
{
    while (*pos < p->len) {
        const char *start = p->buf + *pos;
        const char *nl = memchr(start, '\n', p->len - *pos);
        size_t len = nl ? (size_t)(nl - start) : p->len - *pos;
        *pos += len + (nl ? 1 : 0);
        (*line)++;
        while (len && (start[len - 1] == ' ' || start[len - 1] == '\r' || start[len - 1] == '\t'))
            len--;
        if (len) {
            *s = start;
            *n = len;
            return 1;
        }
    }
    return 0;
}

/* True when no non-blank data line follows position pos. */
static int last_data_line(const parser *p, size_t pos)
{
    for (; pos < p->len; pos++)
        if (!strchr(" \t\r\n", p->buf[pos]))
            return 0;
    return 1;
}

/* Read text data into vals (rows x nch, row-major), growing it; nu_want = 0
 * means "as many rows as there are". */
/* read_text: enough lines for the promised rows? (before allocating) */
static vs_status text_enough_lines(const parser *p, size_t nu_want, size_t per)
{
    size_t lines = 1, need;
    for (const char *c = p->buf + p->data_off, *e = p->buf + p->len;
         (c = memchr(c, '\n', (size_t)(e - c))) != NULL; c++)
        lines++;
    need = p->is_long ? nu_want * ((p->nch + per - 1) / per) : (nu_want * p->nch + per - 1) / per;
    if (lines < need)
        return vs_error_set(p->err, VS_ERR_FORMAT,
                            "OpenCRG file '%s' line %zu: truncated data: expected %zu rows "
                            "(reference_line_start_u/end_u/increment) in %zu lines, the "
                            "file has %zu data lines",
                            p->name, p->data_line, nu_want, need, lines);
    return VS_OK;
}

/* read_text: the shape of one data line s[0..n) of `fields` fields of w
 * characters, `want` expected (pos: where the next line starts). */
static vs_status text_line_shape(parser *p, const char *s, size_t n, size_t line, size_t pos,
                                 size_t nu_want, size_t w, size_t fields, size_t want)
{
    /* numbers are right-aligned in their fields: a short last field was cut
     * (a '*' placeholder may be left-aligned, its blanks trimmed) */
    if (n % w != 0 && !memchr(s + (fields - 1) * w, '*', n % w)) {
        char a[96], b[64];
        snprintf(a, sizeof a, "%zu characters (field %zu of %zu)", n % w, n / w + 1, fields);
        snprintf(b, sizeof b, "%zu", w);
        return fail_line(p, VS_ERR_FORMAT, line, "data field: the last field has only %s, "
                         "a field is %s characters wide (a truncated file?)", a, b);
    }
    if (!p->is_long && fields < want && !last_data_line(p, pos)) {
        char a[96];
        snprintf(a, sizeof a, "%zu of %zu fields", fields, want);
        return fail_line(p, VS_ERR_FORMAT, line, "data record: %s; only the last record may "
                         "be short%s", a, NULL);
    }
    if (!nu_want && pos >= p->len && p->buf[p->len - 1] != '\n') {
        /* without reference_line_end_u the row count cannot be checked: a file
         * whose data stops mid-line was cut, and how much is missing is unknown */
        return fail_line(p, VS_ERR_FORMAT, line, "data: the file ends in the middle of a line "
                         "and gives no reference_line_end_u to count the rows against (a "
                         "truncated file?)%s%s", "", NULL);
    }
    if (p->is_long ? fields != want : fields > want) {
        char a[96], b[64];
        snprintf(a, sizeof a, "%zu fields of %zu characters", want, w);
        snprintf(b, sizeof b, "%zu (%zu characters)", fields, n);
        return fail_line(p, VS_ERR_FORMAT, line, "data row: expected %s, found %s", a, b);
    }
    return VS_OK;
}

/* read_text: room for twice the rows, under the cap on grid cells. */
static vs_status text_grow(parser *p, double **v, size_t *cap_rows, size_t line)
{
    const size_t nch = p->nch;
    if (*cap_rows >= VS_CRG_MAX_CELLS / nch)
        return vs_error_set(p->err, VS_ERR_FORMAT,
                            "OpenCRG file '%s' line %zu: more than %u grid cells",
                            p->name, line, VS_CRG_MAX_CELLS);
    double *g = realloc(*v, 2 * *cap_rows * nch * sizeof *g);
    if (!g)
        return vs_error_set(p->err, VS_ERR_MEMORY, "OpenCRG file '%s': out of memory", p->name);
    *v = g;
    *cap_rows *= 2;
    return VS_OK;
}

/* read_text: the end of the data — k values into an unfinished row (a
 * kernel file's NaN padding is allowed), and the promised row count. */
static vs_status text_complete(parser *p, const double *v, size_t rows, size_t k,
                               size_t nu_want, size_t line)
{
    const size_t nch = p->nch;
    if (k != 0 && !p->is_long && !nu_want) {
        /* kernel text without end_u: a partial last row of NaN is padding */
        int pad = 1;
        for (size_t c = 0; c < k && pad; c++)
            pad = isnan(v[rows * nch + c]);
        if (pad)
            k = 0;
    }
    if (k != 0) {
        char a[64];
        snprintf(a, sizeof a, "%zu of %zu", k, nch);
        return fail_line(p, VS_ERR_FORMAT, line, "last data row is incomplete (%s values)", a,
                         NULL);
    }
    if (nu_want && rows < nu_want)
        return vs_error_set(p->err, VS_ERR_FORMAT,
                            "OpenCRG file '%s' line %zu: truncated data: expected %zu rows "
                            "(reference_line_start_u/end_u/increment), found %zu",
                            p->name, line, nu_want, rows);
    return VS_OK;
}

static vs_status read_text(parser *p, size_t nu_want, double **vals, size_t *nu_out)
{
    const size_t w = p->is_double ? 20 : 10, per = p->is_double ? 4 : 8, nch = p->nch;
    size_t pos = p->data_off, line = p->data_line - 1;
    if (nu_want) {
        vs_status st = text_enough_lines(p, nu_want, per);
        if (st != VS_OK)
            return st;
    }
    size_t cap_rows = nu_want ? nu_want : 1024, rows = 0;
    double *v = malloc(cap_rows * nch * sizeof *v);
    if (!v)
        return vs_error_set(p->err, VS_ERR_MEMORY, "OpenCRG file '%s': out of memory", p->name);
    const char *s;
    size_t n;
    size_t k = 0; /* value index within the current row (kernel: overall) */
    vs_status st = VS_OK;
    while (st == VS_OK && next_data_line(p, &pos, &line, &s, &n)) {
        size_t fields = (n + w - 1) / w;
        /* kernel text: records filled successively */
        size_t want = p->is_long ? (nch - k < per ? nch - k : per) : per;
        if (nu_want && rows >= nu_want) {
            /* kernel text may pad its last record; anything else is extra */
            if (!p->is_long && k == 0)
                break;
            char a[64];
            snprintf(a, sizeof a, "%zu", nu_want);
            st = fail_line(p, VS_ERR_FORMAT, line,
                           "more data rows than the %s given by reference_line_start_u/end_u/"
                           "increment%s", a, NULL);
            break;
        }
        st = text_line_shape(p, s, n, line, pos, nu_want, w, fields, want);
        for (size_t f = 0; f < fields && st == VS_OK; f++) {
            if (rows == cap_rows && (st = text_grow(p, &v, &cap_rows, line)) != VS_OK)
                break;
            size_t c0 = f * w, fw = c0 + w <= n ? w : n - c0;
            double x;
            st = text_field(p, s + c0, fw, line, c0, &x);
            if (st)
                break;
            v[rows * nch + k] = x;
            if (++k == nch) {
                k = 0;
                rows++;
                if (!p->is_long && nu_want && rows == nu_want)
                    break; /* the rest of this record is padding */
            }
        }
    }
    if (st == VS_OK)
        st = text_complete(p, v, rows, k, nu_want, line);
    if (st != VS_OK) {
        free(v);
        return st;
    }
    *vals = v;
    *nu_out = rows;
    return VS_OK;
}

static vs_status read_binary(parser *p, size_t nu_want, double **vals, size_t *nu_out)
{
    const size_t sz = p->is_double ? 8 : 4, nch = p->nch;
    const size_t avail = p->len - p->data_off;
    const size_t row_bytes = p->is_long ? (nch * sz + 79) / 80 * 80 : nch * sz;
    size_t nu = nu_want;
    if (!nu) {
        nu = avail / row_bytes;
        /* kernel formats pad the last 80-byte record with NaN: drop rows that
         * lie wholly in the last record and hold only NaN */
        size_t last_rec = avail >= 80 ? (avail - 1) / 80 * 80 : 0;
        while (nu > 0 && (nu - 1) * row_bytes >= last_rec) {
            const unsigned char *r =
                (const unsigned char *)p->buf + p->data_off + (nu - 1) * row_bytes;
            int all_nan = 1;
            for (size_t c = 0; c < nch && all_nan; c++)
                all_nan = isnan(sz == 8 ? be_f64(r + c * sz) : be_f32(r + c * sz));
            if (!all_nan)
                break;
            nu--;
        }
    }
    if (nu > VS_CRG_MAX_CELLS / nch)
        return vs_error_set(p->err, VS_ERR_FORMAT,
                            "OpenCRG file '%s': %zu rows x %zu channels is more than %u grid cells",
                            p->name, nu, nch, VS_CRG_MAX_CELLS);
    size_t need = p->is_long ? nu * row_bytes : nu * nch * sz;
    if (need > avail)
        return vs_error_set(p->err, VS_ERR_FORMAT,
                            "OpenCRG file '%s' byte %zu: truncated binary data: expected %zu "
                            "values (%zu rows x %zu channels, %s), found %zu",
                            p->name, p->data_off, nu * nch, nu, nch, p->format,
                            p->is_long ? avail / row_bytes * nch +
                                             ((avail % row_bytes) / sz < nch
                                                  ? (avail % row_bytes) / sz
                                                  : nch)
                                       : avail / sz);
    double *v = malloc((nu ? nu : 1) * nch * sizeof *v);
    if (!v)
        return vs_error_set(p->err, VS_ERR_MEMORY, "OpenCRG file '%s': out of memory", p->name);
    const unsigned char *b = (const unsigned char *)p->buf + p->data_off;
    for (size_t r = 0; r < nu; r++)
        for (size_t c = 0; c < nch; c++) {
            const unsigned char *q = b + r * row_bytes + c * sz;
            v[r * nch + c] = sz == 8 ? be_f64(q) : be_f32(q);
            /* NaN marks a missing cell; an infinite, huge (> 1e7) or tiny
             * non-zero (< 1e-30, e.g. subnormal) value is no road quantity in
             * m or rad: most likely bytes in the wrong order */
            double x = v[r * nch + c];
            if (isinf(x) || fabs(x) > 1e7 || (x != 0 && fabs(x) < 1e-30)) {
                free(v);
                return vs_error_set(p->err, VS_ERR_FORMAT,
                                    "OpenCRG file '%s' byte %zu: binary value %g of row %zu, "
                                    "channel %zu is not a road quantity (OpenCRG binary data "
                                    "are big-endian: was the file written little-endian?)",
                                    p->name, p->data_off + (size_t)(q - b), x, r + 1, c + 1);
            }
        }
    *vals = v;
    *nu_out = nu;
    return VS_OK;
}

static int cmp_channel(const void *a, const void *b)
{
    const channel *x = a, *y = b;
    return (x->key > y->key) - (x->key < y->key);
}

/* ------------------------------------------------------------ the grid */

static size_t first_section_line(const parser *p)
{
    for (size_t i = 0; i < p->nch; i++)
        if (p->ch[i].kind == CH_SECTION)
            return p->ch[i].line;
    return 0;
}

/* build: the blocks a file must have, the default format; the
 * number of long sections (at least 2). */
static vs_status check_blocks(parser *p, size_t *nsec_out)
{
    vs_error *err = p->err;
    if (!p->seen_road)
        return vs_error_set(err, VS_ERR_FORMAT, "OpenCRG file '%s': no $ROAD_CRG block",
                            p->name);
    if (!p->seen_kd)
        return vs_error_set(err, VS_ERR_FORMAT, "OpenCRG file '%s': no $KD_DEFINITION block",
                            p->name);
    if (!p->seen_sep)
        return vs_error_set(err, VS_ERR_FORMAT,
                            "OpenCRG file '%s': no '$$$$' separator before the data", p->name);
    if (!p->seen_format) { /* KRBI is the default format */
        memcpy(p->format, "KRBI", 5);
        p->is_long = p->is_double = p->is_text = 0;
    }
    size_t nsec = 0;
    for (size_t i = 0; i < p->nch; i++)
        nsec += p->ch[i].kind == CH_SECTION;
    if (nsec == 0)
        return vs_error_set(err, VS_ERR_FORMAT,
                            "OpenCRG file '%s': no 'D:long section' channels in $KD_DEFINITION",
                            p->name);
    if (nsec < 2)
        return vs_error_set(err, VS_ERR_FORMAT,
                            "OpenCRG file '%s' line %zu: only one long section; at least 2 are "
                            "needed", p->name, first_section_line(p));
    *nsec_out = nsec;
    return VS_OK;
}

/* build: the u axis (start, increment) and, when the header gives
 * its end, the number of rows the data must have (0: whatever it has). */
static vs_status u_axis(parser *p, double *u0_out, double *du_out, size_t *nu_want_out)
{
    vs_error *err = p->err;
    double u0 = p->u_start.set ? p->u_start.value : (p->have_u_line & 1) ? p->u_line_start : 0.0;
    double du = p->u_inc.set ? p->u_inc.value : (p->have_u_line & 2) ? p->u_line_inc : 0.01;
    if (!(du > 0.0)) {
        if (p->u_inc.set)
            return vs_error_set(err, VS_ERR_FORMAT,
                                "OpenCRG file '%s' line %zu: key 'reference_line_increment': "
                                "%g is not positive", p->name, p->u_inc.line, du);
        return vs_error_set(err, VS_ERR_FORMAT,
                            "OpenCRG file '%s': 'U:reference line u' increment %g is not "
                            "positive", p->name, du);
    }
    size_t nu_want = 0;
    if (p->u_end.set) {
        double nf = (p->u_end.value - u0) / du;
        double nr = floor(nf + 0.5);
        if (!(nf >= 1.0 - 1e-3) || nf > 4.0e9 || fabs(nf - nr) > 1e-3)
            return vs_error_set(err, VS_ERR_FORMAT,
                                "OpenCRG file '%s' line %zu: key 'reference_line_end_u' = %.10g: "
                                "(end_u - start_u) / increment = %.6g is not a positive whole "
                                "number of increments",
                                p->name, p->u_end.line, p->u_end.value, nf);
        nu_want = (size_t)nr + 1;
        if (nu_want > VS_CRG_MAX_CELLS / p->nch)
            return vs_error_set(err, VS_ERR_FORMAT,
                                "OpenCRG file '%s': %zu rows x %zu channels is more than %u grid "
                                "cells", p->name, nu_want, p->nch, VS_CRG_MAX_CELLS);
    }
    *u0_out = u0;
    *du_out = du;
    *nu_want_out = nu_want;
    return VS_OK;
}

/* build: the v positions of the sections sorted by key: evenly
 * spaced from the header when the sections are numbered (index
 * definition), else their keys, at least 1e-6 m apart. */
static vs_status v_positions(parser *p, const channel *sec, size_t nsec, double *vpos)
{
    vs_error *err = p->err;
    if (!p->has_index_def) {
        for (size_t i = 0; i < nsec; i++) {
            vpos[i] = sec[i].key;
            if (i && vpos[i] - vpos[i - 1] < 1e-6)
                return vs_error_set(err, VS_ERR_FORMAT,
                                    "OpenCRG file '%s' line %zu: long section at v = %g is closer "
                                    "than 1e-6 m to the one at v = %g",
                                    p->name, sec[i].line, vpos[i], vpos[i - 1]);
        }
        return VS_OK;
    }
    for (size_t i = 0; i < nsec; i++)
        if (sec[i].key != (double)(i + 1))
            return vs_error_set(err, VS_ERR_FORMAT,
                                "OpenCRG file '%s' line %zu: long section number %g: numbers "
                                "must be 1..%zu, each once", p->name, sec[i].line, sec[i].key,
                                nsec);
    double dv = p->v_inc.set ? p->v_inc.value : 0.01;
    if (!(dv > 0.0))
        return vs_error_set(err, VS_ERR_FORMAT,
                            "OpenCRG file '%s' line %zu: key 'long_section_v_increment': %g "
                            "is not positive", p->name, p->v_inc.line, dv);
    double span = (double)(nsec - 1) * dv;
    double vr = p->v_right.set  ? p->v_right.value
                : p->v_left.set ? p->v_left.value - span
                                : -0.5 * span;
    if (p->v_right.set && p->v_left.set && fabs(vr + span - p->v_left.value) > 1e-3 * dv)
        return vs_error_set(err, VS_ERR_FORMAT,
                            "OpenCRG file '%s' line %zu: key 'long_section_v_left' = %g "
                            "disagrees with long_section_v_right + (%zu - 1) * "
                            "long_section_v_increment = %g",
                            p->name, p->v_left.line, p->v_left.value, nsec, vr + span);
    for (size_t i = 0; i < nsec; i++)
        vpos[i] = vr + (double)i * dv;
    return VS_OK;
}

/* build: NaN heights filled (crgLoaderHandleNaNs, mode keep last,
 * offset 0); a cross section with no valid height at all is an error. */
static vs_status fill_nans(parser *p, vs_crg *g)
{
    const size_t nu = g->nu, nsec = g->nv;
    for (size_t iu = 0; iu < nu; iu++) {
        size_t first = nsec;
        for (size_t iv = 0; iv < nsec; iv++)
            if (!isnan(g->z[iv * nu + iu])) {
                first = iv;
                break;
            }
        if (first == nsec)
            return vs_error_set(p->err, VS_ERR_FORMAT,
                                "OpenCRG file '%s': cross section %zu (u = %.6g m) has no valid "
                                "height (all %zu long sections NaN)",
                                p->name, iu + 1, g->u_start + (double)iu * g->u_inc, nsec);
        for (size_t iv = 0; iv < nsec; iv++) {
            double *c = &g->z[iv * nu + iu];
            if (isnan(*c)) {
                *c = iv < first ? g->z[first * nu + iu] : g->z[(iv - 1) * nu + iu];
                g->nan_count++;
            }
        }
    }
    return VS_OK;
}

/* build: the banking per row, from its channel or the header's
 * constant (g->bank allocated when either is there). */
static vs_status banking(parser *p, vs_crg *g, const double *vals, int bank_col)
{
    for (size_t iu = 0; iu < g->nu; iu++) {
        double b = bank_col >= 0 ? vals[iu * p->nch + (size_t)bank_col] : p->b_start.value;
        if (isnan(b))
            return vs_error_set(p->err, VS_ERR_FORMAT,
                                "OpenCRG file '%s': channel 'reference line banking' is NaN "
                                "at row %zu (u = %.6g m)", p->name, iu + 1,
                                g->u_start + (double)iu * g->u_inc);
        g->bank[iu] = b;
    }
    return VS_OK;
}

/* build: the reference line's elevation (calcRefLineZ), integrated
 * from its slope channel or constant slope, pinned to the end elevation
 * when the header gives one. */
static vs_status reference_line(parser *p, vs_crg *g, const double *vals, int slope_col)
{
    const size_t nu = g->nu;
    const double du = g->u_inc;
    double z0 = p->z_start.set ? p->z_start.value : 0.0;
    double s0 = p->s_start.set ? p->s_start.value : 0.0;
    double *rz = g->refz;
    if (slope_col < 0 && s0 == 0.0) {
        for (size_t iu = 0; iu < nu; iu++)
            rz[iu] = z0;
        return VS_OK;
    }
    double *slope = malloc(nu * sizeof *slope);
    if (!slope)
        return vs_error_set(p->err, VS_ERR_MEMORY, "OpenCRG file '%s': out of memory", p->name);
    for (size_t iu = 0; iu < nu; iu++) {
        slope[iu] = slope_col >= 0 ? vals[iu * p->nch + (size_t)slope_col] : s0;
        if (iu > 0 && isnan(slope[iu])) { /* the first value is never used */
            free(slope);
            return vs_error_set(p->err, VS_ERR_FORMAT,
                                "OpenCRG file '%s': channel 'reference line slope' is NaN at "
                                "row %zu (u = %.6g m)", p->name, iu + 1,
                                g->u_start + (double)iu * du);
        }
    }
    if (p->z_end.set) {
        rz[nu - 1] = p->z_end.value;
        for (size_t i = nu - 1; i > 0; i--)
            rz[i - 1] = rz[i] - slope[i] * du;
        rz[0] = z0;
        for (size_t i = 0; i + 2 < nu; i++) {
            double frac = (double)i / (double)(nu - 1);
            rz[i + 1] = (1.0 - frac) * (rz[i] + slope[i + 1] * du) + frac * rz[i + 1];
        }
    } else {
        rz[0] = z0;
        for (size_t i = 0; i + 1 < nu; i++)
            rz[i + 1] = rz[i] + slope[i + 1] * du;
    }
    free(slope);
    return VS_OK;
}

/* build: the grid itself — the section columns of the data rows
 * copied into g->z section by section; refz and bank allocated for
 * banking() and reference_line(). Takes vpos. */
static vs_status grid_new(parser *p, const channel *sec, size_t nsec, const double *vals,
                          size_t nu, double u0, double du, double *vpos, int has_bank,
                          vs_crg **out)
{
    vs_crg *g = calloc(1, sizeof *g);
    if (!g) {
        free(vpos);
        return vs_error_set(p->err, VS_ERR_MEMORY, "OpenCRG file '%s': out of memory", p->name);
    }
    g->nu = nu;
    g->nv = nsec;
    g->u_start = u0;
    g->u_inc = du;
    g->v = vpos;
    g->z = malloc(nu * nsec * sizeof *g->z);
    g->refz = malloc(nu * sizeof *g->refz);
    if (has_bank)
        g->bank = malloc(nu * sizeof *g->bank);
    if (!g->z || !g->refz || (has_bank && !g->bank)) {
        vs_crg_free(g);
        return vs_error_set(p->err, VS_ERR_MEMORY, "OpenCRG file '%s': out of memory for %zu x %zu",
                            p->name, nu, nsec);
    }
    for (size_t iv = 0; iv < nsec; iv++) {
        size_t col = sec[iv].column;
        double *z = g->z + iv * nu;
        for (size_t iu = 0; iu < nu; iu++)
            z[iu] = vals[iu * p->nch + col];
    }
    *out = g;
    return VS_OK;
}

/* The grid from a parsed header and its data: the phases above in order. */
static vs_status build(parser *p, vs_crg **out)
{
    vs_error *err = p->err;
    size_t nsec = 0, nu_want = 0;
    double u0 = 0, du = 0;
    vs_status st = check_blocks(p, &nsec);
    if (st == VS_OK)
        st = u_axis(p, &u0, &du, &nu_want);
    if (st != VS_OK)
        return st;

    /* the v axis: sections sorted by key */
    channel *sec = malloc(nsec * sizeof *sec);
    double *vpos = malloc(nsec * sizeof *vpos);
    if (!sec || !vpos) {
        free(sec);
        free(vpos);
        return vs_error_set(err, VS_ERR_MEMORY, "OpenCRG file '%s': out of memory", p->name);
    }
    for (size_t i = 0, k = 0; i < p->nch; i++)
        if (p->ch[i].kind == CH_SECTION)
            sec[k++] = p->ch[i];
    qsort(sec, nsec, sizeof *sec, cmp_channel);
    st = v_positions(p, sec, nsec, vpos);
    if (st != VS_OK) {
        free(vpos);
        free(sec);
        return st;
    }

    /* the data rows */
    double *vals = NULL;
    size_t nu = 0;
    st = p->is_text ? read_text(p, nu_want, &vals, &nu) : read_binary(p, nu_want, &vals, &nu);
    if (st == VS_OK && nu < 2)
        st = vs_error_set(err, VS_ERR_FORMAT,
                          "OpenCRG file '%s' line %zu: %zu data rows; at least 2 are needed",
                          p->name, p->data_line, nu);
    if (st != VS_OK) {
        free(vals);
        free(vpos);
        free(sec);
        return st;
    }

    int slope_col = -1, bank_col = -1;
    for (size_t i = 0; i < p->nch; i++) {
        if (p->ch[i].kind == CH_SLOPE)
            slope_col = (int)i;
        if (p->ch[i].kind == CH_BANK)
            bank_col = (int)i;
    }
    int has_bank = bank_col >= 0 || (p->b_start.set && p->b_start.value != 0.0);
    vs_crg *g = NULL;
    st = grid_new(p, sec, nsec, vals, nu, u0, du, vpos, has_bank, &g); /* takes vpos */
    if (st == VS_OK)
        st = fill_nans(p, g);
    if (st == VS_OK && has_bank)
        st = banking(p, g, vals, bank_col);
    if (st == VS_OK)
        st = reference_line(p, g, vals, slope_col);
    free(vals);
    free(sec);
    if (st != VS_OK) {
        vs_crg_free(g);
        return st;
    }
    *out = g;
    return VS_OK;
}

/* -------------------------------------------------------------- public */

vs_status vs_crg_parse(const char *buf, size_t len, const char *name, vs_crg **out,
                       vs_error *err)
{
    if (out)
        *out = NULL;
    if (!name)
        name = "(buffer)";
    if (!out || (!buf && len))
        return vs_error_set(err, VS_ERR_INPUT, "OpenCRG file '%s': no buffer or output given",
                            name);
    parser p;
    memset(&p, 0, sizeof p);
    p.buf = buf ? buf : "";
    p.len = len;
    p.name = name;
    p.err = err;
    vs_status st = parse_header(&p);
    if (!st)
        st = build(&p, out);
    free(p.ch);
    return st;
}

vs_status vs_crg_load(const char *path, vs_crg **out, vs_error *err)
{
    if (out)
        *out = NULL;
    if (!path || !out)
        return vs_error_set(err, VS_ERR_INPUT, "OpenCRG file: no path or output given");
    FILE *f = fopen(path, "rb");
    if (!f)
        return vs_error_set(err, VS_ERR_IO, "OpenCRG file '%s': cannot open: %s", path,
                            strerror(errno));
    size_t cap = 1 << 16, len = 0;
    char *buf = malloc(cap);
    vs_status st = VS_OK;
    if (!buf) {
        fclose(f);
        return vs_error_set(err, VS_ERR_MEMORY, "OpenCRG file '%s': out of memory", path);
    }
    for (;;) {
        if (len == cap) {
            if (cap > ((size_t)1 << 34)) {
                st = vs_error_set(err, VS_ERR_FORMAT, "OpenCRG file '%s': larger than 16 GiB",
                                  path);
                break;
            }
            char *b = realloc(buf, 2 * cap);
            if (!b) {
                st = vs_error_set(err, VS_ERR_MEMORY, "OpenCRG file '%s': out of memory", path);
                break;
            }
            buf = b;
            cap *= 2;
        }
        size_t n = fread(buf + len, 1, cap - len, f);
        len += n;
        if (n == 0) {
            if (ferror(f))
                st = vs_error_set(err, VS_ERR_IO, "OpenCRG file '%s': read error: %s", path,
                                  strerror(errno));
            break;
        }
    }
    fclose(f);
    if (!st)
        st = vs_crg_parse(buf, len, path, out, err);
    free(buf);
    return st;
}

void vs_crg_free(vs_crg *crg)
{
    if (!crg)
        return;
    free(crg->v);
    free(crg->z);
    free(crg->refz);
    free(crg->bank);
    free(crg);
}

size_t vs_crg_nu(const vs_crg *crg) { return crg ? crg->nu : 0; }
size_t vs_crg_nv(const vs_crg *crg) { return crg ? crg->nv : 0; }
double vs_crg_u_start(const vs_crg *crg) { return crg ? crg->u_start : NAN; }
double vs_crg_u_increment(const vs_crg *crg) { return crg ? crg->u_inc : NAN; }
size_t vs_crg_nan_count(const vs_crg *crg) { return crg ? crg->nan_count : 0; }

double vs_crg_v(const vs_crg *crg, size_t iv)
{
    return crg && iv < crg->nv ? crg->v[iv] : NAN;
}

double vs_crg_grid(const vs_crg *crg, size_t iu, size_t iv)
{
    return crg && iu < crg->nu && iv < crg->nv ? crg->z[iv * crg->nu + iu] : NAN;
}

double vs_crg_refz(const vs_crg *crg, size_t iu)
{
    return crg && iu < crg->nu ? crg->refz[iu] : NAN;
}

double vs_crg_opencrg_offset(const vs_crg *crg)
{
    if (!crg)
        return NAN;
    double z = crg->z[0] + crg->refz[0]; /* row 0 of section 0 (v_right) */
    if (crg->bank)
        z += crg->bank[0] * crg->v[0];
    return -z;
}

/* Adds w * section(v) to y (x filled by the caller). */
static vs_status accumulate(const vs_crg *g, double v, double w, double *y, vs_error *err)
{
    double vr = g->v[0], vl = g->v[g->nv - 1];
    if (!(v >= vr - BORDER_TOL && v <= vl + BORDER_TOL))
        return vs_error_set(err, VS_ERR_INPUT,
                            "OpenCRG section: v = %g m is outside the road's range [%g, %g] m",
                            v, vr, vl);
    if (v < vr)
        v = vr;
    if (v > vl)
        v = vl;
    size_t lo = 0, hi = g->nv - 1; /* v[lo] <= v <= v[hi] */
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (g->v[mid] <= v)
            lo = mid;
        else
            hi = mid;
    }
    double f = (v - g->v[lo]) / (g->v[hi] - g->v[lo]);
    const double *a = g->z + lo * g->nu, *b = g->z + hi * g->nu;
    for (size_t i = 0; i < g->nu; i++) {
        double z = a[i] + f * (b[i] - a[i]) + g->refz[i];
        if (g->bank)
            z += g->bank[i] * v;
        y[i] += w * z;
    }
    return VS_OK;
}

static vs_status section_combo(const vs_crg *crg, const double *vs, int nvs, vs_profile *out,
                               vs_error *err)
{
    if (!crg || !out)
        return vs_error_set(err, VS_ERR_INPUT, "OpenCRG section: no road or output given");
    for (int k = 0; k < nvs; k++)
        if (!isfinite(vs[k]))
            return vs_error_set(err, VS_ERR_INPUT, "OpenCRG section: v = %g m is not finite",
                                vs[k]);
    vs_profile p;
    vs_status st = vs_profile_alloc(&p, crg->nu, err);
    if (st)
        return st;
    for (size_t i = 0; i < crg->nu; i++) {
        p.x[i] = (double)i * crg->u_inc;
        p.y[i] = 0.0;
    }
    for (int k = 0; k < nvs; k++) {
        st = accumulate(crg, vs[k], 1.0 / nvs, p.y, err);
        if (st) {
            vs_profile_free(&p);
            return st;
        }
    }
    *out = p;
    return VS_OK;
}

vs_status vs_crg_section(const vs_crg *crg, double v, vs_profile *out, vs_error *err)
{
    return section_combo(crg, &v, 1, out, err);
}

vs_status vs_crg_section_mean(const vs_crg *crg, double v1, double v2, vs_profile *out,
                              vs_error *err)
{
    double vs[2] = { v1, v2 };
    return section_combo(crg, vs, 2, out, err);
}
