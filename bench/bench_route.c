/* bench_route.c — cost of the queries a simulation makes: spline height and
 * slope on a measured-road sized profile, advancing (the simulation's pattern,
 * amortised O(1) through the cursor) and at random (bisection), and one
 * characteristic evaluation. Prints figures; never fails on time. */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "charac.h"
#include "route.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(void)
{
    enum { N = 100000 };
    double *x = malloc(N * sizeof *x), *y = malloc(N * sizeof *y);
    for (int i = 0; i < N; i++) {
        x[i] = 0.05 * i;
        y[i] = 0.02 * ((i * 7919) % 101) / 101.0;
    }
    vs_route *r;
    vs_error err;
    double t0 = now();
    if (vs_route_new(x, y, N, VS_ROUTE_REFUSE, "bench", &r, &err) != VS_OK) {
        fprintf(stderr, "%s\n", err.message);
        return 1;
    }
    printf("spline build, %d points: %.2f ms\n", N, 1e3 * (now() - t0));

    const double length = x[N - 1];
    volatile double sink = 0;
    /* advancing: 4 wheels at 30 km/h, RK4 stage times, dt = 1 ms */
    long queries = 0;
    vs_route_cursor cur[4] = {{0}, {0}, {0}, {0}};
    const double v = 30 / 3.6, dt = 1e-3, offsets[4] = {0, 1.4, 2.8, 3.4};
    t0 = now();
    for (int rep = 0; rep < 5; rep++)
        for (double t = 0; v * t + 3.4 < length; t += dt)
            for (int stage = 0; stage < 4; stage++) {
                double ts = t + (stage == 0 ? 0 : stage == 3 ? dt : 0.5 * dt);
                for (int w = 0; w < 4; w++) {
                    double h, s;
                    vs_route_eval(r, &cur[w], v * ts + 3.4 - offsets[w], &h, &s);
                    sink += h + s;
                    queries++;
                }
            }
    double el = now() - t0;
    printf("advancing queries (cursor): %ld in %.3f s, %.1f ns/query\n", queries, el,
           1e9 * el / queries);

    enum { M = 4000000 };
    double *q = malloc(M * sizeof *q);
    unsigned long long s = 88172645463325252ull;
    for (int i = 0; i < M; i++) {
        s ^= s << 13; s ^= s >> 7; s ^= s << 17;
        q[i] = (s >> 11) * (1.0 / 9007199254740992.0) * length;
    }
    t0 = now();
    for (int i = 0; i < M; i++) {
        double h, sl;
        vs_route_eval(r, NULL, q[i], &h, &sl);
        sink += h + sl;
    }
    el = now() - t0;
    printf("random queries (bisection):  %d in %.3f s, %.1f ns/query\n", M, el, 1e9 * el / M);

    vs_charac ch;
    const double cx[6] = {-5, -2.5, -0.2, 0.55, 2.5, 5};
    const double cc[6] = {2000, 3310, 16175, 11818, 37368, 20000};
    vs_charac_init(&ch, cx, cc, "bench damper", NULL);
    t0 = now();
    for (int i = 0; i < M; i++)
        sink += vs_charac_eval(&ch, (q[i] / length - 0.5) * 8.0);
    el = now() - t0;
    printf("characteristic evaluation:   %d in %.3f s, %.2f ns/eval\n", M, el, 1e9 * el / M);

    free(q);
    free(x);
    free(y);
    vs_route_free(r);
    return sink == 12345.678 ? 1 : 0;
}
