/* tyre_map.c — the sector tyre's contact map (see tyre_map.h).
 *
 * Coordinates: wheel x and t = E(x) + r − wy, how far the centre is below
 * the height where the tyre first touches the road (E, the road's envelope
 * for the tyre, tabulated per x node with its slope). t <= 0 is no contact;
 * on level road E is the road height and t the point follower's deflection.
 * Fields tabulated at nodes t = j·ds, each with its gradient (m):
 *   f1 = d_eq − t      the equivalent deflection (tyre.h) less flat ground's
 *   f2 = d_eq · sin φ  the force direction, weighted so it vanishes with
 *                      the contact instead of jumping
 *   f3 = d_max − t     the deepest penetration (area_factor channel only) */
#include "tyre_map.h"

#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define BX 16            /* cells per block along x */
#define BS 8             /* cells per block along t */
#define FIELDS 3
#define LOWER_EXTENT 0.4 /* the grid reaches deflections of 0.4·r */

/* per node and field: value, ∂/∂x·dx, ∂/∂t·ds, ∂²/∂x∂t·dx·ds (the Hermite
 * form's scaled slopes) */
typedef struct {
    float v[FIELDS][4];
} tm_node;

typedef struct tm_block {
    tm_node node[(BS + 1) * (BX + 1)]; /* row-major: t rows, x columns */
} tm_block;

/* the envelope E and its slope·dx at the BX + 1 x nodes of a block column */
typedef struct tm_column {
    double e[BX + 1], de[BX + 1];
} tm_column;

typedef _Atomic(tm_block *) tm_slot;
typedef _Atomic(tm_column *) tm_cslot;

struct vs_tyre_map {
    const vs_route *route;
    double r;
    int spokes;
    double hx, hs, inv_hx, inv_hs, x_lo;
    size_t n_cells_x, n_bx;
    int n_bt;             /* block rows                                  */
    tm_cslot *column;     /* n_bx envelope columns, NULL until built     */
    tm_slot *slot;        /* n_bt × n_bx blocks, NULL until built        */
    pthread_mutex_t lock; /* held while a column or block is built       */
    int lock_ready;
    size_t n_blocks, n_columns, n_nodes;
    double build_seconds;
    struct vs_tyre_map *next; /* the route's next map */
};

static double seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

vs_tyre_map *vs_tyre_map_new(const vs_route *route, double r, int n_spokes, double dx,
                             double ds, vs_error *err)
{
    if (!route || !(r > 0) || !(dx > 0) || !(ds > 0)) {
        vs_error_set(err, VS_ERR_INPUT, "tyre map: radius %g, spacings %g and %g m must be > 0 "
                     "and the road given", r, dx, ds);
        return NULL;
    }
    vs_tyre_map *m = calloc(1, sizeof *m);
    if (!m) {
        vs_error_set(err, VS_ERR_MEMORY, "out of memory for a tyre map");
        return NULL;
    }
    m->route = route;
    m->r = r;
    m->spokes = n_spokes;
    m->hx = dx;
    m->hs = ds;
    m->inv_hx = 1.0 / dx;
    m->inv_hs = 1.0 / ds;
    /* beyond the road's ends ± r the tyre sees only the level continuation */
    m->x_lo = vs_route_start(route) - r - dx;
    double x_hi = vs_route_end(route) + r + dx;
    m->n_bx = ((size_t)ceil((x_hi - m->x_lo) / dx) + BX - 1) / BX;
    m->n_cells_x = m->n_bx * BX;
    m->n_bt = (int)ceil(LOWER_EXTENT * r / (BS * ds));
    m->slot = calloc((size_t)m->n_bt * m->n_bx, sizeof *m->slot);
    m->column = calloc(m->n_bx, sizeof *m->column);
    if (!m->slot || !m->column) {
        vs_tyre_map_free(m);
        vs_error_set(err, VS_ERR_MEMORY, "out of memory for a tyre map index");
        return NULL;
    }
    for (size_t k = 0; k < (size_t)m->n_bt * m->n_bx; k++)
        atomic_init(&m->slot[k], NULL);
    for (size_t k = 0; k < m->n_bx; k++)
        atomic_init(&m->column[k], NULL);
    pthread_mutex_init(&m->lock, NULL);
    m->lock_ready = 1;
    return m;
}

