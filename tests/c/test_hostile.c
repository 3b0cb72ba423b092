/* test_hostile.c — the hostile-input table, C half: inputs that must never
 * crash the core or give a quiet wrong number, each row asserting the exact
 * vs_status class and that the message names the file and line (or byte),
 * or the field by its path.
 *
 * Tables, one row per case: characteristics, road text (a buffer named
 * "hostile.txt", and files), OpenCRG files (buffers named by the row, files
 * for I/O errors; binary data written here), vehicles (each row edits a valid
 * vehicle), run options, and diverging or unsolvable simulations. The Lua
 * half (tests/lua/test_hostile.lua) covers what only the Lua layer sees:
 * table shapes and types, vehicle files, studies and checkpoints. Big inputs
 * (10^6 road points) are generated here, never stored. */
#define _POSIX_C_SOURCE 200809L
#include "check.h"
#include "scratch.h"
#include "crg.h"
#include "run.h"
#include "vehicles.h"

#include <float.h>
#include <stdint.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

static int rows_total = 0;

static void report(const char *category, int rows)
{
    printf("  %-28s %3d rows\n", category, rows);
    rows_total += rows;
}

/* status as a word, for failure messages */
static const char *st(vs_status s) { return s == VS_OK ? "ok" : vs_status_name(s); }

static void expect(const char *row, vs_status got, vs_status want, const char *msg,
                   const char *f1, const char *f2)
{
    CHECK(got == want);
    if (got != want)
        fprintf(stderr, "  row '%s': got %s, want %s: %s\n", row, st(got), st(want), msg);
    if (want != VS_OK) {
        if (f1)
            CHECK_CONTAINS(msg, f1);
        if (f2)
            CHECK_CONTAINS(msg, f2);
        if ((f1 && !strstr(msg, f1)) || (f2 && !strstr(msg, f2)))
            fprintf(stderr, "  (row '%s')\n", row);
    }
}

/* ---- characteristics ------------------------------------------------------ */

#define XS_OK {-0.3, -0.2, -0.1, 0.1, 0.2, 0.3}
#define C_OK {1e5, 1e5, 1e5, 1e5, 1e5, 1e5}

static const struct charac_row {
    const char *name;
    double x[6], c[6];
    vs_status want;
    const char *f1, *f2;
} charac_rows[] = {
    {"unordered x1 > x2", {-0.1, -0.2, -0.05, 0.1, 0.2, 0.3}, C_OK, VS_ERR_INPUT, "spring: ", "x1 = -0.1 >= x2 = -0.2"},
    {"equal abscissas", {-0.3, -0.2, -0.2, 0.1, 0.2, 0.3}, C_OK, VS_ERR_INPUT, "spring: ", "x2 = -0.2 >= x3"},
    {"x3 not negative", {-0.3, -0.2, 0.0, 0.1, 0.2, 0.3}, C_OK, VS_ERR_INPUT, "spring: ", "x3 = 0 must be < 0"},
    {"x4 not positive", {-0.3, -0.2, -0.1, -0.05, 0.2, 0.3}, C_OK, VS_ERR_INPUT, "spring: ", "x4 = -0.05 must be > 0"},
    {"descending x", {0.3, 0.2, 0.1, -0.1, -0.2, -0.3}, C_OK, VS_ERR_INPUT, "spring: ", "out of order"},
    {"NaN abscissa", {-0.3, -0.2, -0.1, NAN, 0.2, 0.3}, C_OK, VS_ERR_INPUT, "spring: ", "x4 = nan is not a finite"},
    {"inf abscissa", {-INFINITY, -0.2, -0.1, 0.1, 0.2, 0.3}, C_OK, VS_ERR_INPUT, "spring: ", "x1 = -inf"},
    {"NaN slope", XS_OK, {1e5, 1e5, NAN, 1e5, 1e5, 1e5}, VS_ERR_INPUT, "spring: ", "c3 = nan is not a finite"},
    {"inf slope", XS_OK, {1e5, 1e5, 1e5, 1e5, 1e5, INFINITY}, VS_ERR_INPUT, "spring: ", "c6 = inf"},
    {"negative slopes are allowed", XS_OK, {-1e5, -1e5, -1e5, -1e5, -1e5, -1e5}, VS_OK, NULL, NULL},
};

static void test_characteristics(void)
{
    int n = 0;
    for (size_t i = 0; i < sizeof charac_rows / sizeof *charac_rows; i++, n++) {
        const struct charac_row *r = &charac_rows[i];
        vs_charac ch;
        vs_error e = {0};
        expect(r->name, vs_charac_init(&ch, r->x, r->c, "spring", &e), r->want, e.message, r->f1, r->f2);
    }
    /* a linear characteristic of non-positive span */
    vs_charac ch;
    vs_error e = {0};
    expect("linear span 0", vs_charac_linear(&ch, 1e5, 0, &e), VS_ERR_INPUT, e.message, "span = 0", NULL);
    expect("linear k NaN", vs_charac_linear(&ch, NAN, 0.2, &e), VS_ERR_INPUT, e.message, "k = nan", NULL);
    n += 2;
    report("characteristics", n);
}

/* ---- road text ------------------------------------------------------------ */

/* Parse text as "hostile.txt"; want_read the reader's status; when it reads,
 * build a route (dup policy) and want_route its status. */
