/* test_tyre.c — the sector tyre's required behaviour (docs/theory/sector-tyre.md):
 *  - level road: the point follower's deflection, φ = 0, A = 1, same rate, to
 *    rounding, for deflections up to 0.3·r and any set of spoke directions;
 *  - long waves (≫ 2πr): within 2 % of the point follower;
 *  - the 200 mm half-round (generated, and the 8 in bump of the OpenCRG
 *    file): force before the centre reaches the leading edge, no steps, the
 *    horizontal component against the motion while climbing and with it while
 *    descending;
 *  - a 50 mm step: force and φ continuous;
 *  - the flat-ground area formula against geometry;
 *  - route rays against hand-solved intersections.
 * The wheel centre is moved along the road at a fixed height, the way a
 * tyre-test rig would. */
#include "check.h"
#include "crg.h"
#include "road_gen.h"
#include "test_roads.h"
#include "tyre.h"

#include <stdlib.h>

#define PI 3.14159265358979323846
#ifndef VS_SHARED_DIR
#define VS_SHARED_DIR "."
#endif


/* vertical force per unit stiffness of a linear tyre: −δ·A·cos φ */
static double vertical(const vs_tyre_contact *c) { return -c->deflection * c->area * c->cos_phi; }

static void test_flat_area(void)
{
    /* half the disc at d = r, the whole disc at 2r, a thin segment ≈ (4/3)√(2r)·d^(3/2) */
    CHECK_NEAR(vs_tyre_flat_area(0.6, 0.6), 0.5 * PI * 0.36, 1e-15);
    CHECK_NEAR(vs_tyre_flat_area(0.6, 1.2), PI * 0.36, 1e-14);
    double d = 1e-6;
    CHECK_REL(vs_tyre_flat_area(0.6, d), 4.0 / 3.0 * sqrt(1.2) * pow(d, 1.5), 1e-5);
}

static void test_ray(void)
{
    const double x[] = {0, 1, 2, 3}, y[] = {0, 0, 0, 0};
    vs_route *r;
    vs_route_new(x, y, 4, VS_ROUTE_REFUSE, "flat", &r, NULL);
    double s;
    /* from (1, 1) down at 45°: hits (2, 0) after √2 */
    CHECK(vs_route_ray(r, NULL, 1, 1, sqrt(0.5), -sqrt(0.5), 2, &s));
    CHECK_NEAR(s, sqrt(2.0), 1e-14);
    CHECK(!vs_route_ray(r, NULL, 1, 1, sqrt(0.5), -sqrt(0.5), 1.4, &s)); /* too short */
    CHECK(vs_route_ray(r, NULL, 2.5, 1, -sqrt(0.5), -sqrt(0.5), 5, &s)); /* backwards, off the end */
    CHECK_NEAR(s, sqrt(2.0), 1e-14);
    CHECK(vs_route_ray(r, NULL, -1, 1, sqrt(0.5), -sqrt(0.5), 5, &s)); /* starting before the road */
    CHECK_NEAR(s, sqrt(2.0), 1e-14);
    vs_route_free(r);
    /* a circle bump of radius 0.2: a ray straight at its centre stops at the surface */
    vs_profile p;
    vs_route *b = route_of(vs_road_half_round(1, 0.2, 1, 0.0005, &p, NULL), &p);
    CHECK(vs_route_ray(b, NULL, 1.2 - 0.5, 0.5, sqrt(0.5), -sqrt(0.5), 2, &s));
    CHECK_NEAR(s, sqrt(0.5) - 0.2, 2e-4); /* spline through 0.5 mm samples of the circle */
    vs_route_free(b);
}

static void test_level_road_identity(void)
{
    const double r = 0.6;
    const int spokes[] = {36, 40, 44, 52, 64};
    /* a level road of many knots, so knots fall anywhere under the tyre */
    vs_profile p;
    vs_route *road = route_of(vs_road_level(20, 0.013, &p, NULL), &p);
    double worst_defl = 0, worst_phi = 0, worst_area = 0, worst_rate = 0;
    for (int si = 0; si < 5; si++)
        for (double d = 0.0005; d <= 0.3 * r; d += 0.0073)
            for (double wx = 5.0; wx < 5.1; wx += 0.0171) {
                vs_tyre_contact pt, sc;
                vs_tyre_point(road, NULL, r, wx, r - d, 12.0, -0.3, &pt);
                vs_tyre_sector(road, NULL, r, spokes[si], wx, r - d, 12.0, -0.3, &sc);
                worst_defl = fmax(worst_defl, fabs(sc.deflection - pt.deflection));
                worst_phi = fmax(worst_phi, fabs(sc.phi));
                worst_area = fmax(worst_area, fabs(sc.area - 1));
                worst_rate = fmax(worst_rate, fabs(sc.rate - pt.rate));
            }
    printf("level road, sector - point: deflection %.2g m, phi %.2g rad, A - 1 %.2g, rate %.2g m/s\n",
           worst_defl, worst_phi, worst_area, worst_rate);
    CHECK_NEAR(worst_defl, 0, 1e-12);
    /* φ = atan of D_x / D_y: the edges are roots at x ≈ 5 m (rounding 1e-15 m)
     * and D_y of a 0.5 mm contact is 1e-5 m³, so 1e-11 rad is rounding here */
    CHECK_NEAR(worst_phi, 0, 1e-11);
    CHECK_NEAR(worst_area, 0, 1e-9); /* 0.5 mm deflections: the edge roots' rounding */
    CHECK_NEAR(worst_rate, 0, 1e-12);
    vs_route_free(road);
}

