/* route.c — natural cubic spline road profiles and the text road reader
 * (see route.h). */
#include "route.h"
#include "tyre_map.h"

#include <errno.h>
#include <math.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Coordinates beyond this are no road on Earth; they would also overflow the
 * spline's cubic terms. */
#define ROUTE_MAX_ABS 1e7

typedef struct {
    double x, y;
    size_t order; /* position in the input: keeps the sort stable */
} route_point;

static int point_compare(const void *pa, const void *pb)
{
    const route_point *a = pa, *b = pb;
    if (a->x < b->x) return -1;
    if (a->x > b->x) return 1;
    return (a->order > b->order) - (a->order < b->order);
}

/* Second derivatives of the natural cubic spline (m[0] = m[n-1] = 0) by the
 * Thomas algorithm; the system is strictly diagonally dominant. */
static vs_status spline_solve(vs_route *r, vs_error *err)
{
    size_t n = r->n;
    double *x = r->x, *y = r->y, *m = r->m;
    double *c = malloc(n * sizeof *c); /* modified super-diagonal */
    if (!c)
        return vs_error_set(err, VS_ERR_MEMORY, "out of memory for a spline of %zu points", n);
    m[0] = 0.0;
    c[0] = 0.0;
    for (size_t i = 1; i + 1 < n; i++) {
        double h0 = x[i] - x[i - 1], h1 = x[i + 1] - x[i];
        double rhs = 6.0 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
        double diag = 2.0 * (h0 + h1) - h0 * c[i - 1];
        c[i] = h1 / diag;
        m[i] = (rhs - h0 * m[i - 1]) / diag;
    }
    m[n - 1] = 0.0;
    for (size_t i = n - 2; i >= 1; i--)
        m[i] -= c[i] * m[i + 1];
    free(c);
    /* S'' is linear on an interval, so the cubic rises above its chord by at
     * most max|S''|·h²/8: a cheap upper bound per interval */
    for (size_t i = 0; i + 1 < n; i++) {
        double h = x[i + 1] - x[i], curv = fabs(m[i]) > fabs(m[i + 1]) ? fabs(m[i]) : fabs(m[i + 1]);
        r->top[i] = (y[i] > y[i + 1] ? y[i] : y[i + 1]) + curv * h * h / 8.0;
    }
    r->top[n - 1] = y[n - 1];
    for (size_t i = 0; i < n; i++)
        if (!isfinite(m[i]))
            return vs_error_set(err, VS_ERR_INPUT,
                                "the spline through the road points is not finite near "
                                "x = %g (points too close together for their heights?)",
                                x[i]);
    return VS_OK;
}

/* The spline on interval i at t = x - x[i] in [0, h] (docs/theory/model.md, the road). */
static double spline_at(const vs_route *r, size_t i, double t)
{
    double h = r->x[i + 1] - r->x[i], a = h - t, m0 = r->m[i], m1 = r->m[i + 1];
    return m0 * a * a * a / (6 * h) + m1 * t * t * t / (6 * h) + (r->y[i] / h - m0 * h / 6) * a +
           (r->y[i + 1] / h - m1 * h / 6) * t;
}

/* The spline on each interval in power form about its left knot (route.h,
 * poly): S(t) = y0 + t·((y1 − y0)/h − h·(2·m0 + m1)/6) + t²·m0/2 + t³·(m1 − m0)/(6h),
 * the same cubic as spline_at, so an evaluation is two Horner sums. */
static void spline_power_form(vs_route *r)
{
    for (size_t i = 0; i + 1 < r->n; i++) {
        double h = r->x[i + 1] - r->x[i], m0 = r->m[i], m1 = r->m[i + 1];
        double *c = r->poly + 4 * i;
        c[0] = r->y[i];
        c[1] = (r->y[i + 1] - r->y[i]) / h - h * (2.0 * m0 + m1) / 6.0;
        c[2] = 0.5 * m0;
        c[3] = (m1 - m0) / (6.0 * h);
    }
    double *last = r->poly + 4 * (r->n - 1); /* no interval: never read, but set */
    last[0] = r->y[r->n - 1];
    last[1] = last[2] = last[3] = 0.0;
}

