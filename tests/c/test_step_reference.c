/* test_step_reference.c — the RK4 step against values recorded before issue 18's
 * rework of the scalar step (model.c, charac look-ups, route evaluation).
 *
 * Provenance of the table: `test_step_reference print` built from main at
 * commit f620ee5 (the model as verified by test_model.c, test_linear.c and the
 * thesis comparisons, before any change of this issue), on x86-64 with GCC 12,
 * -O2 -g (RelWithDebInfo). Each row is one channel at one output instant of a
 * 3 s run of the step_cases.h vehicles (2, 3, 4 axles, point follower; and the
 * 2-axle vehicle on the sector tyre's contact map) over the bump-and-pothole
 * road of step_cases.h, where the bump stops are hit (rows with a non-zero
 * bumpstop_force: instants 95-97 and 113-115).
 * Requirement (issue 18): equal within 1e-12 relative (absolute floor 1e-12
 * times the channel's largest magnitude in the run, for values crossing
 * zero). The test also reports how many rows are bit-identical. */
#include "check.h"
#include "run.h"
#include "step_cases.h"

#include <stdio.h>
#include <string.h>

typedef struct {
    int axles;
    vs_tyre_model tyre;
} ref_case;

static const ref_case cases[] = {
    {2, VS_TYRE_POINT}, {3, VS_TYRE_POINT}, {4, VS_TYRE_POINT}, {2, VS_TYRE_SECTOR}};
#define N_CASES ((int)(sizeof cases / sizeof *cases))

static const char *const channels[] = {"cg.z", "pitch.angle", "driver.az", "wheel1.z",
                                       "wheel2.force", "axle1.rate", "axle1.bumpstop_force",
                                       "axle2.bumpstop_force", "axle2.damper_force",
                                       "axle2.spring_force"};
#define N_CHANNELS ((int)(sizeof channels / sizeof *channels))
static const int instants[] = {50, 95, 96, 97, 113, 114, 115, 150, 230, 300};
#define N_INSTANTS ((int)(sizeof instants / sizeof *instants))

typedef struct {
    int c, ch, k;
    double value;
} ref_row;

/* clang-format off */
static const ref_row reference[] = {
#include "step_reference.inc"
};
/* clang-format on */

static vs_run *case_run(int c)
{
    vs_vehicle v = step_case_vehicle(cases[c].axles, 0);
    vs_route *road = step_case_road();
    vs_sim_options o;
    step_case_options(&o);
    o.tyre = cases[c].tyre;
    vs_run *run = NULL;
    vs_error err;
    if (vs_simulate(&v, road, &o, &run, &err) != VS_OK) {
        fprintf(stderr, "case %d: %s\n", c, err.message);
        vs_run_free(run);
        run = NULL;
    }
    vs_route_free(road); /* the sector maps are the route's: freed with it, after the run */
    return run;
}

static double channel_max(const vs_run *r, int idx)
{
    double m = 0;
    for (size_t k = 0; k < r->n_out; k++)
        m = fmax(m, fabs(vs_run_channel(r, idx)[k]));
    return m;
}

int main(int argc, char **argv)
{
    int print = argc > 1 && strcmp(argv[1], "print") == 0;
    vs_run *runs[N_CASES];
    for (int c = 0; c < N_CASES; c++) {
        runs[c] = case_run(c);
        CHECK(runs[c] != NULL && runs[c]->n_out == 301);
        if (!runs[c])
            return check_summary("test_step_reference");
    }
    if (print) {
        for (int c = 0; c < N_CASES; c++)
            for (int ch = 0; ch < N_CHANNELS; ch++) {
                int idx = vs_run_channel_index(runs[c], channels[ch]);
                for (int k = 0; k < N_INSTANTS; k++)
                    printf("{%d, %d, %d, %a},\n", c, ch, instants[k],
                           vs_run_channel(runs[c], idx)[instants[k]]);
            }
        return 0;
    }
    int n_rows = (int)(sizeof reference / sizeof *reference), identical = 0, bump_rows = 0;
    double worst = 0; /* largest |got − want| / scale, reported */
    CHECK(n_rows == N_CASES * N_CHANNELS * N_INSTANTS);
    for (int r = 0; r < n_rows; r++) {
        const ref_row *row = &reference[r];
        const vs_run *run = runs[row->c];
        int idx = vs_run_channel_index(run, channels[row->ch]);
        double got = vs_run_channel(run, idx)[row->k];
        double tol = 1e-12 * fmax(fabs(row->value), channel_max(run, idx));
        CHECK_NEAR(got, row->value, tol);
        identical += got == row->value;
        if (got != row->value)
            worst = fmax(worst, fabs(got - row->value) / fmax(fabs(row->value), channel_max(run, idx)));
        bump_rows += strstr(channels[row->ch], "bumpstop") && row->value != 0;
    }
    CHECK(bump_rows >= 8); /* the bump stops are hit in every case */
    printf("test_step_reference: %d of %d rows bit-identical, %d with a bump stop in contact; "
           "largest difference %.2g of the channel's scale (tolerance 1e-12)\n",
           identical, n_rows, bump_rows, worst);
    for (int c = 0; c < N_CASES; c++)
        vs_run_free(runs[c]);
    return check_summary("test_step_reference");
}
