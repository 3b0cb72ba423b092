/* route.h — a road profile as a natural cubic spline (docs/theory/model.md, "Road").
 *
 * A route is built once from (x, height) points — sorted, duplicates nudged
 * apart or refused, at least 3 — and queried millions of times by a
 * simulation whose wheels move monotonically forward. Each query carries a
 * vs_route_cursor remembering the interval it found last, so an advancing
 * sequence of queries costs amortised O(1); a jump falls back to bisection.
 * Beyond either end the road continues level at the end height (slope 0) and
 * the query says that it left the profile. A route is immutable once built,
 * so any number of threads may query it, each with its own cursor. */
#ifndef VS_ROUTE_H
#define VS_ROUTE_H

#include <stddef.h>

#include "error.h"
#include "profile.h"

typedef struct vs_route {
    size_t n;
    double *x;   /* strictly increasing abscissas, m         */
    double *y;   /* heights, m                               */
    double *m;   /* spline second derivatives at the points  */
    double *top; /* per interval: an upper bound of the spline on it */
    /* per interval i, the spline as a cubic in t = x − x[i]: height
     * poly[4i] + t·(poly[4i+1] + t·(poly[4i+2] + t·poly[4i+3])), evaluated by
     * Horner with no division (vs_route_eval; set up once with the spline) */
    double *poly;
    size_t nudged; /* how many duplicate abscissas were moved  */
    size_t merged; /* how many repeated points (same x, same height) were dropped */
    double range_min, range_max; /* the data's heights, m */
    double overshoot;    /* how far the spline leaves [range_min, range_max], m */
    double overshoot_x, overshoot_y; /* where, and the spline's height there */
    /* the sector tyre's contact maps on this road, built lazily and freed with
     * it (tyre_map.h): a cache, the road itself never changes */
    struct vs_tyre_map *tyre_maps;
} vs_route;

typedef struct vs_route_cursor {
    size_t i;    /* index of the interval [x[i], x[i+1]] found last */
} vs_route_cursor;

/* What to do with equal abscissas after sorting. A repeat with the same height
 * is merged in either case (one point given twice). */
typedef enum vs_route_duplicates {
    VS_ROUTE_NUDGE,  /* move each repeat a little forward, as Vehsim2d's editor did;
                      * the spline may then swing wildly: see vs_route_wild        */
    VS_ROUTE_REFUSE  /* a repeat with another height is an input error naming both
                      * (lines of a text file), and so is a wild spline          */
} vs_route_duplicates;

/* A spline is wild when it leaves the data's height range by more than this
 * fraction of the range (at least 1 mm of range): a 0.01 mm step nudged apart
 * swings by 8.5 cm, a 5 cm kerb by 425 m. Measured and generated roads stay
 * within a few per cent. */
#define VS_ROUTE_OVERSHOOT_REL 0.5
int vs_route_wild(const vs_route *r);

/* How far a repeated abscissa is moved: a micrometre, relative to the larger of
 * 1 m and |x|, so it stays representable on kilometre-long roads. */
#define VS_ROUTE_NUDGE_REL 1e-6

/* Build a route from n points (copied; the input need not be sorted). `what`
 * names the source in messages. Fails on n < 3, non-finite values, or (with
 * VS_ROUTE_REFUSE) duplicates. */
vs_status vs_route_new(const double *x, const double *y, size_t n, vs_route_duplicates dup,
                       const char *what, vs_route **out, vs_error *err);

/* Same, taking the points of a profile (the profile is not consumed). */
vs_status vs_route_from_profile(const vs_profile *p, vs_route_duplicates dup, const char *what,
                                vs_route **out, vs_error *err);

void vs_route_free(vs_route *route);

/* Start (first x) and end (last x) of the measured profile. */
static inline double vs_route_start(const vs_route *r) { return r->x[0]; }
static inline double vs_route_end(const vs_route *r) { return r->x[r->n - 1]; }

/* Height and slope at x. Returns 0 inside [start, end], -1 before the start,
 * +1 past the end (the level continuation was used). cursor may be NULL. */