/* How far the spline leaves the data's height range [ymin, ymax] (m, >= 0) and
 * where: its extremes on each interval are at the ends or at the roots of S',
 * a quadratic A t² + B t + C. Points packed far closer than their neighbours
 * with a height change between them (a nudged duplicate, a 1 µm "step") make a
 * natural spline swing by metres; the data never does. */
static void spline_overshoot(vs_route *r)
{
    double ymin = r->y[0], ymax = r->y[0];
    for (size_t i = 1; i < r->n; i++) {
        ymin = fmin(ymin, r->y[i]);
        ymax = fmax(ymax, r->y[i]);
    }
    r->overshoot = 0;
    r->overshoot_x = r->x[0];
    r->overshoot_y = r->y[0];
    for (size_t i = 0; i + 1 < r->n; i++) {
        double h = r->x[i + 1] - r->x[i], m0 = r->m[i], m1 = r->m[i + 1];
        double A = (m1 - m0) / (2 * h), B = m0,
               C = -m0 * h / 2 + (r->y[i + 1] - r->y[i]) / h - (m1 - m0) * h / 6;
        double t[2];
        int k = 0;
        if (fabs(A) * h < 1e-12 * (fabs(B) + 1e-300)) {
            if (B != 0)
                t[k++] = -C / B;
        } else {
            double disc = B * B - 4 * A * C;
            if (disc >= 0) {
                t[k++] = (-B + sqrt(disc)) / (2 * A);
                t[k++] = (-B - sqrt(disc)) / (2 * A);
            }
        }
        for (int j = 0; j < k; j++) {
            if (!(t[j] > 0 && t[j] < h))
                continue;
            double s = spline_at(r, i, t[j]);
            double beyond = s > ymax ? s - ymax : s < ymin ? ymin - s : 0;
            if (beyond > r->overshoot) {
                r->overshoot = beyond;
                r->overshoot_x = r->x[i] + t[j];
                r->overshoot_y = s;
            }
        }
    }
    r->range_min = ymin;
    r->range_max = ymax;
}

/* "line 12" of a text file, else "point 3" of the input. */
static void point_name(char *buf, size_t size, const size_t *line, size_t order)
{
    if (line)
        snprintf(buf, size, "line %zu", line[order]);
    else
        snprintf(buf, size, "point %zu", order + 1);
}

/* Spline set-ups so far (vs_route_splines_built): what a test counts to see
 * that a study builds each of its routes once. */
static atomic_size_t splines_built;

