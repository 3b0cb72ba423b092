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
#include <string.h>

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

void vs_tyre_set_airborne(vs_tyre_contact *out)
{
    out->airborne = 1;
    out->depth = 0;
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
    int off = road_at(route, cursor, wx, &h, &slope);
    vs_tyre_point_contact(off, h, slope, r, wy, vx, vy, out);
}

double vs_tyre_flat_area(double r, double d)
{
    if (d <= 0)
        return 0;
    double c = r - d, w = sqrt(fmax(0.0, d * (2 * r - d)));
    return r * r * atan2(w, c) - c * w; /* atan2: well conditioned at small d */
}

double vs_tyre_area_factor(double r, double deflection, double depth)
{
    if (!(depth > 0) || !(deflection < 0))
        return 1.0;
    return vs_tyre_flat_area(r, -deflection) / vs_tyre_flat_area(r, depth);
}

/* 4-point Gauss-Legendre nodes and weights on [-1, 1], ascending. */
static const double gauss_t[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                  0.8611363115940526};
static const double gauss_w[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                  0.3478548451374538};

#define MAX_SAMPLES 512 /* sample directions over the lower half circle */
#define MAX_POINTS 8192 /* road samples (knots, extrema) under the tyre that are used */

/* One evaluation of the sector model: the circle and what is known of the
 * road under it. Angles α run over the lower half, −π < α < 0; the circle
 * point at α is (wx + r cos α, wy + r sin α), and α ↔ x is monotonic there,
 * so roots are found in x. */
