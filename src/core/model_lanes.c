/* model_lanes.c — the model's derivative and RK4 step across lanes (see
 * model_lanes.h). Every loop `for (l = 0; l < W; l++)` is one operation
 * across the design points; W is a compile-time 4 or 8, so the compiler turns
 * each loop into a few vector instructions. The per-lane arithmetic is
 * model_kernel.h's, as vs_model_eval's; the branches of the scalar code are
 * selects here (airborne, clamping) or pieces cached per lane (each
 * characteristic's piece and the road's interval under each wheel, while
 * the argument stays on it: a vector test, the piece found again only when
 * a lane left it), and the parts that cannot vectorise are short scalar
 * loops per lane, run only when needed: the road's interval search, libm's
 * sin/cos beyond the series' range. Compiled with
 * -ffp-contract=off like model.c (CMakeLists.txt): results are bit-identical
 * to the scalar step's, whatever the instruction set. */
#include "model_lanes.h"
#include "model_kernel.h"

#include <float.h>
#include <string.h>

/* GCC or clang on x86-64: one copy of the step per instruction set, the best
 * the processor has chosen at run time (__builtin_cpu_supports); elsewhere
 * the portable loops alone. */
#if defined(__GNUC__) && defined(__x86_64__)
#define LANES_X86 1
#else
#define LANES_X86 0
#endif

/* Each loop over the lanes is one vector operation: `omp simd` (only the
 * pragma, -fopenmp-simd: no OpenMP run time) tells the compiler the lanes are
 * independent; the arithmetic stays IEEE, in order. */
#define LANE_LOOP _Pragma("omp simd")
#define LANE_LOOP_SUM_MOVED _Pragma("omp simd reduction(+:moved)")

int vs_lanes_compatible(const vs_model *a, const vs_model *b)
{
    return a->route == b->route && a->speed == b->speed && a->tyre == VS_TYRE_POINT &&
           b->tyre == VS_TYRE_POINT && a->wheel_equation == b->wheel_equation &&
           a->n_axles == b->n_axles;
}

static void charac_set(vs_lane_charac *lc, int l, const vs_charac *ch)
{
    for (int k = 0; k < 4; k++)
        lc->x[k][l] = ch->x[k + 1];
    for (int k = 0; k < 6; k++)
        lc->c[k][l] = ch->c[k];
    lc->f2[l] = ch->f2;
    lc->f3[l] = ch->f3;
    lc->f4[l] = ch->f4;
    lc->f5[l] = ch->f5;
    lc->piece.lo[l] = INFINITY; /* no piece yet: the first evaluation finds it */
    lc->piece.hi[l] = -INFINITY;
}

void vs_lanes_set(vs_lanes *L, int l, const vs_model *m)
{
    const vs_vehicle *v = &m->veh;
    L->cg_h[l] = v->cg_h;
    L->cg_x[l] = v->cg_x;
    L->inv_mass[l] = m->inv_mass;
    L->inv_inertia[l] = m->inv_inertia;
    for (int i = 0; i < m->n_axles; i++) {
        const vs_axle *a = &v->axle[i];
        vs_lane_axle *la = &L->axle[i];
        la->radius[l] = a->tyre.radius;
        la->initial[l] = a->tyre.initial;
        la->inv_t[l] = m->inv_arm_length[i];
        la->t_arm[l] = m->arm_length[i];
        la->px[l] = m->pivot_x[i];
        la->py[l] = m->pivot_y[i];
        la->sign[l] = m->arm_sign[i];
        la->arm_e[l] = a->arm_e;
        la->mwg[l] = m->unsprung_weight[i];
        la->inv_mw[l] = m->inv_unsprung[i];
        la->tyre_count[l] = m->tyre_count[i];
        la->sp_ratio[l] = a->spring.ratio;
        la->sp_initial[l] = a->spring.initial;
        la->sp_count[l] = m->spring_count[i];
        la->bs_ratio[l] = a->bumpstop.ratio;
        la->bs_initial[l] = a->bumpstop.initial;
        la->bs_count[l] = m->bumpstop_count[i];
        la->dm_ratio[l] = a->damper.ratio;
        la->dm_count[l] = m->damper_count[i];
        charac_set(&la->stiffness, l, &a->tyre.stiffness);
        charac_set(&la->damping, l, &a->tyre.damping);
        charac_set(&la->spring, l, &a->spring.ch);
        charac_set(&la->bumpstop, l, &a->bumpstop.ch);
        charac_set(&la->damper, l, &a->damper.ch);
        L->cursor[i][l] = m->cursor[i];
        L->road[i].lo[l] = INFINITY; /* no piece yet: the first query finds it */
        L->road[i].hi[l] = -INFINITY;
    }
}