static vs_status route_build(vs_route **out, const double *x, const double *y, const size_t *line,
                             size_t n, vs_route_duplicates dup, const char *what, vs_error *err)
{
    *out = NULL;
    if (!what)
        what = "route";
    if (n < 3)
        return vs_error_set(err, VS_ERR_INPUT, "%s: %zu point%s, a road needs at least 3",
                            what, n, n == 1 ? "" : "s");
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(x[i]) || !isfinite(y[i]))
            return vs_error_set(err, VS_ERR_INPUT, "%s: point %zu (x = %g, y = %g) is not finite",
                                what, i + 1, x[i], y[i]);
        if (fabs(x[i]) > ROUTE_MAX_ABS || fabs(y[i]) > ROUTE_MAX_ABS)
            return vs_error_set(err, VS_ERR_INPUT,
                                "%s: point %zu (x = %g, y = %g) is beyond %g m, not a road",
                                what, i + 1, x[i], y[i], ROUTE_MAX_ABS);
    }
    route_point *pts = malloc(n * sizeof *pts);
    vs_route *r = calloc(1, sizeof *r);
    if (r) {
        r->x = malloc(n * sizeof *r->x);
        r->y = malloc(n * sizeof *r->y);
        r->m = malloc(n * sizeof *r->m);
        r->top = malloc(n * sizeof *r->top);
        r->poly = malloc(4 * n * sizeof *r->poly);
    }
    if (!pts || !r || !r->x || !r->y || !r->m || !r->top || !r->poly) {
        free(pts);
        vs_route_free(r);
        return vs_error_set(err, VS_ERR_MEMORY, "%s: out of memory for %zu points", what, n);
    }
    for (size_t i = 0; i < n; i++)
        pts[i] = (route_point){x[i], y[i], i};
    qsort(pts, n, sizeof *pts, point_compare);

    size_t kept = 0;
    for (size_t i = 0; i < n; i++) {
        double xi = pts[i].x;
        if (kept > 0 && pts[i].x == pts[i - 1].x && pts[i].y == r->y[kept - 1]) {
            r->merged++; /* the same point given twice: one point */
            continue;
        }
        if (kept > 0 && !(xi > r->x[kept - 1])) {
            if (dup == VS_ROUTE_REFUSE) {
                char a[48], b[48];
                point_name(a, sizeof a, line, pts[i - 1].order);
                point_name(b, sizeof b, line, pts[i].order);
                vs_status s = vs_error_set(err, VS_ERR_INPUT,
                                           "%s: x = %g appears more than once with different "
                                           "heights, y = %g (%s) and y = %g (%s): a road has one "
                                           "height at each x (duplicates = \"nudge\" moves the "
                                           "repeat 1 µm forward, at the cost of a wild spline)",
                                           what, xi, r->y[kept - 1], a, pts[i].y, b);
                free(pts);
                vs_route_free(r);
                return s;
            }
            double prev = r->x[kept - 1];
            xi = prev + VS_ROUTE_NUDGE_REL * fmax(1.0, fabs(prev));
            if (i + 1 < n && !(xi < pts[i + 1].x) && pts[i + 1].x != pts[i].x) {
                vs_status s = vs_error_set(err, VS_ERR_INPUT,
                                           "%s: points at x = %g are closer than the "
                                           "%g m needed to separate duplicates",
                                           what, pts[i].x, xi - prev);
                free(pts);
                vs_route_free(r);
                return s;
            }
            r->nudged++;
        }
        r->x[kept] = xi;
        r->y[kept] = pts[i].y;
        kept++;
    }
    free(pts);
    r->n = kept;
    if (kept < 3) {
        vs_route_free(r);
        return vs_error_set(err, VS_ERR_INPUT, "%s: %zu distinct point%s (after merging repeats), "
                            "a road needs at least 3", what, kept, kept == 1 ? "" : "s");
    }
    vs_status s = spline_solve(r, err);
    if (s != VS_OK) {
        vs_error_prefix(err, "%s: ", what);
        vs_route_free(r);
        return s;
    }
    spline_overshoot(r);
    spline_power_form(r);
    atomic_fetch_add(&splines_built, 1);
    if (vs_route_wild(r) && dup == VS_ROUTE_REFUSE) {
        s = vs_error_set(err, VS_ERR_INPUT,
                         "%s: the spline through the points swings to y = %.4g m at x = %.6g, "
                         "%.3g m beyond the data's heights [%.4g, %.4g] m: the data holds no such "
                         "height (a step or bump needs points around it at an even spacing, "
                         "not a jump between far and near points)", what, r->overshoot_y, r->overshoot_x,
                         r->overshoot, r->range_min, r->range_max);
        vs_route_free(r);
        return s;
    }
    *out = r;
    return VS_OK;
}

size_t vs_route_splines_built(void) { return atomic_load(&splines_built); }

int vs_route_wild(const vs_route *r)
{
    return r->overshoot > VS_ROUTE_OVERSHOOT_REL * fmax(r->range_max - r->range_min, 1e-3);
}

