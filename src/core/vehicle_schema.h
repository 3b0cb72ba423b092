/* vehicle_schema.h — the one table of a vehicle's fields.
 *
 * Every field of a vehicle file is one row of vs_vehicle_fields: where it
 * lives in the struct, what kind of value it is, its unit, its legacy number
 * (thesis Table 4.1, docs/legacy-numbers.md), its default, the rule that
 * validates it and a one-line description. The parameter registry (paths and
 * legacy numbers, get/set), validation, equality, the Lua binding's reading
 * and writing of vehicle tables, vs.vehicle.fields and the docs' field check
 * all walk this table, so adding a field is one row (and a struct member).
 *
 * A row of scope AXLE is described once and applies to every axle: its path
 * is below "axleN." and its offset is within vs_axle. A row of scope POINT
 * applies to every measuring point ("points.NAME.x", offset within vs_point). */
#ifndef VS_VEHICLE_SCHEMA_H
#define VS_VEHICLE_SCHEMA_H

#include <stddef.h>

typedef enum vs_field_scope {
    VS_SCOPE_VEHICLE, /* in vs_vehicle: "name", "body.mass"          */
    VS_SCOPE_AXLE,    /* in vs_axle, for each axle: "spring.ratio"   */
    VS_SCOPE_POINT,   /* in vs_point, for each point: "x"            */
} vs_field_scope;

typedef enum vs_field_kind {
    VS_FIELD_REAL,  /* a double                                              */
    VS_FIELD_COUNT, /* an int >= 1                                           */
    VS_FIELD_SIX,   /* x[6] or c[6] of a characteristic: parameters PATH1..PATH6 */
    VS_FIELD_TEXT,  /* a char[VS_NAME_MAX] name (not a parameter)            */
} vs_field_kind;

typedef enum vs_field_rule {
    VS_RULE_NONE,         /* anything of its kind (x of a characteristic: checked with its c) */
    VS_RULE_FINITE,       /* a finite number                                   */
    VS_RULE_POSITIVE,     /* finite and > 0                                    */
    VS_RULE_ARM_LENGTH,   /* finite and != 0 (> 0 trailing, < 0 leading)       */
    VS_RULE_SPACING,      /* 0 on the front axle, finite and > 0 behind it     */
    VS_RULE_TYRE_INITIAL, /* finite, <= 0 and smaller in size than the radius  */
    VS_RULE_COUNT,        /* an integer >= 1                                   */
    VS_RULE_PASSIVE,      /* c of a characteristic: x ordered, every slope >= 0 */
    VS_RULE_POINT_X,      /* finite, within 1000 m of the front axle           */
    VS_RULE_POINT_H,      /* finite, within 1000 m of the ground               */
    VS_RULE_NAME,         /* text: a point name, non-empty and unique           */
} vs_field_rule;

typedef struct vs_field {
    const char *path;   /* below its scope: "body.cg.x", "damper.c", "x"           */
    vs_field_scope scope;
    vs_field_kind kind;
    size_t offset;      /* of the value in vs_vehicle, vs_axle or vs_point          */
    size_t charac;      /* VS_FIELD_SIX: offset of the vs_charac it belongs to      */
    int legacy;         /* VEHICLE: the number; AXLE: its place in the axle's block
                           (1 unsprung mass, 2 spacing, 3 spring x1, ...; entry i of
                           a SIX adds i-1); 0: no number                             */
    int required;       /* 1: a vehicle file must give it; 0: `deflt` applies        */
    double deflt;       /* the default (SIX: the zero characteristic, vs_charac_zero) */
    const char *deflt_text; /* TEXT: the default, NULL when required            */
    int first_axle;     /* AXLE: the first axle (1-based) that has it (spacing: 2)   */
    vs_field_rule rule;
    const char *unit;   /* SI unit, "" for counts and names                          */
    const char *description;
} vs_field;

extern const vs_field vs_vehicle_fields[];
extern const int vs_vehicle_n_fields;

struct vs_vehicle;

/* Where field f of axle `axle` or point `point` (0-based; the one that its
 * scope uses) lives in v: a double, an int, a double[6] or a char[]. */
void *vs_field_at(struct vs_vehicle *v, const vs_field *f, int axle, int point);

/* The legacy number of entry `entry` (0-based; 0 for scalars) of field f on
 * axle `axle` (0-based; ignored for VEHICLE rows), or 0 when it has none. */
int vs_field_legacy_number(const vs_field *f, int axle, int entry);

/* The component a field belongs to: the length of its path up to the last
 * '.' ("tyre.stiffness.x" -> 14 for "tyre.stiffness"), 0 for a top field. */
size_t vs_field_group_length(const vs_field *f);

#endif
