/* test_schema.c — the one field table (vehicle_schema.h) against facts written
 * out here independently: struct members reached by path, Table 4.1's numbers
 * (thesis examples and the block layout), what equality sees, and the rules. */
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "vehicle.h"
#include "vehicle_schema.h"
#include "vehicles.h"

static vs_vehicle four_axles(void)
{
    vs_vehicle v = test_vehicle(4, 3e5, 2e4, 1e6, 0.5, 0.1);
    v.n_points = 2;
    strcpy(v.point[0].name, "mp1");
    v.point[0].x = 0.5;
    v.point[0].h = 2.0;
    strcpy(v.point[1].name, "mp2");
    v.point[1].x = 3.0;
    v.point[1].h = 2.1;
    return v;
}

static double get(const vs_vehicle *v, const char *path)
{
    vs_param p;
    vs_error e;
    if (vs_vehicle_param_find(v, path, &p, &e) != VS_OK) {
        fprintf(stderr, "find %s: %s\n", path, e.message);
        return -12345;
    }
    return vs_vehicle_param_get(v, &p);
}

/* A path names the struct member a reader of vehicle.h expects. */
static void test_paths_reach_members(void)
{
    vs_vehicle v = four_axles();
    v.axle[1].damper.ch.c[2] = 777;
    v.axle[3].tyre.damping.x[5] = 9.5;
    v.axle[2].bumpstop.initial = 0.031;
    v.axle[0].spring.count = 3;
    const struct { const char *path; double want; } rows[] = {
        {"body.mass", v.mass},
        {"body.pitch_inertia", v.pitch_inertia},
        {"body.cg.x", v.cg_x},
        {"body.cg.h", v.cg_h},
        {"axle2.unsprung_mass", v.axle[1].unsprung_mass},
        {"axle3.spacing", v.axle[2].spacing},
        {"axle1.arm.d", v.axle[0].arm_d},
        {"axle4.arm.e", v.axle[3].arm_e},
        {"axle1.spring.count", 3},
        {"axle1.spring.initial", v.axle[0].spring.initial},
        {"axle2.spring.x4", v.axle[1].spring.ch.x[3]},
        {"axle2.damper.c3", 777},
        {"axle3.bumpstop.initial", 0.031},
        {"axle1.bumpstop.c6", v.axle[0].bumpstop.ch.c[5]},
        {"axle4.tyre.radius", v.axle[3].tyre.radius},
        {"axle2.tyre.initial", v.axle[1].tyre.initial},
        {"axle3.tyre.stiffness.c1", v.axle[2].tyre.stiffness.c[0]},
        {"axle4.tyre.damping.x6", 9.5},
        {"points.mp2.x", 3.0},
        {"points.mp1.h", 2.0},
    };
    for (size_t i = 0; i < sizeof rows / sizeof *rows; i++) {
        double got = get(&v, rows[i].path);
        if (got != rows[i].want)
            fprintf(stderr, "  %s = %g, want %g\n", rows[i].path, got, rows[i].want);
        CHECK(got == rows[i].want);
    }
}

/* Table 4.1 as the spec states it: body 1-4; axle 1 from 5 with 62 numbers
 * (no spacing); axles 2-4 from 67, 130, 193 with 63; the thesis's examples. */
