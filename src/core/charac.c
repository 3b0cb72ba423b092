/* charac.c — validation, construction and scaling of characteristics
 * (see charac.h; docs/theory/model.md eqs. 2.1-2.6). */
#include "charac.h"

#include <math.h>
#include <stdio.h>

static void charac_precompute(vs_charac *ch)
{
    ch->f3 = ch->c[2] * ch->x[2];
    ch->f2 = ch->f3 + ch->c[1] * (ch->x[1] - ch->x[2]);
    ch->f4 = ch->c[3] * ch->x[3];
    ch->f5 = ch->f4 + ch->c[4] * (ch->x[4] - ch->x[3]);
}

static void format_six(char *buf, size_t size, const double v[6])
{
    snprintf(buf, size, "{%g, %g, %g, %g, %g, %g}", v[0], v[1], v[2], v[3], v[4], v[5]);
}

vs_status vs_charac_init(vs_charac *ch, const double x[6], const double c[6],
                         const char *what, vs_error *err)
{
    char shown[160];
    if (!what)
        what = "characteristic";
    for (int i = 0; i < 6; i++) {
        if (!isfinite(x[i]))
            return vs_error_set(err, VS_ERR_INPUT, "%s: x%d = %g is not a finite number",
                                what, i + 1, x[i]);
        if (!isfinite(c[i]))
            return vs_error_set(err, VS_ERR_INPUT, "%s: c%d = %g is not a finite number",
                                what, i + 1, c[i]);
    }
    format_six(shown, sizeof shown, x);
    for (int i = 0; i < 5; i++)
        if (!(x[i] < x[i + 1]))
            return vs_error_set(err, VS_ERR_INPUT,
                                "%s: abscissas out of order, x%d = %g >= x%d = %g "
                                "(need x1<x2<x3<0<x4<x5<x6), x = %s",
                                what, i + 1, x[i], i + 2, x[i + 1], shown);
    if (!(x[2] < 0.0))
        return vs_error_set(err, VS_ERR_INPUT, "%s: x3 = %g must be < 0, x = %s", what,
                            x[2], shown);
    if (!(x[3] > 0.0))
        return vs_error_set(err, VS_ERR_INPUT, "%s: x4 = %g must be > 0, x = %s", what,
                            x[3], shown);
    for (int i = 0; i < 6; i++) {
        ch->x[i] = x[i];
        ch->c[i] = c[i];
    }
    charac_precompute(ch);
    return VS_OK;
}

vs_status vs_charac_linear(vs_charac *ch, double k, double span, vs_error *err)
{
    if (!isfinite(k))
        return vs_error_set(err, VS_ERR_INPUT, "linear characteristic: k = %g is not finite", k);
    if (!(span > 0.0) || !isfinite(span))
        return vs_error_set(err, VS_ERR_INPUT,
                            "linear characteristic: span = %g must be a finite number > 0", span);
    const double x[6] = {-span, -2.0 * span / 3.0, -span / 3.0,
                         span / 3.0, 2.0 * span / 3.0, span};
    const double c[6] = {k, k, k, k, k, k};
    return vs_charac_init(ch, x, c, "linear characteristic", err);
}

void vs_charac_zero(vs_charac *ch)
{
    static const double x[6] = {-3, -2, -1, 1, 2, 3};
    for (int i = 0; i < 6; i++) {
        ch->x[i] = x[i];
        ch->c[i] = 0.0;
    }
    charac_precompute(ch);
}

int vs_charac_is_zero(const vs_charac *ch)
{
    for (int i = 0; i < 6; i++)
        if (ch->c[i] != 0.0)
            return 0;
    return 1;
}

int vs_charac_equal(const vs_charac *a, const vs_charac *b)
{
    for (int i = 0; i < 6; i++)
        if (a->x[i] != b->x[i] || a->c[i] != b->c[i])
            return 0;
    return 1;
}

vs_status vs_charac_scale(vs_charac *out, const vs_charac *in, const double fx[6],
                          const double fc[6], const char *what, vs_error *err)
{
    double x[6], c[6];
    for (int i = 0; i < 6; i++) {
        x[i] = in->x[i] * (fx ? fx[i] : 1.0);
        c[i] = in->c[i] * (fc ? fc[i] : 1.0);
    }
    return vs_charac_init(out, x, c, what, err);
}

double vs_charac_slope(const vs_charac *ch, double x)
{
    if (x < 0.0) {
        if (x >= ch->x[2])
            return ch->c[2];
        return x >= ch->x[1] ? ch->c[1] : ch->c[0];
    }
    if (x < ch->x[3])
        return ch->c[3];
    return x < ch->x[4] ? ch->c[4] : ch->c[5];
}

vs_status vs_charac_inverse(const vs_charac *ch, double f, double *x, const char *what,
                            vs_error *err)
{
    if (f == 0.0) {
        *x = 0.0;
        return VS_OK;
    }
    /* walk the pieces outwards from the origin: (start, start force, slope, end) */
    const double neg[3][4] = {{0.0, 0.0, ch->c[2], ch->x[2]},
                              {ch->x[2], ch->f3, ch->c[1], ch->x[1]},
                              {ch->x[1], ch->f2, ch->c[0], -INFINITY}};
    const double pos[3][4] = {{0.0, 0.0, ch->c[3], ch->x[3]},
                              {ch->x[3], ch->f4, ch->c[4], ch->x[4]},
                              {ch->x[4], ch->f5, ch->c[5], INFINITY}};
    const double (*pieces)[4] = f < 0 ? neg : pos;
    for (int k = 0; k < 3; k++) {
        double x0 = pieces[k][0], f0 = pieces[k][1], c = pieces[k][2], x1 = pieces[k][3];
        if (c == 0.0)
            continue;
        double xs = x0 + (f - f0) / c;
        if ((f < 0 && xs <= x0 && xs >= x1) || (f > 0 && xs >= x0 && xs <= x1)) {
            *x = xs;
            return VS_OK;
        }
    }
    return vs_error_set(err, VS_ERR_INPUT, "%s: no deflection gives a force of %g N",
                        what ? what : "characteristic", f);
}