vs_status vs_route_new(const double *x, const double *y, size_t n, vs_route_duplicates dup,
                       const char *what, vs_route **out, vs_error *err)
{
    return route_build(out, x, y, NULL, n, dup, what, err);
}

vs_status vs_route_from_profile(const vs_profile *p, vs_route_duplicates dup, const char *what,
                                vs_route **out, vs_error *err)
{
    return route_build(out, p->x, p->y, p->line, p->n, dup, what, err);
}

void vs_route_free(vs_route *r)
{
    if (!r)
        return;
    vs_tyre_maps_free(r->tyre_maps);
    free(r->x);
    free(r->y);
    free(r->m);
    free(r->top);
    free(r->poly);
    free(r);
}

/* Index i of the interval with x[i] <= x < x[i+1], for x inside the profile.
 * Steps from the cursor's last interval when x is near it (the simulation's
 * advancing pattern); bisects otherwise. */
static size_t route_find(const vs_route *r, vs_route_cursor *cursor, double x)
{
    const double *xs = r->x;
    const size_t last = r->n - 2;
    size_t lo = 0, hi = last;
    if (cursor) {
        /* gallop from the last interval (1, 2, 4, ... intervals away) until x
         * is bracketed: O(1) for small moves, O(log distance) for jumps */
        size_t i = cursor->i <= last ? cursor->i : last, stride = 1;
        if (x < xs[i]) {
            size_t j = i; /* xs[j] > x */
            for (;;) {
                size_t probe = j > stride ? j - stride : 0;
                if (xs[probe] <= x || probe == 0) {
                    lo = probe;
                    hi = j - 1;
                    break;
                }
                j = probe;
                stride *= 2;
            }
        } else if (i < last && x >= xs[i + 1]) {
            size_t j = i + 1; /* xs[j] <= x */
            for (;;) {
                size_t probe = j + stride < last ? j + stride : last;
                if (xs[probe] > x) {
                    lo = j;
                    hi = probe - 1;
                    break;
                }
                if (probe == last) {
                    lo = hi = last;
                    break;
                }
                j = probe;
                stride *= 2;
            }
        } else {
            return i;
        }
    }
    /* invariant: xs[lo] <= x (or lo == 0), and x < xs[hi+1] (or hi == last) */
    while (lo < hi) {
        size_t mid = lo + (hi - lo + 1) / 2;
        if (xs[mid] <= x)
            lo = mid;
        else
            hi = mid - 1;
    }
    if (cursor)
        cursor->i = lo;
    return lo;
}

int vs_route_eval(const vs_route *r, vs_route_cursor *cursor, double x, double *height,
                  double *slope)
{
    if (x < r->x[0]) {
        *height = r->y[0];
        *slope = 0.0;
        return -1;
    }
    if (x > r->x[r->n - 1]) {
        *height = r->y[r->n - 1];
        *slope = 0.0;
        return 1;
    }
    size_t i = route_find(r, cursor, x);
    double x0 = r->x[i], h = r->x[i + 1] - x0;
    double b = (x - x0) / h, a = 1.0 - b;
    double m0 = r->m[i], m1 = r->m[i + 1], y0 = r->y[i], y1 = r->y[i + 1];
    *height = a * y0 + b * y1 + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * (h * h) / 6.0;
    *slope = (y1 - y0) / h + ((3.0 * b * b - 1.0) * m1 - (3.0 * a * a - 1.0) * m0) * h / 6.0;
    return 0;
}

int vs_route_piece_find(const vs_route *r, vs_route_cursor *cursor, double x, vs_route_piece *p)
{
    int off = x < r->x[0] ? -1 : x > r->x[r->n - 1] ? 1 : 0;
    if (off) { /* the level continuation at the end height (vs_route_eval) */
        p->c[0] = off < 0 ? r->y[0] : r->y[r->n - 1];
        p->c[1] = p->c[2] = p->c[3] = 0.0;
        p->t = 0.0;
        return off;
    }
    size_t i = route_find(r, cursor, x);
    const double *c = r->poly + 4 * i;
    for (int k = 0; k < 4; k++)
        p->c[k] = c[k];
    p->t = x - r->x[i];
    return 0;
}

