/* vehicle.c — validation of vehicle data, equality and the parameter
 * registry: paths and the thesis's legacy numbers 1-255 (see vehicle.h,
 * docs/legacy-numbers.md). All of it walks the field table of
 * vehicle_schema.c; nothing here lists fields. */
#include "vehicle.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vehicle_schema.h"

#define FIELDS vs_vehicle_fields
#define N_FIELDS vs_vehicle_n_fields

/* "body.mass", "axle2.damper.c3" (entry 2 of a SIX), "points.mp1.x" */
static void field_path(const vs_vehicle *v, const vs_field *f, int axle, int point, int entry,
                       char *buf, size_t size)
{
    char tail[16] = "";
    if (f->kind == VS_FIELD_SIX && entry >= 0)
        snprintf(tail, sizeof tail, "%d", entry + 1);
    if (f->scope == VS_SCOPE_VEHICLE)
        snprintf(buf, size, "%s%s", f->path, tail);
    else if (f->scope == VS_SCOPE_AXLE)
        snprintf(buf, size, "axle%d.%s%s", axle + 1, f->path, tail);
    else
        snprintf(buf, size, "points.%s.%s%s", v->point[point].name, f->path, tail);
}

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

/* A measuring point lies on the vehicle: within 1 km, so that its channels
 * (CG motion + lever x pitch) cannot overflow to inf. */
static vs_status check_on_vehicle(double value, const char *path, const char *from,
                                  vs_error *err)
{
    vs_status s = check_finite(value, path, err);
    if (s == VS_OK && fabs(value) > 1e3)
        return vs_error_set(err, VS_ERR_INPUT, "%s = %g: a measuring point lies within "
                            "1000 m of %s", path, value, from);
    return s;
}

/* Field f of axle `axle` / point `point` (its path in `path`) against its rule. */
static vs_status check_rule(vs_vehicle *v, const vs_field *f, int axle, int point, char *path,
                            vs_error *err)
{
    const void *at = vs_field_at(v, f, axle, point);
    double x = f->kind == VS_FIELD_REAL ? *(const double *)at : 0;
    switch (f->rule) {
    case VS_RULE_NONE:
        return VS_OK;
    case VS_RULE_FINITE:
        return check_finite(x, path, err);
    case VS_RULE_POSITIVE:
        return check_positive(x, path, err);
    case VS_RULE_ARM_LENGTH: {
        vs_status s = check_finite(x, path, err);
        if (s == VS_OK && x == 0)
            return vs_error_set(err, VS_ERR_INPUT,
                                "%s = 0: the equivalent arm needs a horizontal length "
                                "(> 0 trailing, < 0 leading)", path);
        return s;
    }
    case VS_RULE_SPACING:
        if (axle == 0 && x != 0)
            return vs_error_set(err, VS_ERR_INPUT,
                                "axle1.spacing = %g: the front axle has no spacing (spacing is the "
                                "distance from the previous axle)", x);
        return axle == 0 ? VS_OK : check_positive(x, path, err);
    case VS_RULE_TYRE_INITIAL: {
        vs_status s = check_finite(x, path, err);
        double radius = v->axle[axle].tyre.radius;
        if (s == VS_OK && x > 0)
            return vs_error_set(err, VS_ERR_INPUT,
                                "%s = %g: the static tyre deflection is a compression, <= 0",
                                path, x);
        if (s == VS_OK && -x >= radius)
            return vs_error_set(err, VS_ERR_INPUT, "%s = %g is not smaller than the radius %g",
                                path, x, radius);
        return s;
    }
    case VS_RULE_COUNT:
        if (*(const int *)at < 1)
            return vs_error_set(err, VS_ERR_INPUT, "%s = %d must be a positive integer", path,
                                *(const int *)at);
        return VS_OK;
    case VS_RULE_PASSIVE: {
        size_t group = vs_field_group_length(f); /* "axle2.damper" */
        path[strlen(path) - (strlen(f->path) - group)] = '\0';
        return check_charac((const vs_charac *)((const char *)at - f->offset + f->charac), path,
                            err);
    }
    case VS_RULE_POINT_X:
        return check_on_vehicle(x, path, "the front axle", err);
    case VS_RULE_POINT_H:
        return check_on_vehicle(x, path, "the ground", err);
    case VS_RULE_NAME: {
        const char *name = v->point[point].name;
        if (!name[0])
            return vs_error_set(err, VS_ERR_INPUT, "points[%d].name is empty", point + 1);
        for (int j = 0; j < point; j++)
            if (strcmp(name, v->point[j].name) == 0)
                return vs_error_set(err, VS_ERR_INPUT, "points[%d].name = \"%s\" is used twice",
                                    point + 1, name);
        return VS_OK;
    }
    }
    return VS_OK;
}

