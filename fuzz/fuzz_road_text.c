/* fuzz_road_text.c — libFuzzer harness of the free-format road text reader
 * (vs_profile_parse_text, and with column and unit choices) and the spline
 * built from what it reads (vs_route_from_profile, both duplicate policies, then queries).
 *
 * Beyond "no crash, no sanitizer report" it checks the reader's promises:
 * success gives n >= 1 finite points; failure gives a non-empty message
 * naming the file; a route that builds answers every query with finite
 * numbers (never a quiet NaN).
 *
 * Built two ways by cmake/fuzz.cmake: with clang -fsanitize=fuzzer
 * (VEHSIM_FUZZ=ON, LLVMFuzzerTestOneInput driven by libFuzzer), and always as
 * a plain replay program (this file's main) that feeds every file of the
 * directories given on its command line: the CTest test fuzz.regress.* runs
 * fuzz/regressions/ and fuzz/corpus/ through it in every build. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "profile_text.h"
#include "route.h"

#define NAME "fuzz.txt"

static void require(int cond, const char *what, const char *detail)
{
    if (!cond) {
        fprintf(stderr, "fuzz_road_text: broken promise: %s (%s)\n", what, detail ? detail : "");
        abort();
    }
}

static void check_error(vs_status s, const vs_error *err)
{
    require(s != VS_OK, "error status", NULL);
    require(err->message[0] != '\0', "an error has a message", NULL);
    require(strstr(err->message, NAME) != NULL, "the message names the file", err->message);
}

static void query(const vs_route *r)
{
    vs_route_cursor cur = {0};
    size_t step = r->n > 2000 ? r->n / 2000 : 1;
    double x0 = vs_route_start(r), x1 = vs_route_end(r);
    for (size_t i = 0; i + 1 < r->n; i += step) {
        double xm = 0.5 * (r->x[i] + r->x[i + 1]), h, s, c;
        int where = vs_route_eval2(r, &cur, xm, &h, &s, &c);
        require(where == 0, "a point inside the profile is inside", NULL);
        require(isfinite(h) && isfinite(s) && isfinite(c), "finite height, slope and curvature",
                NULL);
        size_t k = vs_route_index(r, &cur, xm);
        require(k < r->n - 1, "interval index in range", NULL);
    }
    double h, s;
    require(vs_route_eval(r, NULL, x0 - 1.0, &h, &s) == -1 && isfinite(h), "before the start", NULL);
    require(vs_route_eval(r, NULL, x1 + 1.0, &h, &s) == 1 && isfinite(h), "past the end", NULL);
    double top = vs_route_max_height(r, &cur, x0, x1);
    require(!isnan(top), "max height is a number", NULL);
    double t;
    if (isfinite(top))
        (void)vs_route_ray(r, &cur, x0, top + 1.0, 0.0, -1.0, 2.0 + fabs(top), &t);
}

/* The same promises for the column and unit choices (profile_text.h): two
 * tracks averaged from a header's names or columns 2 and 3, and a column by
 * number in mm. */
static void choices(const uint8_t *data, size_t size)
{
    static const vs_profile_text_opts opts[] = {
        {.track = "mean", .z_unit = "mm"},
        {.x_no = 2, .nz = 1, .z_no = {3}, .x_unit = "km"},
    };
    for (size_t k = 0; k < sizeof opts / sizeof *opts; k++) {
        vs_profile p;
        vs_error err = {0};
        vs_status s = vs_profile_parse_text_opts((const char *)data, size, NAME, &opts[k], &p, &err);
        if (s != VS_OK) {
            check_error(s, &err);
            require(p.n == 0 && p.x == NULL, "a failed read leaves the profile empty", NULL);
            continue;
        }
        for (size_t i = 0; i < p.n; i++)
            require(isfinite(p.x[i]) && isfinite(p.y[i]), "every point read is finite", NULL);
        vs_profile_free(&p);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    choices(data, size);
    vs_profile p;
    vs_error err = {0};
    vs_status s = vs_profile_parse_text((const char *)data, size, NAME, &p, &err);
    if (s != VS_OK) {
        check_error(s, &err);
        require(p.n == 0 && p.x == NULL && p.y == NULL, "a failed read leaves the profile empty",
                NULL);
        return 0;
    }
    require(p.n >= 1 && p.x && p.y && p.line, "a successful read has points and their lines", NULL);
    for (size_t i = 0; i < p.n; i++) {
        require(isfinite(p.x[i]) && isfinite(p.y[i]), "every point read is finite", NULL);
        require(p.line[i] >= 1 && (i == 0 || p.line[i] > p.line[i - 1]),
                "source lines increase from 1", NULL);
    }
    for (int dup = 0; dup < 2; dup++) {
        vs_route *r = NULL;
        err.message[0] = '\0';
        s = vs_route_from_profile(&r, &p, dup ? VS_ROUTE_REFUSE : VS_ROUTE_NUDGE, NAME, &err);
        /* dup == 1: refusal (the default of the Lua layer) */
        if (s != VS_OK) {
            require(r == NULL, "a failed route is NULL", NULL);
            require(s == VS_ERR_INPUT || s == VS_ERR_MEMORY, "route errors are input errors",
                    err.message);
            require(err.message[0] != '\0', "a route error has a message", NULL);
            continue;
        }
        require(r->n + r->merged == p.n, "the route keeps every point but merged repeats", NULL);
        require(!dup || r->nudged == 0, "nothing is nudged unless asked", NULL);
        for (size_t i = 1; i < r->n; i++)
            require(r->x[i] > r->x[i - 1], "abscissas strictly increase", NULL);
        require(r->overshoot >= 0 && isfinite(r->overshoot), "the overshoot is a finite number", NULL);
        require(!dup || !vs_route_wild(r), "a route built with refusal is never wild", NULL);
        query(r);
        vs_route_free(r);
    }
    vs_profile_free(&p);
    return 0;
}

#include "replay_main.h"
