/* vehicle_schema.c — the table of a vehicle's fields (see vehicle_schema.h).
 *
 * The rows are in the order of the vehicle file (which is also the order in
 * which vs_vehicle_validate checks them and v:parameters() lists them). The
 * legacy places of the axle rows follow thesis Table 4.1 as
 * docs/legacy-numbers.md tells it: an axle's block is unsprung mass,
 * spacing, then spring x1..x6, spring c1..c6, damper x, damper c, bump-stop
 * initial deflection, bump-stop x, c, tyre-stiffness x, c, tyre-damping x, c. */
#include "vehicle_schema.h"

#include <string.h>

#include "vehicle.h"

#define VEHICLE(path, member, legacy, rule, unit, description)                                 \
    {path, VS_SCOPE_VEHICLE, VS_FIELD_REAL, offsetof(vs_vehicle, member), 0, legacy, 1, 0,     \
     NULL, 1, rule, unit, description}
/* a scalar of every axle; required, or optional with a default */
#define AXLE(path, kind, member, legacy, required, deflt, rule, unit, description)             \
    {path, VS_SCOPE_AXLE, kind, offsetof(vs_axle, member), 0, legacy, required, deflt, NULL,   \
     1, rule, unit, description}
/* x or c of a characteristic of every axle (an optional one is the zero characteristic) */
#define SIX(path, ch, xc, legacy, required, rule, unit, description)                           \
    {path, VS_SCOPE_AXLE, VS_FIELD_SIX, offsetof(vs_axle, ch.xc), offsetof(vs_axle, ch),       \
     legacy, required, 0, NULL, 1, rule, unit, description}
#define POINT(path, kind, member, rule, unit, description)                                     \
    {path, VS_SCOPE_POINT, kind, offsetof(vs_point, member), 0, 0, 1, 0, NULL, 1, rule, unit,  \
     description}

#define R VS_FIELD_REAL
#define N VS_FIELD_COUNT

