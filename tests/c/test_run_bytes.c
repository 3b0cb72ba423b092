/* test_run_bytes.c — vs_run_encode / vs_run_decode (run_bytes.h): a run
 * read back from its bytes is the run, bit for bit (every channel, the
 * equilibrium, the vehicle as simulated, the step count, the road's record)
 * for 2, 3 and 4 axles, the sector tyre and a run that diverged; a buffer
 * cut short, altered in one byte, of another vehicle or not a run at all is
 * refused with VS_ERR_FORMAT, never read. */
#include "check.h"
#include "run_bytes.h"
#include "vehicles.h"

#include <stdlib.h>
#include <string.h>

static vs_route *step_road(void)
{
    double x[] = {0, 10, 10.2, 60}, y[] = {0, 0, 0.05, 0.05};
    vs_route *road = NULL;
    vs_error err;
    CHECK(vs_route_new(x, y, 4, VS_ROUTE_NUDGE, "step", &road, &err) == VS_OK);
    return road;
}

static int same_run(const vs_run *a, const vs_run *b)
{
    if (a->n_channels != b->n_channels || a->n_out != b->n_out || a->steps != b->steps ||
        a->diverged != b->diverged || a->row_len != b->row_len)
        return 0;
    for (int k = 0; k < a->n_channels; k++) {
        if (strcmp(a->names[k], b->names[k]) != 0)
            return 0;
        if (a->n_out && memcmp(vs_run_channel(a, k), vs_run_channel(b, k), a->n_out * sizeof(double)))
            return 0;
    }
    return memcmp(&a->t_stopped, &b->t_stopped, sizeof a->t_stopped) == 0 &&
           memcmp(a->t_past_end, b->t_past_end, sizeof a->t_past_end) == 0 &&
           memcmp(a->t_airborne, b->t_airborne, sizeof a->t_airborne) == 0 &&
           memcmp(a->point_body, b->point_body, sizeof a->point_body) == 0 &&
           memcmp(a->equilibrium.q, b->equilibrium.q, sizeof a->equilibrium.q) == 0 &&
           a->equilibrium.iterations == b->equilibrium.iterations &&
           memcmp(&a->options, &b->options, sizeof a->options) == 0 &&
           memcmp(&a->vehicle, &b->vehicle, sizeof a->vehicle) == 0;
}

/* The run of (v, road, o) and its round trip; returns the bytes' size. */
static size_t round_trip(const vs_vehicle *v, const vs_route *road, const vs_sim_options *o,
                         vs_status want)
{
    vs_run *run = NULL, *back = NULL;
    vs_error err;
    CHECK(vs_simulate(v, road, o, &run, &err) == want);
    CHECK(run != NULL);
    if (!run)
        return 0;
    CHECK(run->diverged == (want == VS_ERR_DIVERGED));
    unsigned char *bytes = NULL;
    size_t len = 0;
    CHECK(vs_run_encode(run, &bytes, &len, &err) == VS_OK);
    CHECK(len == vs_run_encoded_size(run));
    CHECK(vs_run_decode(bytes, len, v, &back, &err) == VS_OK);
    CHECK(back && same_run(run, back));
    /* and again from the decoded run: the same bytes */
    unsigned char *again = NULL;
    size_t len2 = 0;
    CHECK(back && vs_run_encode(back, &again, &len2, &err) == VS_OK);
    CHECK(len2 == len && again && memcmp(bytes, again, len) == 0);
    free(again);
    vs_run_free(back);
    vs_run_free(run);
    free(bytes);
    return len;
}

