/* test_fast_paths.c — the inner loop's short cuts against the plain paths
 * they replace: the road's power form (Horner, no division) against the
 * spline's textbook form (vs_route_eval) at every kind of point, the inline
 * look-up from the cursor's interval against the called one (bit-equal),
 * the RK4 step that reuses an output instant's evaluation against the one
 * that evaluates it (bit-equal), and the pitch angle's series sin/cos
 * continuous where it hands over to libm (|θ| = 0.25 rad). */
#include "check.h"
#include "model.h"
#include "vehicles.h"

#include <stdlib.h>

enum { N_POINTS = 2000 };

/* A rough road on an uneven grid: heights from a fixed linear congruential
 * sequence (±5 cm), spacing 10-30 mm. */
static vs_route *rough_road(double *y_max)
{
    static double x[N_POINTS], y[N_POINTS];
    unsigned long s = 12345;
    *y_max = 0;
    for (int i = 0; i < N_POINTS; i++) {
        s = s * 6364136223846793005UL + 1442695040888963407UL;
        double u = (double)(s >> 11) / 9007199254740992.0; /* [0, 1) */
        x[i] = i == 0 ? 0.0 : x[i - 1] + 0.01 + 0.02 * u;
        y[i] = i < 10 ? 0.0 : 0.1 * (u - 0.5);
        if (fabs(y[i]) > *y_max)
            *y_max = fabs(y[i]);
    }
    vs_route *r = NULL;
    vs_error err;
    if (vs_route_new(&r, x, y, N_POINTS, VS_ROUTE_REFUSE, "rough road", &err) != VS_OK)
        fprintf(stderr, "unexpected: %s\n", err.message);
    return r;
}

/* Horner on the power form equals the textbook form to rounding: within
 * 1e-14 of the road's height range (a few ulps of 5 cm), the slope within
 * 1e-11 m/m (slopes reach ~10 here; the form's 1/h terms lose some digits). */
static void test_power_form_equals_spline(void)
{
    double y_max;
    vs_route *r = rough_road(&y_max);
    if (!r)
        return;
    vs_route_cursor a = {0}, b = {0};
    double worst_h = 0, worst_s = 0;
    int same_where = 1;
    const double end = vs_route_end(r);
    for (int k = -50; k <= 40050; k++) {
        double x = k * end / 40000.0; /* before the start, inside, past the end */
        double h1, s1, h2, s2;
        int w1 = vs_route_eval(r, &a, x, &h1, &s1), w2 = vs_route_eval_horner(r, &b, x, &h2, &s2);
        same_where &= w1 == w2;
        worst_h = fmax(worst_h, fabs(h1 - h2));
        worst_s = fmax(worst_s, fabs(s1 - s2));
    }
    for (size_t i = 0; i < r->n; i++) { /* at every knot, the last one included */
        double h1, s1, h2, s2;
        vs_route_eval(r, NULL, r->x[i], &h1, &s1);
        vs_route_eval_horner(r, NULL, r->x[i], &h2, &s2);
        CHECK_NEAR(h2, r->y[i], 1e-14 * y_max); /* interpolates its data */
        worst_h = fmax(worst_h, fabs(h1 - h2));
        worst_s = fmax(worst_s, fabs(s1 - s2));
    }
    CHECK(same_where);
    CHECK_NEAR(worst_h, 0.0, 1e-14 * y_max);
    CHECK_NEAR(worst_s, 0.0, 1e-11);
    vs_route_free(r);
}

/* The inline look-up gives exactly what the called one gives, whether x is in
 * the cursor's interval, ahead of it, behind it, or off the road. */
static void test_near_equals_called(void)
{
    double y_max;
    vs_route *r = rough_road(&y_max);
    if (!r)
        return;
    vs_route_cursor a = {0}, b = {0};
    int equal = 1;
    double x = -0.5;
    for (int k = 0; k < 20000; k++) {
        x += (k % 97 == 0) ? -3.0 : 0.0083; /* a wheel's steps, and jumps back */
        double h1, s1, h2, s2;
        int w1 = vs_route_eval_near(r, &a, x, &h1, &s1), w2 = vs_route_eval_horner(r, &b, x, &h2, &s2);
        equal &= w1 == w2 && h1 == h2 && s1 == s2;
    }
    CHECK(equal);
    vs_route_free(r);
}

/* vs_model_rk4_step_from with the evaluation at (t, y) is the same step as
 * vs_model_rk4_step, to the bit, for 2 and 4 axles over 3000 steps on the
 * rough road. */
static void test_step_from_evaluation(void)
{
    double y_max;
    vs_route *r = rough_road(&y_max);
    if (!r)
        return;
    for (int n = 2; n <= 4; n += 2) {
        vs_vehicle v = test_vehicle(n, 2.5e5, 1.5e4, 1.2e6, 0.8, 0.1);
        v.cg_h = 1.1;
        vs_model m1, m2;
        vs_error err;
        if (vs_model_init(&m1, &v, r, 30 / 3.6, VS_TYRE_POINT, &err) != VS_OK ||
            vs_model_init(&m2, &v, r, 30 / 3.6, VS_TYRE_POINT, &err) != VS_OK) {
            fprintf(stderr, "unexpected: %s\n", err.message);
            CHECK(0);
            continue;
        }
        double y1[2 * VS_MAX_DOF] = {0}, y2[2 * VS_MAX_DOF] = {0};
        int equal = 1, bad = 0;
        for (int k = 0; k < 3000 && !bad; k++) {
            double t = k * 1e-3;
            vs_eval e;
            bad |= vs_model_eval(&m2, t, y2, y2 + m2.n_dof, &e);
            bad |= vs_model_rk4_step(&m1, t, 1e-3, y1);
            bad |= vs_model_rk4_step_from(&m2, t, 1e-3, y2, &e);
            for (int j = 0; j < 2 * m1.n_dof; j++)
                equal &= y1[j] == y2[j];
        }
        CHECK(!bad);
        CHECK(equal);
        CHECK(fabs(y1[0]) > 1e-4); /* the road moved the body: a real test */
    }
    vs_route_free(r);
}

/* The accelerations are continuous in θ where the series hands over to libm:
 * at θ = 0.25 and the next double above, q̈ agrees to 1e-12 of its size. */
static void test_pitch_series_handover(void)
{
    vs_vehicle v = test_vehicle(2, 2.5e5, 1.5e4, 1.2e6, 0.8, 0.1);
    v.cg_h = 1.1;
    vs_model m;
    vs_error err;
    if (vs_model_init(&m, &v, NULL, 0, VS_TYRE_POINT, &err) != VS_OK) {
        fprintf(stderr, "unexpected: %s\n", err.message);
        CHECK(0);
        return;
    }
    double q[VS_MAX_DOF] = {0.01, 0.25, 0.0, -0.01}, qd[VS_MAX_DOF] = {0.1, 0.2, -0.1, 0.3};
    vs_eval below, above;
    vs_model_eval(&m, 0, q, qd, &below);
    q[1] = nextafter(0.25, 1.0);
    vs_model_eval(&m, 0, q, qd, &above);
    for (int j = 0; j < m.n_dof; j++)
        CHECK_NEAR(above.qdd[j], below.qdd[j], 1e-12 * (1 + fabs(below.qdd[j])));
}

int main(void)
{
    test_power_form_equals_spline();
    test_near_equals_called();
    test_step_from_evaluation();
    test_pitch_series_handover();
    return check_summary("test_fast_paths");
}
