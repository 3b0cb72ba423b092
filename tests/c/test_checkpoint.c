/* test_checkpoint.c — sealed checkpoint rows (src/core/checkpoint.c): the seal
 * is FNV-1a 64 (checked against the published test vectors of Fowler, Noll
 * and Vo), rows read back to the exact doubles written with %a, every kind of
 * damage is refused naming the file and line, and a final row cut mid-line is
 * dropped with keep at the end of the last complete row. */
#include "check.h"
#include "checkpoint.h"

#include <stdlib.h>

static void test_fnv_vectors(void)
{
    /* FNV-1a 64-bit test vectors (http://www.isthe.com/chongo/src/fnv/test_fnv.c) */
    CHECK(vs_checkpoint_hash("", 0) == 0xcbf29ce484222325ULL);
    CHECK(vs_checkpoint_hash("a", 1) == 0xaf63dc4c8601ec8cULL);
    CHECK(vs_checkpoint_hash("foobar", 6) == 0x85944171f73967e8ULL);
    char seal[VS_CHECKPOINT_SEAL_LEN + 1];
    vs_checkpoint_seal("a", 1, seal);
    CHECK(strcmp(seal, "af63dc4c8601ec8c") == 0);
}

/* text = header + sealed rows built from bodies */
static char *sealed(const char *header, const char *const *bodies, int n)
{
    size_t len = strlen(header) + 2;
    for (int i = 0; i < n; i++)
        len += strlen(bodies[i]) + VS_CHECKPOINT_SEAL_LEN + 2;
    char *t = malloc(len), *p = t;
    p += sprintf(p, "%s\n", header);
    for (int i = 0; i < n; i++) {
        char seal[VS_CHECKPOINT_SEAL_LEN + 1];
        vs_checkpoint_seal(bodies[i], strlen(bodies[i]), seal);
        p += sprintf(p, "%s,%s\n", bodies[i], seal);
    }
    return t;
}

static const vs_checkpoint_layout OPT = {"evaluation,x_exact,F,g_exact,X1,X2,objective,C1,check", 1, 2, 2, 3, 4, 1};
static const char *const ROWS[] = {"1,0x1p+0 0x1p+0,0x1.9282d7ff1d6f8p+5,-0x1.031c67c1e4a98p+15,1,1,50.3,-33166",
                                   "2,0x1.0cccccccccccdp+0 0x1p+0,0x1.94719a7d98636p+5,-0x1p+15,1.05,1,50.5,-32768",
                                   "3,0x1p-1 0x1p+1,-inf,0x0p+0,0.5,2,-inf,0"};

static void test_rows_read_back(void)
{
    char *t = sealed(OPT.header, ROWS, 3);
    vs_checkpoint cp;
    vs_error err = {0};
    CHECK(vs_checkpoint_read(t, strlen(t), "h.csv", &OPT, &cp, &err) == VS_OK);
    CHECK(cp.n == 3 && !cp.cut && cp.keep == strlen(t));
    CHECK(cp.x[0] == 1.0 && cp.x[1] == 1.0 && cp.x[2] == 1.05 && cp.x[4] == 0.5 && cp.x[5] == 2.0);
    CHECK(cp.f[0] == 0x1.9282d7ff1d6f8p+5 && cp.f[2] == -INFINITY); /* exact bits, not rounded */
    CHECK(cp.g[0] == -0x1.031c67c1e4a98p+15 && cp.g[1] == -32768.0 && cp.g[2] == 0.0);
    vs_checkpoint_free(&cp);
    /* a final row cut mid-line: dropped, keep = the end of row 2 */
    size_t full = strlen(t), cut_at = full - 10;
    CHECK(vs_checkpoint_read(t, cut_at, "h.csv", &OPT, &cp, &err) == VS_OK);
    CHECK(cp.n == 2 && cp.cut);
    CHECK(cp.keep == full - (strlen(ROWS[2]) + VS_CHECKPOINT_SEAL_LEN + 2));
    vs_checkpoint_free(&cp);
    /* no text, or a header cut: no rows, nothing kept */
    CHECK(vs_checkpoint_read("", 0, "h.csv", &OPT, &cp, &err) == VS_OK && cp.n == 0 && cp.keep == 0 && !cp.cut);
    CHECK(vs_checkpoint_read("evalu", 5, "h.csv", &OPT, &cp, &err) == VS_OK && cp.n == 0 && cp.keep == 0 && cp.cut);
    free(t);
}

static void refused(char *t, const char *fragment)
{
    vs_checkpoint cp;
    vs_error err = {0};
    vs_status s = vs_checkpoint_read(t, strlen(t), "h.csv", &OPT, &cp, &err);
    CHECK(s == VS_ERR_FORMAT);
    CHECK_CONTAINS(err.message, fragment);
    CHECK(cp.n == 0 && cp.x == NULL && cp.f == NULL && cp.g == NULL);
    free(t);
}

static void test_damage_refused(void)
{
    char *t = sealed(OPT.header, ROWS, 3);
    char *p = strstr(t, "p+5"); /* one exponent digit of F in row 1 */
    p[2] = '6';
    refused(t, "h.csv line 2: the row's seal does not verify");

    t = sealed("another,header", ROWS, 3);
    refused(t, "h.csv line 1: the header is not this study's");

    const char *const skipped[] = {ROWS[0], ROWS[2]};
    refused(sealed(OPT.header, skipped, 2), "h.csv line 3: the evaluation number is out of sequence");

    const char *const short_x[] = {"1,0x1p+0,0x1p+0,0x1p+0,1,1,1,1"};
    refused(sealed(OPT.header, short_x, 1), "line 2: the design point X is not readable");
    const char *const nan_f[] = {"1,0x1p+0 0x1p+0,nan,0x1p+0,1,1,1,1"};
    refused(sealed(OPT.header, nan_f, 1), "line 2: the objective F is not readable");
    const char *const inf_x[] = {"1,0x1p+0 inf,0x1p+0,0x1p+0,1,1,1,1"};
    refused(sealed(OPT.header, inf_x, 1), "line 2: the design point X is not finite");
    const char *const junk_g[] = {"1,0x1p+0 0x1p+0,0x1p+0,0x1p+0x,1,1,1,1"};
    refused(sealed(OPT.header, junk_g, 1), "line 2: the constraint values are not readable");
    const char *const two_spaces[] = {"1,0x1p+0  0x1p+0,0x1p+0,0x1p+0,1,1,1,1"};
    refused(sealed(OPT.header, two_spaces, 1), "line 2: the design point X is not readable");
    const char *const zero[] = {"01,0x1p+0 0x1p+0,0x1p+0,0x1p+0,1,1,1,1"};
    refused(sealed(OPT.header, zero, 1), "out of sequence");

    char *bare = malloc(64);
    sprintf(bare, "%s\n1,2,3\n", OPT.header); /* no seal at all */
    refused(bare, "line 2: the row's seal does not verify");
}

static void test_bad_layout(void)
{
    vs_checkpoint cp;
    vs_error err = {0};
    vs_checkpoint_layout bad = OPT;
    bad.n_x = 0;
    CHECK(vs_checkpoint_read("x\n", 2, "h.csv", &bad, &cp, &err) == VS_ERR_INPUT);
    bad = OPT;
    bad.x_cell = 1; /* the counter's cell */
    CHECK(vs_checkpoint_read("x\n", 2, "h.csv", &bad, &cp, &err) == VS_ERR_INPUT);
}

int main(void)
{
    test_fnv_vectors();
    test_rows_read_back();
    test_damage_refused();
    test_bad_layout();
    return check_summary("test_checkpoint");
}
