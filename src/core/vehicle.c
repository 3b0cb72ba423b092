/* vehicle.c — validation of vehicle data and the parameter registry: paths
 * and the thesis's legacy numbers 1-255 (see vehicle.h, docs/legacy-numbers.md). */
#include "vehicle.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum field {
    F_MASS, F_INERTIA, F_CG_X, F_CG_H,
    F_UNSPRUNG, F_SPACING, F_ARM_D, F_ARM_E,
    F_SPRING_RATIO, F_SPRING_COUNT, F_SPRING_INITIAL, F_SPRING_X, F_SPRING_C,
    F_DAMPER_RATIO, F_DAMPER_COUNT, F_DAMPER_X, F_DAMPER_C,
    F_BUMP_RATIO, F_BUMP_COUNT, F_BUMP_INITIAL, F_BUMP_X, F_BUMP_C,
    F_TYRE_RADIUS, F_TYRE_INITIAL, F_TYRE_COUNT, F_TYRE_KX, F_TYRE_KC, F_TYRE_DX, F_TYRE_DC,
    F_POINT_X, F_POINT_H
};

/* ---- validation -------------------------------------------------------------- */

static vs_status check_positive(double value, const char *path, vs_error *err)
{
    if (!isfinite(value) || !(value > 0))
        return vs_error_set(err, VS_ERR_INPUT, "%s = %g must be a finite number > 0", path, value);
    return VS_OK;
}

static vs_status check_finite(double value, const char *path, vs_error *err)
{
    if (!isfinite(value))
        return vs_error_set(err, VS_ERR_INPUT, "%s = %g must be a finite number", path, value);
    return VS_OK;
}

/* Every component of the model is passive: its force opposes its deflection or
 * rate, so no slope may be negative. A negative damper or tyre-damping slope
 * feeds energy into the vehicle (a VDV of 60 instead of 12 with no warning),
 * a negative spring, bump-stop or tyre slope has no stable static state. */
static vs_status check_charac(const vs_charac *ch, const char *path, vs_error *err)
{
    vs_charac copy;
    vs_status s = vs_charac_init(&copy, ch->x, ch->c, path, err);
    if (s != VS_OK)
        return s;
    for (int i = 0; i < 6; i++)
        if (ch->c[i] < 0)
            return vs_error_set(err, VS_ERR_INPUT,
                                "%s.c%d = %g is negative: a suspension or tyre element is passive "
                                "(its slopes are >= 0); a negative slope %s", path, i + 1, ch->c[i],
                                strstr(path, "damp") ? "feeds energy into the vehicle"
                                                     : "has no stable static state");
    return VS_OK;
}

static vs_status check_element(const vs_element *e, const char *path, int has_initial,
                               vs_error *err)
{
    char buf[96];
    vs_status s;
    snprintf(buf, sizeof buf, "%s.ratio", path);
    if ((s = check_positive(e->ratio, buf, err)) != VS_OK)
        return s;
    if (e->count < 1)
        return vs_error_set(err, VS_ERR_INPUT, "%s.count = %d must be a positive integer", path,
                            e->count);
    if (has_initial) {
        snprintf(buf, sizeof buf, "%s.initial", path);
        if ((s = check_finite(e->initial, buf, err)) != VS_OK)
            return s;
    }
    return check_charac(&e->ch, path, err);
}

