/* vehicles.h — test vehicles built in C, for the core's unit tests. */
#ifndef VS_TEST_VEHICLES_H
#define VS_TEST_VEHICLES_H

#include <string.h>

#include "vehicle.h"

/* A linear vehicle of n axles: spring k, damper c, tyre kt per axle (counts
 * 1, ratios 1), arms of length d (negative: leading) and height e. The CG
 * sits at the loaded wheel-centre height when e = 0 ("horizontal arms at CG
 * height", docs/theory/model.md's eigenfrequency test). */
static inline vs_vehicle test_vehicle(int n_axles, double k, double c, double kt, double d,
                                      double e)
{
    vs_vehicle v;
    memset(&v, 0, sizeof v);
    strcpy(v.name, "test vehicle");
    v.mass = 10000;
    v.pitch_inertia = 30000;
    v.n_axles = n_axles;
    const double spacing[4] = {0, 2.0, 1.4, 1.4};
    double wheelbase = 0;
    for (int i = 1; i < n_axles; i++)
        wheelbase += spacing[i];
    v.cg_x = 0.45 * wheelbase; /* off-centre: unequal axle loads */
    for (int i = 0; i < n_axles; i++) {
        vs_axle *a = &v.axle[i];
        a->unsprung_mass = 400 + 50 * i;
        a->spacing = spacing[i];
        a->arm_d = d;
        a->arm_e = e;
        vs_charac_linear(&a->spring.ch, k, 0.3, NULL);
        a->spring.ratio = 1;
        a->spring.count = 1;
        a->spring.initial = -0.1;
        vs_charac_linear(&a->damper.ch, c, 3.0, NULL);
        if (c == 0)
            vs_charac_zero(&a->damper.ch);
        a->damper.ratio = 1;
        a->damper.count = 1;
        vs_charac_zero(&a->bumpstop.ch);
        a->bumpstop.ratio = 1;
        a->bumpstop.count = 1;
        a->bumpstop.initial = 0.05;
        a->tyre.radius = 0.5;
        a->tyre.initial = -0.04;
        a->tyre.count = 1;
        vs_charac_linear(&a->tyre.stiffness, kt, 0.2, NULL);
        vs_charac_zero(&a->tyre.damping);
    }
    v.cg_h = v.axle[0].tyre.radius + v.axle[0].tyre.initial + 0.0; /* wheel-centre height */
    v.n_points = 0;
    return v;
}

#endif
