/* test_lanes_pieces.c — the lock-step lanes evaluate a characteristic from
 * the piece cached per lane (F0 + c·(x − X0) while x stays in the piece's
 * range; the inner pieces c·x cached as −0 + c·(x − (+0))). Walked through
 * vs_lanes_charac_walk, every value must equal vs_charac_eval's bit for bit
 * (the scalar path, checked against the thesis's tables in test_charac.c):
 * up and down through all six pieces, at each break point and the doubles
 * either side of it, just across it from either side, ±0, ±infinity, far
 * outside, and NaN (NaN both); for a
 * bump stop (zero slopes in extension), a damper with six slopes, a linear
 * and the zero characteristic. */
#include "check.h"
#include "model_lanes.h"

#include <math.h>
#include <string.h>

#define MAX_X 400

/* The abscissas to walk: a sweep up and back down, then the break points,
 * their neighbours, the signed zeros, the infinities, repeated values (a
 * piece kept) and jumps across several pieces. */
static int walk_points(const vs_charac *ch, double *x)
{
    int n = 0;
    const double lo = 2 * ch->x[0] - 0.1, hi = 2 * ch->x[5] + 0.1;
    for (int k = 0; k <= 100; k++)
        x[n++] = lo + (hi - lo) * k / 100.0;
    for (int k = 100; k >= 0; k--)
        x[n++] = lo + (hi - lo) * k / 100.0;
    for (int k = 0; k < 6; k++) {
        const double b = ch->x[k];
        x[n++] = b;
        x[n++] = nextafter(b, -INFINITY);
        x[n++] = b;
        x[n++] = nextafter(b, INFINITY);
        x[n++] = nextafter(b, -INFINITY);
        /* from one side just across (a piece's range too wide shows here) */
        const double d = fabs(b);
        const double across[] = {b - 0.01 * d, b + 0.001 * d, b + 0.005 * d, b + 0.02 * d,
                                 b + 0.01 * d, b - 0.001 * d, b - 0.005 * d, b - 0.02 * d};
        for (int j = 0; j < 8; j++)
            x[n++] = across[j];
    }
    const double special[] = {0.0, -0.0, 0.0, nextafter(0.0, 1.0), -0.0, nextafter(0.0, -1.0),
                              -0.0, INFINITY, INFINITY, -INFINITY, -INFINITY, 1e300, -1e300,
                              0.0, NAN, 0.0, -NAN, -0.0};
    for (size_t k = 0; k < sizeof special / sizeof *special; k++)
        x[n++] = special[k];
    return n;
}

/* Returns how many values differ from vs_charac_eval's. */
static int walk(const vs_charac *ch)
{
    double x[MAX_X], got[MAX_X];
    int n = walk_points(ch, x), differ = 0;
    vs_lanes_charac_walk(ch, n, x, got);
    for (int k = 0; k < n; k++) {
        double want = vs_charac_eval(ch, x[k]);
        int same = isnan(want) ? isnan(got[k]) : memcmp(&want, &got[k], sizeof want) == 0;
        if (!same) {
            differ++;
            fprintf(stderr, "x = %a: lanes %a, scalar %a\n", x[k], got[k], want);
        }
    }
    return differ;
}

int main(void)
{
    vs_charac bump, damper, lin, zero;
    const double bx[6] = {-0.06, -0.04, -0.02, 0.05, 0.10, 0.15};
    const double bc[6] = {4.0e6, 1.5e6, 0.3e6, 0, 0, 0};
    const double dx[6] = {-1.0, -0.3, -0.1, 0.1, 0.3, 1.0};
    const double dc[6] = {0.6e4, 1.0e4, 1.4e4, 2.0e4, 2.6e4, 1.6e4};
    CHECK(vs_charac_init(&bump, bx, bc, "bump stop", NULL) == VS_OK);
    CHECK(vs_charac_init(&damper, dx, dc, "damper", NULL) == VS_OK);
    CHECK(vs_charac_linear(&lin, 2.5e5, 0.3, NULL) == VS_OK);
    vs_charac_zero(&zero);
    CHECK(walk(&bump) == 0);
    CHECK(walk(&damper) == 0);
    CHECK(walk(&lin) == 0);
    CHECK(walk(&zero) == 0);
    /* the walk reaches every piece of each: the pieces by vs_charac_eval's
     * ranges (charac.h), counted here, not by the lanes */
    const vs_charac *all[] = {&bump, &damper, &lin, &zero};
    for (int c = 0; c < 4; c++) {
        double x[MAX_X];
        int n = walk_points(all[c], x), hits[6] = {0};
        const double *b = all[c]->x;
        for (int k = 0; k < n; k++)
            if (!isnan(x[k]))
                hits[x[k] < b[1] ? 0 : x[k] < b[2] ? 1 : x[k] < 0 ? 2 : x[k] < b[3] ? 3
                     : x[k] < b[4] ? 4 : 5]++;
        for (int p = 0; p < 6; p++)
            CHECK(hits[p] >= 3);
    }
    return check_summary("test_lanes_pieces");
}