static void test_axles_and_tyres(const vs_route *road)
{
    for (int n = 2; n <= 4; n++) {
        vs_vehicle v = test_vehicle(n, 2e5, 1e4, 1.2e6, 0.8, 0.1);
        v.cg_h = 1.1;
        v.n_points = 1; /* a measuring point: its z, vz, az channels */
        strcpy(v.point[0].name, "seat");
        v.point[0].x = 0.5;
        v.point[0].h = 1.5;
        vs_sim_options o;
        vs_sim_options_default(&o);
        o.t_end = 2.0;
        o.speed = 20 / 3.6;
        size_t len = round_trip(&v, road, &o, VS_OK);
        /* 201 instants of 1 + 3(2 + n) + 10n values, 8 bytes each, and the header */
        size_t rows = 201 * (size_t)(1 + 3 * (2 + n) + 10 * n) * 8;
        CHECK(len > rows && len < rows + 4 * sizeof(vs_vehicle));
        o.tyre = VS_TYRE_SECTOR;
        round_trip(&v, road, &o, VS_OK);
    }
}

/* A run that stops early: a tyre of 1.2e8 N/m under 400 kg (ω = 548 rad/s)
 * at dt = 0.01 s is far beyond RK4's stability limit (ω·dt < 2.8). */
static void test_diverged(const vs_route *road)
{
    vs_vehicle v = test_vehicle(2, 2e5, 1e4, 1.2e8, 0.8, 0.1);
    v.cg_h = 1.1;
    vs_sim_options o;
    vs_sim_options_default(&o);
    o.t_end = 2.0;
    o.dt = 0.01;
    o.output_dt = 0.01;
    round_trip(&v, road, &o, VS_ERR_DIVERGED);
}

static void test_refused(const vs_route *road)
{
    vs_vehicle v = test_vehicle(3, 2e5, 1e4, 1.2e6, 0.8, 0.1), other = v;
    v.cg_h = other.cg_h = 1.1;
    other.n_axles = 2;
    vs_sim_options o;
    vs_sim_options_default(&o);
    o.t_end = 1.0;
    vs_run *run = NULL, *back = (vs_run *)&o; /* must come back NULL */
    vs_error err;
    CHECK(vs_simulate(&v, road, &o, &run, &err) == VS_OK);
    unsigned char *bytes = NULL;
    size_t len = 0;
    CHECK(run && vs_run_encode(run, &bytes, &len, &err) == VS_OK);
    if (!bytes)
        return;
    /* cut short anywhere: at 0, 1, inside the header, inside the rows, one byte short */
    size_t cuts[] = {0, 1, 40, len / 2, len - 9, len - 1};
    for (size_t i = 0; i < sizeof cuts / sizeof cuts[0]; i++) {
        back = (vs_run *)&o;
        CHECK(vs_run_decode(bytes, cuts[i], &v, &back, &err) == VS_ERR_FORMAT);
        CHECK(back == NULL);
    }
    /* one byte altered: in the magic, the counts, the rows, the checksum */
    size_t at[] = {0, 60, len / 2, len - 1};
    for (size_t i = 0; i < sizeof at / sizeof at[0]; i++) {
        bytes[at[i]] ^= 0x10;
        CHECK(vs_run_decode(bytes, len, &v, &back, &err) == VS_ERR_FORMAT);
        CHECK(back == NULL);
        bytes[at[i]] ^= 0x10;
    }
    /* a longer buffer (trailing bytes) */
    unsigned char *longer = calloc(len + 8, 1);
    memcpy(longer, bytes, len);
    CHECK(vs_run_decode(longer, len + 8, &v, &back, &err) == VS_ERR_FORMAT);
    free(longer);
    /* another vehicle's run */
    CHECK(vs_run_decode(bytes, len, &other, &back, &err) == VS_ERR_FORMAT);
    CHECK(strstr(err.message, "3 axles") != NULL);
    /* the untouched buffer still reads */
    CHECK(vs_run_decode(bytes, len, &v, &back, &err) == VS_OK);
    vs_run_free(back);
    vs_run_free(run);
    free(bytes);
}

int main(void)
{
    vs_route *road = step_road();
    test_axles_and_tyres(road);
    test_diverged(road);
    test_refused(road);
    vs_route_free(road);
    return check_summary("run_bytes");
}