static int isa_index(void);

void vs_lanes_init(vs_lanes *L, const vs_model *const *models, int n)
{
    memset(L, 0, sizeof *L);
    L->n_lanes = n;
    L->width = n <= 4 ? 4 : VS_LANES;
    L->n_axles = models[0]->n_axles;
    L->n_dof = models[0]->n_dof;
    L->thesis = models[0]->wheel_equation == VS_WHEEL_THESIS;
    L->route = models[0]->route;
    L->speed = models[0]->speed;
    L->isa = isa_index(); /* once: not a look-up per step */
    for (int l = 0; l < VS_LANES; l++)
        vs_lanes_set(L, l, models[l < n ? l : 0]);
}

/* vs_charac_eval of lane l's characteristic at x, from the piece cached for
 * the lane (lane_piece_find): F0 + c·(x − X0), the scalar code's operations
 * on the same piece. The inner pieces, c·x there, are cached with X0 = +0
 * and F0 = −0: x − (+0) = x and −0 + v = v exactly for every double
 * (signed zeros and NaN included), so they give c·x to the bit. */
static inline __attribute__((always_inline)) double lane_charac(const vs_lane_charac *ch, int l,
                                                                double x)
{
    return ch->piece.f0[l] + ch->piece.slope[l] * (x - ch->piece.x0[l]);
}

/* Is x outside lane l's cached piece? 1.0 or 0.0 (doubles: vector selects). */
static inline __attribute__((always_inline)) double lane_piece_missed(const vs_lane_charac *ch,
                                                                      int l, double x)
{
    return ch->piece.lo[l] <= x && x < ch->piece.hi[l] ? 0.0 : 1.0;
}

/* Lane l's piece of its characteristic at x, as vs_charac_eval chooses it
 * (x < 0 compression: x ≥ x3, x ≥ x2, else; x ≥ 0 or NaN: x < x4, x < x5,
 * else), and the range over which it holds; selects of doubles only, so that
 * the lane loop calling it vectorises. A lane whose x has not moved off its
 * piece gets the same piece again. */
static inline __attribute__((always_inline)) void lane_piece_find(vs_lane_charac *ch, int l,
                                                                 double x)
{
    const double x1 = ch->x[0][l], x2 = ch->x[1][l], x3 = ch->x[2][l], x4 = ch->x[3][l];
    const int n2 = x >= x2, n1 = x >= x1, p3 = x < x3, p4 = x < x4, neg = x < 0.0;
    const double ns = n2 ? ch->c[2][l] : n1 ? ch->c[1][l] : ch->c[0][l];
    const double nx = n2 ? 0.0 : n1 ? x2 : x1;
    const double nf = n2 ? -0.0 : n1 ? ch->f3[l] : ch->f2[l];
    const double nlo = n2 ? x2 : n1 ? x1 : -INFINITY;
    const double nhi = n2 ? 0.0 : n1 ? x2 : x1;
    const double ps = p3 ? ch->c[3][l] : p4 ? ch->c[4][l] : ch->c[5][l];
    const double px = p3 ? 0.0 : p4 ? x3 : x4;
    const double pf = p3 ? -0.0 : p4 ? ch->f4[l] : ch->f5[l];
    const double plo = p3 ? 0.0 : p4 ? x3 : x4;
    const double phi = p3 ? x3 : p4 ? x4 : INFINITY;
    ch->piece.slope[l] = neg ? ns : ps;
    ch->piece.x0[l] = neg ? nx : px;
    ch->piece.f0[l] = neg ? nf : pf;
    ch->piece.lo[l] = neg ? nlo : plo;
    ch->piece.hi[l] = neg ? nhi : phi;
}

void vs_lanes_charac_walk(const vs_charac *ch, int n, const double *x, double *f)
{
    vs_lane_charac lc;
    memset(&lc, 0, sizeof lc);
    charac_set(&lc, 0, ch);
    for (int k = 0; k < n; k++) {
        if (lane_piece_missed(&lc, 0, x[k]) != 0.0)
            lane_piece_find(&lc, 0, x[k]);
        f[k] = lane_charac(&lc, 0, x[k]);
    }
}

