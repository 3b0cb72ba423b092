/* bench_linear.c — cost of the linear analysis (linear.h) on a 2-axle linear test
 * vehicle: µs per linearisation, per eigen-decomposition (modes), per FRF point
 * and per spectral ride evaluation (512 and 256 grid points), against a 25 s
 * simulation (dt = 1 ms) measured in the same moment. Prints figures only. */
#include <stdio.h>
#include <time.h>

#include "../tests/c/vehicles.h"
#include "linear.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(void)
{
    vs_vehicle v = test_vehicle(2, 2.0e5, 8000, 1.2e6, 0.8, 0.0);
    vs_linear_options o;
    vs_linear_options_default(&o);
    static vs_linear lin;
    vs_error err;
    double t0 = now();
    int reps = 200;
    for (int r = 0; r < reps; r++)
        if (vs_linearise(&v, &o, &lin, &err) != VS_OK) {
            fprintf(stderr, "%s\n", err.message);
            return 1;
        }
    double t_lin = (now() - t0) / reps;

    vs_mode osc[VS_LINEAR_MAX_STATES], real[VS_LINEAR_MAX_STATES];
    int n_osc, n_real;
    reps = 20000;
    t0 = now();
    for (int r = 0; r < reps; r++)
        vs_linear_modes(&lin, osc, &n_osc, real, &n_real, &err);
    double t_modes = (now() - t0) / reps;

    int k = vs_linear_output_index(&lin, "cg.az");
    double re, im, sink = 0;
    reps = 200000;
    t0 = now();
    for (int r = 0; r < reps; r++) {
        vs_linear_frf(&lin, k, 10.0, 0.1 + 1e-4 * r, &re, &im, &err);
        sink += re;
    }
    double t_frf = (now() - t0) / reps;

    vs_road_psd psd = {.gd_n0 = 256e-6, .n0 = 0.1, .w = 2};
    double t_ride[2], rms;
    const size_t counts[2] = {512, 256};
    for (int c = 0; c < 2; c++) {
        reps = 200;
        t0 = now();
        for (int r = 0; r < reps; r++)
            vs_linear_ride(&lin, k, 40 / 3.6, &psd, VS_WEIGHTING_WB, 0.011, 2.83, counts[c], NULL, &rms,
                           &err);
        t_ride[c] = (now() - t0) / reps;
    }

    vs_sim_options so;
    vs_sim_options_default(&so);
    so.speed = 0;
    so.q0[0] = 1e-3;
    vs_run *run;
    t0 = now();
    vs_simulate(&v, NULL, &so, &run, &err);
    double t_sim = now() - t0;
    vs_run_free(run);

    printf("linearise (equilibrium + %d central differences): %8.1f µs\n",
           2 * lin.n_states + 2 * lin.n_axles, 1e6 * t_lin);
    printf("modes (dgeev, %dx%d):                             %8.2f µs\n", lin.n_states, lin.n_states,
           1e6 * t_modes);
    printf("FRF, one frequency, one output:                    %8.3f µs (sink %g)\n", 1e6 * t_frf,
           sink * 0);
    for (int c = 0; c < 2; c++)
        printf("spectral ride r.m.s., %4zu points:                 %8.1f µs\n", counts[c],
               1e6 * t_ride[c]);
    printf("baseline: 25 s simulation at dt = 1 ms:            %8.1f µs (%.0fx a 512-point spectral value)\n",
           1e6 * t_sim, t_sim / t_ride[0]);
    return 0;
}
