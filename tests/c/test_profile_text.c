/* test_profile_text.c — the text / CSV road reader's options, row by row:
 * each text is parsed from an exact-size buffer (no terminating NUL to lean
 * on) and the points read are compared with the values written, scaled by
 * hand (mm -> m is 1e-3, a mean is (a + b) / 2). */
#include "check.h"
#include "profile_text.h"

#include <stdlib.h>

#define MM 1e-3

static const struct row {
    const char *name, *text;
    vs_profile_text_opts opts;
    vs_status want;
    size_t n;                  /* points, when read                  */
    double x_last, y_last;     /* the last point, m                  */
    const char *f1, *f2;       /* fragments of the message otherwise */
} rows[] = {
    {"two columns, no header", "0 0\n1 0.5\n2 0.25\n", {0}, VS_OK, 3, 2, 0.25, NULL, NULL},
    {"header x,z", "x,z\n0,0\n1,0.5\n2,0.25\n", {0}, VS_OK, 3, 2, 0.25, NULL, NULL},
    {"semicolons, header units", "d [m];left [mm];right [mm]\n0;0;0\n1;4;6\n2;10;8\n",
     {.track = "mean"}, VS_OK, 3, 2, 9 * MM, NULL, NULL},
    {"track right", "d [m];left [mm];right [mm]\n0;0;0\n1;4;6\n2;10;8\n",
     {.track = "right"}, VS_OK, 3, 2, 8 * MM, NULL, NULL},
    {"tabs, z by number, z_unit", "0\t0\t0\n1\t4\t6\n2\t10\t8\n", {.nz = 1, .z_no = {2}, .z_unit = "mm"},
     VS_OK, 3, 2, 10 * MM, NULL, NULL},
    {"no header: track left = column 2", "0 0 0\n1 4 6\n2 10 8\n", {.track = "left", .z_unit = "cm"},
     VS_OK, 3, 2, 0.10, NULL, NULL},
    {"z = {3, 2} mean", "0 0 0\n1 4 6\n2 10 8\n", {.nz = 2, .z_no = {3, 2}, .z_unit = "mm"},
     VS_OK, 3, 2, 9 * MM, NULL, NULL},
    {"blank separated header with units", "x [km]  z (mm)\r\n0 0\r\n0.001 5\r\n0.002 7\r\n", {0},
     VS_OK, 3, 2, 7 * MM, NULL, NULL},
    {"x and z named, x second", "\"h\",\"s\"\n0,0\n0.5,1\n0.25,2\n",
     {.x_name = "S", .nz = 1, .z_name = {"h"}}, VS_OK, 3, 2, 0.25, NULL, NULL},
    {"comment lines and trailing comments", "# export\n#\nx;z # m\n0;0\n1;1 # peak\n2;0", {0},
     VS_OK, 3, 2, 0, NULL, NULL},
    {"unit for both columns", "0 0\n1000 5\n2000 7\n", {.x_unit = "mm", .z_unit = "mm"},
     VS_OK, 3, 2, 7 * MM, NULL, NULL},
    {"a column named by its unit only", "[mm] z\n0 0\n1000 1\n", {0}, VS_OK, 2, 1, 1, NULL, NULL},
    /* refusals */
    {"three columns, no choice", "x,l,r\n0,0,0\n", {0}, VS_ERR_FORMAT, 0, 0, 0,
     "t.csv:1: 3 columns (x, l, r)", "choose the height"},
    {"unknown column", "x,l,r\n0,0,0\n", {.nz = 1, .z_name = {"mid"}}, VS_ERR_INPUT, 0, 0, 0,
     "t.csv: z = \"mid\": no such column (columns: x, l, r)", NULL},
    {"column number beyond", "0 0\n", {.nz = 1, .z_no = {5}}, VS_ERR_INPUT, 0, 0, 0,
     "z = 5: no such column (the file has 2: 2 unnamed columns)", NULL},
    {"name without header", "0 0\n", {.nz = 1, .z_name = {"z"}}, VS_ERR_INPUT, 0, 0, 0,
     "z = \"z\": no such column (the file has 2 unnamed columns)", NULL},
    {"unit contradicting header", "x [m],z [mm]\n0,0\n", {.z_unit = "m"}, VS_ERR_INPUT, 0, 0, 0,
     "z_unit = \"m\" but the header says \"z [mm]\" (line 1)", NULL},
    {"unit not a length", "t [s],z\n0,0\n", {0}, VS_ERR_INPUT, 0, 0, 0,
     "t.csv:1: column 1 \"t [s]\": \"s\" is not a length unit", "give x_unit"},
    {"bad option unit", "0 0\n", {.x_unit = "furlong"}, VS_ERR_INPUT, 0, 0, 0,
     "x_unit = \"furlong\" is not a length unit", NULL},
    {"track word missing", "x,a,b\n0,0,0\n", {.track = "left"}, VS_ERR_INPUT, 0, 0, 0,
     "track = \"left\": no column named so (columns: x, a, b)", NULL},
    {"track and z", "0 0 0\n", {.track = "left", .nz = 1, .z_no = {2}}, VS_ERR_INPUT, 0, 0, 0,
     "give z or track, not both", NULL},
    {"bad value named", "x;left [mm]\n0;0\n1;1,5\n", {0}, VS_ERR_FORMAT, 0, 0, 0,
     "t.csv:3: column 2 (left [mm]): expected a number, got \"1,5\" in \"1;1,5\"", NULL},
    {"a row too long", "0 0\n1 0 0\n", {0}, VS_ERR_FORMAT, 0, 0, 0, "t.csv:2: 3 fields where line 1 has 2", NULL},
    {"an empty field", "x,z\n0,\n", {0}, VS_ERR_FORMAT, 0, 0, 0, "t.csv:2: column 2 (z): expected a number, got \"\"", NULL},
    {"one column", "0\n1\n", {0}, VS_ERR_FORMAT, 0, 0, 0, "t.csv:1: 1 column", NULL},
    {"a header later is data", "0 0\nx z\n", {0}, VS_ERR_FORMAT, 0, 0, 0, "t.csv:2: column 1: expected a number, got \"x\"", NULL},
    {"header only", "x;z\n", {0}, VS_ERR_FORMAT, 0, 0, 0, "t.csv: no road points found", NULL},
    {"65 columns", "0 1 2 3 4 5 6 7 8 9 0 1 2 3 4 5 6 7 8 9 0 1 2 3 4 5 6 7 8 9 0 1 2 3 4 5 6 7 8 9 "
                   "0 1 2 3 4 5 6 7 8 9 0 1 2 3 4 5 6 7 8 9 0 1 2 3 4\n", {0}, VS_ERR_FORMAT, 0, 0, 0,
     "t.csv:1: more than 64 columns", NULL},
    {"an 80-character header name", "x,zzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzz,q\n0,0,0\n",
     {0}, VS_ERR_FORMAT, 0, 0, 0, "3 columns (x, zzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzz, q)", NULL},
};