int vs_route_eval(const vs_route *r, vs_route_cursor *cursor, double x,
                  double *height, double *slope);

/* Height and slope at x as vs_route_eval, from the power form (poly) by
 * Horner: no division, equal to vs_route_eval to rounding (a few ulps). The
 * point follower's; the sector tyre keeps vs_route_eval, whose root finding
 * would turn those ulps into changes at its tolerance. */
int vs_route_eval_horner(const vs_route *r, vs_route_cursor *cursor, double x, double *height,
                         double *slope);

/* The cubic that gives the road at x, as vs_route_eval_horner evaluates it:
 * its power-form coefficients c and the distance t from its interval's left
 * knot (height c0 + t·(c1 + t·(c2 + t·c3)), model_kernel.h's vs_kernel_road).
 * Beyond either end, the level continuation: c = (end height, 0, 0, 0), t = 0. */
typedef struct vs_route_piece {
    double c[4];
    double t;
} vs_route_piece;

/* Fills p for x through the cursor and returns vs_route_eval's off-profile
 * code; inline while x is still in the cursor's interval (the simulation's
 * usual case: a wheel moves 8 mm per step on a 10-50 mm grid). */
int vs_route_piece_find(const vs_route *r, vs_route_cursor *cursor, double x, vs_route_piece *p);
static inline int vs_route_piece_at(const vs_route *r, vs_route_cursor *cursor, double x,
                                    vs_route_piece *p)
{
    size_t i = cursor->i;
    if (i + 1 < r->n && r->x[i] <= x && x < r->x[i + 1]) {
        const double *c = r->poly + 4 * i;
        p->c[0] = c[0];
        p->c[1] = c[1];
        p->c[2] = c[2];
        p->c[3] = c[3];
        p->t = x - r->x[i];
        return 0;
    }
    return vs_route_piece_find(r, cursor, x, p);
}

/* vs_route_eval_horner, inline when x is still in the cursor's interval. */
static inline int vs_route_eval_near(const vs_route *r, vs_route_cursor *cursor, double x,
                                     double *height, double *slope)
{
    vs_route_piece p;
    int off = vs_route_piece_at(r, cursor, x, &p);
    *height = p.c[0] + p.t * (p.c[1] + p.t * (p.c[2] + p.t * p.c[3]));
    *slope = p.c[1] + p.t * (2.0 * p.c[2] + p.t * (3.0 * p.c[3]));
    return off;
}

/* Height, slope and curvature (second derivative) at x; as vs_route_eval. */
int vs_route_eval2(const vs_route *r, vs_route_cursor *cursor, double x, double *height,
                   double *slope, double *curvature);

/* Height only (same rules as vs_route_eval). */
double vs_route_height(const vs_route *r, vs_route_cursor *cursor, double x);

/* Index i of the knot interval [x[i], x[i+1]] holding x (clamped to the
 * profile), through the cursor. */
size_t vs_route_index(const vs_route *r, vs_route_cursor *cursor, double x);

/* Upper bound of the road height over [x0, x1] (x0 <= x1): the highest of
 * the intervals' bounds in the window (each its higher knot plus the most the
 * cubic can rise above its chord, max|y''|·h²/8), or the end heights beyond
 * the profile. Conservative, for quick contact rejection. */
double vs_route_max_height(const vs_route *r, vs_route_cursor *cursor, double x0, double x1);

/* First point where the ray (x0, y0) + s·(ux, uy), 0 <= s <= smax, meets the
 * road, coming from above (unit direction). Returns 1 and *s when it does, 0
 * when the ray stays above the road up to smax. Exact for the spline: on
 * each knot interval the height along the ray is a cubic, split at its
 * turning points and bisected to rounding. */
int vs_route_ray(const vs_route *r, vs_route_cursor *cursor, double x0, double y0, double ux,
                 double uy, double smax, double *s);

/* Routes whose spline has been set up since the process started (a debug
 * counter: a study's routes are built once and shared, never per simulation). */
size_t vs_route_splines_built(void);

#endif