static void test_legacy_numbers(void)
{
    vs_vehicle v = four_axles();
    const struct { int n; const char *path; } rows[] = {
        {1, "body.mass"},           {4, "body.cg.h"},
        {5, "axle1.unsprung_mass"}, {6, "axle1.spring.x1"},
        {20, "axle1.damper.x3"},    {24, "axle1.damper.c1"},
        {30, "axle1.bumpstop.initial"}, {66, "axle1.tyre.damping.c6"},
        {67, "axle2.unsprung_mass"}, {68, "axle2.spacing"},
        {83, "axle2.damper.x3"},    {87, "axle2.damper.c1"},
        {129, "axle2.tyre.damping.c6"}, {130, "axle3.unsprung_mass"},
        {146, "axle3.damper.x3"},   {156, "axle3.bumpstop.initial"},
        {193, "axle4.unsprung_mass"}, {255, "axle4.tyre.damping.c6"},
    };
    for (size_t i = 0; i < sizeof rows / sizeof *rows; i++) {
        vs_param p;
        vs_error e;
        char path[96];
        CHECK(vs_vehicle_param_legacy(&v, rows[i].n, &p, &e) == VS_OK);
        vs_vehicle_param_path(&v, &p, path, sizeof path);
        if (strcmp(path, rows[i].path) != 0)
            fprintf(stderr, "  legacy %d -> %s, want %s\n", rows[i].n, path, rows[i].path);
        CHECK(strcmp(path, rows[i].path) == 0);
        CHECK(vs_vehicle_param_find(&v, rows[i].path, &p, &e) == VS_OK);
        CHECK(vs_vehicle_param_legacy_number(&p) == rows[i].n);
    }
    /* 1..255 each name a distinct parameter, and back */
    int numbered = 0, round_trip = 1;
    for (int i = 0; i < vs_vehicle_n_fields; i++) {
        const vs_field *f = &vs_vehicle_fields[i];
        int instances = f->scope == VS_SCOPE_AXLE ? 4 : 1;
        for (int a = 0; a < instances; a++)
            for (int k = 0; k < (f->kind == VS_FIELD_SIX ? 6 : 1); k++)
                numbered += vs_field_legacy_number(f, a, k) > 0;
    }
    CHECK(numbered == 255);
    for (int n = 1; n <= 255; n++) {
        vs_param p;
        vs_error e;
        round_trip &= vs_vehicle_param_legacy(&v, n, &p, &e) == VS_OK &&
                      vs_vehicle_param_legacy_number(&p) == n;
    }
    CHECK(round_trip);
    /* an axle's block: 62 numbers on axle 1, 63 on the others */
    int per_axle[4] = {0};
    for (int i = 0; i < vs_vehicle_n_fields; i++)
        for (int a = 0; a < 4; a++)
            for (int k = 0; k < (vs_vehicle_fields[i].kind == VS_FIELD_SIX ? 6 : 1); k++)
                per_axle[a] += vs_vehicle_fields[i].scope == VS_SCOPE_AXLE &&
                               vs_field_legacy_number(&vs_vehicle_fields[i], a, k) > 0;
    CHECK(per_axle[0] == 62 && per_axle[1] == 63 && per_axle[2] == 63 && per_axle[3] == 63);
}

/* 75 parameters per axle (74 on the front one): the paths of every row. */
static void test_parameter_count(void)
{
    int per_axle = 0;
    for (int i = 0; i < vs_vehicle_n_fields; i++) {
        const vs_field *f = &vs_vehicle_fields[i];
        if (f->scope == VS_SCOPE_AXLE)
            per_axle += f->kind == VS_FIELD_SIX ? 6 : 1;
    }
    CHECK(per_axle == 75);
}

