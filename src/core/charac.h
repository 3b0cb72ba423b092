/* charac.h — the six-piece-wise continuous linear characteristic.
 *
 * Every spring, damper, bump stop, tyre stiffness and tyre damping of a vehicle
 * is one of these: a force as a function of a deflection (or deflection rate),
 * through the origin, given by six abscissas x1 < x2 < x3 < 0 < x4 < x5 < x6 and
 * six slopes c1..c6 (docs/theory/model.md, eqs. 2.1-2.6, with the thesis's
 * c3·x2 typo corrected to c3·x3). x1 and x6 only bound the prescribed range:
 * beyond x2 and x5 the end slopes c1 and c6 continue indefinitely.
 *
 * The forces at the four inner break points are precomputed so that the
 * simulation's inner loop evaluates a characteristic with at most three
 * comparisons and one multiply-add. */
#ifndef VS_CHARAC_H
#define VS_CHARAC_H

#include "error.h"

typedef struct vs_charac {
    double x[6];    /* abscissas x1..x6 (m, or m/s for dampers)          */
    double c[6];    /* slopes c1..c6 (N/m, or N·s/m)                      */
    double f2, f3;  /* F(x2), F(x3): compression break-point forces       */
    double f4, f5;  /* F(x4), F(x5): extension break-point forces         */
} vs_charac;

/* Validate and build. `what` names the component in messages ("damper of
 * axle 2"); x must satisfy x1<x2<x3<0<x4<x5<x6, every value finite. */
vs_status vs_charac_init(vs_charac *ch, const double x[6], const double c[6],
                         const char *what, vs_error *err);

/* A characteristic of constant slope k over [-span, span]. span > 0. */
vs_status vs_charac_linear(vs_charac *ch, double k, double span, vs_error *err);

/* The zero characteristic (an absent component): all slopes zero. */
void vs_charac_zero(vs_charac *ch);

/* True when every slope is zero. */
int vs_charac_is_zero(const vs_charac *ch);

/* True when the two have the same abscissas and slopes (compared with ==). */
int vs_charac_equal(const vs_charac *a, const vs_charac *b);

/* Multiply x[i] by fx[i] and c[i] by fc[i] (either array may be NULL for "all
 * ones"), then validate as vs_charac_init does: a scaling that puts the
 * abscissas out of order is an error, never a silent clamp. */
vs_status vs_charac_scale(vs_charac *out, const vs_charac *in, const double fx[6],
                          const double fc[6], const char *what, vs_error *err);

/* Force at deflection x (eqs. 2.1-2.6). */
static inline double vs_charac_eval(const vs_charac *ch, double x)
{
    if (x < 0.0) {
        if (x >= ch->x[2])
            return ch->c[2] * x;
        if (x >= ch->x[1])
            return ch->f3 + ch->c[1] * (x - ch->x[2]);
        return ch->f2 + ch->c[0] * (x - ch->x[1]);
    }
    if (x < ch->x[3])
        return ch->c[3] * x;
    if (x < ch->x[4])
        return ch->f4 + ch->c[4] * (x - ch->x[3]);
    return ch->f5 + ch->c[5] * (x - ch->x[4]);
}

/* The deflection x at which the characteristic gives force f: the nearest
 * solution to the origin on the side of f's sign (compression for f < 0).
 * Fails when no piece reaches f (e.g. zero slopes). */
vs_status vs_charac_inverse(const vs_charac *ch, double f, double *x, const char *what,
                            vs_error *err);

/* Local slope dF/dx at x (the right-hand derivative at a break point). */
double vs_charac_slope(const vs_charac *ch, double x);

#endif