/* Field f against its rule; a refusal names the field (the error value's
 * `field` in Lua): the component for a characteristic, "axle2.damper". */
static vs_status check_field(vs_vehicle *v, const vs_field *f, int axle, int point,
                             vs_error *err)
{
    char path[96];
    field_path(v, f, axle, point, -1, path, sizeof path);
    vs_status s = check_rule(v, f, axle, point, path, err);
    if (s != VS_OK && err)
        vs_error_field(err, path);
    return s;
}

/* Every row of `scope` for one axle or point, in the table's order. */
static vs_status check_scope(vs_vehicle *v, vs_field_scope scope, int axle, int point,
                             vs_error *err)
{
    for (int i = 0; i < N_FIELDS; i++) {
        if (FIELDS[i].scope != scope)
            continue;
        vs_status s = check_field(v, &FIELDS[i], axle, point, err);
        if (s != VS_OK)
            return s;
    }
    return VS_OK;
}

vs_status vs_vehicle_validate(const vs_vehicle *v, vs_error *err)
{
    vs_vehicle *mv = (vs_vehicle *)v; /* the checks read through vs_field_at only */
    vs_status s = check_scope(mv, VS_SCOPE_VEHICLE, 0, 0, err);
    if (s != VS_OK)
        return s;
    if (v->n_axles < VS_MIN_AXLES || v->n_axles > VS_MAX_AXLES)
        return vs_error_set(err, VS_ERR_INPUT, "axles: %d axles, a vehicle has %d to %d",
                            v->n_axles, VS_MIN_AXLES, VS_MAX_AXLES);
    for (int i = 0; i < v->n_axles; i++)
        if ((s = check_scope(mv, VS_SCOPE_AXLE, i, 0, err)) != VS_OK)
            return s;
    if (v->n_points < 0 || v->n_points > VS_MAX_POINTS)
        return vs_error_set(err, VS_ERR_INPUT, "points: %d measuring points, at most %d",
                            v->n_points, VS_MAX_POINTS);
    for (int i = 0; i < v->n_points; i++)
        if ((s = check_scope(mv, VS_SCOPE_POINT, 0, i, err)) != VS_OK)
            return s;
    return VS_OK;
}

/* ---- equality ----------------------------------------------------------------- */

static int same_field(vs_vehicle *a, vs_vehicle *b, const vs_field *f, int axle, int point)
{
    const void *p = vs_field_at(a, f, axle, point), *q = vs_field_at(b, f, axle, point);
    switch (f->kind) {
    case VS_FIELD_REAL: return *(const double *)p == *(const double *)q;
    case VS_FIELD_COUNT: return *(const int *)p == *(const int *)q;
    case VS_FIELD_TEXT: return strcmp(p, q) == 0;
    case VS_FIELD_SIX:
        for (int k = 0; k < 6; k++)
            if (((const double *)p)[k] != ((const double *)q)[k])
                return 0;
        return 1;
    }
    return 0;
}

