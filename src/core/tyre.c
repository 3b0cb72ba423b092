/* tyre.c — point-follower and sector tyre contact (see tyre.h;
 * docs/theory/sector-tyre.md).
 *
 * The sector model follows the specification's construction with one
 * refinement: the 40 spoke directions (and midway directions between them)
 * only *detect* where the tyre's circle dips below the road; the contact
 * edges are then located exactly (root of the circle-road clearance), and the
 * deflected area a and the direction vector D are integrals over the contact
 * arc computed with Gauss-Legendre quadrature on rays cast at the Gauss
 * angles. So nothing jumps as a spoke touches down, the result does not
 * depend on where the spokes happen to point, and on level road a, D and the
 * resultant deflection reproduce the flat-ground values (hence the point
 * follower) to rounding. */
#include "tyre.h"

#include <math.h>

#define PI 3.14159265358979323846

/* Road height and slope at x (level at 0 without a route). */
static int road_at(const vs_route *route, vs_route_cursor *cursor, double x, double *h,
                   double *slope)
{
    if (!route) {
        *h = 0;
        *slope = 0;
        return 0;
    }
    return vs_route_eval(route, cursor, x, h, slope);
}

static void set_airborne(vs_tyre_contact *out)
{
    out->airborne = 1;
    out->deflection = 0;
    out->rate = 0;
    out->phi = 0;
    out->sin_phi = 0;
    out->cos_phi = 1;
    out->area = 1;
}

void vs_tyre_point(const vs_route *route, vs_route_cursor *cursor, double r, double wx,
                   double wy, double vx, double vy, vs_tyre_contact *out)
{
    double h, slope;
    out->off_profile = road_at(route, cursor, wx, &h, &slope);
    out->road_height = h;
    out->road_slope = slope;
    double defl = wy - r - h; /* = q + δ^t − h^r (2.22) */
    if (defl > 0) {
        set_airborne(out);
        return;
    }
    out->airborne = 0;
    out->deflection = defl;
    out->rate = vy - slope * vx; /* exact: the road point moves with the wheel */
    out->phi = 0;
    out->sin_phi = 0;
    out->cos_phi = 1;
    out->area = 1;
}

double vs_tyre_flat_area(double r, double d)
{
    if (d <= 0)
        return 0;
    double c = r - d;
    return r * r * acos(c / r) - c * sqrt(fmax(0.0, 2 * r * d - d * d));
}

/* 4-point Gauss-Legendre nodes and weights on [-1, 1], ascending. */
static const double gauss_t[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                  0.8611363115940526};
static const double gauss_w[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                  0.3478548451374538};

#define MAX_SAMPLES 512 /* sample directions over the lower half circle */
#define MAX_KNOTS 1024  /* knots inside the circle that are remembered */

/* One evaluation of the sector model: the circle and what is known of the
 * road under it. Angles α run over the lower half, −π < α < 0; the circle
 * point at α is (wx + r cos α, wy + r sin α), and α ↔ x is monotonic there,
 * so roots are found in x. */
typedef struct {
    const vs_route *route;
    vs_route_cursor *cursor;
    double r, wx, wy;
    /* accumulated over the contact arcs */
    double area, dx, dy;
    double near_dist2, near_x, near_y; /* road point nearest the centre so far */
} sector;

static double road_height(const sector *c, double x)
{
    double h, slope;
    road_at(c->route, c->cursor, x, &h, &slope);
    return h;
}

/* Height of the circle's lower arc above the road at abscissa x (< 0: the
 * road is inside the circle there). */
static double clearance_x(const sector *c, double x)
{
    double u = x - c->wx, q = c->r * c->r - u * u;
    return c->wy - sqrt(q > 0 ? q : 0) - road_height(c, x);
}

/* The abscissa in [a, b] where the clearance changes sign (fa, fb of opposite
 * signs), by the Illinois variant of regula falsi, to rounding. */