static const struct road_row {
    const char *name, *text;
    vs_status want_read, want_route;
    vs_route_duplicates dup;
    const char *f1, *f2;
} road_rows[] = {
    {"empty", "", VS_ERR_FORMAT, VS_OK, VS_ROUTE_NUDGE, "hostile.txt: no road points", NULL},
    {"only comments and blanks", "# x y\n\n   \n\t# none\n", VS_ERR_FORMAT, VS_OK, VS_ROUTE_NUDGE, "hostile.txt: no road points", NULL},
    {"one point", "0 0\n", VS_OK, VS_ERR_INPUT, VS_ROUTE_NUDGE, "hostile.txt: 1 point, a road needs at least 3", NULL},
    {"two points", "0 0\n1 0\n", VS_OK, VS_ERR_INPUT, VS_ROUTE_NUDGE, "hostile.txt: 2 points", NULL},
    {"unsorted with duplicates, refused", "5 0\n1 0\n3 0.1\n1 0.2\n", VS_OK, VS_ERR_INPUT, VS_ROUTE_REFUSE, "hostile.txt: x = 1 appears more than once with different heights", "(line 2) and y = 0.2 (line 4)"},
    {"non-numeric y", "0 0\n1 abc\n2 0\n", VS_ERR_FORMAT, VS_OK, VS_ROUTE_NUDGE, "hostile.txt:2:", "\"1 abc\""},
    {"non-numeric x", "0 0\n1 0\nx 0\n", VS_ERR_FORMAT, VS_OK, VS_ROUTE_NUDGE, "hostile.txt:3:", NULL},
    {"one number", "0 0\n1\n2 0\n", VS_ERR_FORMAT, VS_OK, VS_ROUTE_NUDGE, "hostile.txt:2:", "1 field where line 1 has 2"},
    {"three numbers", "0 0 0\n", VS_ERR_FORMAT, VS_OK, VS_ROUTE_NUDGE, "hostile.txt:1:", NULL},
    {"two commas", "0,,0\n", VS_ERR_FORMAT, VS_OK, VS_ROUTE_NUDGE, "hostile.txt:1:", NULL},
    {"nan", "0 0\n1 nan\n2 0\n", VS_ERR_FORMAT, VS_OK, VS_ROUTE_NUDGE, "hostile.txt:2:", NULL},
    {"inf", "0 0\n1 0\ninf 0\n", VS_ERR_FORMAT, VS_OK, VS_ROUTE_NUDGE, "hostile.txt:3:", NULL},
    {"overflow 1e400", "0 0\n1 1e400\n2 0\n", VS_ERR_FORMAT, VS_OK, VS_ROUTE_NUDGE, "hostile.txt:2:", NULL},
    {"huge value 1e9 m", "0 0\n1e9 0\n2e9 0\n", VS_OK, VS_ERR_INPUT, VS_ROUTE_NUDGE, "hostile.txt: point 2", "not a road"},
    {"huge height", "0 0\n1 5e8\n2 0\n", VS_OK, VS_ERR_INPUT, VS_ROUTE_NUDGE, "hostile.txt: point 2", "not a road"},
    {"a 70-character number", "0 0\n1 0.000000000000000000000000000000000000000000000000000000000000000000001\n2 0\n", VS_ERR_FORMAT, VS_OK, VS_ROUTE_NUDGE, "hostile.txt:2:", NULL},
    {"control bytes", "0 0\n\001\002\003 4\n", VS_ERR_FORMAT, VS_OK, VS_ROUTE_NUDGE, "hostile.txt:2:", "\"??? 4\""},
    {"trailing garbage", "0 0\n1 0 zz\n", VS_ERR_FORMAT, VS_OK, VS_ROUTE_NUDGE, "hostile.txt:2:", NULL},
    {"CRLF and comments are fine", "0 0\r\n1,0.1 # c\r\n2\t0\r\n", VS_OK, VS_OK, VS_ROUTE_REFUSE, NULL, NULL},
    {"last line without newline", "0 0\n1 0\n2 0", VS_OK, VS_OK, VS_ROUTE_REFUSE, NULL, NULL},
};