int vs_vehicle_equal(const vs_vehicle *a, const vs_vehicle *b)
{
    vs_vehicle *ma = (vs_vehicle *)a, *mb = (vs_vehicle *)b; /* read only */
    if (a->n_axles != b->n_axles || a->n_points != b->n_points)
        return 0;
    for (int i = 0; i < N_FIELDS; i++) {
        const vs_field *f = &FIELDS[i];
        int n = f->scope == VS_SCOPE_VEHICLE ? 1 : f->scope == VS_SCOPE_AXLE ? a->n_axles
                                                                            : a->n_points;
        for (int j = 0; j < n; j++)
            if (!same_field(ma, mb, f, j, j))
                return 0;
    }
    return 1;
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

static vs_param_kind param_kind(const vs_field *f)
{
    return f->kind == VS_FIELD_COUNT ? VS_PARAM_COUNT : VS_PARAM_REAL;
}

static int is_parameter(const vs_field *f)
{
    return f->kind != VS_FIELD_TEXT;
}

/* p.field is the row of vs_vehicle_fields; p.index the entry of a SIX or the point */
static void *param_at(vs_vehicle *v, const vs_param *p)
{
    const vs_field *f = &FIELDS[p->field];
    char *at = vs_field_at(v, f, p->axle, p->index);
    return f->kind == VS_FIELD_SIX ? at + sizeof(double) * (size_t)p->index : at;
}

static vs_status find_point(const vs_vehicle *v, const char *path, vs_param *p, int *found,
                            vs_error *err)
{
    const char *name = path + 7, *dot = strrchr(name, '.');
    *found = 0;
    if (!dot)
        return VS_OK;
    for (int i = 0; i < N_FIELDS; i++) {
        const vs_field *f = &FIELDS[i];
        if (f->scope != VS_SCOPE_POINT || !is_parameter(f) || strcmp(dot + 1, f->path) != 0)
            continue;
        *found = 1;
        size_t len = (size_t)(dot - name);
        for (int j = 0; j < v->n_points; j++)
            if (strlen(v->point[j].name) == len && strncmp(v->point[j].name, name, len) == 0) {
                *p = (vs_param){-1, i, j, param_kind(f)};
                return VS_OK;
            }
        return vs_error_set(err, VS_ERR_INPUT, "parameter '%s': the vehicle has no point '%.*s'",
                            path, (int)len, name);
    }
    return VS_OK;
}

/* "spring.c3" (a SIX and one digit 1-6) or "spring.ratio" below "axleN." */
static vs_status find_axle(const vs_vehicle *v, const char *path, int axle, const char *rest,
                           vs_param *p, int *found, vs_error *err)
{
    *found = 0;
    for (int i = 0; i < N_FIELDS; i++) {
        const vs_field *f = &FIELDS[i];
        size_t len = strlen(f->path);
        if (f->scope != VS_SCOPE_AXLE || !is_parameter(f) || strncmp(rest, f->path, len) != 0)
            continue;
        if (f->kind == VS_FIELD_SIX) {
            if (rest[len] >= '1' && rest[len] <= '6' && rest[len + 1] == '\0') {
                *found = 1;
                *p = (vs_param){axle - 1, i, rest[len] - '1', VS_PARAM_REAL};
                return VS_OK;
            }
            continue;
        }
        if (rest[len] != '\0')
            continue;
        *found = 1;
        if (axle < f->first_axle)
            return vs_error_set(err, VS_ERR_INPUT, "parameter '%s': the front axle has no %s",
                                path, f->path);
        *p = (vs_param){axle - 1, i, 0, param_kind(f)};
        return VS_OK;
    }
    (void)v;
    return VS_OK;
}

vs_status vs_vehicle_param_find(const vs_vehicle *v, const char *path, vs_param *p,
                                vs_error *err)
{
    for (int i = 0; i < N_FIELDS; i++)
        if (FIELDS[i].scope == VS_SCOPE_VEHICLE && is_parameter(&FIELDS[i]) &&
            strcmp(path, FIELDS[i].path) == 0) {
            *p = (vs_param){-1, i, 0, param_kind(&FIELDS[i])};
            return VS_OK;
        }
    int found = 0;
    vs_status s;
    if (strncmp(path, "points.", 7) == 0) {
        s = find_point(v, path, p, &found, err);
        if (found || s != VS_OK)
            return s;
    }
    int axle;
    int used = 0;
    if (sscanf(path, "axle%d.%n", &axle, &used) == 1 && used > 0) {
        if (axle < 1 || axle > v->n_axles)
            return vs_error_set(err, VS_ERR_INPUT, "parameter '%s': the vehicle has %d axles",
                                path, v->n_axles);
        s = find_axle(v, path, axle, path + used, p, &found, err);
        if (found || s != VS_OK)
            return s;
    }
    return vs_error_set(err, VS_ERR_INPUT,
                        "unknown vehicle parameter '%s' (examples: body.mass, body.cg.x, "
                        "axle2.damper.c3, axle1.spring.initial, axle1.tyre.stiffness.x4, "
                        "points.mp1.x)", path);
}

vs_status vs_vehicle_param_legacy(const vs_vehicle *v, int number, vs_param *p, vs_error *err)
{
    if (number < 1 || number > 255)
        return vs_error_set(err, VS_ERR_INPUT, "legacy parameter %d: numbers run from 1 to 255",
                            number);
    for (int i = 0; i < N_FIELDS; i++)
        if (FIELDS[i].scope == VS_SCOPE_VEHICLE && vs_field_legacy_number(&FIELDS[i], 0, 0) == number) {
            *p = (vs_param){-1, i, 0, param_kind(&FIELDS[i])};
            return VS_OK;
        }
    /* the axle whose block holds the number (docs/legacy-numbers.md) */
    int axle = number <= 66 ? 0 : 1 + (number - 67) / 63;
    if (axle >= v->n_axles)
        return vs_error_set(err, VS_ERR_INPUT,
                            "legacy parameter %d belongs to axle %d, but the vehicle has %d axles",
                            number, axle + 1, v->n_axles);
    for (int i = 0; i < N_FIELDS; i++) {
        const vs_field *f = &FIELDS[i];
        if (f->scope != VS_SCOPE_AXLE)
            continue;
        for (int k = 0; k < (f->kind == VS_FIELD_SIX ? 6 : 1); k++)
            if (vs_field_legacy_number(f, axle, k) == number) {
                *p = (vs_param){axle, i, k, param_kind(f)};
                return VS_OK;
            }
    }
    return vs_error_set(err, VS_ERR_INPUT, "legacy parameter %d: no field has it (a bug)", number);
}

int vs_vehicle_param_legacy_number(const vs_param *p)
{
    const vs_field *f = &FIELDS[p->field];
    return vs_field_legacy_number(f, p->axle, f->kind == VS_FIELD_SIX ? p->index : 0);
}

void vs_vehicle_param_path(const vs_vehicle *v, const vs_param *p, char *buf, size_t size)
{
    if (p->field < 0 || p->field >= N_FIELDS) {
        snprintf(buf, size, "(unknown parameter)");
        return;
    }
    field_path(v, &FIELDS[p->field], p->axle, p->index, p->index, buf, size);
}

double vs_vehicle_param_get(const vs_vehicle *v, const vs_param *p)
{
    const void *at = param_at((vs_vehicle *)v, p); /* read only */
    if (p->kind == VS_PARAM_COUNT)
        return *(const int *)at;
    return *(const double *)at;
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
        *(int *)param_at(&trial, p) = (int)value;
    } else {
        *(double *)param_at(&trial, p) = value;
    }
    const vs_field *f = &FIELDS[p->field];
    if (f->kind == VS_FIELD_SIX) { /* keep its break-point forces in step */
        vs_charac *ch = (vs_charac *)((char *)&trial.axle[p->axle] + f->charac);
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