const vs_field vs_vehicle_fields[] = {
    {"name", VS_SCOPE_VEHICLE, VS_FIELD_TEXT, offsetof(vs_vehicle, name), 0, 0, 0, 0, "unnamed", 1,
     VS_RULE_NONE, "", "shown in reports and plots; picks the outline vehicles/NAME.geo.lua"},
    VEHICLE("body.mass", mass, 1, VS_RULE_POSITIVE, "kg", "sprung mass m1"),
    VEHICLE("body.pitch_inertia", pitch_inertia, 2, VS_RULE_POSITIVE, "kg·m²", "pitch moment of inertia about the CG"),
    VEHICLE("body.cg.x", cg_x, 3, VS_RULE_FINITE, "m", "CG distance behind the front axle, L"),
    VEHICLE("body.cg.h", cg_h, 4, VS_RULE_POSITIVE, "m", "CG height above the ground, h"),

    AXLE("unsprung_mass", R, unsprung_mass, 1, 1, 0, VS_RULE_POSITIVE, "kg", "axle mass m_{i+1}"),
    {"spacing", VS_SCOPE_AXLE, R, offsetof(vs_axle, spacing), 0, 2, 1, 0, NULL, 2, VS_RULE_SPACING,
     "m", "distance from the previous axle (every axle but the front one)"},
    AXLE("arm.d", R, arm_d, 0, 1, 0, VS_RULE_ARM_LENGTH, "m", "equivalent arm: horizontal length, > 0 trailing (pivot ahead of the wheel), < 0 leading"),
    AXLE("arm.e", R, arm_e, 0, 1, 0, VS_RULE_FINITE, "m", "equivalent arm: pivot height above the wheel centre"),

    AXLE("spring.ratio", R, spring.ratio, 0, 0, 1, VS_RULE_POSITIVE, "", "spring geometric ratio κ"),
    AXLE("spring.count", N, spring.count, 0, 0, 1, VS_RULE_COUNT, "", "springs on the axle"),
    AXLE("spring.initial", R, spring.initial, 0, 0, 0, VS_RULE_FINITE, "m", "spring deflection in the prescribed position"),
    SIX("spring.x", spring.ch, x, 3, 1, VS_RULE_NONE, "m", "spring characteristic: abscissas x1..x6"),
    SIX("spring.c", spring.ch, c, 9, 1, VS_RULE_PASSIVE, "N/m", "spring characteristic: slopes c1..c6"),

    AXLE("damper.ratio", R, damper.ratio, 0, 0, 1, VS_RULE_POSITIVE, "", "damper geometric ratio κ"),
    AXLE("damper.count", N, damper.count, 0, 0, 1, VS_RULE_COUNT, "", "dampers on the axle"),
    SIX("damper.x", damper.ch, x, 15, 0, VS_RULE_NONE, "m/s", "damper characteristic: abscissas x1..x6"),
    SIX("damper.c", damper.ch, c, 21, 0, VS_RULE_PASSIVE, "N·s/m", "damper characteristic: slopes c1..c6"),

    AXLE("bumpstop.ratio", R, bumpstop.ratio, 0, 0, 1, VS_RULE_POSITIVE, "", "bump-stop geometric ratio κ"),
    AXLE("bumpstop.count", N, bumpstop.count, 0, 0, 1, VS_RULE_COUNT, "", "bump stops on the axle"),
    AXLE("bumpstop.initial", R, bumpstop.initial, 27, 0, 0, VS_RULE_FINITE, "m", "bump-stop deflection in the prescribed position (a clearance > 0)"),
    SIX("bumpstop.x", bumpstop.ch, x, 28, 0, VS_RULE_NONE, "m", "bump-stop characteristic: abscissas x1..x6"),
    SIX("bumpstop.c", bumpstop.ch, c, 34, 0, VS_RULE_PASSIVE, "N/m", "bump-stop characteristic: slopes c1..c6"),

    AXLE("tyre.radius", R, tyre.radius, 0, 1, 0, VS_RULE_POSITIVE, "m", "unloaded tyre radius r"),
    AXLE("tyre.initial", R, tyre.initial, 0, 1, 0, VS_RULE_TYRE_INITIAL, "m", "static tyre deflection (<= 0), the equilibrium's starting guess"),
    AXLE("tyre.count", N, tyre.count, 0, 0, 1, VS_RULE_COUNT, "", "tyres on the axle"),
    SIX("tyre.stiffness.x", tyre.stiffness, x, 40, 1, VS_RULE_NONE, "m", "tyre stiffness per tyre: abscissas x1..x6"),
    SIX("tyre.stiffness.c", tyre.stiffness, c, 46, 1, VS_RULE_PASSIVE, "N/m", "tyre stiffness per tyre: slopes c1..c6"),
    SIX("tyre.damping.x", tyre.damping, x, 52, 0, VS_RULE_NONE, "m/s", "tyre damping per tyre: abscissas x1..x6"),
    SIX("tyre.damping.c", tyre.damping, c, 58, 0, VS_RULE_PASSIVE, "N·s/m", "tyre damping per tyre: slopes c1..c6"),

    POINT("name", VS_FIELD_TEXT, name, VS_RULE_NAME, "", "measuring-point name, a word: channels NAME.z, NAME.vz, NAME.az"),
    POINT("x", R, x, VS_RULE_POINT_X, "m", "measuring point behind the front axle"),
    POINT("h", R, h, VS_RULE_POINT_H, "m", "measuring point above the ground"),
};
const int vs_vehicle_n_fields = (int)(sizeof vs_vehicle_fields / sizeof *vs_vehicle_fields);

void *vs_field_at(struct vs_vehicle *v, const vs_field *f, int axle, int point)
{
    char *base = f->scope == VS_SCOPE_VEHICLE ? (char *)v
                 : f->scope == VS_SCOPE_AXLE  ? (char *)&v->axle[axle]
                                              : (char *)&v->point[point];
    return base + f->offset;
}

/* Table 4.1: axle 1 takes 5-66 (it has no spacing), axle k > 1 takes the 63
 * numbers from 67 + 63 (k - 2). */
#define LEGACY_AXLE1_FIRST 5
#define LEGACY_AXLE2_FIRST 67
#define LEGACY_AXLE_BLOCK 63

int vs_field_legacy_number(const vs_field *f, int axle, int entry)
{
    if (f->legacy == 0 || f->scope == VS_SCOPE_POINT)
        return 0;
    if (f->scope == VS_SCOPE_VEHICLE)
        return f->legacy;
    int place = f->legacy + entry; /* 1-based place in the axle's block */
    if (axle == 0) {
        if (place == 2)
            return 0; /* the front axle has no spacing, and no number for it */
        return LEGACY_AXLE1_FIRST + place - (place == 1 ? 1 : 2);
    }
    return LEGACY_AXLE2_FIRST + LEGACY_AXLE_BLOCK * (axle - 1) + place - 1;
}

size_t vs_field_group_length(const vs_field *f)
{
    const char *dot = strrchr(f->path, '.');
    return dot ? (size_t)(dot - f->path) : 0;
}