/* Equality: every parameter counts, padding and unused slots do not. */
static void test_equality(void)
{
    vs_vehicle a = four_axles(), b;
    memset(&b, 0xA5, sizeof b); /* other bytes in padding and beyond the names */
    b.n_axles = a.n_axles;
    b.n_points = a.n_points;
    memcpy(b.name, a.name, strlen(a.name) + 1);
    memcpy(b.axle, a.axle, sizeof a.axle);
    for (int i = 0; i < a.n_points; i++) {
        memcpy(b.point[i].name, a.point[i].name, strlen(a.point[i].name) + 1);
        b.point[i].x = a.point[i].x;
        b.point[i].h = a.point[i].h;
    }
    b.mass = a.mass;
    b.pitch_inertia = a.pitch_inertia;
    b.cg_x = a.cg_x;
    b.cg_h = a.cg_h;
    CHECK(vs_vehicle_equal(&a, &b));
    int all_seen = 1, n = 0;
    for (int k = 1; k <= 255; k++) { /* each numbered parameter changed alone is seen */
        vs_vehicle c = a;
        vs_param p;
        vs_error e;
        vs_vehicle_param_legacy(&c, k, &p, &e);
        vs_vehicle trial = c;
        double before = vs_vehicle_param_get(&trial, &p);
        if (vs_vehicle_param_set(&trial, &p, before + 1e-3 * (1 + fabs(before)), &e) != VS_OK)
            continue; /* e.g. an abscissa pushed out of order */
        n++;
        if (vs_vehicle_equal(&a, &trial)) {
            fprintf(stderr, "  changing legacy parameter %d is not seen\n", k);
            all_seen = 0;
        }
    }
    CHECK(all_seen);
    CHECK(n > 200);
    vs_vehicle c = a;
    strcpy(c.point[1].name, "mp9");
    CHECK(!vs_vehicle_equal(&a, &c));
    c = a;
    c.axle[2].damper.count = 2;
    CHECK(!vs_vehicle_equal(&a, &c));
    c = a;
    c.n_points = 1;
    CHECK(!vs_vehicle_equal(&a, &c));

    vs_charac p, q;
    vs_charac_linear(&p, 1000, 0.1, NULL);
    q = p;
    CHECK(vs_charac_equal(&p, &q));
    q.c[4] = 1001;
    CHECK(!vs_charac_equal(&p, &q));
    q = p;
    q.f2 = 99; /* derived values are not compared */
    CHECK(vs_charac_equal(&p, &q));
}

static void expect_error(vs_vehicle *v, const char *fragment)
{
    vs_error e;
    vs_status s = vs_vehicle_validate(v, &e);
    CHECK(s == VS_ERR_INPUT);
    if (s == VS_ERR_INPUT && !strstr(e.message, fragment))
        fprintf(stderr, "  got \"%s\", want \"%s\"\n", e.message, fragment);
    CHECK(s == VS_ERR_INPUT && strstr(e.message, fragment) != NULL);
}

/* Each rule of the table, by the message that names the field. */
static void test_rules(void)
{
    vs_vehicle v = four_axles();
    vs_error e;
    CHECK(vs_vehicle_validate(&v, &e) == VS_OK);
    vs_vehicle w;
    w = v; w.pitch_inertia = 0; expect_error(&w, "body.pitch_inertia = 0 must be a finite number > 0");
    w = v; w.cg_x = NAN; expect_error(&w, "body.cg.x = nan must be a finite number");
    w = v; w.axle[0].spacing = 1; expect_error(&w, "axle1.spacing = 1: the front axle has no spacing");
    w = v; w.axle[2].spacing = -1; expect_error(&w, "axle3.spacing = -1 must be");
    w = v; w.axle[1].arm_d = 0; expect_error(&w, "axle2.arm.d = 0: the equivalent arm");
    w = v; w.axle[3].damper.count = 0; expect_error(&w, "axle4.damper.count = 0 must be a positive integer");
    w = v; w.axle[1].tyre.initial = 0.01; expect_error(&w, "axle2.tyre.initial = 0.01: the static tyre deflection");
    w = v; w.axle[1].tyre.initial = -1; expect_error(&w, "is not smaller than the radius");
    w = v; w.axle[2].damper.ch.c[1] = -1; expect_error(&w, "axle3.damper.c2 = -1 is negative");
    w = v; w.axle[0].tyre.stiffness.x[3] = -0.5; expect_error(&w, "axle1.tyre.stiffness: abscissas out of order");
    w = v; w.point[1].x = 2e3; expect_error(&w, "points.mp2.x = 2000: a measuring point lies within 1000 m of the front axle");
    w = v; w.point[0].h = -2e3; expect_error(&w, "of the ground");
    w = v; strcpy(w.point[1].name, "mp1"); expect_error(&w, "points[2].name = \"mp1\" is used twice");
    w = v; w.point[0].name[0] = '\0'; expect_error(&w, "points[1].name is empty");
}

int main(void)
{
    test_paths_reach_members();
    test_legacy_numbers();
    test_parameter_count();
    test_equality();
    test_rules();
    return check_summary("test_schema");
}