static void test_long_waves(void)
{
    const double r = 0.6, depth = 0.04;
    vs_profile p;
    vs_route *road = route_of(vs_road_sine(5, 0.01, 20.0, 3, 5, &p, NULL), &p);
    double worst = 0;
    for (double wx = 6; wx < 64; wx += 0.05) {
        double h = vs_route_height(road, NULL, wx);
        vs_tyre_contact pt, sc;
        vs_tyre_point(road, NULL, r, wx, h + r - depth, 10, 0, &pt);
        vs_tyre_sector(road, NULL, r, 40, wx, h + r - depth, 10, 0, &sc);
        worst = fmax(worst, fabs(vertical(&sc) / vertical(&pt) - 1));
    }
    printf("long waves (20 m, 10 mm): worst vertical-force difference %.3f %%\n", 100 * worst);
    CHECK(worst < 0.02);
    vs_route_free(road);
}

/* Roll the tyre over a bump at a fixed centre height; check onset, smoothness
 * and the horizontal component. lead is where the bump's leading edge is. */
static void check_bump(vs_route *road, double lead, double trail, const char *name)
{
    /* 0.1 mm steps: a smooth force changes little between them, a sector
     * step (a jump) would show whatever the resolution */
    const double r = 0.6, wy = r - 0.04, step = 0.0001;
    int n = (int)((trail - lead + 2 * r) / step);
    double *f = malloc((size_t)n * sizeof *f), *phi = malloc((size_t)n * sizeof *phi);
    double peak = 0, onset = NAN;
    vs_route_cursor cur = {0};
    vs_tyre_contact flat;
    vs_tyre_point(road, NULL, r, lead - 2, wy, 5, 0, &flat);
    for (int i = 0; i < n; i++) {
        double wx = lead - r + i * step;
        vs_tyre_contact c;
        vs_tyre_sector(road, &cur, r, 40, wx, wy, 5, 0, &c);
        f[i] = vertical(&c);
        phi[i] = c.phi;
        peak = fmax(peak, f[i]);
        if (isnan(onset) && f[i] > vertical(&flat) * 1.001)
            onset = wx;
    }
    double worst_jump = 0, worst_kink = 0;
    int climbing_back = 1, descending_forward = 1;
    for (int i = 1; i < n; i++) {
        worst_jump = fmax(worst_jump, fabs(f[i] - f[i - 1]));
        if (i > 1)
            worst_kink = fmax(worst_kink, fabs(f[i] - 2 * f[i - 1] + f[i - 2]));
        double wx = lead - r + i * step, mid = 0.5 * (lead + trail);
        if (f[i] > vertical(&flat) * 1.01) { /* on the bump */
            if (wx < mid - 0.02) climbing_back &= phi[i] > 0;      /* force up and back */
            if (wx > mid + 0.02) descending_forward &= phi[i] < 0; /* up and forward */
        }
    }
    printf("%s: onset at %.3f m (leading edge %.3f), peak %.4f, largest 0.1 mm step %.3f %%, "
           "largest kink %.3f %% of the peak\n", name, onset, lead, peak, 100 * worst_jump / peak,
           100 * worst_kink / peak);
    CHECK(onset < lead); /* felt before the centre reaches the edge */
    CHECK(worst_jump < 0.01 * peak);
    CHECK(climbing_back);
    CHECK(descending_forward);
    free(f);
    free(phi);
}

static void test_half_round(void)
{
    vs_profile p;
    vs_route *bump = route_of(vs_road_half_round(5, 0.2, 5, 0.001, &p, NULL), &p);
    check_bump(bump, 5.0, 5.4, "200 mm half-round");
    vs_route_free(bump);

    vs_crg *crg;
    vs_error err;
    if (vs_crg_load(VS_SHARED_DIR "/data/roads/halfround_8in.crg", &crg, &err) != VS_OK) {
        fprintf(stderr, "%s\n", err.message);
        CHECK(0);
        return;
    }
    vs_crg_section(crg, 0, &p, &err);
    vs_crg_free(crg);
    vs_route *crg_bump = route_of(VS_OK, &p);
    check_bump(crg_bump, 50.0, 50.4064, "8 in half-round (OpenCRG)");
    vs_route_free(crg_bump);
}

static void test_step(void)
{
    const double r = 0.6, wy = r - 0.03; /* resting on the lower level, 30 mm deflection */
    vs_profile p;
    vs_route *road = route_of(vs_road_step(5, 0.05, 0.005, 5, &p, NULL), &p);
    double prev_f = NAN, prev_phi = NAN, worst_f = 0, worst_phi = 0, peak = 0;
    for (double wx = 4.3; wx < 5.6; wx += 0.0001) { /* 0.1 mm: see check_bump */
        vs_tyre_contact c;
        vs_tyre_sector(road, NULL, r, 40, wx, wy, 5, 0, &c);
        double f = vertical(&c);
        if (!isnan(prev_f)) {
            worst_f = fmax(worst_f, fabs(f - prev_f));
            worst_phi = fmax(worst_phi, fabs(c.phi - prev_phi));
        }
        peak = fmax(peak, f);
        prev_f = f;
        prev_phi = c.phi;
    }
    printf("50 mm step: largest 0.1 mm change of force %.3f %% of its peak, of phi %.4f rad\n",
           100 * worst_f / peak, worst_phi);
    CHECK(worst_f < 0.01 * peak);
    CHECK(worst_phi < 0.005);
    vs_route_free(road);
}

int main(void)
{
    test_flat_area();
    test_ray();
    test_level_road_identity();
    test_long_waves();
    test_half_round();
    test_step();
    return check_summary("test_tyre");
}