typedef struct {
    const vs_route *route;
    vs_route_cursor *cursor;
    double r, wx, wy;
    double h0; /* road height under the centre: the quadrature integrates h − h0 only */
    /* accumulated over the contact arcs: the quadrature's part (h − h0) */
    double area, dx, dy;
    /* the closed-form part (circle against the level h0) and the arc sums
     * behind the gradients (see arc_closed_form) */
    double c_area, c_dx, c_dy, len, dadx, cc, ss, sc;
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

/* The road's part of the cross-section over [xa, xb] inside one knot
 * interval i of the spline, measured from the level h0 of the road under the
 * centre: ∫ (h − h0) dx and its first moments ∫ u (h − h0) dx and
 * ∫ ½ (h − h0)(h + h0 − 2 wy) dx. The integrands are polynomials of degree
 * 3, 4 and 6 there, so 4-point Gauss-Legendre (exact to degree 7) gives them
 * to rounding, whatever the road's shape; on level road they are zero. The
 * circle's part against the level h0 is closed form (arc_closed_form). */
static void integrate_cubic(sector *c, size_t i, double xa, double xb)
{
    const vs_route *rt = c->route;
    double x0 = rt->x[i], h = rt->x[i + 1] - x0, y0 = rt->y[i], y1 = rt->y[i + 1];
    double m0 = rt->m[i], m1 = rt->m[i + 1], h6 = h * h / 6.0;
    double mid = 0.5 * (xa + xb), half = 0.5 * (xb - xa);
    for (int k = 0; k < 4; k++) {
        double x = mid + half * gauss_t[k], w = half * gauss_w[k];
        double b = (x - x0) / h, a = 1.0 - b;
        double y = a * y0 + b * y1 + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h6;
        double e = (y - c->h0) * w, u = x - c->wx;
        c->area += e;
        c->dx += u * e;
        c->dy += 0.5 * e * (y + c->h0 - 2 * c->wy);
        double gy = y - c->wy, d2 = u * u + gy * gy;
        if (d2 < c->near_dist2) {
            c->near_dist2 = d2;
            c->near_x = x;
            c->near_y = y;
        }
    }
}

/* The same over [xa, xb] where the road is level at height y (its
 * continuation beyond either end). */
static void integrate_level(sector *c, double y, double xa, double xb)
{
    double e = y - c->h0, ua = xa - c->wx, ub = xb - c->wx;
    c->area += e * (xb - xa);
    c->dx += 0.5 * e * (ub * ub - ua * ua);
    c->dy += 0.5 * e * (y + c->h0 - 2 * c->wy) * (xb - xa);
}

/* The road's part over one contact arc [xa, xb], piece by piece. */
static void integrate_arc(sector *c, double xa, double xb)
{
    const vs_route *rt = c->route;
    if (!rt)
        return; /* level road at 0 = h0: nothing */
    const size_t n = rt->n;
    double x = xa;
    if (x < rt->x[0]) {
        double e = fmin(xb, rt->x[0]);
        integrate_level(c, rt->y[0], x, e);
        x = e;
    }
    if (x < xb && x < rt->x[n - 1]) {
        for (size_t i = vs_route_index(rt, c->cursor, x); x < xb && i + 1 < n; i++) {
            double q = fmin(xb, rt->x[i + 1]);
            if (q > x)
                integrate_cubic(c, i, x, q);
            x = q;
        }
    }
    if (x < xb)
        integrate_level(c, rt->y[n - 1], x, xb);
}

/* The closed-form part of one contact arc between the edges ua < ub (circle
 * abscissas relative to the centre, angles α = −acos(u/r)): the area between
 * the level h0 and the circle, ∫ (h0 − y_c) dx, its moments, and the arc
 * integrals that give the gradients of the area and moments with respect to
 * the centre (transport over the moving circle arc, normal (cos α, sin α)):
 *   ∂a/∂wx = r Σ(sin αb − sin αa),  ∂a/∂wy = −Σ(ub − ua) (the contact length),
 *   ∂D/∂w  = −a·I + r² ∫ (cos α, sin α)(cos α, sin α)ᵀ dα.
 * Angle differences come from asin(u/r) = α + π/2, accurate for the short
 * arcs of small deflections where two acos near π/2 would cancel. */
static void arc_closed_form(sector *c, double ua, double ub)
{
    const double r = c->r, r2 = r * r, k = c->h0 - c->wy;
    ua = fmax(-r, fmin(r, ua));
    ub = fmax(-r, fmin(r, ub));
    double qa = sqrt((r - ua) * (r + ua)), qb = sqrt((r - ub) * (r + ub)); /* −r sin α */
    double span = asin(ub / r) - asin(ua / r);                              /* αb − αa */
    /* ∫ (k + √(r² − u²)) du = k u + (u √(r² − u²) + r² asin(u/r)) / 2 */
    c->c_area += k * (ub - ua) + 0.5 * (ub * qb - ua * qa + r2 * span);
    c->c_dx += 0.5 * k * (ub - ua) * (ub + ua) - (qb * qb * qb - qa * qa * qa) / 3.0;
    c->c_dy += 0.5 * ((k * k - r2) * (ub - ua) + (ub * ub * ub - ua * ua * ua) / 3.0);
    c->len += ub - ua;
    c->dadx += qa - qb;
    /* ∫cos² = α/2 + sin2α/4, ∫sin² = α/2 − sin2α/4, ∫sin cos = sin²α/2, with
     * cos α = u/r, sin α = −q/r */
    double s2 = 0.5 * (ub * qb - ua * qa) / r2 * -1.0;
    c->cc += 0.5 * span + s2;
    c->ss += 0.5 * span - s2;
    c->sc += 0.5 * (qb * qb - qa * qa) / r2;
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

double vs_tyre_flat_depth(double r, double a)
{
    if (!(a > 0))
        return 0;
    if (a >= PI * r * r)
        return 2 * r;
    /* a ≈ (4/3)√(2r)·d^(3/2) for small d: a guess from the left; a_flat is
     * increasing, with derivative the chord 2√(2rd − d²), so Newton then
     * converges from the right after one step */
    double d = fmin(2 * r, pow(0.75 * a / sqrt(2 * r), 2.0 / 3.0));
    for (int it = 0; it < 40; it++) {
        double chord = 2 * sqrt(fmax(0.0, d * (2 * r - d)));
        if (!(chord > 0))
            break;
        double step = (vs_tyre_flat_area(r, d) - a) / chord;
        double next = fmin(2 * r, fmax(0.5 * d, d - step));
        if (fabs(next - d) <= 1e-15 * r) {
            d = next;
            break;
        }
        d = next;
    }
    return d;
}

/* The contact's area, moments and equivalent deflection, with gradients,
 * from the closed-form and quadrature sums. */
static void geometry_from_sums(const sector *c, vs_tyre_geometry *g)
{
    const double r2 = c->r * c->r;
    double a = c->area + c->c_area;
    double mx = c->dx + c->c_dx, my = c->dy + c->c_dy;
    if (!(a > 0) || !(hypot(mx, my) > 0))
        return;
    /* d_eq = a_flat⁻¹(a): the flat-ground depth that cuts the same area; it
     * grows with the area at the rate 1 / chord(d_eq). Below a micrometre
     * per metre of radius the closed-form area is rounding (a tangent
     * circle) and its rate meaningless: that is no contact, the point
     * follower's touch-down, with a force of the order of the stiffness
     * times 1e-6·r. */
    double d = vs_tyre_flat_depth(c->r, a);
    if (!(d >= VS_TYRE_MIN_DEPTH * c->r))
        return;
    double chord = 2 * sqrt(d * (2 * c->r - d));
    g->contact = 1;
    g->area = a;
    g->grad_area[0] = c->dadx;
    g->grad_area[1] = -c->len;
    g->moment[0] = mx;
    g->moment[1] = my;
    g->grad_moment[0][0] = -a + r2 * c->cc;
    g->grad_moment[0][1] = r2 * c->sc;
    g->grad_moment[1][0] = r2 * c->sc;
    g->grad_moment[1][1] = -a + r2 * c->ss;
    g->depth_eq = d;
    g->grad_eq[0] = g->grad_area[0] / chord;
    g->grad_eq[1] = g->grad_area[1] / chord;
}

void vs_tyre_sector_geometry(const vs_route *route, vs_route_cursor *cursor, double r,
                             int n_spokes, double wx, double wy, vs_tyre_geometry *g)
{
    double h0, slope0;
    memset(g, 0, sizeof *g);
    g->off_profile = road_at(route, cursor, wx, &h0, &slope0);
    g->road_height = h0;
    g->road_slope = slope0;
    sector c = {route, cursor, r, wx, wy, h0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, INFINITY, 0, 0};

    /* One pass over the knots under the tyre: an upper bound of the road
     * there (knots plus the cubic's rise above its chord, max|y''|·h²/8),
     * the nearest knot inside the circle, and the road's own sample points:
     * every knot under the circle and the interior extrema of every cubic
     * piece that can reach the circle. With those among the samples the
     * clearance between two neighbouring samples changes sign at most once
     * in all but contrived cases, so a contact arc, or a gap between two
     * arcs (the ground and a step's corner), is found as soon as it opens,
     * and the arcs change continuously as the tyre rolls. */
    double hmax = route ? -INFINITY : 0.0, knot_x = NAN, knot_d2 = INFINITY;
    static _Thread_local double px[MAX_POINTS], pf[MAX_POINTS];
    int n_points = 0;
    if (route) {
        const size_t n = route->n;
        if (wx - r < route->x[0])
            hmax = route->y[0];
        if (wx + r > route->x[n - 1] && route->y[n - 1] > hmax)
            hmax = route->y[n - 1];
        size_t i0 = vs_route_index(route, cursor, wx - r);
        for (size_t i = i0; i < n && route->x[i] <= wx + r; i++)
            if (route->top[i] > hmax)
                hmax = route->top[i];
        if (i0 > 0 && route->top[i0 - 1] > hmax && route->x[i0] > wx - r)
            hmax = route->top[i0 - 1];
        for (size_t i = i0; i < n && route->x[i] < wx + r && n_points < MAX_POINTS - 2; i++) {
            double kx = route->x[i] - wx, ky = route->y[i] - wy, d2 = kx * kx + ky * ky;
            if (kx > -r) {
                px[n_points] = route->x[i];
                pf[n_points++] = -sqrt((r - kx) * (r + kx)) - ky;
                if (ky < 0 && d2 < r * r && d2 < knot_d2) {
                    knot_d2 = d2;
                    knot_x = route->x[i];
                }
            }
            if (i + 1 >= n)
                break;
            /* the piece's extrema, where it may reach the circle: the
             * circle's lowest point over the piece below the piece's bound */
            double xl = route->x[i], xr = route->x[i + 1];
            double near = wx < xl ? xl : (wx > xr ? xr : wx), un = near - wx;
            if (fabs(un) >= r || wy - sqrt((r - un) * (r + un)) >= route->top[i])
                continue;
            double h = xr - xl, y0 = route->y[i], y1 = route->y[i + 1];
            double m0 = route->m[i], m1 = route->m[i + 1];
            /* S'(b) = A b² + B b + C on b = (x − xl)/h */
            double qa = 0.5 * h * (m1 - m0), qb = h * m0, qc = (y1 - y0) / h - h * (m1 + 2 * m0) / 6;
            double roots[2];
            int nr = 0;
            if (fabs(qa) > 1e-300) {
                double disc = qb * qb - 4 * qa * qc;
                if (disc > 0) {
                    double sq = sqrt(disc), q = -0.5 * (qb + (qb >= 0 ? sq : -sq));
                    roots[nr++] = q / qa;
                    if (q != 0)
                        roots[nr++] = qc / q;
                    if (nr == 2 && roots[0] > roots[1]) {
                        double t = roots[0];
                        roots[0] = roots[1];
                        roots[1] = t;
                    }
                }
            } else if (fabs(qb) > 1e-300) {
                roots[nr++] = -qc / qb;
            }
            for (int k = 0; k < nr; k++) {
                double bb = roots[k], aa = 1 - bb, x = xl + bb * h, u = x - wx;
                if (!(bb > 0 && bb < 1) || fabs(u) >= r)
                    continue;
                double y = aa * y0 + bb * y1 + ((aa * aa * aa - aa) * m0 + (bb * bb * bb - bb) * m1) * h * h / 6;
                px[n_points] = x;
                pf[n_points++] = wy - sqrt((r - u) * (r + u)) - y;
            }
        }
    }
    if (wy - r >= hmax) /* nothing under the tyre reaches its circle */
        return;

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
        /* above every road height the clearance is at least y − hmax: a
         * bound that still orders the samples for the hidden-arc search */
        fs[j] = (j == 0 || j == n_samples + 1) ? 1.0 : (y >= hmax ? y - hmax : y - road_height(&c, xs[j]));
    }

    /* the spoke and road samples merged in order of abscissa */
    static _Thread_local double mx[MAX_POINTS + MAX_SAMPLES], mf[MAX_POINTS + MAX_SAMPLES];
    int m = 0;
    for (int j = 0, k = 0; j <= n_samples + 1 || k < n_points;) {
        if (k >= n_points || (j <= n_samples + 1 && xs[j] <= px[k])) {
            mx[m] = xs[j];
            mf[m++] = fs[j++];
        } else {
            mx[m] = px[k];
            mf[m++] = pf[k++];
        }
    }

    /* Contact arcs: runs of negative clearance, with exact edges; an arc can
     * also hide between two positive samples (a positive local minimum,
     * refined). Each is integrated exactly (integrate_arc, arc_closed_form),
     * so the sums change continuously as the tyre rolls. */
    for (int q = 1; q < m - 1; q++) {
        double xa, xb;
        if (mf[q] < 0 && mf[q - 1] >= 0) {
            int k = q;
            while (mf[k + 1] < 0)
                k++;
            xa = edge(&c, mx[q - 1], mf[q - 1], mx[q], mf[q]);
            xb = edge(&c, mx[k], mf[k], mx[k + 1], mf[k + 1]);
        } else if (mf[q] >= 0 && mf[q] < mf[q - 1] && mf[q] <= mf[q + 1] && mf[q] < 1.0) {
            /* (<= on one side: two samples either side of the bottom tie) */
            /* a hidden arc needs the road between the neighbours to rise
             * above the circle's lowest point there (the circle is convex) */
            double xn = fmin(fmax(wx, mx[q - 1]), mx[q + 1]), un = xn - wx;
            double low = wy - sqrt(fmax(0.0, (r - un) * (r + un)));
            if (route && low >= vs_route_max_height(route, cursor, mx[q - 1], mx[q + 1]))
                continue;
            double xm, fm = min_clearance(&c, mx[q - 1], mx[q + 1], &xm);
            if (fm >= 0)
                continue;
            xa = edge(&c, mx[q - 1], mf[q - 1], xm, fm);
            xb = edge(&c, xm, fm, mx[q + 1], mf[q + 1]);
        } else {
            continue;
        }
        arc_closed_form(&c, xa - wx, xb - wx);
        integrate_arc(&c, xa, xb);
    }

    geometry_from_sums(&c, g);
    if (!g->contact)
        return;
    /* the deepest penetration: r less the distance to the nearest road point
     * (the nearest of the quadrature's and the knots' points, each polished
     * by Newton); it moves towards the centre as n̂ (the unit vector to it) */
    polish(&c, c.near_x);
    if (knot_d2 < r * r)
        polish(&c, knot_x);
    double dist = sqrt(c.near_dist2);
    if (dist < r && dist > 0) {
        g->depth_max = r - dist;
        g->grad_max[0] = (c.near_x - wx) / dist;
        g->grad_max[1] = (c.near_y - wy) / dist;
    }
}

void vs_tyre_sector(const vs_route *route, vs_route_cursor *cursor, double r, int n_spokes,
                    double wx, double wy, double vx, double vy, vs_tyre_contact *out)
{
    vs_tyre_geometry g;
    vs_tyre_sector_geometry(route, cursor, r, n_spokes, wx, wy, &g);
    vs_tyre_contact_from_geometry(&g, vx, vy, out);
}

void vs_tyre_contact_from_geometry(const vs_tyre_geometry *g, double vx, double vy,
                                   vs_tyre_contact *out)
{
    out->off_profile = g->off_profile;
    out->road_height = g->road_height;
    out->road_slope = g->road_slope;
    out->depth = g->depth_max;
    if (!g->contact) {
        vs_tyre_set_airborne(out);
        return;
    }
    out->airborne = 0;
    out->deflection = -g->depth_eq;
    out->rate = -(g->grad_eq[0] * vx + g->grad_eq[1] * vy);
    /* the ground pushes along −D; φ from the upward vertical, + leaning back */
    double dn = hypot(g->moment[0], g->moment[1]);
    out->sin_phi = g->moment[0] / dn;
    out->cos_phi = -g->moment[1] / dn;
    out->phi = atan2(out->sin_phi, out->cos_phi);
    out->area = 1.0; /* the area is in the equivalent deflection (tyre.h) */
}