int vs_route_eval_horner(const vs_route *r, vs_route_cursor *cursor, double x, double *height,
                         double *slope)
{
    if (x < r->x[0] || x > r->x[r->n - 1])
        return vs_route_eval(r, cursor, x, height, slope);
    vs_route_piece p;
    vs_route_piece_find(r, cursor, x, &p);
    *height = p.c[0] + p.t * (p.c[1] + p.t * (p.c[2] + p.t * p.c[3]));
    *slope = p.c[1] + p.t * (2.0 * p.c[2] + p.t * (3.0 * p.c[3]));
    return 0;
}

int vs_route_eval2(const vs_route *r, vs_route_cursor *cursor, double x, double *height,
                   double *slope, double *curvature)
{
    int where = vs_route_eval(r, cursor, x, height, slope);
    if (where != 0) {
        *curvature = 0.0;
        return where;
    }
    size_t i = route_find(r, cursor, x);
    double b = (x - r->x[i]) / (r->x[i + 1] - r->x[i]);
    *curvature = (1.0 - b) * r->m[i] + b * r->m[i + 1]; /* S'' is linear between knots */
    return 0;
}

double vs_route_height(const vs_route *r, vs_route_cursor *cursor, double x)
{
    double h, s;
    vs_route_eval(r, cursor, x, &h, &s);
    return h;
}

size_t vs_route_index(const vs_route *r, vs_route_cursor *cursor, double x)
{
    x = fmin(fmax(x, r->x[0]), r->x[r->n - 1]);
    return route_find(r, cursor, x);
}

double vs_route_max_height(const vs_route *r, vs_route_cursor *cursor, double x0, double x1)
{
    double best = -INFINITY;
    if (x0 < r->x[0])
        best = r->y[0];
    if (x1 > r->x[r->n - 1] && r->y[r->n - 1] > best)
        best = r->y[r->n - 1];
    if (x1 < r->x[0] || x0 > r->x[r->n - 1])
        return best;
    for (size_t i = route_find(r, cursor, x0 > r->x[0] ? x0 : r->x[0]); i + 1 < r->n && r->x[i] <= x1; i++)
        if (r->top[i] > best)
            best = r->top[i];
    return best;
}

/* The first b in [b0, b1] (traversed from b0 towards b1, either direction)
 * where the cubic c0 + c1 b + c2 b² + c3 b³ reaches <= 0, given it is > 0 at
 * b0. Splits at the turning points so each piece is monotonic, then bisects
 * the first piece whose end is <= 0. */
static int first_root(const double c[4], double b0, double b1, double *root)
{
#define G(b) (c[0] + (b) * (c[1] + (b) * (c[2] + (b) * c[3])))
    double pts[4];
    int n = 0;
    pts[n++] = b0;
    /* turning points: c1 + 2 c2 b + 3 c3 b² = 0 */
    double qa = 3 * c[3], qb = 2 * c[2], qc = c[1], turn[2];
    int nt = 0;
    if (fabs(qa) > 1e-300) {
        double disc = qb * qb - 4 * qa * qc;
        if (disc >= 0) {
            double sq = sqrt(disc), q = -0.5 * (qb + (qb >= 0 ? sq : -sq));
            turn[nt++] = q / qa;
            if (q != 0)
                turn[nt++] = qc / q;
        }
    } else if (fabs(qb) > 1e-300) {
        turn[nt++] = -qc / qb;
    }
    double lo = fmin(b0, b1), hi = fmax(b0, b1);
    if (nt == 2 && ((b1 > b0) != (turn[0] < turn[1]))) { /* order along the traversal */
        double t = turn[0];
        turn[0] = turn[1];
        turn[1] = t;
    }
    for (int k = 0; k < nt; k++)
        if (turn[k] > lo && turn[k] < hi)
            pts[n++] = turn[k];
    pts[n++] = b1;
    for (int k = 1; k < n; k++) {
        double a = pts[k - 1], b = pts[k];
        if (G(b) > 0)
            continue;
        /* G(a) > 0 >= G(b): bisect to rounding */
        for (int it = 0; it < 80; it++) {
            double mid = 0.5 * (a + b);
            if (mid == a || mid == b)
                break;
            if (G(mid) > 0)
                a = mid;
            else
                b = mid;
        }
        *root = b;
        return 1;
    }
    return 0;
#undef G
}

