/* step_cases.h — the model-step test cases of issue 18: 2-, 3- and 4-axle
 * vehicles with nonlinear dampers, tyre damping, measuring points and bump
 * stops that are hit on a road with a 12 cm ramp bump and a pothole. Used by
 * test_step_reference.c (values recorded from the code before the step was
 * reworked) and test_batch_lockstep.c (lock-step lanes against scalar runs). */
#ifndef VS_TEST_STEP_CASES_H
#define VS_TEST_STEP_CASES_H

#include <math.h>
#include <string.h>

#include "route.h"
#include "run.h"
#include "vehicles.h"

/* Vehicle of n axles; `variant` scales stiffness and damping a little, as the
 * points of a finite-difference gradient or a sweep row differ. */
static inline vs_vehicle step_case_vehicle(int n, double variant)
{
    vs_vehicle v = test_vehicle(n, 2.5e5 * (1 + 0.1 * variant), 1.5e4, 1.2e6, n == 3 ? -0.6 : 0.8,
                                0.1);
    v.cg_h = 1.1;
    /* the demo 4x4's bump stop (vehicles/demo4x4.lua) with 4 cm clearance */
    const double bx[6] = {-0.06, -0.04, -0.02, 0.05, 0.10, 0.15};
    const double bc[6] = {4.0e6, 1.5e6, 0.3e6, 0, 0, 0};
    /* a damper stiffer in rebound, with blow-off in bump */
    const double dx[6] = {-1.0, -0.3, -0.1, 0.1, 0.3, 1.0};
    const double dc[6] = {0.6e4, 1.0e4, 1.4e4, 2.0e4, 2.6e4, 1.6e4};
    for (int i = 0; i < n; i++) {
        vs_axle *a = &v.axle[i];
        vs_charac_init(&a->bumpstop.ch, bx, bc, "bump stop", NULL);
        a->bumpstop.initial = 0.04;
        double dcs[6];
        for (int k = 0; k < 6; k++)
            dcs[k] = dc[k] * (1 + 0.05 * variant);
        vs_charac_init(&a->damper.ch, dx, dcs, "damper", NULL);
        vs_charac_linear(&a->tyre.damping, 2000, 3.0, NULL);
    }
    v.n_points = 2;
    strcpy(v.point[0].name, "driver");
    v.point[0].x = 0.3;
    v.point[0].h = 1.8;
    strcpy(v.point[1].name, "rear");
    v.point[1].x = 3.0;
    v.point[1].h = 1.5;
    return v;
}

/* Level road sampled every 5 cm with a 1 m long, 12 cm high cosine bump at 10 m
 * and a 0.5 m long, 6 cm deep cosine pothole at 25 m, to 80 m. */
static inline vs_route *step_case_road(void)
{
    enum { N = 1601 };
    static double x[N], y[N];
    const double pi = 3.14159265358979323846;
    for (int k = 0; k < N; k++) {
        x[k] = 0.05 * k;
        y[k] = 0;
        if (x[k] > 10 && x[k] < 11)
            y[k] = 0.06 * (1 - cos(2 * pi * (x[k] - 10)));
        if (x[k] > 25 && x[k] < 25.5)
            y[k] = -0.03 * (1 - cos(2 * pi * (x[k] - 25) / 0.5));
    }
    vs_route *r = NULL;
    vs_error err;
    vs_route_new(x, y, N, VS_ROUTE_REFUSE, "step case road", &r, &err);
    return r;
}

static inline void step_case_options(vs_sim_options *o)
{
    vs_sim_options_default(o);
    o->speed = 40 / 3.6;
    o->t_end = 3.0;
}

#endif