vs_status vs_vehicle_validate(const vs_vehicle *v, vs_error *err)
{
    vs_status s;
    if ((s = check_positive(v->mass, "body.mass", err)) != VS_OK ||
        (s = check_positive(v->pitch_inertia, "body.pitch_inertia", err)) != VS_OK ||
        (s = check_finite(v->cg_x, "body.cg.x", err)) != VS_OK ||
        (s = check_positive(v->cg_h, "body.cg.h", err)) != VS_OK)
        return s;
    if (v->n_axles < VS_MIN_AXLES || v->n_axles > VS_MAX_AXLES)
        return vs_error_set(err, VS_ERR_INPUT, "axles: %d axles, a vehicle has %d to %d",
                            v->n_axles, VS_MIN_AXLES, VS_MAX_AXLES);
    for (int i = 0; i < v->n_axles; i++) {
        const vs_axle *a = &v->axle[i];
        char p[64], buf[96];
        snprintf(p, sizeof p, "axle%d", i + 1);
        snprintf(buf, sizeof buf, "%s.unsprung_mass", p);
        if ((s = check_positive(a->unsprung_mass, buf, err)) != VS_OK)
            return s;
        if (i == 0 && a->spacing != 0)
            return vs_error_set(err, VS_ERR_INPUT,
                                "axle1.spacing = %g: the front axle has no spacing (spacing is the "
                                "distance from the previous axle)", a->spacing);
        if (i > 0) {
            snprintf(buf, sizeof buf, "%s.spacing", p);
            if ((s = check_positive(a->spacing, buf, err)) != VS_OK)
                return s;
        }
        snprintf(buf, sizeof buf, "%s.arm.d", p);
        if ((s = check_finite(a->arm_d, buf, err)) != VS_OK)
            return s;
        snprintf(buf, sizeof buf, "%s.arm.e", p);
        if ((s = check_finite(a->arm_e, buf, err)) != VS_OK)
            return s;
        if (a->arm_d == 0)
            return vs_error_set(err, VS_ERR_INPUT,
                                "%s.arm.d = 0: the equivalent arm needs a horizontal length "
                                "(> 0 trailing, < 0 leading)", p);
        snprintf(buf, sizeof buf, "%s.spring", p);
        if ((s = check_element(&a->spring, buf, 1, err)) != VS_OK)
            return s;
        snprintf(buf, sizeof buf, "%s.damper", p);
        if ((s = check_element(&a->damper, buf, 0, err)) != VS_OK)
            return s;
        snprintf(buf, sizeof buf, "%s.bumpstop", p);
        if ((s = check_element(&a->bumpstop, buf, 1, err)) != VS_OK)
            return s;
        const vs_tyre *t = &a->tyre;
        snprintf(buf, sizeof buf, "%s.tyre.radius", p);
        if ((s = check_positive(t->radius, buf, err)) != VS_OK)
            return s;
        snprintf(buf, sizeof buf, "%s.tyre.initial", p);
        if ((s = check_finite(t->initial, buf, err)) != VS_OK)
            return s;
        if (t->initial > 0)
            return vs_error_set(err, VS_ERR_INPUT,
                                "%s.tyre.initial = %g: the static tyre deflection is a "
                                "compression, <= 0", p, t->initial);
        if (-t->initial >= t->radius)
            return vs_error_set(err, VS_ERR_INPUT,
                                "%s.tyre.initial = %g is not smaller than the radius %g", p,
                                t->initial, t->radius);
        if (t->count < 1)
            return vs_error_set(err, VS_ERR_INPUT, "%s.tyre.count = %d must be a positive integer",
                                p, t->count);
        snprintf(buf, sizeof buf, "%s.tyre.stiffness", p);
        if ((s = check_charac(&t->stiffness, buf, err)) != VS_OK)
            return s;
        snprintf(buf, sizeof buf, "%s.tyre.damping", p);
        if ((s = check_charac(&t->damping, buf, err)) != VS_OK)
            return s;
        double pivot_height = v->cg_h - t->radius - t->initial - a->arm_e;
        (void)pivot_height; /* any pivot height is allowed; only the arm length matters */
    }
    if (v->n_points < 0 || v->n_points > VS_MAX_POINTS)
        return vs_error_set(err, VS_ERR_INPUT, "points: %d measuring points, at most %d",
                            v->n_points, VS_MAX_POINTS);
    for (int i = 0; i < v->n_points; i++) {
        const vs_point *pt = &v->point[i];
        char buf[96];
        if (!pt->name[0])
            return vs_error_set(err, VS_ERR_INPUT, "points[%d].name is empty", i + 1);
        for (int j = 0; j < i; j++)
            if (strcmp(pt->name, v->point[j].name) == 0)
                return vs_error_set(err, VS_ERR_INPUT, "points[%d].name = \"%s\" is used twice",
                                    i + 1, pt->name);
        /* a measuring point lies on the vehicle: within 1 km, so that its
         * channels (CG motion + lever x pitch) cannot overflow to inf */
        snprintf(buf, sizeof buf, "points.%s.x", pt->name);
        if ((s = check_finite(pt->x, buf, err)) != VS_OK)
            return s;
        if (fabs(pt->x) > 1e3)
            return vs_error_set(err, VS_ERR_INPUT, "%s = %g: a measuring point lies within "
                                "1000 m of the front axle", buf, pt->x);
        snprintf(buf, sizeof buf, "points.%s.h", pt->name);
        if ((s = check_finite(pt->h, buf, err)) != VS_OK)
            return s;
        if (fabs(pt->h) > 1e3)
            return vs_error_set(err, VS_ERR_INPUT, "%s = %g: a measuring point lies within "
                                "1000 m of the ground", buf, pt->h);
    }
    return VS_OK;
}