/* Lane l's road piece under axle i's wheel at x (vs_route_piece_at; the
 * level road without a route), and the x range over which it holds. */
static void lane_road_find(vs_lanes *L, int i, int l, double x)
{
    struct vs_lane_road *rd = &L->road[i];
    vs_route_piece p = {{0.0, 0.0, 0.0, 0.0}, 0.0};
    const vs_route *r = L->route;
    int off = r ? vs_route_piece_at(r, &L->cursor[i][l], x, &p) : 2;
    for (int k = 0; k < 4; k++)
        rd->c[k][l] = p.c[k];
    rd->level[l] = off ? 1.0 : 0.0;
    rd->origin[l] = 0.0; /* off the profile t = 0, whatever x */
    if (off == 2) { /* no route: level at 0 everywhere */
        rd->lo[l] = -INFINITY;
        rd->hi[l] = INFINITY;
    } else if (off < 0) {
        rd->lo[l] = -INFINITY;
        rd->hi[l] = r->x[0];
    } else if (off > 0) {
        rd->lo[l] = nextafter(r->x[r->n - 1], INFINITY); /* x > x[n-1] */
        rd->hi[l] = INFINITY;
    } else {
        size_t k = L->cursor[i][l].i;
        int inside = k + 1 < r->n && r->x[k] <= x && x < r->x[k + 1];
        rd->origin[l] = r->x[k]; /* t = x − x[k], as the piece's */
        rd->lo[l] = inside ? r->x[k] : INFINITY; /* the end point: not cached */
        rd->hi[l] = inside ? r->x[k + 1] : -INFINITY;
    }
}

/* Per-axle values the wheel equations need after the body's accelerations. */
typedef struct {
    VS_LANE_ALIGN double fe[VS_LANES], fw[VS_LANES], s_rel[VS_LANES], c_rel[VS_LANES], cb[VS_LANES];
} axle_out;

/* q̈ of every lane at time t from state y (model_eval of model.c, lane-wise);
 * stage_bad[l]: the first axle out of reach (1-based) or 0 (a double: the
 * lanes' loops then hold doubles only, whole vectors). */
