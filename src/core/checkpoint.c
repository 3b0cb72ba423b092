/* checkpoint.c — reading and verifying sealed checkpoint rows (checkpoint.h). */
#include "checkpoint.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define MAX_CELLS_INDEX 100000 /* a layout naming a cell beyond this is a caller's mistake */
#define MAX_TOKEN 64           /* "%a" of a double is at most 24 characters */

uint64_t vs_checkpoint_hash(const void *data, size_t len)
{
    const unsigned char *p = data;
    uint64_t h = 14695981039346656037ULL;
    for (size_t i = 0; i < len; i++) {
        h ^= p[i];
        h *= 1099511628211ULL;
    }
    return h;
}

void vs_checkpoint_seal(const char *body, size_t len, char out[VS_CHECKPOINT_SEAL_LEN + 1])
{
    static const char digits[] = "0123456789abcdef";
    uint64_t h = vs_checkpoint_hash(body, len);
    for (int i = VS_CHECKPOINT_SEAL_LEN - 1; i >= 0; i--) {
        out[i] = digits[h & 0xf];
        h >>= 4;
    }
    out[VS_CHECKPOINT_SEAL_LEN] = '\0';
}

void vs_checkpoint_free(vs_checkpoint *cp)
{
    if (!cp)
        return;
    free(cp->x);
    free(cp->f);
    free(cp->g);
    memset(cp, 0, sizeof *cp);
}

/* ---- phases of one row ------------------------------------------------------ */

typedef struct {
    const char *s;
    size_t len;
} span;

/* The seal: the row ends in ",<16 lowercase hex digits>" that equal the hash
 * of everything before that comma. *body gets the part before it. */
static int seal_verifies(span line, span *body)
{
    if (line.len < VS_CHECKPOINT_SEAL_LEN + 1)
        return 0;
    size_t at = line.len - VS_CHECKPOINT_SEAL_LEN - 1;
    if (line.s[at] != ',')
        return 0;
    char want[VS_CHECKPOINT_SEAL_LEN + 1];
    vs_checkpoint_seal(line.s, at, want);
    if (memcmp(line.s + at + 1, want, VS_CHECKPOINT_SEAL_LEN) != 0)
        return 0;
    body->s = line.s;
    body->len = at;
    return 1;
}

/* Cell `index` (1-based) of a comma-separated body; 0 when there are fewer. */
static int cell(span body, int index, span *out)
{
    size_t start = 0;
    int k = 1;
    for (size_t i = 0; i <= body.len; i++) {
        if (i == body.len || body.s[i] == ',') {
            if (k == index) {
                out->s = body.s + start;
                out->len = i - start;
                return 1;
            }
            k++;
            start = i + 1;
        }
    }
    return 0;
}

/* One number of a cell: the whole token must be read; NaN is never a value
 * a study wrote (its objective and constraints refuse NaN). */
static int parse_number(const char *s, size_t len, double *out)
{
    char buf[MAX_TOKEN];
    if (len == 0 || len >= sizeof buf)
        return 0;
    memcpy(buf, s, len);
    buf[len] = '\0';
    if (buf[0] == ' ' || buf[0] == '\t' || buf[0] == '\n' || buf[0] == '\r' || buf[0] == '\v' ||
        buf[0] == '\f')
        return 0;
    char *end = NULL;
    double v = strtod(buf, &end);
    if (end != buf + len || isnan(v))
        return 0;
    *out = v;
    return 1;
}

/* Exactly `count` numbers one space apart (count 0: an empty cell). */
static int parse_list(span c, int count, double *out)
{
    if (count == 0)
        return c.len == 0;
    size_t start = 0;
    int k = 0;
    for (size_t i = 0; i <= c.len; i++) {
        if (i == c.len || c.s[i] == ' ') {
            if (k >= count || !parse_number(c.s + start, i - start, &out[k]))
                return 0;
            k++;
            start = i + 1;
        }
    }
    return k == count;
}

static int parse_counter(span c, size_t want)
{
    if (c.len == 0 || c.len > 19)
        return 0;
    size_t v = 0;
    for (size_t i = 0; i < c.len; i++) {
        if (c.s[i] < '0' || c.s[i] > '9')
            return 0;
        v = v * 10 + (size_t)(c.s[i] - '0');
    }
    return v == want && c.s[0] != '0';
}

/* ---- growing the output ------------------------------------------------------- */

