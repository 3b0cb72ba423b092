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

typedef struct vs_tyre_contact {
    double deflection;  /* δ^w <= 0 (compression), 0 when airborne                   */
    double rate;        /* δ̇^w, consistent with the state (no finite differences)     */
    double phi;         /* angle of the ground force from the upward vertical, + back */
    double sin_phi, cos_phi;
    double area;        /* A: deflected area / flat-ground area at the same deflection */
    double road_height, road_slope; /* under the wheel centre                          */
    int airborne;
    int off_profile;    /* -1 before the road's start, +1 past its end, 0 on it         */
} vs_tyre_contact;

/* Point follower (2.21-2.28): wheel centre (wx, wy) moving at (vx, vy), tyre
 * radius r. A NULL route is level road at height 0. */
void vs_tyre_point(const vs_route *route, vs_route_cursor *cursor, double r, double wx,
                   double wy, double vx, double vy, vs_tyre_contact *out);

/* Sector model (docs/theory/sector-tyre.md) with n_spokes sample directions. */
void vs_tyre_sector(const vs_route *route, vs_route_cursor *cursor, double r, int n_spokes,
                    double wx, double wy, double vx, double vy, vs_tyre_contact *out);

/* Area cut from a circle of radius r by flat ground at depth d (0 <= d <= 2r). */
double vs_tyre_flat_area(double r, double d);

#endif