static double edge(const sector *c, double a, double fa, double b, double fb)
{
    int side = 0;
    for (int it = 0; it < 100 && fabs(b - a) > 1e-15 * (1 + fabs(a)); it++) {
        double m = (a * fb - b * fa) / (fb - fa);
        if (!((m > a && m < b) || (m > b && m < a)))
            m = 0.5 * (a + b); /* rounding put the secant outside: bisect */
        double fm = clearance_x(c, m);
        if (fm == 0)
            return m;
        if ((fm > 0) == (fb > 0)) {
            b = m;
            fb = fm;
            if (side == -1)
                fa *= 0.5;
            side = -1;
        } else {
            a = m;
            fa = fm;
            if (side == 1)
                fb *= 0.5;
            side = 1;
        }
    }
    return 0.5 * (a + b);
}

/* The least clearance on [a, b] (golden section; called on a sampled local
 * minimum, where it is unimodal), and where; stops once below zero. */
static double min_clearance(const sector *c, double a, double b, double *at)
{
    const double g = 0.6180339887498949;
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    double f1 = clearance_x(c, x1), f2 = clearance_x(c, x2);
    for (int it = 0; it < 40 && f1 >= 0 && f2 >= 0; it++) {
        if (f1 < f2) {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - g * (b - a);
            f1 = clearance_x(c, x1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + g * (b - a);
            f2 = clearance_x(c, x2);
        }
    }
    *at = f1 < f2 ? x1 : x2;
    return fmin(f1, f2);
}

/* One Gauss node at angle (cos ca, sin sa), weight w (in α): the road's
 * cross-section inside the circle, ∫ (h(x) − y_circle(x)) dx with
 * dx = −r sin α dα, and its first moments for the centroid direction D. */
static void add_node(sector *c, double ca, double sa, double w)
{
    double x = c->wx + c->r * ca, ylow = c->wy + c->r * sa, h = road_height(c, x);
    double depth = h - ylow;
    if (depth <= 0)
        return;
    double dxw = -c->r * sa * w;
    double gx = x - c->wx, gy = h - c->wy, ly = ylow - c->wy;
    c->area += depth * dxw;
    c->dx += gx * depth * dxw;
    c->dy += 0.5 * (gy * gy - ly * ly) * dxw;
    double d2 = gx * gx + gy * gy;
    if (d2 < c->near_dist2) {
        c->near_dist2 = d2;
        c->near_x = x;
        c->near_y = h;
    }
}

/* Gauss over the piece [a, b] of angles (arbitrary ends: one sincos for the
 * middle and two for the half-width offsets). */
static void integrate_piece(sector *c, double a, double b)
{
    double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    double cm = cos(mid), sm = sin(mid);
    for (int k = 0; k < 4; k++) {
        double ct = cos(half * gauss_t[k]), st = sin(half * gauss_t[k]);
        add_node(c, cm * ct - sm * st, sm * ct + cm * st, gauss_w[k] * half);
    }
}

/* Gauss over the whole sample interval starting at (cj, sj) = (cos, sin)
 * of its first angle: the node rotations are constants. */
static void integrate_full(sector *c, double cj, double sj, const double (*rot)[2], double half)
{
    for (int k = 0; k < 4; k++)
        add_node(c, cj * rot[k][0] - sj * rot[k][1], sj * rot[k][0] + cj * rot[k][1],
                 gauss_w[k] * half);
}

/* Newton on the road abscissa for a stationary distance to the centre,
 * d/dx [(x − wx)² + (h(x) − wy)²] = 0, from x; keeps the nearest point seen.
 * Exact in one step on flat ground (the point straight below). */
static void polish(sector *c, double x)
{
    for (int it = 0; it < 8; it++) {
        double h, s, k;
        if (c->route)
            vs_route_eval2(c->route, c->cursor, x, &h, &s, &k);
        else
            h = s = k = 0;
        double gx = x - c->wx, gy = h - c->wy, d2 = gx * gx + gy * gy;
        if (d2 < c->near_dist2) {
            c->near_dist2 = d2;
            c->near_x = x;
            c->near_y = h;
        }
        double f = gx + gy * s, df = 1 + s * s + gy * k;
        if (!(df > 0) || fabs(f) < 1e-15)
            break;
        x -= f / df;
    }
}

void vs_tyre_sector(const vs_route *route, vs_route_cursor *cursor, double r, int n_spokes,
                    double wx, double wy, double vx, double vy, vs_tyre_contact *out)
{
    double h0, slope0;
    out->off_profile = road_at(route, cursor, wx, &h0, &slope0);
    out->road_height = h0;
    out->road_slope = slope0;
    sector c = {route, cursor, r, wx, wy, 0, 0, 0, INFINITY, 0, 0};

    /* One pass over the knots under the tyre: an upper bound of the road
     * there (knots plus the cubic's rise above its chord, max|y''|·h²/8),
     * the knots inside the circle, and the nearest knot. */
    double hmax = route ? -INFINITY : 0.0, knot_x = NAN, knot_d2 = INFINITY;
    size_t inside[MAX_KNOTS];
    int n_inside = 0;
    if (route) {
        const size_t n = route->n;
        if (wx - r < route->x[0])
            hmax = route->y[0];
        if (wx + r > route->x[n - 1] && route->y[n - 1] > hmax)
            hmax = route->y[n - 1];
        for (size_t i = vs_route_index(route, cursor, wx - r); i < n && route->x[i] <= wx + r; i++) {
            if (route->top[i] > hmax)
                hmax = route->top[i];
            double kx = route->x[i] - wx, ky = route->y[i] - wy, d2 = kx * kx + ky * ky;
            if (ky < 0 && d2 < r * r) {
                if (n_inside < MAX_KNOTS)
                    inside[n_inside++] = i;
                if (d2 < knot_d2) {
                    knot_d2 = d2;
                    knot_x = route->x[i];
                }
            }
        }
    }
    if (wy - r >= hmax) { /* nothing under the tyre reaches its circle */
        set_airborne(out);
        return;
    }

    /* Sample directions: the spokes (one straight down, 2π/N apart) and the
     * directions midway, α_j = −π + j·step, j = 1..n; j = 0 and n+1 are the
     * horizontals, taken as clear. A circle point above every road height
     * needs no road look-up. Their sines and cosines by rotation. */
    if (n_spokes < 8)
        n_spokes = 8;
    int n_samples = n_spokes - 1; /* directions strictly inside the lower half */
    if (n_samples > MAX_SAMPLES - 2)
        n_samples = MAX_SAMPLES - 2;
    const double step = PI / (n_samples + 1), cstep = cos(step), sstep = sin(step);
    double xs[MAX_SAMPLES], fs[MAX_SAMPLES], cs[MAX_SAMPLES], ss[MAX_SAMPLES];
    cs[0] = -1;
    ss[0] = 0;
    for (int j = 1; j <= n_samples + 1; j++) {
        cs[j] = cs[j - 1] * cstep - ss[j - 1] * sstep;
        ss[j] = ss[j - 1] * cstep + cs[j - 1] * sstep;
    }
    cs[n_samples + 1] = 1;
    ss[n_samples + 1] = 0;
    for (int j = 0; j <= n_samples + 1; j++) {
        xs[j] = wx + r * cs[j];
        double y = wy + r * ss[j];
        fs[j] = (j == 0 || j == n_samples + 1 || y >= hmax) ? 1.0 : y - road_height(&c, xs[j]);
    }

    /* A knot inside the circle between two samples that both clear the road
     * marks contact the samples missed (a step's corner): it becomes an extra
     * sample there, so an arc is found as soon as a knot enters the circle,
     * with next to no area. */
    double extra_x[MAX_SAMPLES], extra_f[MAX_SAMPLES];
    for (int j = 0; j <= n_samples; j++)
        extra_f[j] = 0;
    for (int k = 0; k < n_inside; k++) {
        double kx = route->x[inside[k]];
        double alpha = -acos(fmax(-1.0, fmin(1.0, (kx - wx) / r)));
        int j = (int)floor((alpha + PI) / step);
        if (j < 0 || j > n_samples || fs[j] < 0 || fs[j + 1] < 0)
            continue;
        double f = clearance_x(&c, kx);
        if (f < extra_f[j]) {
            extra_f[j] = f;
            extra_x[j] = kx;
        }
    }
    /* the regular and extra samples merged, in order: abscissa, clearance */
    double mx[2 * MAX_SAMPLES], mf[2 * MAX_SAMPLES];
    int m = 0;
    for (int j = 0; j <= n_samples + 1; j++) {
        mx[m] = xs[j];
        mf[m++] = fs[j];
        if (j <= n_samples && extra_f[j] < 0) {
            mx[m] = extra_x[j];
            mf[m++] = extra_f[j];
        }
    }

    /* Contact arcs: runs of negative clearance, with exact edges; an arc can
     * also hide between two positive samples (a positive local minimum,
     * refined). Each arc is integrated in pieces cut at the fixed sample
     * angles, so that an edge crossing a cut only starts a piece of zero
     * width and the sums change continuously as the tyre rolls. */
    double rot[4][2], half = 0.5 * step;
    for (int k = 0; k < 4; k++) {
        rot[k][0] = cos(half * (1 + gauss_t[k]));
        rot[k][1] = sin(half * (1 + gauss_t[k]));
    }
    for (int q = 1; q < m - 1; q++) {
        double xa, xb;
        if (mf[q] < 0 && mf[q - 1] >= 0) {
            int k = q;
            while (mf[k + 1] < 0)
                k++;
            xa = edge(&c, mx[q - 1], mf[q - 1], mx[q], mf[q]);
            xb = edge(&c, mx[k], mf[k], mx[k + 1], mf[k + 1]);
        } else if (mf[q] >= 0 && mf[q] < mf[q - 1] && mf[q] < mf[q + 1] && mf[q] < 1.0) {
            double xm, fm = min_clearance(&c, mx[q - 1], mx[q + 1], &xm);
            if (fm >= 0)
                continue;
            xa = edge(&c, mx[q - 1], mf[q - 1], xm, fm);
            xb = edge(&c, xm, fm, mx[q + 1], mf[q + 1]);
        } else {
            continue;
        }
        double aa = -acos(fmax(-1.0, fmin(1.0, (xa - wx) / r)));
        double ab = -acos(fmax(-1.0, fmin(1.0, (xb - wx) / r)));
        /* the sample intervals holding the two edges */
        int ja = (int)floor((aa + PI) / step), jb = (int)floor((ab + PI) / step);
        ja = ja < 0 ? 0 : (ja > n_samples ? n_samples : ja);
        jb = jb < ja ? ja : (jb > n_samples ? n_samples : jb);
        if (ja == jb) {
            integrate_piece(&c, aa, ab);
            continue;
        }
        integrate_piece(&c, aa, -PI + (ja + 1) * step);
        for (int j = ja + 1; j < jb; j++)
            integrate_full(&c, cs[j], ss[j], rot, half);
        integrate_piece(&c, -PI + jb * step, ab);
    }

    double dn = sqrt(c.dx * c.dx + c.dy * c.dy);
    if (!(c.area > 0) || !(dn > 0)) {
        set_airborne(out);
        return;
    }
    out->airborne = 0;
    /* the ground pushes along −D; φ from the upward vertical, + leaning back */
    out->sin_phi = c.dx / dn;
    out->cos_phi = -c.dy / dn;
    out->phi = atan2(out->sin_phi, out->cos_phi);
    /* Resultant deflection: how deep the road reaches into the circle, r less
     * the distance from the centre to the nearest road point (the nearest of
     * the quadrature's and the knots' points, each polished by Newton). On
     * flat ground that is the point follower's deflection exactly; on one
     * convex obstacle it is the depth where D points; and unlike a single ray
     * along D it stays continuous when the contact splits into two arcs or
     * two arcs merge (a tyre on the ground touching a bump ahead). Its rate
     * follows by the envelope theorem: δ̇ = −n̂·v with n̂ the unit vector to
     * the nearest point — exact within RK4's stages; on flat ground the
     * point follower's q̇. */
    double node_x = c.near_x;
    polish(&c, node_x);
    if (knot_d2 < r * r)
        polish(&c, knot_x);
    double dist = sqrt(c.near_dist2);
    out->deflection = dist - r;
    if (out->deflection > 0) {
        set_airborne(out);
        return;
    }
    double nx = (c.near_x - wx) / dist, ny = (c.near_y - wy) / dist;
    out->rate = -(nx * vx + ny * vy);
    double flat = vs_tyre_flat_area(r, -out->deflection);
    out->area = flat > 1e-15 ? c.area / flat : 1.0;
}
