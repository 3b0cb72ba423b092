/* test_roads.h — a route from a generated profile, for the tyre tests. */
#ifndef VS_TEST_ROADS_H
#define VS_TEST_ROADS_H

#include "route.h"

/* The route of profile p (freed here) when the generator returned VS_OK,
 * else NULL. */
static inline vs_route *route_of(vs_status s, vs_profile *p)
{
    vs_route *r = NULL;
    vs_error err;
    if (s == VS_OK)
        vs_route_from_profile(p, VS_ROUTE_REFUSE, "test road", &r, &err);
    vs_profile_free(p);
    return r;
}

#endif