static inline __attribute__((always_inline)) void lanes_eval(vs_lanes *restrict L, const int W,
                                                             double t,
                                                             const double (*restrict y)[VS_LANES],
                                                             double (*restrict qdd)[VS_LANES],
                                                             double *restrict stage_bad)
{
    const int n = L->n_dof, thesis = L->thesis;
    const double speed = L->speed;
    const double *q0 = y[0], *q1 = y[1], *qd0 = y[n], *qd1 = y[n + 1];
    VS_LANE_ALIGN double st[VS_LANES], ct[VS_LANES], cy[VS_LANES], cx[VS_LANES];
    VS_LANE_ALIGN double bf[VS_LANES], bm[VS_LANES];
    axle_out ax[VS_MAX_AXLES];
    LANE_LOOP for (int l = 0; l < W; l++) {
        vs_kernel_sincos_poly(q1[l], &st[l], &ct[l]);
        cy[l] = L->cg_h[l] + q0[l];         /* (2.7) */
        cx[l] = speed * t - L->cg_x[l];     /* (2.8) */
        bf[l] = 0.0;
        bm[l] = 0.0;
        stage_bad[l] = 0.0;
    }
    for (int l = 0; l < W; l++) /* beyond the series' range, libm, as small_sincos */
        if (!(fabs(q1[l]) <= VS_KERNEL_SINCOS_POLY_MAX)) {
            st[l] = sin(q1[l]);
            ct[l] = cos(q1[l]);
        }

    for (int i = 0; i < L->n_axles; i++) {
        vs_lane_axle *restrict a = &L->axle[i];
        axle_out *restrict o = &ax[i];
        const double *qi = y[2 + i], *qdi = y[n + 2 + i];
        VS_LANE_ALIGN double wy[VS_LANES], sb[VS_LANES], xb[VS_LANES], defl[VS_LANES],
            rate[VS_LANES], wx[VS_LANES], wvx[VS_LANES];
        LANE_LOOP for (int l = 0; l < W; l++) {
            vs_kernel_arm k;
            int ok = vs_kernel_arm_eval(qi[l], qdi[l], qd0[l], qd1[l], cy[l], cx[l], st[l], ct[l],
                                        speed, a->radius[l], a->initial[l], a->inv_t[l],
                                        a->t_arm[l], a->px[l], a->py[l], a->sign[l], a->arm_e[l],
                                        &k);
            stage_bad[l] = ok || stage_bad[l] != 0.0 ? stage_bad[l] : (double)(i + 1);
            wy[l] = k.wy;
            o->s_rel[l] = k.s_rel;
            o->c_rel[l] = k.c_rel;
            sb[l] = k.sb;
            o->cb[l] = k.cb;
            xb[l] = k.xb;
            defl[l] = k.deflection;
            rate[l] = k.rate;
            wx[l] = k.wheel_x;
            wvx[l] = k.wheel_vx;
        }
        /* the road under each wheel: its piece while the wheel stays on it
         * (a vector test), else the interval search, lane by lane */
        struct vs_lane_road *restrict rd = &L->road[i];
        double moved = 0.0;
        LANE_LOOP_SUM_MOVED for (int l = 0; l < W; l++)
            moved += rd->lo[l] <= wx[l] && wx[l] < rd->hi[l] ? 0.0 : 1.0;
        if (moved > 0.0)
            for (int l = 0; l < W; l++)
                if (!(rd->lo[l] <= wx[l] && wx[l] < rd->hi[l]))
                    lane_road_find(L, i, l, wx[l]);
        /* the characteristics' arguments, and whether any lane left one
         * of its pieces (a vector test; then every lane's pieces found
         * again, in vector loops) */
        VS_LANE_ALIGN double d[VS_LANES], xs[5][VS_LANES];
        moved = 0.0;
        LANE_LOOP_SUM_MOVED for (int l = 0; l < W; l++) {
            double h, slope;
            double tt = rd->level[l] > 0.0 ? 0.0 : wx[l] - rd->origin[l];
            vs_kernel_road(rd->c[0][l], rd->c[1][l], rd->c[2][l], rd->c[3][l], tt, &h, &slope);
            /* the point follower (model.c tyre_force) */
            double dl = vs_kernel_point_deflection(wy[l], a->radius[l], h);
            double rt = vs_kernel_point_rate(qdi[l], slope, wvx[l]);
            d[l] = dl;
            xs[0][l] = dl > 0 ? 0.0 : dl; /* airborne: no contact */
            xs[1][l] = dl > 0 ? 0.0 : rt;
            xs[2][l] = a->sp_ratio[l] * defl[l] + a->sp_initial[l]; /* (2.31-2.37) */
            xs[3][l] = a->bs_ratio[l] * defl[l] + a->bs_initial[l];
            xs[4][l] = a->dm_ratio[l] * rate[l];
            moved += lane_piece_missed(&a->stiffness, l, xs[0][l]) +
                     lane_piece_missed(&a->damping, l, xs[1][l]) +
                     lane_piece_missed(&a->spring, l, xs[2][l]) +
                     lane_piece_missed(&a->bumpstop, l, xs[3][l]) +
                     lane_piece_missed(&a->damper, l, xs[4][l]);
        }
        if (moved > 0.0) {
            vs_lane_charac *chs[5] = {&a->stiffness, &a->damping, &a->spring, &a->bumpstop,
                                      &a->damper};
            for (int c = 0; c < 5; c++) {
                vs_lane_charac *restrict ch = chs[c];
                LANE_LOOP for (int l = 0; l < W; l++)
                    lane_piece_find(ch, l, xs[c][l]);
            }
        }
        LANE_LOOP for (int l = 0; l < W; l++) {
            double fw = vs_kernel_wheel_force(d[l], lane_charac(&a->stiffness, l, xs[0][l]),
                                              lane_charac(&a->damping, l, xs[1][l]),
                                              a->tyre_count[l], 1.0);
            double fs = vs_kernel_element(lane_charac(&a->spring, l, xs[2][l]), a->sp_count[l],
                                          a->sp_ratio[l]);
            double fb = vs_kernel_element(lane_charac(&a->bumpstop, l, xs[3][l]),
                                          a->bs_count[l], a->bs_ratio[l]);
            double fd = vs_kernel_element(lane_charac(&a->damper, l, xs[4][l]), a->dm_count[l],
                                          a->dm_ratio[l]);
            double fe = fs + fd + fb;
            vs_kernel_arm k = {.s_rel = o->s_rel[l], .c_rel = o->c_rel[l], .sb = sb[l],
                               .cb = o->cb[l], .xb = xb[l]};
            double fa;
            vs_kernel_loads(fe, fw, 0.0, 1.0, &k, a->mwg[l], ct[l], a->px[l], a->py[l], &fa,
                            &bf[l], &bm[l]);
            o->fe[l] = fe;
            o->fw[l] = fw;
        }
    }

    LANE_LOOP for (int l = 0; l < W; l++)
        vs_kernel_body(bf[l], bm[l], L->inv_mass[l], L->inv_inertia[l], &qdd[0][l], &qdd[1][l]);
    for (int i = 0; i < L->n_axles; i++) {
        const vs_lane_axle *restrict a = &L->axle[i];
        const axle_out *restrict o = &ax[i];
        LANE_LOOP for (int l = 0; l < W; l++)
            qdd[2 + i][l] = vs_kernel_wheel_acc(o->fe[l], o->fw[l], 0.0, 1.0, o->s_rel[l],
                                                o->c_rel[l], o->cb[l], a->mwg[l], a->inv_mw[l],
                                                a->px[l], a->py[l], st[l], ct[l], qdd[0][l],
                                                qdd[1][l], thesis);
    }
}