static void test_roads(void)
{
    int n = 0;
    for (size_t i = 0; i < sizeof road_rows / sizeof *road_rows; i++, n++) {
        const struct road_row *r = &road_rows[i];
        size_t len = strlen(r->text);
        char *buf = malloc(len ? len : 1); /* exact size: no terminating NUL to lean on */
        memcpy(buf, r->text, len);
        vs_profile p;
        vs_error e = {0};
        vs_status s = vs_profile_parse_text(buf, len, "hostile.txt", &p, &e);
        free(buf);
        if (r->want_read != VS_OK) {
            expect(r->name, s, r->want_read, e.message, r->f1, r->f2);
            CHECK(p.n == 0 && p.x == NULL);
            continue;
        }
        expect(r->name, s, VS_OK, e.message, NULL, NULL);
        vs_route *rt = NULL;
        s = vs_route_from_profile(&rt, &p, r->dup, "hostile.txt", &e);
        expect(r->name, s, r->want_route, e.message, r->f1, r->f2);
        CHECK((rt == NULL) == (s != VS_OK));
        vs_route_free(rt);
        vs_profile_free(&p);
    }

    /* unsorted with duplicates, nudged: sorted, the repeat moved 1 µm forward */
    vs_profile p;
    vs_error e = {0};
    const char *dups = "5 0\n1 0\n3 0.1\n1 0.2\n";
    CHECK(vs_profile_parse_text(dups, strlen(dups), "hostile.txt", &p, &e) == VS_OK);
    vs_route *rt = NULL;
    expect("unsorted with duplicates, nudged", vs_route_from_profile(&rt, &p, VS_ROUTE_NUDGE, "hostile.txt", &e),
           VS_OK, e.message, NULL, NULL);
    if (rt) {
        CHECK(rt->n == 4 && rt->nudged == 1);
        CHECK_NEAR(rt->x[0], 1.0, 0.0);
        CHECK_NEAR(rt->x[1], 1.0 + 1e-6, 1e-15);
        CHECK_NEAR(rt->y[1], 0.2, 0.0); /* file order kept among equal x */
        CHECK_NEAR(rt->x[3], 5.0, 0.0);
    }
    vs_route_free(rt);
    vs_profile_free(&p);
    n++;

    /* files: missing, a directory, and 10^6 points generated here */
    vs_status s = vs_profile_read_text("/nonexistent/road.txt", &p, &e);
    expect("missing file", s, VS_ERR_IO, e.message, "'/nonexistent/road.txt'", "No such file");
    s = vs_profile_read_text(tmpdir, &p, &e);
    expect("a directory", s, VS_ERR_IO, e.message, tmpdir, NULL);
    n += 2;

    const size_t N = 1000000;
    size_t cap = N * 32 + 64, len = 0;
    char *big = malloc(cap);
    for (size_t i = 0; i < N; i++)
        len += (size_t)snprintf(big + len, cap - len, "%.3f %.6f\n", 0.01 * (double)i,
                                0.01 * sin(0.05 * (double)i));
    const char *path = write_file("million.txt", big, len);
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    s = vs_profile_read_text(path, &p, &e);
    expect("10^6 points", s, VS_OK, e.message, NULL, NULL);
    rt = NULL;
    if (s == VS_OK) {
        CHECK(p.n == N);
        s = vs_route_from_profile(&rt, &p, VS_ROUTE_REFUSE, path, &e);
        expect("10^6 points route", s, VS_OK, e.message, NULL, NULL);
        if (rt) {
            double h = vs_route_height(rt, NULL, 0.01 * 777777.5);
            CHECK_NEAR(h, 0.01 * sin(0.05 * 777777.5), 2e-5);
        }
        vs_route_free(rt);
        vs_profile_free(&p);
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    printf("  10^6-point road read and splined in %.2f s\n",
           (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec));
    /* the same with one bad line at the very end: the message names line 10^6 + 1 */
    len += (size_t)snprintf(big + len, cap - len, "10000.5 oops\n");
    path = write_file("million_bad.txt", big, len);
    s = vs_profile_read_text(path, &p, &e);
    expect("10^6 points, last line bad", s, VS_ERR_FORMAT, e.message, "million_bad.txt:1000001:", "oops");
    free(big);
    n += 2;
    report("roads (text)", n);
}

/* ---- OpenCRG files ---------------------------------------------------------- */

#define HEAD3 "$ROAD_CRG\nREFERENCE_LINE_INCREMENT = 1.0\nLONG_SECTION_V_INCREMENT = 1.0\n"
#define KD3 "$KD_DEFINITION\n#:LRFI\nD:long section 1,m\nD:long section 2,m\nD:long section 3,m\n"
#define SEP "$$$$\n"
#define ROWS3 " 1.0000000 2.0000000 3.0000000\n 4.0000000 5.0000000 6.0000000\n"
#define NANROW " *missing* *missing* *missing*\n"

static const struct crg_row {
    const char *name, *text;
    vs_status want;
    const char *f1, *f2;
} crg_rows[] = {
    {"empty.crg", "", VS_ERR_FORMAT, "$ROAD_CRG", NULL},
    {"header_cut_in_road.crg", "$ROAD_CRG\nREFERENCE_LINE_INC", VS_ERR_FORMAT, "line 2", NULL},
    {"header_cut_in_kd.crg", HEAD3 "$KD_DEFINITION\n#:LRFI\nD:long sec", VS_ERR_FORMAT, "line 6", NULL},
    {"header_without_data.crg", HEAD3 KD3, VS_ERR_FORMAT, "'$$$$' separator", NULL},
    {"header_only.crg", HEAD3 KD3 SEP, VS_ERR_FORMAT, "0 data rows", NULL},
    {"too_few_columns.crg", HEAD3 KD3 SEP " 1.0000000 2.0000000\n" ROWS3, VS_ERR_FORMAT, "line 10", "expected 3 fields"},
    {"too_many_columns.crg", HEAD3 KD3 SEP " 1.0000000 2.0000000 3.0000000 4.0000000\n" ROWS3, VS_ERR_FORMAT, "line 10", "expected 3 fields"},
    {"text_nan_word.crg", HEAD3 KD3 SEP " 1.0000000       nan 3.0000000\n" ROWS3, VS_ERR_FORMAT, "line 10", "'nan'"},
    {"text_inf.crg", HEAD3 KD3 SEP " 1.0000000 2.0000000       inf\n" ROWS3, VS_ERR_FORMAT, "line 10", "'inf'"},
    {"text_overflow.crg", HEAD3 KD3 SEP " 1.0000000 2.0000000     1e999\n" ROWS3, VS_ERR_FORMAT, "line 10", "1e999"},
    {"all_nan_cross_section.crg", HEAD3 KD3 SEP ROWS3 NANROW, VS_ERR_FORMAT, "cross section 3", "u = 2 m"},
    {"all_nan_everywhere.crg", HEAD3 KD3 SEP NANROW NANROW NANROW, VS_ERR_FORMAT, "cross section 1", NULL},
    {"key_not_a_number.crg", "$ROAD_CRG\nreference_line_increment = one\n" KD3 SEP ROWS3, VS_ERR_FORMAT, "line 2", "reference_line_increment"},
    {"key_nan.crg", "$ROAD_CRG\nreference_line_start_u = nan\n" KD3 SEP ROWS3, VS_ERR_FORMAT, "line 2", "reference_line_start_u"},
    {"negative_increment.crg", "$ROAD_CRG\nreference_line_increment = -1\n" KD3 SEP ROWS3, VS_ERR_FORMAT, "reference_line_increment", "not positive"},
    {"rows_disagree_with_end_u.crg", "$ROAD_CRG\nreference_line_end_u = 9\nreference_line_increment = 1.0\n" KD3 SEP ROWS3, VS_ERR_FORMAT, "expected 10 rows", NULL},
    {"billion_rows.crg", "$ROAD_CRG\nreference_line_end_u = 1e12\nreference_line_increment = 1.0\n" KD3 SEP ROWS3, VS_ERR_FORMAT, "line 2", "reference_line_end_u"},
    {"one_channel.crg", HEAD3 "$KD_DEFINITION\n#:LRFI\nD:long section 1,m\n" SEP " 1.0000000\n 2.0000000\n", VS_ERR_FORMAT, "line 6", "at least 2"},
    {"unknown_channel.crg", HEAD3 KD3 "D:temperature,K\n" SEP ROWS3, VS_ERR_FORMAT, "line 9", "temperature"},
    {"unknown_format.crg", HEAD3 "$KD_DEFINITION\n#:QQQQ\nD:long section 1,m\nD:long section 2,m\n" SEP, VS_ERR_FORMAT, "line 5", "#:QQQQ"},
    {"binary_junk.crg", "\x7f" "ELF\x02\x01\x01\0\0\0\0\0", VS_ERR_FORMAT, "$ROAD_CRG", NULL},
};

static vs_status parse_exact(const char *text, size_t len, const char *name, vs_crg **g,
                             vs_error *e)
{
    char *buf = malloc(len ? len : 1); /* exact size: ASan sees any over-read */
    memcpy(buf, text, len);
    vs_status s = vs_crg_parse(buf, len, name, g, e);
    free(buf);
    return s;
}

static void put_be64(unsigned char *b, double d)
{
    uint64_t u;
    memcpy(&u, &d, 8);
    for (int i = 0; i < 8; i++)
        b[i] = (unsigned char)(u >> (56 - 8 * i));
}

static void put_le64(unsigned char *b, double d) { memcpy(b, &d, 8); } /* x86, ARM: little */

static void put_be32(unsigned char *b, float f)
{
    uint32_t u;
    memcpy(&u, &f, 4);
    for (int i = 0; i < 4; i++)
        b[i] = (unsigned char)(u >> (24 - 8 * i));
}

static void put_le32(unsigned char *b, float f) { memcpy(b, &f, 4); }

/* A KDBI (double) or KRBI (float) file of 6 rows x 3 sections; fill(i) the
 * value of cell i (row-major); put the byte writer; cut bytes dropped from
 * the end. */
static size_t binary_crg(unsigned char *buf, size_t size, int dbl, double (*fill)(size_t),
                         void (*put)(unsigned char *, double), size_t cut)
{
    int n = snprintf((char *)buf, size,
                     "$ROAD_CRG\nreference_line_start_u = 0\nreference_line_end_u = 2.5\n"
                     "reference_line_increment = 0.5\nlong_section_v_right = -1\n"
                     "long_section_v_left = 1\nlong_section_v_increment = 1\n"
                     "$KD_DEFINITION\n#:%s\nD:long section 1,m\nD:long section 2,m\n"
                     "D:long section 3,m\n$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$\n",
                     dbl ? "KDBI" : "KRBI");
    size_t sz = dbl ? 8 : 4, per = 80 / sz, nval = 18, nrec = (nval + per - 1) / per;
    for (size_t i = 0; i < nrec * per; i++) {
        double x = i < nval ? fill(i) : NAN;
        put(buf + n + i * sz, x);
    }
    return (size_t)n + nrec * 80 - cut;
}

static double fill_plain(size_t i) { return 0.01 * (double)(i % 7) - 0.02; }
static double fill_big(size_t i) { return 1.5 + 0.123456789 * (double)i; }
static double fill_inf(size_t i) { return i == 7 ? INFINITY : fill_plain(i); }
static double fill_section_nan(size_t i) { return i % 3 == 1 ? NAN : fill_plain(i); }
static double fill_all_nan(size_t i) { (void)i; return NAN; }
static void be64(unsigned char *b, double d) { put_be64(b, d); }
static void le64(unsigned char *b, double d) { put_le64(b, d); }
static void be32(unsigned char *b, double d) { put_be32(b, (float)d); }
static void le32(unsigned char *b, double d) { put_le32(b, (float)d); }

static void test_crg(void)
{
    int n = 0;
    for (size_t i = 0; i < sizeof crg_rows / sizeof *crg_rows; i++, n++) {
        const struct crg_row *r = &crg_rows[i];
        size_t len = strcmp(r->name, "binary_junk.crg") == 0 ? 12 : strlen(r->text);
        vs_crg *g = (vs_crg *)1;
        vs_error e = {0};
        vs_status s = parse_exact(r->text, len, r->name, &g, &e);
        expect(r->name, s, r->want, e.message, r->name, r->f1);
        if (r->f2)
            CHECK_CONTAINS(e.message, r->f2);
        CHECK(g == NULL);
    }

    /* binary data: byte order, truncation, non-finite values */
    static const struct bin_row {
        const char *name;
        int dbl;
        double (*fill)(size_t);
        void (*put)(unsigned char *, double);
        size_t cut;
        vs_status want;
        const char *f1, *f2;
    } bin_rows[] = {
        {"kdbi_ok.crg", 1, fill_plain, be64, 0, VS_OK, NULL, NULL},
        {"krbi_ok.crg", 0, fill_plain, be32, 0, VS_OK, NULL, NULL},
        {"kdbi_little_endian.crg", 1, fill_plain, le64, 0, VS_ERR_FORMAT, "byte ", "big-endian"},
        {"krbi_little_endian.crg", 0, fill_plain, le32, 0, VS_ERR_FORMAT, "byte ", "big-endian"},
        {"kdbi_little_endian_big_values.crg", 1, fill_big, le64, 0, VS_ERR_FORMAT, "byte ", "big-endian"},
        {"krbi_little_endian_big_values.crg", 0, fill_big, le32, 0, VS_ERR_FORMAT, "byte ", "big-endian"},
        {"kdbi_truncated.crg", 1, fill_plain, be64, 80 + 17, VS_ERR_FORMAT, "truncated binary data", "byte "},
        {"krbi_truncated.crg", 0, fill_plain, be32, 20, VS_ERR_FORMAT, "truncated binary data", "byte "},
        {"kdbi_infinite_cell.crg", 1, fill_inf, be64, 0, VS_ERR_FORMAT, "row 3, channel 2", "byte "},
        {"kdbi_all_nan.crg", 1, fill_all_nan, be64, 0, VS_ERR_FORMAT, "cross section 1", NULL},
        {"kdbi_nan_long_section.crg", 1, fill_section_nan, be64, 0, VS_OK, NULL, NULL},
    };
    for (size_t i = 0; i < sizeof bin_rows / sizeof *bin_rows; i++, n++) {
        const struct bin_row *r = &bin_rows[i];
        unsigned char buf[4096];
        size_t len = binary_crg(buf, sizeof buf, r->dbl, r->fill, r->put, r->cut);
        vs_crg *g = (vs_crg *)1;
        vs_error e = {0};
        vs_status s = parse_exact((const char *)buf, len, r->name, &g, &e);
        expect(r->name, s, r->want, e.message, r->want ? r->name : NULL, r->f1);
        if (r->f2 && r->want)
            CHECK_CONTAINS(e.message, r->f2);
        if (s == VS_OK) {
            /* what loads is right: the cells as written (float rounding) */
            CHECK(vs_crg_nu(g) == 6 && vs_crg_nv(g) == 3);
            for (size_t iu = 0; iu < 6; iu++)
                for (size_t iv = 0; iv < 3; iv++) {
                    double want = r->fill(iu * 3 + iv);
                    if (isnan(want)) /* keep last: the right neighbour's value */
                        want = r->fill(iu * 3 + iv - 1);
                    CHECK_NEAR(vs_crg_grid(g, iu, iv), want, r->dbl ? 0.0 : 1e-7);
                }
            if (r->fill == fill_section_nan)
                CHECK(vs_crg_nan_count(g) == 6);
            vs_crg_free(g);
        } else {
            CHECK(g == NULL);
        }
    }

    /* files: missing, a directory, a file cut inside its header */
    vs_crg *g = NULL;
    vs_error e = {0};
    vs_status s = vs_crg_load("/nonexistent/road.crg", &g, &e);
    expect("missing crg", s, VS_ERR_IO, e.message, "'/nonexistent/road.crg'", "cannot open");
    s = vs_crg_load(tmpdir, &g, &e);
    expect("crg is a directory", s, VS_ERR_IO, e.message, tmpdir, NULL);
    const char *whole = "$CT\nx\n$\n" HEAD3 KD3 SEP ROWS3;
    const char *path = write_file("cut.crg", whole, 40);
    s = vs_crg_load(path, &g, &e);
    expect("crg file cut in its header", s, VS_ERR_FORMAT, e.message, "cut.crg", NULL);
    n += 3;

    /* a section outside the road: an input error naming v and the range */
    s = parse_exact(HEAD3 KD3 SEP ROWS3, strlen(HEAD3 KD3 SEP ROWS3), "ok.crg", &g, &e);
    CHECK(s == VS_OK);
    if (g) {
        vs_profile p = {0};
        expect("section beyond v_left", vs_crg_section(g, 1.5, &p, &e), VS_ERR_INPUT, e.message, "v = 1.5", NULL);
        expect("section at NaN", vs_crg_section(g, NAN, &p, &e), VS_ERR_INPUT, e.message, "not finite", NULL);
        vs_crg_free(g);
    }
    n += 2;
    report("CRG files", n);
}

/* ---- vehicles ----------------------------------------------------------------- */

typedef void (*edit_fn)(vs_vehicle *);
#define EDIT(fn, body) static void fn(vs_vehicle *v) { body; }
EDIT(mass0, v->mass = 0)
EDIT(mass_neg, v->mass = -13600)
EDIT(mass_nan, v->mass = NAN)
EDIT(mass_inf, v->mass = INFINITY)
EDIT(inertia0, v->pitch_inertia = 0)
EDIT(inertia_neg, v->pitch_inertia = -1)
EDIT(cgx_nan, v->cg_x = NAN)
EDIT(cgh0, v->cg_h = 0)
EDIT(axles1, v->n_axles = 1)
EDIT(axles5, v->n_axles = 5)
EDIT(axles_neg, v->n_axles = -2)
EDIT(unsprung0, v->axle[1].unsprung_mass = 0)
EDIT(unsprung_neg, v->axle[0].unsprung_mass = -400)
EDIT(front_spacing, v->axle[0].spacing = 1.0)
EDIT(spacing0, v->axle[1].spacing = 0)
EDIT(spacing_neg, v->axle[2].spacing = -1.4)
EDIT(arm_d0, v->axle[0].arm_d = 0)
EDIT(arm_e_nan, v->axle[1].arm_e = NAN)
EDIT(spring_ratio0, v->axle[0].spring.ratio = 0)
EDIT(spring_count0, v->axle[1].spring.count = 0)
EDIT(spring_initial_inf, v->axle[0].spring.initial = -INFINITY)
EDIT(spring_unordered, v->axle[0].spring.ch.x[1] = -0.5)
EDIT(damper_ratio_neg, v->axle[1].damper.ratio = -0.9)
EDIT(damper_count_neg, v->axle[0].damper.count = -1)
EDIT(bump_count0, v->axle[2].bumpstop.count = 0)
EDIT(bump_nan_slope, v->axle[0].bumpstop.ch.c[0] = NAN)
EDIT(radius0, v->axle[0].tyre.radius = 0)
EDIT(radius_neg, v->axle[1].tyre.radius = -0.6)
EDIT(tyre_initial_pos, v->axle[0].tyre.initial = 0.01)
EDIT(tyre_initial_big, v->axle[0].tyre.initial = -0.6)
EDIT(tyre_count0, v->axle[1].tyre.count = 0)
EDIT(tyre_stiff_x3, v->axle[0].tyre.stiffness.x[2] = 0.01)
EDIT(tyre_damp_inf, v->axle[1].tyre.damping.c[5] = INFINITY)
EDIT(points17, v->n_points = 17)
EDIT(point_empty, v->n_points = 2; strcpy(v->point[0].name, "a"); v->point[1].name[0] = '\0')
EDIT(point_twice, v->n_points = 2; strcpy(v->point[0].name, "mp"); strcpy(v->point[1].name, "mp"))
EDIT(point_x_nan, v->n_points = 1; strcpy(v->point[0].name, "driver"); v->point[0].x = NAN)
EDIT(point_far, v->n_points = 1; strcpy(v->point[0].name, "driver"); v->point[0].x = 1e308)
EDIT(four_axles_ok, (void)v)

static const struct vehicle_row {
    const char *name;
    edit_fn edit;
    vs_status want;
    const char *f1, *f2;
} vehicle_rows[] = {
    {"zero mass", mass0, VS_ERR_INPUT, "body.mass = 0", "> 0"},
    {"negative mass", mass_neg, VS_ERR_INPUT, "body.mass = -13600", NULL},
    {"NaN mass", mass_nan, VS_ERR_INPUT, "body.mass = nan", NULL},
    {"infinite mass", mass_inf, VS_ERR_INPUT, "body.mass = inf", NULL},
    {"zero pitch inertia", inertia0, VS_ERR_INPUT, "body.pitch_inertia = 0", NULL},
    {"negative pitch inertia", inertia_neg, VS_ERR_INPUT, "body.pitch_inertia = -1", NULL},
    {"NaN cg.x", cgx_nan, VS_ERR_INPUT, "body.cg.x = nan", NULL},
    {"zero cg.h", cgh0, VS_ERR_INPUT, "body.cg.h = 0", NULL},
    {"1 axle", axles1, VS_ERR_INPUT, "axles: 1 axles", "2 to 4"},
    {"5 axles", axles5, VS_ERR_INPUT, "axles: 5 axles", "2 to 4"},
    {"-2 axles", axles_neg, VS_ERR_INPUT, "axles: -2 axles", NULL},
    {"zero unsprung mass", unsprung0, VS_ERR_INPUT, "axle2.unsprung_mass = 0", NULL},
    {"negative unsprung mass", unsprung_neg, VS_ERR_INPUT, "axle1.unsprung_mass = -400", NULL},
    {"front axle spacing", front_spacing, VS_ERR_INPUT, "axle1.spacing = 1", "front axle"},
    {"zero spacing", spacing0, VS_ERR_INPUT, "axle2.spacing = 0", NULL},
    {"negative spacing", spacing_neg, VS_ERR_INPUT, "axle3.spacing = -1.4", NULL},
    {"zero arm length", arm_d0, VS_ERR_INPUT, "axle1.arm.d = 0", NULL},
    {"NaN arm height", arm_e_nan, VS_ERR_INPUT, "axle2.arm.e = nan", NULL},
    {"zero spring ratio", spring_ratio0, VS_ERR_INPUT, "axle1.spring.ratio = 0", NULL},
    {"zero spring count", spring_count0, VS_ERR_INPUT, "axle2.spring.count = 0", NULL},
    {"infinite spring initial", spring_initial_inf, VS_ERR_INPUT, "axle1.spring.initial = -inf", NULL},
    {"unordered spring", spring_unordered, VS_ERR_INPUT, "axle1.spring: abscissas out of order", NULL},
    {"negative damper ratio", damper_ratio_neg, VS_ERR_INPUT, "axle2.damper.ratio = -0.9", NULL},
    {"negative damper count", damper_count_neg, VS_ERR_INPUT, "axle1.damper.count = -1", NULL},
    {"zero bump-stop count", bump_count0, VS_ERR_INPUT, "axle3.bumpstop.count = 0", NULL},
    {"NaN bump-stop slope", bump_nan_slope, VS_ERR_INPUT, "axle1.bumpstop: c1 = nan", NULL},
    {"zero tyre radius", radius0, VS_ERR_INPUT, "axle1.tyre.radius = 0", NULL},
    {"negative tyre radius", radius_neg, VS_ERR_INPUT, "axle2.tyre.radius = -0.6", NULL},
    {"positive tyre initial", tyre_initial_pos, VS_ERR_INPUT, "axle1.tyre.initial = 0.01", "<= 0"},
    {"tyre initial beyond the radius", tyre_initial_big, VS_ERR_INPUT, "axle1.tyre.initial = -0.6", "radius"},
    {"zero tyre count", tyre_count0, VS_ERR_INPUT, "axle2.tyre.count = 0", NULL},
    {"tyre stiffness x3 > 0", tyre_stiff_x3, VS_ERR_INPUT, "axle1.tyre.stiffness", NULL},
    {"infinite tyre damping", tyre_damp_inf, VS_ERR_INPUT, "axle2.tyre.damping: c6 = inf", NULL},
    {"17 points", points17, VS_ERR_INPUT, "points: 17 measuring points", "at most 16"},
    {"empty point name", point_empty, VS_ERR_INPUT, "points[2].name is empty", NULL},
    {"point name twice", point_twice, VS_ERR_INPUT, "points[2].name = \"mp\" is used twice", NULL},
    {"NaN point x", point_x_nan, VS_ERR_INPUT, "points.driver.x = nan", NULL},
    {"point 1e308 m away (fuzz_vehicle)", point_far, VS_ERR_INPUT, "points.driver.x = 1e+308", "within 1000 m"},
    {"four axles are fine", four_axles_ok, VS_OK, NULL, NULL},
};

static void test_vehicles(void)
{
    int n = 0;
    for (size_t i = 0; i < sizeof vehicle_rows / sizeof *vehicle_rows; i++, n++) {
        const struct vehicle_row *r = &vehicle_rows[i];
        vs_vehicle v = test_vehicle(r->edit == four_axles_ok ? 4 : 3, 2e5, 1e4, 1e6, 0.8, 0.0);
        r->edit(&v);
        vs_error e = {0};
        expect(r->name, vs_vehicle_validate(&v, &e), r->want, e.message, r->f1, r->f2);
    }
    /* the parameter registry refuses what the validator would */
    vs_vehicle v = test_vehicle(2, 2e5, 1e4, 1e6, 0.8, 0.0);
    vs_vehicle before = v;
    vs_param p;
    vs_error e = {0};
    CHECK(vs_vehicle_param_find(&v, "body.mass", &p, &e) == VS_OK);
    expect("set mass to -1", vs_vehicle_param_set(&v, &p, -1, &e), VS_ERR_INPUT, e.message, "body.mass = -1", NULL);
    expect("set mass to NaN", vs_vehicle_param_set(&v, &p, NAN, &e), VS_ERR_INPUT, e.message, "body.mass = nan", NULL);
    CHECK(vs_vehicle_param_find(&v, "axle1.spring.count", &p, &e) == VS_OK);
    expect("set a count to 2.5", vs_vehicle_param_set(&v, &p, 2.5, &e), VS_ERR_INPUT, e.message, "axle1.spring.count = 2.5", "positive integer");
    expect("unknown path", vs_vehicle_param_find(&v, "axle1.sprng.c3", &p, &e), VS_ERR_INPUT, e.message, "'axle1.sprng.c3'", NULL);
    expect("axle 3 of 2", vs_vehicle_param_find(&v, "axle3.damper.c1", &p, &e), VS_ERR_INPUT, e.message, "has 2 axles", NULL);
    expect("legacy 256", vs_vehicle_param_legacy(&v, 256, &p, &e), VS_ERR_INPUT, e.message, "legacy parameter 256", NULL);
    expect("legacy of a missing axle", vs_vehicle_param_legacy(&v, 200, &p, &e), VS_ERR_INPUT, e.message, "belongs to axle", NULL);
    CHECK(memcmp(&v, &before, sizeof v) == 0); /* refused sets change nothing */
    n += 7;
    report("vehicles", n);
}

/* ---- run options ---------------------------------------------------------------- */

typedef void (*opt_fn)(vs_sim_options *);
#define OPT(fn, body) static void fn(vs_sim_options *o) { body; }
OPT(dt0, o->dt = 0)
OPT(dt_neg, o->dt = -1e-3)
OPT(dt_nan, o->dt = NAN)
OPT(out0, o->output_dt = 0)
OPT(out_neg, o->output_dt = -0.01)
OPT(out_not_multiple, o->output_dt = 0.0015)
OPT(out_below_dt, o->output_dt = 0.0005)
OPT(tend_neg, o->t_end = -1)
OPT(tend_inf, o->t_end = INFINITY)
OPT(speed_nan, o->speed = NAN)
OPT(too_many_steps, o->dt = 1e-9; o->output_dt = 1e-9; o->t_end = 1e4)
OPT(q0_nan, o->q0[1] = NAN)
OPT(tyre_unknown, o->tyre = (vs_tyre_model)99)
OPT(tend0_ok, o->t_end = 0)

static const struct option_row {
    const char *name;
    opt_fn edit;
    vs_status want;
    const char *f1, *f2;
} option_rows[] = {
    {"dt = 0", dt0, VS_ERR_INPUT, "dt = 0 must be a finite number > 0", NULL},
    {"dt < 0", dt_neg, VS_ERR_INPUT, "dt = -0.001", NULL},
    {"dt NaN", dt_nan, VS_ERR_INPUT, "dt = nan", NULL},
    {"output_dt = 0", out0, VS_ERR_INPUT, "output_dt = 0", NULL},
    {"output_dt < 0", out_neg, VS_ERR_INPUT, "output_dt = -0.01", NULL},
    {"output_dt not a multiple", out_not_multiple, VS_ERR_INPUT, "output_dt = 0.0015", "whole multiple of dt = 0.001"},
    {"output_dt below dt", out_below_dt, VS_ERR_INPUT, "output_dt = 0.0005", "whole multiple"},
    {"t_end < 0", tend_neg, VS_ERR_INPUT, "t_end = -1", ">= 0"},
    {"t_end inf", tend_inf, VS_ERR_INPUT, "t_end = inf", NULL},
    {"speed NaN", speed_nan, VS_ERR_INPUT, "speed = nan", NULL},
    {"10^13 steps", too_many_steps, VS_ERR_INPUT, "too many", NULL},
    {"NaN initial perturbation", q0_nan, VS_ERR_INPUT, "initial perturbation of q2", NULL},
    {"unknown tyre model", tyre_unknown, VS_ERR_INPUT, "unknown tyre model 99", NULL},
    {"t_end = 0: one instant", tend0_ok, VS_OK, NULL, NULL},
};

static void test_options(void)
{
    int n = 0;
    vs_vehicle v = test_vehicle(2, 2e5, 1e4, 1e6, 0.8, 0.0);
    for (size_t i = 0; i < sizeof option_rows / sizeof *option_rows; i++, n++) {
        const struct option_row *r = &option_rows[i];
        vs_sim_options o;
        vs_sim_options_default(&o);
        o.t_end = 0.1;
        r->edit(&o);
        vs_run *run = (vs_run *)1;
        vs_error e = {0};
        vs_status s = vs_simulate(&v, NULL, &o, &run, &e);
        expect(r->name, s, r->want, e.message, r->f1, r->f2);
        if (s == VS_OK)
            CHECK(run->n_out == 1);
        else
            CHECK(run == NULL);
        vs_run_free(s == VS_OK ? run : NULL);
    }
    vs_equilibrium_option eq;
    vs_error e = {0};
    expect("unknown equilibrium option", vs_equilibrium_option_parse("equal", &eq, &e), VS_ERR_INPUT,
           e.message, "equilibrium = \"equal\"", "equal_springs_reset_bumpstops");
    expect("empty equilibrium option", vs_equilibrium_option_parse("", &eq, &e), VS_ERR_INPUT,
           e.message, "equilibrium = \"\"", NULL);
    n += 2;
    report("run options", n);
}

/* ---- diverging and unsolvable simulations -------------------------------------- */

static void check_partial(const vs_run *run)
{
    CHECK(run != NULL && run->diverged);
    if (!run)
        return;
    CHECK(run->n_out >= 1);
    int finite = 1;
    for (int c = 0; c < run->n_channels; c++)
        for (size_t k = 0; k < run->n_out; k++)
            finite &= isfinite(vs_run_channel(run, c)[k]) != 0;
    CHECK(finite); /* what was recorded is the good part only: no NaN */
}

static void test_divergence(void)
{
    int n = 0;
    vs_sim_options o;
    vs_error e = {0};
    vs_run *run = NULL;

    /* RK4 past its stability limit (a 1e9 N/m tyre at dt = 0.01 s: omega·dt
     * about 14 > 2.8): the time/state error, never NaN results. (A negative
     * spring, the old way to diverge, is now refused as input.) */
    vs_vehicle v = test_vehicle(2, 2e5, 1e4, 1e9, 0.8, 0.0);
    vs_sim_options_default(&o);
    o.equilibrium = VS_EQ_NONE;
    o.dt = o.output_dt = 0.01;
    o.t_end = 5;
    o.q0[2] = 0.001;
    vs_status s = vs_simulate(&v, NULL, &o, &run, &e);
    expect("RK4 beyond its stability limit", s, VS_ERR_DIVERGED, e.message, "t = ", "cg.z = ");
    check_partial(run);
    if (run)
        CHECK(run->t_stopped < 5);
    vs_run_free(run);
    n++;

    /* a huge initial velocity: the wheel leaves its arm's reach */
    v = test_vehicle(2, 2e5, 1e4, 1e6, 0.8, 0.0);
    vs_sim_options_default(&o);
    o.t_end = 2;
    o.qd0[2] = 200; /* m/s on the front wheel */
    run = NULL;
    s = vs_simulate(&v, NULL, &o, &run, &e);
    expect("200 m/s wheel kick", s, VS_ERR_DIVERGED, e.message, "t = ", "axle 1");
    check_partial(run);
    vs_run_free(run);
    n++;

    /* a negative-stiffness spring has no stable static state: refused */
    v = test_vehicle(2, -2e6, 1e4, 1e6, 0.8, 0.0);
    vs_sim_options_default(&o);
    o.t_end = 1;
    run = (vs_run *)1;
    s = vs_simulate(&v, NULL, &o, &run, &e);
    expect("negative-stiffness spring", s, VS_ERR_INPUT, e.message, "axle1.spring.c1 = -2e+06",
           "negative");
    CHECK(run == NULL);
    n++;

    /* springs far too soft to carry the body (1 N/m) and no preload
     * adjustment: no equilibrium within the arms' reach */
    v = test_vehicle(2, 1.0, 1e4, 1e6, 0.8, 0.0);
    vs_sim_options_default(&o);
    o.t_end = 1;
    o.equilibrium = VS_EQ_EQUILIBRIUM;
    run = (vs_run *)1;
    s = vs_simulate(&v, NULL, &o, &run, &e);
    CHECK(s != VS_OK);
    if (s == VS_OK)
        fprintf(stderr, "  row 'springs of 1 N/m': ran\n");
    expect("springs of 1 N/m", s, VS_ERR_NOCONVERGE, e.message, "no static equilibrium", "'test vehicle'");
    CHECK(run == NULL);
    n++;
    report("diverging simulations", n);
}

int main(void)
{
    if (!scratch_open("vs_hostile"))
        return 1;
    printf("hostile-input table (C):\n");
    test_characteristics();
    test_roads();
    test_crg();
    test_vehicles();
    test_options();
    test_divergence();
    printf("  %-28s %3d rows\n", "total", rows_total);
    scratch_close();
    return check_summary("test_hostile");
}
