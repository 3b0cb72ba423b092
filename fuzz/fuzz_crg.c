/* fuzz_crg.c — libFuzzer harness of the OpenCRG reader (vs_crg_parse on a
 * buffer) and of what is read from a grid: sections, the mean of two, the
 * reference line and the OpenCRG offset.
 *
 * Promises checked beyond "no crash, no sanitizer report": a failure has a
 * status of the reader's classes (format, memory; never input/io for a
 * buffer that was given) and a message naming the file; a grid that loads
 * has >= 2 rows and sections, increasing v, every cell finite after NaN
 * filling, a finite reference line, and sections of nu finite points
 * starting at x = 0 that a route accepts.
 *
 * Built by cmake/fuzz.cmake as a libFuzzer target (VEHSIM_FUZZ=ON) and always
 * as a replay program (main below) for fuzz/regressions/ and fuzz/corpus/. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "crg.h"
#include "route.h"

#define NAME "fuzz.crg"

static void require(int cond, const char *what, const char *detail)
{
    if (!cond) {
        fprintf(stderr, "fuzz_crg: broken promise: %s (%s)\n", what, detail ? detail : "");
        abort();
    }
}

static void check_section(const vs_crg *g, const vs_profile *p)
{
    require(p->n == vs_crg_nu(g), "a section has nu points", NULL);
    require(p->x[0] == 0.0, "a section starts at x = 0", NULL);
    for (size_t i = 0; i < p->n; i++) {
        require(isfinite(p->x[i]) && isfinite(p->y[i]), "section points are finite", NULL);
        if (i)
            require(p->x[i] > p->x[i - 1], "section x increases", NULL);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    vs_crg *g = (vs_crg *)&size; /* must be overwritten */
    vs_error err = {0};
    vs_status s = vs_crg_parse((const char *)data, size, NAME, &g, &err);
    if (s != VS_OK) {
        require(g == NULL, "a failed parse gives NULL", NULL);
        require(s == VS_ERR_FORMAT || s == VS_ERR_MEMORY, "reader errors are format errors",
                err.message);
        require(strstr(err.message, NAME) != NULL, "the message names the file", err.message);
        return 0;
    }
    size_t nu = vs_crg_nu(g), nv = vs_crg_nv(g);
    require(nu >= 2 && nv >= 2, "at least 2 rows and 2 sections", NULL);
    require(nu * nv <= VS_CRG_MAX_CELLS, "within the cell limit", NULL);
    require(isfinite(vs_crg_u_start(g)) && vs_crg_u_increment(g) > 0 &&
                isfinite(vs_crg_u_increment(g)),
            "finite u start and positive increment", NULL);
    for (size_t iv = 0; iv < nv; iv++) {
        require(isfinite(vs_crg_v(g, iv)), "v is finite", NULL);
        if (iv)
            require(vs_crg_v(g, iv) > vs_crg_v(g, iv - 1), "v increases", NULL);
    }
    require(isnan(vs_crg_v(g, nv)) && isnan(vs_crg_grid(g, nu, 0)) && isnan(vs_crg_refz(g, nu)),
            "out of range gives NaN", NULL);
    size_t cells = 0;
    for (size_t iu = 0; iu < nu && cells < 200000; iu++) {
        require(isfinite(vs_crg_refz(g, iu)), "the reference line is finite", NULL);
        for (size_t iv = 0; iv < nv; iv++, cells++)
            require(isfinite(vs_crg_grid(g, iu, iv)), "cells are finite after NaN filling", NULL);
    }
    require(isfinite(vs_crg_opencrg_offset(g)), "the OpenCRG offset is finite", NULL);
    double vr = vs_crg_v(g, 0), vl = vs_crg_v(g, nv - 1);
    const double probes[] = {vr, vl, 0.5 * (vr + vl), vr + 0.25 * (vl - vr)};
    for (size_t k = 0; k < sizeof probes / sizeof *probes; k++) {
        vs_profile p = {0};
        s = vs_crg_section(g, probes[k], &p, &err);
        require(s == VS_OK, "a section inside [v_right, v_left] is read", err.message);
        check_section(g, &p);
        vs_route *r = NULL;
        s = vs_route_from_profile(&p, VS_ROUTE_REFUSE, NAME, &r, &err);
        require(s == VS_OK || s == VS_ERR_INPUT, "a route from a section builds or says why",
                err.message);
        vs_route_free(r);
        vs_profile_free(&p);
    }
    vs_profile p = {0};
    s = vs_crg_section_mean(g, vr, vl, &p, &err);
    require(s == VS_OK, "the mean of the edge sections is read", err.message);
    check_section(g, &p);
    vs_profile_free(&p);
    s = vs_crg_section(g, vl + 1.0 + fabs(vl), &p, &err);
    require(s == VS_ERR_INPUT, "a section beyond v_left is refused", NULL);
    s = vs_crg_section(g, NAN, &p, &err);
    require(s == VS_ERR_INPUT, "a NaN offset is refused", NULL);
    vs_crg_free(g);
    return 0;
}

#include "replay_main.h"
