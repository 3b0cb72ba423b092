/* tyre.h — where a tyre touches the road, and how much it is squashed.
 *
 * Two models (docs/theory/model.md "Forces", docs/theory/sector-tyre.md): the point follower feels
 * the road under the wheel centre only; the sector model finds the whole
 * region where the tyre's circle dips below the road and takes the
 * resultant deflection, its direction φ and an area factor A from it, so
 * that a sharp obstacle is felt before the wheel centre reaches it. Both
 * return a vs_tyre_contact; the model turns it into the wheel force. */
#ifndef VS_TYRE_H
#define VS_TYRE_H

#include "route.h"

#define VS_TYRE_SPOKES 40 /* the thesis's 40 sectors */

/* The sector model's contact starts at an equivalent deflection of this
 * times the radius (below it the area is rounding): a micrometre. */
#define VS_TYRE_MIN_DEPTH 1e-6

typedef struct vs_tyre_contact {
    double deflection;  /* δ^w <= 0 (compression), 0 when airborne                   */
    double rate;        /* δ̇^w, consistent with the state (no finite differences)     */
    double phi;         /* angle of the ground force from the upward vertical, + back */
    double sin_phi, cos_phi;
    double area;        /* A, the factor on the force: 1 (the sector model's area is
                           in its equivalent deflection)                             */
    double depth;       /* deepest penetration of the road into the circle (>= 0),
                           behind the area_factor channel (vs_tyre_area_factor)     */
    double road_height, road_slope; /* under the wheel centre                          */
    int airborne;
    int off_profile;    /* -1 before the road's start, +1 past its end, 0 on it         */
} vs_tyre_contact;

/* Sets out to no contact (deflection, rate, φ, depth 0; A = 1); the road
 * fields are left as they are. */
void vs_tyre_set_airborne(vs_tyre_contact *out);

/* The point follower's contact (2.21-2.28) from the road height h and slope
 * under the wheel centre (off_profile as vs_route_eval returned): inline, for
 * the simulation's inner loop (vs_model_eval) and vs_tyre_point. */
static inline void vs_tyre_point_contact(int off_profile, double h, double slope, double r,
                                         double wy, double vx, double vy, vs_tyre_contact *out)
{
    out->off_profile = off_profile;
    out->road_height = h;
    out->road_slope = slope;
    double defl = wy - r - h; /* = q + δ^t − h^r (2.22) */
    if (defl > 0) {
        vs_tyre_set_airborne(out);
        return;
    }
    out->airborne = 0;
    out->depth = -defl;
    out->deflection = defl;
    out->rate = vy - slope * vx; /* exact: the road point moves with the wheel */
    out->phi = 0;
    out->sin_phi = 0;
    out->cos_phi = 1;
    out->area = 1;
}

/* Point follower (2.21-2.28): wheel centre (wx, wy) moving at (vx, vy), tyre
 * radius r. A NULL route is level road at height 0. */
void vs_tyre_point(const vs_route *route, vs_route_cursor *cursor, double r, double wx,
                   double wy, double vx, double vy, vs_tyre_contact *out);

/* Sector model, exact evaluation (every call finds the contact arcs anew),
 * with n_spokes sample directions. The deflection is the equivalent
 * deflection δ^w = −d_eq, d_eq = a_flat⁻¹(a): the depth of flat ground that
 * cuts the same area a from the tyre's circle as the road does. It is
 * continuous in the wheel's position however the contact regions appear,
 * merge or split, because the area is; its rate follows from the area's
 * exact gradient, δ̇^w = −(∇a·v)/chord(d_eq). The force acts along −D, D the
 * first moment of the deflected area about the centre (its centroid
 * direction). On level road all of it is the point follower's. */
void vs_tyre_sector(const vs_route *route, vs_route_cursor *cursor, double r, int n_spokes,
                    double wx, double wy, double vx, double vy, vs_tyre_contact *out);

/* The geometry behind the sector model at one centre position, with its
 * gradients with respect to the centre (wx, wy) — what the contact map
 * (tyre_map.h) tabulates. */
typedef struct vs_tyre_geometry {
    int contact;               /* 0: the road does not reach into the circle      */
    double area, grad_area[2]; /* a (m²) and ∂a/∂(wx, wy)                          */
    double moment[2];          /* D = ∫(p − c) dA over the deflected area (m³)      */
    double grad_moment[2][2];  /* ∂D_i/∂(wx, wy)_j                                 */
    double depth_eq, grad_eq[2];   /* d_eq = a_flat⁻¹(a) >= 0 and its gradient      */
    double depth_max, grad_max[2]; /* deepest penetration and its gradient          */
    double road_height, road_slope; /* under the wheel centre                        */
    int off_profile;
} vs_tyre_geometry;

void vs_tyre_sector_geometry(const vs_route *route, vs_route_cursor *cursor, double r,
                             int n_spokes, double wx, double wy, vs_tyre_geometry *g);

/* The contact of a geometry for a centre moving at (vx, vy). */
void vs_tyre_contact_from_geometry(const vs_tyre_geometry *g, double vx, double vy,
                                   vs_tyre_contact *out);

/* Area cut from a circle of radius r by flat ground at depth d (0 <= d <= 2r),
 * and its inverse: the depth that cuts area a (0 <= a <= πr²). */
double vs_tyre_flat_area(double r, double d);
double vs_tyre_flat_depth(double r, double a);

/* The area factor reported in the wheel<i>.area_factor channel: the deflected
 * area over the flat-ground area at the deepest penetration,
 * a_flat(−deflection) / a_flat(depth). 1 on level road (and airborne), below 1
 * on a single convex obstacle (the spec's A with the depth as deflection),
 * above 1 while the tyre touches two places at once (ground and an obstacle).
 * Diagnostic only: it does not scale the force. */
double vs_tyre_area_factor(double r, double deflection, double depth);

#endif