void vs_tyre_map_free(vs_tyre_map *m)
{
    if (!m)
        return;
    if (m->slot)
        for (size_t k = 0; k < (size_t)m->n_bt * m->n_bx; k++)
            free(atomic_load(&m->slot[k]));
    if (m->column)
        for (size_t k = 0; k < m->n_bx; k++)
            free(atomic_load(&m->column[k]));
    free(m->slot);
    free(m->column);
    if (m->lock_ready)
        pthread_mutex_destroy(&m->lock);
    free(m);
}

/* ---- the shared maps of a route ---------------------------------------- */

static pthread_mutex_t maps_lock = PTHREAD_MUTEX_INITIALIZER;

vs_tyre_map *vs_tyre_map_get(const vs_route *route, double r, int n_spokes, vs_error *err)
{
    pthread_mutex_lock(&maps_lock);
    vs_tyre_map *m = route->tyre_maps;
    while (m && !(m->r == r && m->spokes == n_spokes))
        m = m->next;
    if (!m) {
        m = vs_tyre_map_new(route, r, n_spokes, VS_TYRE_MAP_DX, VS_TYRE_MAP_DS, err);
        if (m) {
            /* a cache of the (immutable) route, so it may be filled in
             * through a const route: nothing observable of the road changes */
            vs_route *owner = (vs_route *)route;
            m->next = owner->tyre_maps;
            owner->tyre_maps = m;
        }
    }
    pthread_mutex_unlock(&maps_lock);
    return m;
}

void vs_tyre_maps_free(struct vs_tyre_map *maps)
{
    while (maps) {
        vs_tyre_map *next = maps->next;
        vs_tyre_map_free(maps);
        maps = next;
    }
}

/* ---- the envelope ---------------------------------------------------------- */

/* How high the circle's lowest point is when the tyre, lowered straight down
 * at x, first touches the road: E(x) = max over the road under it of
 * h(x') − r + √(r² − (x' − x)²); and its slope (the envelope theorem: the
 * circle's slope at the touching point). Sampled at every knot under the
 * tyre, at x itself and at r/64 steps, the best refined by golden section. */
static double touch(const vs_route *rt, vs_route_cursor *cur, double r, double x, double xp)
{
    double u = xp - x;
    return vs_route_height(rt, cur, xp) - r + sqrt(fmax(0.0, (r - u) * (r + u)));
}