static int grow(vs_checkpoint *cp, size_t *cap, const vs_checkpoint_layout *lay)
{
    if (cp->n < *cap)
        return 1;
    size_t cap2 = *cap ? 2 * *cap : 64;
    size_t nx = (size_t)lay->n_x, ng = (size_t)lay->n_g;
    if (cap2 > SIZE_MAX / sizeof(double) / (nx > ng ? nx : ng + 1))
        return 0;
    double *x = realloc(cp->x, cap2 * nx * sizeof *x);
    if (!x)
        return 0;
    cp->x = x;
    double *f = realloc(cp->f, cap2 * sizeof *f);
    if (!f)
        return 0;
    cp->f = f;
    if (ng) {
        double *g = realloc(cp->g, cap2 * ng * sizeof *g);
        if (!g)
            return 0;
        cp->g = g;
    }
    *cap = cap2;
    return 1;
}

static int layout_ok(const vs_checkpoint_layout *l)
{
    if (!l || !l->header || l->n_x < 1 || l->n_x > MAX_CELLS_INDEX || l->n_g < 0 ||
        l->n_g > MAX_CELLS_INDEX)
        return 0;
    if (l->x_cell < 1 || l->x_cell > MAX_CELLS_INDEX || l->f_cell < 1 ||
        l->f_cell > MAX_CELLS_INDEX || l->g_cell < 0 || l->g_cell > MAX_CELLS_INDEX)
        return 0;
    if (l->n_g > 0 && l->g_cell == 0)
        return 0;
    return !(l->counter && (l->x_cell == 1 || l->f_cell == 1 || l->g_cell == 1));
}

/* ---- the file ------------------------------------------------------------------ */

static vs_status row_error(vs_checkpoint *cp, vs_error *err, const char *name, size_t line_no,
                           const char *what)
{
    vs_checkpoint_free(cp);
    return vs_error_set(err, VS_ERR_FORMAT, "%s line %zu: %s: the checkpoint cannot be trusted",
                        name, line_no, what);
}

vs_status vs_checkpoint_read(const char *text, size_t len, const char *name,
                             const vs_checkpoint_layout *layout, vs_checkpoint *cp,
                             vs_error *err)
{
    if (!cp)
        return vs_error_set(err, VS_ERR_INPUT, "checkpoint: no output given");
    memset(cp, 0, sizeof *cp);
    if (!name)
        name = "checkpoint";
    if (!layout_ok(layout))
        return vs_error_set(err, VS_ERR_INPUT, "%s: invalid checkpoint layout", name);
    if (!text && len)
        return vs_error_set(err, VS_ERR_INPUT, "%s: no text given", name);
    const char *nl = len ? memchr(text, '\n', len) : NULL;
    if (!nl) { /* nothing, or a header cut mid-line: no rows yet */
        cp->cut = len > 0;
        return VS_OK;
    }
    size_t hlen = (size_t)(nl - text);
    if (hlen != strlen(layout->header) || memcmp(text, layout->header, hlen) != 0)
        return row_error(cp, err, name, 1, "the header is not this study's");
    size_t pos = hlen + 1, cap = 0, line_no = 1;
    cp->keep = pos;
    while (pos < len) {
        line_no++;
        const char *end = memchr(text + pos, '\n', len - pos);
        if (!end) { /* a write stopped mid-row: drop it, the caller truncates */
            cp->cut = 1;
            break;
        }
        span line = {text + pos, (size_t)(end - (text + pos))}, body, c;
        if (!seal_verifies(line, &body))
            return row_error(cp, err, name, line_no,
                             "the row's seal does not verify (it was changed after it was "
                             "written, or is damaged)");
        if (!grow(cp, &cap, layout)) {
            vs_checkpoint_free(cp);
            return vs_error_set(err, VS_ERR_MEMORY, "%s: out of memory at line %zu", name,
                                line_no);
        }
        size_t r = cp->n;
        if (layout->counter && !(cell(body, 1, &c) && parse_counter(c, r + 1)))
            return row_error(cp, err, name, line_no, "the evaluation number is out of sequence");
        double *x = cp->x + r * (size_t)layout->n_x;
        if (!(cell(body, layout->x_cell, &c) && parse_list(c, layout->n_x, x)))
            return row_error(cp, err, name, line_no, "the design point X is not readable");
        for (int k = 0; k < layout->n_x; k++)
            if (!isfinite(x[k]))
                return row_error(cp, err, name, line_no, "the design point X is not finite");
        if (!(cell(body, layout->f_cell, &c) && parse_list(c, 1, cp->f + r)))
            return row_error(cp, err, name, line_no, "the objective F is not readable");
        if (layout->g_cell &&
            !(cell(body, layout->g_cell, &c) &&
              parse_list(c, layout->n_g, layout->n_g ? cp->g + r * (size_t)layout->n_g : NULL)))
            return row_error(cp, err, name, line_no, "the constraint values are not readable");
        cp->n = r + 1;
        pos = (size_t)(end - text) + 1;
        cp->keep = pos;
    }
    return VS_OK;
}