double vs_vehicle_wheel_ahead(const vs_vehicle *v, int i)
{
    double d = v->cg_x;
    for (int j = 1; j <= i; j++)
        d -= v->axle[j].spacing;
    return d;
}

double vs_vehicle_weight(const vs_vehicle *v)
{
    double m = v->mass;
    for (int i = 0; i < v->n_axles; i++)
        m += v->axle[i].unsprung_mass;
    return m * VS_GRAVITY;
}

/* ---- the parameter registry ------------------------------------------------- */

/* Where a field lives: a double, an int count, or a characteristic entry. */
static double *param_real(vs_vehicle *v, const vs_param *p)
{
    vs_axle *a = p->axle >= 0 ? &v->axle[p->axle] : NULL;
    switch ((enum field)p->field) {
    case F_MASS: return &v->mass;
    case F_INERTIA: return &v->pitch_inertia;
    case F_CG_X: return &v->cg_x;
    case F_CG_H: return &v->cg_h;
    case F_UNSPRUNG: return &a->unsprung_mass;
    case F_SPACING: return &a->spacing;
    case F_ARM_D: return &a->arm_d;
    case F_ARM_E: return &a->arm_e;
    case F_SPRING_RATIO: return &a->spring.ratio;
    case F_SPRING_INITIAL: return &a->spring.initial;
    case F_SPRING_X: return &a->spring.ch.x[p->index];
    case F_SPRING_C: return &a->spring.ch.c[p->index];
    case F_DAMPER_RATIO: return &a->damper.ratio;
    case F_DAMPER_X: return &a->damper.ch.x[p->index];
    case F_DAMPER_C: return &a->damper.ch.c[p->index];
    case F_BUMP_RATIO: return &a->bumpstop.ratio;
    case F_BUMP_INITIAL: return &a->bumpstop.initial;
    case F_BUMP_X: return &a->bumpstop.ch.x[p->index];
    case F_BUMP_C: return &a->bumpstop.ch.c[p->index];
    case F_TYRE_RADIUS: return &a->tyre.radius;
    case F_TYRE_INITIAL: return &a->tyre.initial;
    case F_TYRE_KX: return &a->tyre.stiffness.x[p->index];
    case F_TYRE_KC: return &a->tyre.stiffness.c[p->index];
    case F_TYRE_DX: return &a->tyre.damping.x[p->index];
    case F_TYRE_DC: return &a->tyre.damping.c[p->index];
    case F_POINT_X: return &v->point[p->index].x;
    case F_POINT_H: return &v->point[p->index].h;
    default: return NULL;
    }
}

static int *param_count(vs_vehicle *v, const vs_param *p)
{
    vs_axle *a = &v->axle[p->axle];
    switch ((enum field)p->field) {
    case F_SPRING_COUNT: return &a->spring.count;
    case F_DAMPER_COUNT: return &a->damper.count;
    case F_BUMP_COUNT: return &a->bumpstop.count;
    case F_TYRE_COUNT: return &a->tyre.count;
    default: return NULL;
    }
}