static void envelope(const vs_tyre_map *m, vs_route_cursor *cur, double x, double *e, double *de)
{
    const vs_route *rt = m->route;
    const double r = m->r, step = r / 64;
    double best = touch(rt, cur, r, x, x), bx = x, lo = x, hi = x;
    /* candidates: the regular samples and the knots, in two passes */
    for (int k = -63; k <= 63; k++) {
        double xp = x + k * step, f = touch(rt, cur, r, x, xp);
        if (f > best) {
            best = f;
            bx = xp;
            lo = xp - step;
            hi = xp + step;
        }
    }
    for (size_t i = vs_route_index(rt, cur, x - r); i < rt->n && rt->x[i] < x + r; i++) {
        double u = rt->x[i] - x;
        if (u <= -r)
            continue;
        double f = rt->y[i] - r + sqrt((r - u) * (r + u));
        if (f > best) {
            best = f;
            bx = rt->x[i];
            lo = fmax(x - r, bx - fmin(step, i > 0 ? bx - rt->x[i - 1] : step));
            hi = fmin(x + r, bx + fmin(step, i + 1 < rt->n ? rt->x[i + 1] - bx : step));
        }
    }
    /* refine within the best sample's neighbours (unimodal there) */
    const double g = 0.6180339887498949;
    double a = fmax(lo, x - r), b = fmin(hi, x + r);
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    double f1 = touch(rt, cur, r, x, x1), f2 = touch(rt, cur, r, x, x2);
    for (int it = 0; it < 60 && b - a > 1e-12; it++) {
        if (f1 > f2) {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - g * (b - a);
            f1 = touch(rt, cur, r, x, x1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + g * (b - a);
            f2 = touch(rt, cur, r, x, x2);
        }
    }
    if (f1 > best) {
        best = f1;
        bx = x1;
    }
    if (f2 > best) {
        best = f2;
        bx = x2;
    }
    double u = bx - x, q = sqrt(fmax(0.0, (r - u) * (r + u)));
    *e = best;
    *de = q > 1e-3 * r ? u / q : (u > 0 ? 1e3 : -1e3); /* a wall: steep, bounded */
}

static tm_column *column_at(vs_tyre_map *m, size_t bx);

/* ---- building ------------------------------------------------------------ */

/* The three fields at node (x, t) (envelope e, slope de there) and their
 * derivatives along x (at fixed t) and t, as f[field][0..2]. */
static void node_fields(const vs_tyre_map *m, vs_route_cursor *cur, double x, double e,
                        double de, double t, double f[FIELDS][3])
{
    vs_tyre_geometry g;
    vs_tyre_sector_geometry(m->route, cur, m->r, m->spokes, x, e + m->r - t, &g);
    double w[FIELDS][3] = {{0}}; /* value, ∂/∂wx, ∂/∂wy */
    if (g.contact) {
        double mx = g.moment[0], my = g.moment[1], n2 = mx * mx + my * my, n = sqrt(n2);
        double sn = mx / n, d = g.depth_eq;
        w[0][0] = d;
        w[0][1] = g.grad_eq[0];
        w[0][2] = g.grad_eq[1];
        for (int j = 0; j < 2; j++) {
            /* ∂ sin φ = my (my ∂mx − mx ∂my) / |D|³ */
            double dsn = my * (my * g.grad_moment[0][j] - mx * g.grad_moment[1][j]) / (n2 * n);
            w[1][1 + j] = g.grad_eq[j] * sn + d * dsn;
        }
        w[1][0] = d * sn;
        w[2][0] = g.depth_max;
        w[2][1] = g.grad_max[0];
        w[2][2] = g.grad_max[1];
    }
    for (int k = 0; k < FIELDS; k++) {
        f[k][0] = w[k][0];
        f[k][1] = w[k][1] + de * w[k][2]; /* along x at fixed t the centre follows E */
        f[k][2] = -w[k][2];
    }
    /* less flat ground: d = t there, so f − t and ∂/∂t − 1 */
    f[0][0] -= t;
    f[0][2] -= 1.0;
    f[2][0] -= t;
    f[2][2] -= 1.0;
}

/* Build block (bt, bx); NULL when memory runs out. Rows one beyond the
 * block on either side give the cross derivatives by central differences of
 * ∂/∂x along t (one-sided at the grid's ends), so blocks that share a row
 * agree on it exactly. Called with the map's lock held. */
static tm_block *build_block(vs_tyre_map *m, tm_column *col, size_t bt, size_t bx)
{
    double t0 = seconds();
    const int n_rows = m->n_bt * BS; /* the last node row */
    const int j0 = (int)bt * BS;
    const size_t i0 = bx * BX;
    enum { ROWS = BS + 3, COLS = BX + 1 };
    static _Thread_local double f[ROWS][COLS][FIELDS][3];
    int have[ROWS];
    vs_route_cursor cur = {0};
    for (int rr = 0; rr < ROWS; rr++) {
        int j = j0 - 1 + rr;
        have[rr] = j >= 0 && j <= n_rows;
        if (!have[rr])
            continue;
        /* the row t = 0 is the limit from inside the contact: taken just
         * past its start (VS_TYRE_MIN_DEPTH) */
        double t = j ? j * m->hs : 2 * VS_TYRE_MIN_DEPTH * m->r;
        for (int c = 0; c < COLS; c++)
            node_fields(m, &cur, m->x_lo + (double)(i0 + (size_t)c) * m->hx, col->e[c],
                        col->de[c] * m->inv_hx, t, f[rr][c]);
    }
    tm_block *b = malloc(sizeof *b);
    if (!b)
        return NULL;
    for (int rr = 1; rr <= BS + 1; rr++)
        for (int c = 0; c < COLS; c++) {
            tm_node *nd = &b->node[(rr - 1) * COLS + c];
            int up = have[rr + 1], dn = have[rr - 1];
            for (int k = 0; k < FIELDS; k++) {
                /* ∂²f/∂x∂t·dx·ds from the change of ∂f/∂x over the rows */
                double cross = (up && dn) ? (f[rr + 1][c][k][1] - f[rr - 1][c][k][1]) * 0.5
                               : up ? f[rr + 1][c][k][1] - f[rr][c][k][1]
                               : dn ? f[rr][c][k][1] - f[rr - 1][c][k][1] : 0.0;
                nd->v[k][0] = (float)f[rr][c][k][0];
                nd->v[k][1] = (float)(f[rr][c][k][1] * m->hx);
                nd->v[k][2] = (float)(f[rr][c][k][2] * m->hs);
                nd->v[k][3] = (float)(cross * m->hx);
            }
        }
    int rows_done = 0;
    for (int rr = 0; rr < ROWS; rr++)
        rows_done += have[rr];
    m->n_nodes += (size_t)rows_done * COLS;
    m->n_blocks++;
    m->build_seconds += seconds() - t0;
    return b;
}

/* The envelope column bx, built if it is not yet (once, under the lock). */
static tm_column *column_at(vs_tyre_map *m, size_t bx)
{
    tm_cslot *slot = &m->column[bx];
    tm_column *c = atomic_load_explicit(slot, memory_order_acquire);
    if (c)
        return c;
    pthread_mutex_lock(&m->lock);
    c = atomic_load_explicit(slot, memory_order_relaxed);
    if (!c && (c = malloc(sizeof *c)) != NULL) {
        double t0 = seconds();
        vs_route_cursor cur = {0};
        for (int k = 0; k <= BX; k++) {
            double de;
            envelope(m, &cur, m->x_lo + (double)(bx * BX + (size_t)k) * m->hx, &c->e[k], &de);
            c->de[k] = de * m->hx;
        }
        m->n_columns++;
        m->build_seconds += seconds() - t0;
        atomic_store_explicit(slot, c, memory_order_release);
    }
    pthread_mutex_unlock(&m->lock);
    return c;
}

/* The block, built if it is not yet (once, under the map's lock). */
static tm_block *block_at(vs_tyre_map *m, tm_column *col, size_t bt, size_t bx)
{
    tm_slot *slot = &m->slot[bt * m->n_bx + bx];
    tm_block *b = atomic_load_explicit(slot, memory_order_acquire);
    if (b)
        return b;
    pthread_mutex_lock(&m->lock);
    b = atomic_load_explicit(slot, memory_order_relaxed);
    if (!b) {
        b = build_block(m, col, bt, bx);
        if (b)
            atomic_store_explicit(slot, b, memory_order_release);
    }
    pthread_mutex_unlock(&m->lock);
    return b;
}

vs_status vs_tyre_map_build(vs_tyre_map *m, double x0, double x1, double t0, double t1,
                            vs_error *err)
{
    double fx0 = fmax(0.0, (x0 - m->x_lo) * m->inv_hx), fx1 = (x1 - m->x_lo) * m->inv_hx;
    size_t b0 = (size_t)fx0 / BX, b1 = (size_t)fmin(fx1, (double)m->n_cells_x - 1) / BX;
    int r0 = (int)(fmax(0.0, t0) * m->inv_hs) / BS, r1 = (int)(fmax(0.0, t1) * m->inv_hs) / BS;
    if (r1 >= m->n_bt)
        r1 = m->n_bt - 1;
    for (size_t bx = b0; bx <= b1 && bx < m->n_bx; bx++) {
        tm_column *col = column_at(m, bx);
        if (!col)
            return vs_error_set(err, VS_ERR_MEMORY, "out of memory building a tyre map");
        for (int bt = r0; bt <= r1; bt++)
            if (!block_at(m, col, (size_t)bt, bx))
                return vs_error_set(err, VS_ERR_MEMORY, "out of memory building a tyre map");
    }
    return VS_OK;
}

void vs_tyre_map_stats_get(vs_tyre_map *m, vs_tyre_map_stats *out)
{
    pthread_mutex_lock(&m->lock);
    out->blocks = m->n_blocks;
    out->columns = m->n_columns;
    out->nodes = m->n_nodes;
    out->build_seconds = m->build_seconds;
    out->bytes = m->n_blocks * sizeof(tm_block) + m->n_columns * sizeof(tm_column) +
                 (size_t)m->n_bt * m->n_bx * sizeof(tm_slot) + m->n_bx * sizeof(tm_cslot) +
                 sizeof *m;
    pthread_mutex_unlock(&m->lock);
}

/* ---- evaluation ------------------------------------------------------------ */

void vs_tyre_map_contact(vs_tyre_map *m, vs_route_cursor *cursor, double wx, double wy,
                         double vx, double vy, vs_tyre_contact *out)
{
    const double fx = (wx - m->x_lo) * m->inv_hx;
    if (!(fx >= 0 && fx < (double)m->n_cells_x)) { /* only the level continuation */
        vs_tyre_point(m->route, cursor, m->r, wx, wy, vx, vy, out);
        return;
    }
    const size_t i = (size_t)fx, li = i % BX;
    tm_column *col = column_at(m, i / BX);
    if (!col) { /* no memory for the map: exact */
        vs_tyre_sector(m->route, cursor, m->r, m->spokes, wx, wy, vx, vy, out);
        return;
    }
    double h, slope;
    out->off_profile = vs_route_eval(m->route, cursor, wx, &h, &slope);
    out->road_height = h;
    out->road_slope = slope;
    out->area = 1.0;
    /* the envelope by cubic Hermite between the column's nodes */
    const double u = fx - (double)i, u2 = u * u, u3 = u2 * u;
    const double pu[2] = {1 - 3 * u2 + 2 * u3, 3 * u2 - 2 * u3};
    const double qu[2] = {u - 2 * u2 + u3, u3 - u2};
    const double dpu[2] = {6 * (u2 - u), 6 * (u - u2)}, dqu[2] = {1 - 4 * u + 3 * u2, 3 * u2 - 2 * u};
    const double e = pu[0] * col->e[li] + pu[1] * col->e[li + 1] + qu[0] * col->de[li] +
                     qu[1] * col->de[li + 1];
    const double de = (dpu[0] * col->e[li] + dpu[1] * col->e[li + 1] + dqu[0] * col->de[li] +
                       dqu[1] * col->de[li + 1]) * m->inv_hx;
    const double t = e + m->r - wy, ft = t * m->inv_hs;
    if (!(t > 0)) { /* above the first touch */
        vs_tyre_set_airborne(out);
        return;
    }
    if (!(ft < (double)(m->n_bt * BS))) { /* beyond the grid: exact */
        vs_tyre_sector(m->route, cursor, m->r, m->spokes, wx, wy, vx, vy, out);
        return;
    }
    const size_t j = (size_t)ft, lj = j % BS;
    tm_block *b = block_at(m, col, j / BS, i / BX);
    if (!b) {
        vs_tyre_sector(m->route, cursor, m->r, m->spokes, wx, wy, vx, vy, out);
        return;
    }

    /* bicubic Hermite on the cell: basis in u (x) and v (t), and d/du, d/dv */
    const double v = ft - (double)j, v2 = v * v, v3 = v2 * v;
    const double pv[2] = {1 - 3 * v2 + 2 * v3, 3 * v2 - 2 * v3};
    const double qv[2] = {v - 2 * v2 + v3, v3 - v2};
    const double dpv[2] = {6 * (v2 - v), 6 * (v - v2)}, dqv[2] = {1 - 4 * v + 3 * v2, 3 * v2 - 2 * v};
    double f[FIELDS] = {0, 0, 0}, fu = 0, fv = 0;
    for (int a = 0; a < 2; a++)
        for (int c = 0; c < 2; c++) {
            const tm_node *nd = &b->node[(lj + (size_t)c) * (BX + 1) + li + (size_t)a];
            const double w0 = pu[a] * pv[c], w1 = qu[a] * pv[c], w2 = pu[a] * qv[c], w3 = qu[a] * qv[c];
            for (int k = 0; k < FIELDS; k++)
                f[k] += nd->v[k][0] * w0 + nd->v[k][1] * w1 + nd->v[k][2] * w2 + nd->v[k][3] * w3;
            const float *g = nd->v[0];
            fu += g[0] * dpu[a] * pv[c] + g[1] * dqu[a] * pv[c] + g[2] * dpu[a] * qv[c] +
                  g[3] * dqu[a] * qv[c];
            fv += g[0] * pu[a] * dpv[c] + g[1] * qu[a] * dpv[c] + g[2] * pu[a] * dqv[c] +
                  g[3] * qu[a] * dqv[c];
        }
    /* back to the deflection: add flat ground's */
    const double d = f[0] + t;
    if (!(d > 0)) {
        vs_tyre_set_airborne(out);
        return;
    }
    /* ṫ = E'·vx − vy: the centre's approach to the first-touch height */
    const double dd_x = fu * m->inv_hx, dd_t = fv * m->inv_hs + 1.0, t_rate = de * vx - vy;
    out->airborne = 0;
    out->deflection = -d;
    out->rate = -(dd_x * vx + dd_t * t_rate);
    double sn = f[1] / d;
    sn = sn > 1 ? 1 : (sn < -1 ? -1 : sn);
    out->sin_phi = sn;
    out->cos_phi = sqrt(1 - sn * sn);
    out->phi = asin(sn);
    double depth = f[2] + t;
    out->depth = depth > 0 ? depth : 0;
}