int main(void)
{
    for (size_t i = 0; i < sizeof rows / sizeof *rows; i++) {
        const struct row *r = &rows[i];
        size_t len = strlen(r->text);
        char *buf = malloc(len ? len : 1);
        memcpy(buf, r->text, len);
        vs_profile p;
        vs_error err = {0};
        vs_status s = vs_profile_parse_text_opts(buf, len, "t.csv", &r->opts, &p, &err);
        free(buf);
        if (s != r->want)
            fprintf(stderr, "row '%s': status %d, want %d: %s\n", r->name, (int)s, (int)r->want,
                    s ? err.message : "");
        CHECK(s == r->want);
        if (s == VS_OK) {
            CHECK(p.n == r->n);
            if (p.n == r->n) {
                CHECK_NEAR(p.x[p.n - 1], r->x_last, 1e-12);
                CHECK_NEAR(p.y[p.n - 1], r->y_last, 1e-15);
            }
            vs_profile_free(&p);
        } else {
            CHECK(p.n == 0 && p.x == NULL);
            if (r->f1)
                CHECK_CONTAINS(err.message, r->f1);
            if (r->f2)
                CHECK_CONTAINS(err.message, r->f2);
        }
    }
    CHECK_NEAR(vs_length_unit("mm"), 1e-3, 0);
    CHECK_NEAR(vs_length_unit("km"), 1e3, 0);
    CHECK(vs_length_unit("s") == 0 && vs_length_unit(NULL) == 0);
    printf("%zu rows\n", sizeof rows / sizeof *rows);
    return check_summary("test_profile_text");
}
