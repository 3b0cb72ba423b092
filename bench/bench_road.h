/* bench_road.h — the benchmarks' road: 2.2 km of ISO 8608 class D (seed 2200,
 * 5 cm grid), built once per benchmark. NULL (message printed) on failure. */
#ifndef VS_BENCH_ROAD_H
#define VS_BENCH_ROAD_H

#include <stdio.h>

#include "road_gen.h"
#include "route.h"

static inline vs_route *bench_road(void)
{
    vs_iso8608 p = {.length = 2200, .dx = 0.05, .n_min = 0.01, .n_max = 4, .fade = 5,
                    .lead_in = 10, .run_out = 20, .seed = 2200};
    vs_error err;
    vs_profile prof;
    vs_route *road = NULL;
    if (vs_iso8608_class_gd("D", &p.gd_n0, &err) != VS_OK || vs_road_iso8608(&p, &prof, &err) != VS_OK) {
        fprintf(stderr, "%s\n", err.message);
        return NULL;
    }
    if (vs_route_from_profile(&prof, VS_ROUTE_REFUSE, "bench road", &road, &err) != VS_OK)
        fprintf(stderr, "%s\n", err.message);
    vs_profile_free(&prof);
    return road;
}

#endif