/* q̈ of every lane at stage state y; a lane's bad keeps its first stage's. */
static inline __attribute__((always_inline)) void lanes_stage(vs_lanes *restrict L, const int W,
                                                              double t,
                                                              const double (*restrict y)[VS_LANES],
                                                              double (*restrict qdd)[VS_LANES],
                                                              int *restrict bad)
{
    VS_LANE_ALIGN double stage_bad[VS_LANES];
    lanes_eval(L, W, t, y, qdd, stage_bad);
    LANE_LOOP for (int l = 0; l < W; l++)
        bad[l] = bad[l] ? bad[l] : (int)stage_bad[l];
}

/* vs_model_rk4_step_from, lane-wise, with the same operations in the same
 * order and its layout: a stage's q̇ read in place from its state (s1..s3,
 * y itself for the first), its q̈ written straight into a1..a4. Returns the
 * number of lanes (of W) whose step failed or whose new state is not
 * finite: 0, the usual case, spares the caller any per-lane look. */
static inline __attribute__((always_inline)) int lanes_rk4(vs_lanes *restrict L, const int W,
                                                           double t, double dt,
                                                           double (*restrict y)[VS_LANES],
                                                           const double (*restrict k1q)[VS_LANES],
                                                           int *restrict bad)
{
    const int n = L->n_dof;
    VS_LANE_ALIGN double a1[VS_MAX_DOF][VS_LANES], a2[VS_MAX_DOF][VS_LANES],
        a3[VS_MAX_DOF][VS_LANES], a4[VS_MAX_DOF][VS_LANES];
    VS_LANE_ALIGN double s1[2 * VS_MAX_DOF][VS_LANES], s2[2 * VS_MAX_DOF][VS_LANES],
        s3[2 * VS_MAX_DOF][VS_LANES];
    const double (*v0)[VS_LANES] = (const double (*)[VS_LANES])y + n, (*v1)[VS_LANES] = s1 + n,
        (*v2)[VS_LANES] = s2 + n, (*v3)[VS_LANES] = s3 + n;
    LANE_LOOP for (int l = 0; l < W; l++)
        bad[l] = 0;
    if (k1q) {
        for (int j = 0; j < n; j++)
            LANE_LOOP for (int l = 0; l < W; l++)
                a1[j][l] = k1q[j][l];
    } else {
        lanes_stage(L, W, t, (const double (*)[VS_LANES])y, a1, bad);
    }
    for (int j = 0; j < n; j++)
        LANE_LOOP for (int l = 0; l < W; l++) {
            s1[j][l] = y[j][l] + 0.5 * dt * v0[j][l];
            s1[n + j][l] = y[n + j][l] + 0.5 * dt * a1[j][l];
        }
    lanes_stage(L, W, t + 0.5 * dt, (const double (*)[VS_LANES])s1, a2, bad);
    for (int j = 0; j < n; j++)
        LANE_LOOP for (int l = 0; l < W; l++) {
            s2[j][l] = y[j][l] + 0.5 * dt * v1[j][l];
            s2[n + j][l] = y[n + j][l] + 0.5 * dt * a2[j][l];
        }
    lanes_stage(L, W, t + 0.5 * dt, (const double (*)[VS_LANES])s2, a3, bad);
    for (int j = 0; j < n; j++)
        LANE_LOOP for (int l = 0; l < W; l++) {
            s3[j][l] = y[j][l] + dt * v2[j][l];
            s3[n + j][l] = y[n + j][l] + dt * a3[j][l];
        }
    lanes_stage(L, W, t + dt, (const double (*)[VS_LANES])s3, a4, bad);
    VS_LANE_ALIGN double finite[VS_LANES];
    LANE_LOOP for (int l = 0; l < W; l++)
        finite[l] = bad[l] ? 0.0 : 1.0;
    for (int j = 0; j < n; j++) /* q first: v0 is y's q̇, still the step's start */
        LANE_LOOP for (int l = 0; l < W; l++) {
            y[j][l] += dt / 6.0 * (v0[j][l] + 2.0 * v1[j][l] + 2.0 * v2[j][l] + v3[j][l]);
            finite[l] = fabs(y[j][l]) <= DBL_MAX ? finite[l] : 0.0;
        }
    for (int j = 0; j < n; j++)
        LANE_LOOP for (int l = 0; l < W; l++) {
            y[n + j][l] += dt / 6.0 * (a1[j][l] + 2.0 * a2[j][l] + 2.0 * a3[j][l] + a4[j][l]);
            finite[l] = fabs(y[n + j][l]) <= DBL_MAX ? finite[l] : 0.0;
        }
    double trouble = 0.0;
    _Pragma("omp simd reduction(+:trouble)") for (int l = 0; l < W; l++)
        trouble += finite[l] != 0.0 ? 0.0 : 1.0;
    return (int)trouble;
}