static vs_charac *param_charac(vs_vehicle *v, const vs_param *p)
{
    if (p->axle < 0)
        return NULL;
    vs_axle *a = &v->axle[p->axle];
    switch ((enum field)p->field) {
    case F_SPRING_X: case F_SPRING_C: return &a->spring.ch;
    case F_DAMPER_X: case F_DAMPER_C: return &a->damper.ch;
    case F_BUMP_X: case F_BUMP_C: return &a->bumpstop.ch;
    case F_TYRE_KX: case F_TYRE_KC: return &a->tyre.stiffness;
    case F_TYRE_DX: case F_TYRE_DC: return &a->tyre.damping;
    default: return NULL;
    }
}

/* Names of the fields below "axleN." (the order of the path grammar). */
static const struct {
    const char *name;
    int field;
    vs_param_kind kind;
} axle_fields[] = {
    {"unsprung_mass", F_UNSPRUNG, VS_PARAM_REAL},   {"spacing", F_SPACING, VS_PARAM_REAL},
    {"arm.d", F_ARM_D, VS_PARAM_REAL},              {"arm.e", F_ARM_E, VS_PARAM_REAL},
    {"spring.ratio", F_SPRING_RATIO, VS_PARAM_REAL}, {"spring.count", F_SPRING_COUNT, VS_PARAM_COUNT},
    {"spring.initial", F_SPRING_INITIAL, VS_PARAM_REAL}, {"spring.x", F_SPRING_X, VS_PARAM_REAL},
    {"spring.c", F_SPRING_C, VS_PARAM_REAL},        {"damper.ratio", F_DAMPER_RATIO, VS_PARAM_REAL},
    {"damper.count", F_DAMPER_COUNT, VS_PARAM_COUNT}, {"damper.x", F_DAMPER_X, VS_PARAM_REAL},
    {"damper.c", F_DAMPER_C, VS_PARAM_REAL},        {"bumpstop.ratio", F_BUMP_RATIO, VS_PARAM_REAL},
    {"bumpstop.count", F_BUMP_COUNT, VS_PARAM_COUNT}, {"bumpstop.initial", F_BUMP_INITIAL, VS_PARAM_REAL},
    {"bumpstop.x", F_BUMP_X, VS_PARAM_REAL},        {"bumpstop.c", F_BUMP_C, VS_PARAM_REAL},
    {"tyre.radius", F_TYRE_RADIUS, VS_PARAM_REAL},  {"tyre.initial", F_TYRE_INITIAL, VS_PARAM_REAL},
    {"tyre.count", F_TYRE_COUNT, VS_PARAM_COUNT},   {"tyre.stiffness.x", F_TYRE_KX, VS_PARAM_REAL},
    {"tyre.stiffness.c", F_TYRE_KC, VS_PARAM_REAL}, {"tyre.damping.x", F_TYRE_DX, VS_PARAM_REAL},
    {"tyre.damping.c", F_TYRE_DC, VS_PARAM_REAL},
};
#define N_AXLE_FIELDS (sizeof axle_fields / sizeof *axle_fields)

static int is_charac_field(int f)
{
    return f == F_SPRING_X || f == F_SPRING_C || f == F_DAMPER_X || f == F_DAMPER_C ||
           f == F_BUMP_X || f == F_BUMP_C || f == F_TYRE_KX || f == F_TYRE_KC ||
           f == F_TYRE_DX || f == F_TYRE_DC;
}

