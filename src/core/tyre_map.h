/* tyre_map.h — the sector tyre's contact, tabulated once per road.
 *
 * The sector contact depends only on where the wheel centre is relative to
 * a fixed road, so it can be tabulated on a grid of wheel x and depth
 * t = E(x) + r − wy below the height where the tyre, lowered straight down,
 * first touches the road (E: the road's envelope for this tyre; on level
 * road the road height, and t the point follower's deflection). t <= 0 is no
 * contact, so the contact's start — a kink of the deflection — lies on the
 * grid line t = 0. The contact is interpolated by bicubic Hermite on each
 * cell, with values and gradients from the exact evaluation
 * (vs_tyre_sector_geometry) at the nodes, so the interpolated deflection has
 * continuous first derivatives and its rate is continuous too. The map holds
 * the difference from flat ground, exactly zero on level road, so there the
 * map gives the point follower's result to rounding.
 *
 * A map is made of blocks of 16 × 8 cells, built when a wheel first enters
 * them and then shared, read-only, by every simulation and thread using the
 * same route, tyre radius and spoke count (vs_tyre_map_get: the route owns
 * its maps and frees them with itself). Outside the grid (deflections beyond
 * 0.4·r) or if memory runs out, the exact evaluation is used instead. */
#ifndef VS_TYRE_MAP_H
#define VS_TYRE_MAP_H

#include <stddef.h>

#include "error.h"
#include "tyre.h"

typedef struct vs_tyre_map vs_tyre_map;

/* Grid spacings used by vs_tyre_map_get: wheel x and height s (m). */
#define VS_TYRE_MAP_DX 0.005
#define VS_TYRE_MAP_DS 0.0025

/* The map of route for tyres of radius r with n_spokes, created on first use
 * and owned by the route (thread-safe). route must not be NULL (level road
 * needs no map). NULL with err set when memory runs out. */
vs_tyre_map *vs_tyre_map_get(const vs_route *route, double r, int n_spokes, vs_error *err);

/* A private map with chosen spacings (tests, benchmarks); free it with
 * vs_tyre_map_free. */
vs_tyre_map *vs_tyre_map_new(const vs_route *route, double r, int n_spokes, double dx,
                             double ds, vs_error *err);
void vs_tyre_map_free(vs_tyre_map *map);

/* The sector contact of a centre at (wx, wy) moving at (vx, vy), from the
 * map (the route's cursor for the height under the centre). Builds missing
 * blocks on the way. */
void vs_tyre_map_contact(vs_tyre_map *map, vs_route_cursor *cursor, double wx, double wy,
                         double vx, double vy, vs_tyre_contact *out);

/* Build every block for centres between x0 and x1, t0 to t1 below the
 * first-touch height (before a batch, or to measure the build). */
vs_status vs_tyre_map_build(vs_tyre_map *map, double x0, double x1, double t0, double t1,
                            vs_error *err);

typedef struct vs_tyre_map_stats {
    size_t blocks;        /* blocks built (16 × 8 cells of contact data)   */
    size_t columns;       /* envelope columns built (16 x nodes each)       */
    size_t bytes;         /* memory of the built blocks and the index      */
    size_t nodes;         /* exact evaluations made for them               */
    double build_seconds; /* time spent building (summed over threads)     */
} vs_tyre_map_stats;

void vs_tyre_map_stats_get(vs_tyre_map *map, vs_tyre_map_stats *out);

/* Frees every map a route owns (called by vs_route_free). */
void vs_tyre_maps_free(struct vs_tyre_map *maps);

#endif