int vs_route_ray(const vs_route *r, vs_route_cursor *cursor, double x0, double y0, double ux,
                 double uy, double smax, double *s)
{
    double h0, slope;
    vs_route_eval(r, cursor, x0, &h0, &slope);
    if (y0 <= h0) {
        *s = 0;
        return 1;
    }
    if (fabs(ux) < 1e-12) { /* vertical: the height under the start point */
        if (uy >= 0)
            return 0;
        double hit = (y0 - h0) / -uy;
        if (hit > smax)
            return 0;
        *s = hit;
        return 1;
    }
    const double k = uy / ux, x_end = x0 + smax * ux;
    const int forward = ux > 0;
    const size_t n = r->n;
    /* level continuation before the start: y0 + (x − x0)k = y[0] */
    double x_first = r->x[0], x_last = r->x[n - 1];
    double x = x0;
    /* segments in traversal order: before-start, knot intervals, after-end */
    size_t i = x < x_first ? 0 : route_find(r, cursor, fmin(x, x_last));
    int region = x < x_first ? -1 : (x > x_last ? 1 : 0); /* -1 before, 0 knots, +1 after */
    for (;;) {
        double xa = x, xb;
        if (region != 0) {
            double level = region < 0 ? r->y[0] : r->y[n - 1];
            /* the level part the ray crosses before it reaches the profile (or ends) */
            xb = region < 0 ? (forward ? fmin(x_end, x_first) : x_end)
                            : (forward ? x_end : fmax(x_end, x_last));
            double ya = y0 + (xa - x0) * k, yb = y0 + (xb - x0) * k;
            if (yb <= level) {
                double xh = xa + (level - ya) / k;
                *s = (xh - x0) / ux;
                return 1;
            }
            if (xb == x_end)
                return 0;
            region = 0;
            i = region < 0 ? 0 : (forward ? 0 : n - 2);
            i = forward ? 0 : n - 2;
            x = xb;
            continue;
        }
        double xl = r->x[i], h = r->x[i + 1] - xl;
        xb = forward ? fmin(x_end, r->x[i + 1]) : fmax(x_end, xl);
        /* road on this interval as a cubic in b = (x − xl)/h (see vs_route_eval) */
        double y_0 = r->y[i], y_1 = r->y[i + 1], m0 = r->m[i], m1 = r->m[i + 1], h2 = h * h;
        double d0 = y_0, d1 = (y_1 - y_0) - h2 * (2 * m0 + m1) / 6.0, d2 = h2 * m0 / 2.0,
               d3 = h2 * (m1 - m0) / 6.0;
        double e0 = y0 + (xl - x0) * k, e1 = h * k; /* the ray: e0 + e1 b */
        double c[4] = {e0 - d0, e1 - d1, -d2, -d3};
        double b_root;
        if (first_root(c, (xa - xl) / h, (xb - xl) / h, &b_root)) {
            *s = (xl + b_root * h - x0) / ux;
            return 1;
        }
        if (xb == x_end)
            return 0;
        x = xb;
        if (forward) {
            if (i + 2 >= n) {
                region = 1;
                continue;
            }
            i++;
        } else {
            if (i == 0) {
                region = -1;
                continue;
            }
            i--;
        }
    }
}