vs_status vs_vehicle_param_find(const vs_vehicle *v, const char *path, vs_param *p,
                                vs_error *err)
{
    static const struct { const char *name; int field; } body[] = {
        {"body.mass", F_MASS}, {"body.pitch_inertia", F_INERTIA},
        {"body.cg.x", F_CG_X}, {"body.cg.h", F_CG_H}};
    for (size_t i = 0; i < sizeof body / sizeof *body; i++)
        if (strcmp(path, body[i].name) == 0) {
            *p = (vs_param){-1, body[i].field, 0, VS_PARAM_REAL};
            return VS_OK;
        }
    if (strncmp(path, "points.", 7) == 0) {
        const char *name = path + 7, *dot = strrchr(name, '.');
        if (dot && (strcmp(dot, ".x") == 0 || strcmp(dot, ".h") == 0)) {
            size_t len = (size_t)(dot - name);
            for (int i = 0; i < v->n_points; i++)
                if (strlen(v->point[i].name) == len && strncmp(v->point[i].name, name, len) == 0) {
                    *p = (vs_param){-1, dot[1] == 'x' ? F_POINT_X : F_POINT_H, i, VS_PARAM_REAL};
                    return VS_OK;
                }
            return vs_error_set(err, VS_ERR_INPUT, "parameter '%s': the vehicle has no point '%.*s'",
                                path, (int)len, name);
        }
    }
    int axle;
    int used = 0;
    if (sscanf(path, "axle%d.%n", &axle, &used) == 1 && used > 0) {
        if (axle < 1 || axle > v->n_axles)
            return vs_error_set(err, VS_ERR_INPUT, "parameter '%s': the vehicle has %d axles",
                                path, v->n_axles);
        const char *rest = path + used;
        for (size_t i = 0; i < N_AXLE_FIELDS; i++) {
            size_t len = strlen(axle_fields[i].name);
            if (strncmp(rest, axle_fields[i].name, len) != 0)
                continue;
            int f = axle_fields[i].field;
            if (is_charac_field(f)) {
                /* "spring.c3": one digit 1-6 follows */
                if (rest[len] >= '1' && rest[len] <= '6' && rest[len + 1] == '\0') {
                    *p = (vs_param){axle - 1, f, rest[len] - '1', VS_PARAM_REAL};
                    return VS_OK;
                }
                continue;
            }
            if (rest[len] == '\0') {
                if (f == F_SPACING && axle == 1)
                    return vs_error_set(err, VS_ERR_INPUT,
                                        "parameter '%s': the front axle has no spacing", path);
                *p = (vs_param){axle - 1, f, 0, axle_fields[i].kind};
                return VS_OK;
            }
        }
    }
    return vs_error_set(err, VS_ERR_INPUT,
                        "unknown vehicle parameter '%s' (examples: body.mass, body.cg.x, "
                        "axle2.damper.c3, axle1.spring.initial, axle1.tyre.stiffness.x4, "
                        "points.mp1.x)", path);
}

/* The 61 per-axle legacy entries from "spring x1" on, in Table 4.1's order. */
static void legacy_sequence(int k, int *field, int *index)
{
    static const int blocks[] = {F_SPRING_X, F_SPRING_C, F_DAMPER_X, F_DAMPER_C};
    if (k < 24) {
        *field = blocks[k / 6];
        *index = k % 6;
    } else if (k == 24) {
        *field = F_BUMP_INITIAL;
        *index = 0;
    } else {
        static const int rest[] = {F_BUMP_X, F_BUMP_C, F_TYRE_KX, F_TYRE_KC, F_TYRE_DX, F_TYRE_DC};
        *field = rest[(k - 25) / 6];
        *index = (k - 25) % 6;
    }
}

vs_status vs_vehicle_param_legacy(const vs_vehicle *v, int number, vs_param *p, vs_error *err)
{
    if (number < 1 || number > 255)
        return vs_error_set(err, VS_ERR_INPUT, "legacy parameter %d: numbers run from 1 to 255",
                            number);
    if (number <= 4) {
        static const int body[] = {F_MASS, F_INERTIA, F_CG_X, F_CG_H};
        *p = (vs_param){-1, body[number - 1], 0, VS_PARAM_REAL};
        return VS_OK;
    }
    int axle, k; /* k: offset from the axle's first number */
    if (number <= 66) {
        axle = 0;
        k = number - 5;
    } else {
        axle = 1 + (number - 67) / 63;
        k = (number - 67) % 63;
    }
    if (axle >= v->n_axles)
        return vs_error_set(err, VS_ERR_INPUT,
                            "legacy parameter %d belongs to axle %d, but the vehicle has %d axles",
                            number, axle + 1, v->n_axles);
    int field, index = 0;
    if (k == 0) {
        field = F_UNSPRUNG;
    } else if (axle > 0 && k == 1) {
        field = F_SPACING;
    } else {
        legacy_sequence(k - (axle > 0 ? 2 : 1), &field, &index);
    }
    *p = (vs_param){axle, field, index, VS_PARAM_REAL};
    return VS_OK;
}