/* One copy of the step per instruction set and width; the loops are the same
 * C, so each copy does the same IEEE operations in the same order. */
#define LANES_STEPS(suffix, attr)                                                               \
    attr static int step4_##suffix(vs_lanes *L, double t, double dt, double (*y)[VS_LANES],    \
                                   const double (*k1)[VS_LANES], int *bad)                      \
    {                                                                                           \
        return lanes_rk4(L, 4, t, dt, y, k1, bad);                                              \
    }                                                                                           \
    attr static int step8_##suffix(vs_lanes *L, double t, double dt, double (*y)[VS_LANES],    \
                                   const double (*k1)[VS_LANES], int *bad)                      \
    {                                                                                           \
        return lanes_rk4(L, VS_LANES, t, dt, y, k1, bad);                                       \
    }
LANES_STEPS(default, )
#if LANES_X86
LANES_STEPS(avx2, __attribute__((target("avx2"))))
/* AVX-512 with VL and DQ: the 4-lane step in 256-bit vectors with mask
 * registers and 32 vector registers (with AVX-512F alone, AVX2's code:
 * 136 -> 106 CPU ns per simulation-step, 2 axles) */
LANES_STEPS(avx512, __attribute__((target("avx512f,avx512vl,avx512dq"))))
#endif

typedef int lanes_step(vs_lanes *, double, double, double (*)[VS_LANES], const double (*)[VS_LANES],
                        int *);
static const struct {
    const char *name;
    lanes_step *step4, *step8;
} isas[] = {
#if LANES_X86
    {"avx512", step4_avx512, step8_avx512},
    {"avx2", step4_avx2, step8_avx2},
#endif
    {"default", step4_default, step8_default},
};
#define N_ISAS ((int)(sizeof isas / sizeof *isas))

/* The best the processor has, at or below the cap (vs_lanes_use_isa). */
static int isa_cap = 0;

static int isa_available(int k)
{
#if LANES_X86
    if (strcmp(isas[k].name, "avx512") == 0)
        return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
               __builtin_cpu_supports("avx512dq");
    if (strcmp(isas[k].name, "avx2") == 0)
        return __builtin_cpu_supports("avx2");
#endif
    return strcmp(isas[k].name, "default") == 0;
}

static int isa_index(void)
{
    for (int k = isa_cap; k < N_ISAS; k++)
        if (isa_available(k))
            return k;
    return N_ISAS - 1;
}

int vs_lanes_use_isa(const char *name)
{
    for (int k = 0; k < N_ISAS; k++)
        if (strcmp(isas[k].name, name) == 0 && isa_available(k)) {
            isa_cap = k;
            return 1;
        }
    return 0;
}

int vs_lanes_rk4_step(vs_lanes *L, double t, double dt, double (*y)[VS_LANES],
                      const double (*k1)[VS_LANES], int *bad)
{
    return (L->width == 4 ? isas[L->isa].step4 : isas[L->isa].step8)(L, t, dt, y, k1, bad);
}

const char *vs_lanes_isa(void)
{
    return isas[isa_index()].name;
}
