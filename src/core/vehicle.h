/* vehicle.h — the data of a pitch-plane vehicle: one body on 2-4 axles.
 *
 * A vs_vehicle is a plain struct without pointers, so copying it is an
 * assignment: worker threads each take their own copy, design variables are
 * applied to a copy, and nothing is shared. Every field is SI and named as in
 * docs/theory/model.md and the vehicle file of docs/vehicles.md. Parameters are also
 * reachable by path ("axle2.damper.c3") and by the thesis's legacy numbers
 * 1-255 (docs/legacy-numbers.md) through vs_vehicle_param_*. The fields
 * themselves — paths, units, legacy numbers, defaults, rules — are one table,
 * vs_vehicle_fields in vehicle_schema.h, which everything that lists them reads. */
#ifndef VS_VEHICLE_H
#define VS_VEHICLE_H

#include "charac.h"
#include "error.h"

#define VS_MAX_AXLES 4
#define VS_MIN_AXLES 2
#define VS_MAX_POINTS 16
#define VS_NAME_MAX 64
#define VS_MAX_DOF (2 + VS_MAX_AXLES)
#define VS_GRAVITY 9.81 /* m/s², as the thesis (docs/theory/model.md) */

/* A spring, damper or bump stop: characteristic, geometric ratio κ, count n
 * and (spring, bump stop) initial deflection δ (docs/theory/model.md 2.31-2.37). */
typedef struct vs_element {
    vs_charac ch;
    double ratio;   /* κ > 0                                             */
    int count;      /* n >= 1 (an absent part: zero characteristic)      */
    double initial; /* initial deflection (m); unused for dampers         */
} vs_element;

typedef struct vs_tyre {
    double radius;    /* rolling radius r (m) > 0                          */
    double initial;   /* initial (static) tyre deflection δ^t (m), <= 0     */
    int count;        /* tyres on the axle, n^w >= 1                        */
    vs_charac stiffness; /* force vs tyre deflection                        */
    vs_charac damping;   /* force vs tyre deflection rate                   */
} vs_tyre;

typedef struct vs_axle {
    double unsprung_mass; /* m_{i+1} (kg) > 0                               */
    double spacing;       /* a_{i-1}: distance from the previous axle (m); 0 for the front */
    double arm_d;         /* equivalent trailing arm: horizontal length d (m), > 0 trailing, < 0 leading */
    double arm_e;         /* and height e (m) of the pivot above the wheel centre */
    vs_element spring, damper, bumpstop;
    vs_tyre tyre;
} vs_axle;

typedef struct vs_point {
    char name[VS_NAME_MAX];
    double x; /* behind the front axle (m) */
    double h; /* above the ground (m)      */
} vs_point;

typedef struct vs_vehicle {
    char name[VS_NAME_MAX];
    double mass;          /* sprung mass m1 (kg)                       */
    double pitch_inertia; /* I about the CG (kg·m²)                    */
    double cg_x;          /* L: CG behind the front axle (m)           */
    double cg_h;          /* h: CG above the ground (m)                */
    int n_axles;
    vs_axle axle[VS_MAX_AXLES];
    int n_points;
    vs_point point[VS_MAX_POINTS];
} vs_vehicle;

/* Check the whole vehicle: masses, inertia and radii > 0, 2-4 axles, counts
 * positive, ratios > 0, spacings > 0 after the front axle, arms of non-zero
 * length, tyre initial deflection <= 0, point names unique. The message names
 * the field by its path ("axle2.tyre.radius = -0.6 must be > 0"). */
vs_status vs_vehicle_validate(const vs_vehicle *v, vs_error *err);

/* Field by field, every field of vs_vehicle_fields (not memcmp of the
 * struct: padding, unused axles and points may differ). Numbers compare
 * with ==, names as strings. */
int vs_vehicle_equal(const vs_vehicle *a, const vs_vehicle *b);

/* d_i^w: distance of wheel i (0-based) ahead of the CG (docs/theory/model.md 2.10-2.13). */
double vs_vehicle_wheel_ahead(const vs_vehicle *v, int i);

/* Total weight (N) of body and axles. */
double vs_vehicle_weight(const vs_vehicle *v);

/* ---- parameters by path and by legacy number ------------------------------- */

typedef enum vs_param_kind {
    VS_PARAM_REAL,
    VS_PARAM_COUNT, /* a positive integer */
} vs_param_kind;

typedef struct vs_param {
    int axle;    /* 0-based axle, or -1 for a body parameter */
    int field;   /* row of vs_vehicle_fields (vehicle_schema.h) */
    int index;   /* 0..5 for characteristic x/c entries; the point of a point field */
    vs_param_kind kind;
} vs_param;

/* Resolve a path such as "body.mass", "axle2.damper.c3", "axle1.arm.d",
 * "axle3.tyre.stiffness.x4" or "points.mp1.x" for vehicle v (an axle or point
 * it lacks is an error naming it). */
vs_status vs_vehicle_param_find(const vs_vehicle *v, const char *path, vs_param *p,
                                vs_error *err);

/* Resolve a legacy parameter number 1-255 (docs/legacy-numbers.md). */
vs_status vs_vehicle_param_legacy(const vs_vehicle *v, int number, vs_param *p,
                                  vs_error *err);

/* The path of a parameter, e.g. for messages and for writing vehicle files. */
void vs_vehicle_param_path(const vs_vehicle *v, const vs_param *p, char *buf, size_t size);

double vs_vehicle_param_get(const vs_vehicle *v, const vs_param *p);

/* Set and re-validate what the change touches (a characteristic stays ordered,
 * a mass positive...). On error v is unchanged. */
vs_status vs_vehicle_param_set(vs_vehicle *v, const vs_param *p, double value, vs_error *err);

/* Legacy number of a parameter, or 0 when it has none (e.g. spring initial). */
int vs_vehicle_param_legacy_number(const vs_param *p);

#endif