int vs_vehicle_param_legacy_number(const vs_param *p)
{
    if (p->axle < 0) {
        switch (p->field) {
        case F_MASS: return 1;
        case F_INERTIA: return 2;
        case F_CG_X: return 3;
        case F_CG_H: return 4;
        default: return 0;
        }
    }
    int first = p->axle == 0 ? 5 : 67 + 63 * (p->axle - 1);
    int seq = first + (p->axle == 0 ? 1 : 2);
    if (p->field == F_UNSPRUNG) return first;
    if (p->field == F_SPACING) return p->axle > 0 ? first + 1 : 0;
    for (int k = 0; k < 61; k++) {
        int f, i;
        legacy_sequence(k, &f, &i);
        if (f == p->field && i == p->index)
            return seq + k;
    }
    return 0;
}

void vs_vehicle_param_path(const vs_vehicle *v, const vs_param *p, char *buf, size_t size)
{
    switch (p->field) {
    case F_MASS: snprintf(buf, size, "body.mass"); return;
    case F_INERTIA: snprintf(buf, size, "body.pitch_inertia"); return;
    case F_CG_X: snprintf(buf, size, "body.cg.x"); return;
    case F_CG_H: snprintf(buf, size, "body.cg.h"); return;
    case F_POINT_X: case F_POINT_H:
        snprintf(buf, size, "points.%s.%c", v->point[p->index].name,
                 p->field == F_POINT_X ? 'x' : 'h');
        return;
    }
    for (size_t i = 0; i < N_AXLE_FIELDS; i++)
        if (axle_fields[i].field == p->field) {
            if (is_charac_field(p->field))
                snprintf(buf, size, "axle%d.%s%d", p->axle + 1, axle_fields[i].name, p->index + 1);
            else
                snprintf(buf, size, "axle%d.%s", p->axle + 1, axle_fields[i].name);
            return;
        }
    snprintf(buf, size, "(unknown parameter)");
}

double vs_vehicle_param_get(const vs_vehicle *v, const vs_param *p)
{
    vs_vehicle *mv = (vs_vehicle *)v; /* the accessors return pointers; nothing is written */
    if (p->kind == VS_PARAM_COUNT)
        return *param_count(mv, p);
    return *param_real(mv, p);
}

vs_status vs_vehicle_param_set(vs_vehicle *v, const vs_param *p, double value, vs_error *err)
{
    char path[96];
    vs_vehicle_param_path(v, p, path, sizeof path);
    if (!isfinite(value))
        return vs_error_set(err, VS_ERR_INPUT, "%s = %g must be a finite number", path, value);
    vs_vehicle trial = *v;
    if (p->kind == VS_PARAM_COUNT) {
        if (value != floor(value) || value < 1 || value > 1e6)
            return vs_error_set(err, VS_ERR_INPUT, "%s = %g must be a positive integer", path, value);
        *param_count(&trial, p) = (int)value;
    } else {
        *param_real(&trial, p) = value;
    }
    vs_charac *ch = param_charac(&trial, p);
    if (ch) {
        vs_status s = vs_charac_init(ch, ch->x, ch->c, path, err);
        if (s != VS_OK)
            return s;
    }
    vs_status s = vs_vehicle_validate(&trial, err);
    if (s != VS_OK)
        return s;
    *v = trial;
    return VS_OK;
}
