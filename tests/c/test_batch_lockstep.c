/* test_batch_lockstep.c — lock-step lanes (model_lanes.h, lockstep.h) give
 * exactly the runs vs_simulate gives job by job: every channel bit for bit,
 * the step count, the stop time and the error message, for 2-, 3- and
 * 4-axle groups of 1..11 design points whose bump stops are hit, mixed
 * batches (other routes, tyres, speeds, axle counts), a lane that goes out of
 * its arm's reach, a lane that blows up (RK4 unstable), a refused vehicle and
 * one without an equilibrium in a group, a pitch beyond the sin/cos series, on no
 * pool and on pools of 1 and 2 workers, and the same again on a second run;
 * all of it with each instruction set the processor has (AVX-512, AVX2, SSE2).
 * The reference is vs_simulate, the scalar path verified by test_model.c and
 * test_step_reference.c; nothing here is compared with values the lanes made. */
#include "batch.h"
#include "check.h"
#include "lockstep.h"
#include "step_cases.h"

#include <stdlib.h>
#include <string.h>

#define MAX_JOBS 24

typedef struct {
    vs_vehicle v[MAX_JOBS];
    vs_sim_job jobs[MAX_JOBS];
    int n;
} batch_case;

/* vs_simulate's result for one job */
static void scalar_result(const vs_sim_job *j, vs_sim_result *r)
{
    r->err.message[0] = '\0';
    r->status = vs_simulate(j->vehicle, j->route, &j->options, &r->run, &r->err);
}

static int same_result(const vs_sim_result *a, const vs_sim_result *b)
{
    if (a->status != b->status || (a->run == NULL) != (b->run == NULL))
        return 0;
    if (a->status != VS_OK && strcmp(a->err.message, b->err.message) != 0)
        return 0;
    if (!a->run)
        return 1;
    const vs_run *x = a->run, *y = b->run;
    if (x->n_channels != y->n_channels || x->n_out != y->n_out || x->steps != y->steps ||
        x->diverged != y->diverged || memcmp(&x->t_stopped, &y->t_stopped, sizeof(double)) ||
        memcmp(x->t_airborne, y->t_airborne, sizeof x->t_airborne) ||
        memcmp(x->t_past_end, y->t_past_end, sizeof x->t_past_end))
        return 0;
    for (int k = 0; k < x->n_channels; k++)
        if (memcmp(vs_run_channel(x, k), vs_run_channel(y, k), x->n_out * sizeof(double)) != 0)
            return 0;
    return 1;
}

/* All jobs through vs_simulate_many on no pool, 1 and 2 workers (twice on 2),
 * each result compared with vs_simulate's. Returns the number of jobs that
 * differ in any of the runs. */
static int compare_batch(const batch_case *c)
{
    vs_sim_result want[MAX_JOBS];
    for (int i = 0; i < c->n; i++)
        scalar_result(&c->jobs[i], &want[i]);
    int differ = 0;
    for (int round = 0; round < 4; round++) {
        int workers = round == 0 ? 0 : round == 1 ? 1 : 2;
        vs_pool *pool = workers ? vs_pool_new(workers) : NULL;
        vs_sim_result got[MAX_JOBS];
        vs_error err;
        vs_simulate_many(c->jobs, c->n, pool, got, &err);
        for (int i = 0; i < c->n; i++)
            if (!same_result(&want[i], &got[i])) {
                differ++;
                fprintf(stderr, "job %d (workers %d) differs: status %d/%d '%s' / '%s'\n", i + 1,
                        workers, want[i].status, got[i].status, want[i].err.message,
                        got[i].err.message);
            }
        vs_sim_results_free(got, c->n);
        vs_pool_free(pool);
    }
    vs_sim_results_free(want, c->n);
    return differ;
}

static void add_job(batch_case *c, vs_vehicle v, const vs_route *road)
{
    c->v[c->n] = v;
    vs_sim_job *j = &c->jobs[c->n];
    j->vehicle = &c->v[c->n];
    j->route = road;
    step_case_options(&j->options);
    c->n++;
}

/* g design points of an n-axle vehicle, as a gradient's: parameters varied */
static void add_group(batch_case *c, int axles, int g, const vs_route *road)
{
    for (int k = 0; k < g; k++)
        add_job(c, step_case_vehicle(axles, 0.1 * k), road);
}

/* Groups of every size a batch cuts: 1 (scalar), 3 and 4 (4 lanes), 5, 8 and
 * 11 (8 lanes, or 8 + 3), on 2, 3 and 4 axles; the bump stops are hit. */
static void test_groups(void)
{
    vs_route *road = step_case_road();
    CHECK(road != NULL);
    const int sizes[] = {1, 3, 4, 5, 8, 11};
    for (int axles = 2; axles <= 4; axles++)
        for (size_t s = 0; s < sizeof sizes / sizeof *sizes; s++) {
            batch_case *c = calloc(1, sizeof *c);
            add_group(c, axles, sizes[s], road);
            int differ = compare_batch(c);
            CHECK(differ == 0);
            if (differ)
                fprintf(stderr, "  %d axles, group of %d\n", axles, sizes[s]);
            free(c);
        }
    /* the bump stops are in contact in these runs (the lanes' selects meet
     * every piece of the characteristic) */
    vs_vehicle v = step_case_vehicle(4, 0.3);
    vs_sim_options o;
    step_case_options(&o);
    vs_run *run = NULL;
    vs_error err;
    CHECK(vs_simulate(&v, road, &o, &run, &err) == VS_OK);
    int idx = vs_run_channel_index(run, "axle1.bumpstop_force"), contact = 0;
    for (size_t k = 0; k < run->n_out; k++)
        contact += vs_run_channel(run, idx)[k] != 0;
    CHECK(contact >= 3);
    vs_run_free(run);
    vs_route_free(road);
}

/* One batch of everything: two groups interleaved, a sector-tyre job, a level
 * road, another speed, a refused vehicle inside a group, a lane that leaves
 * its arm's reach, a lane that blows up, a lane that starts perturbed. */
static void test_mixed(void)
{
    vs_route *road = step_case_road();
    batch_case *c = calloc(1, sizeof *c);
    for (int k = 0; k < 5; k++) {
        add_job(c, step_case_vehicle(2, 0.2 * k), road);
        add_job(c, step_case_vehicle(3, 0.2 * k), road);
    }
    add_job(c, step_case_vehicle(2, 0.5), road);
    c->jobs[c->n - 1].options.tyre = VS_TYRE_SECTOR;
    add_job(c, step_case_vehicle(2, 0.5), NULL);
    add_job(c, step_case_vehicle(2, 0.5), NULL);
    add_job(c, step_case_vehicle(3, 0.5), road);
    c->jobs[c->n - 1].options.speed = 20 / 3.6;
    vs_vehicle bad = step_case_vehicle(2, 0.1);
    bad.mass = -1; /* refused by validation, inside the 2-axle group */
    add_job(c, bad, road);
    vs_vehicle weak = step_case_vehicle(2, 0.2);
    weak.pitch_inertia = 1e-2; /* no equilibrium: refused after the model's set-up */
    add_job(c, weak, road);
    add_job(c, step_case_vehicle(2, 0.3), road);
    c->jobs[c->n - 1].options.q0[2] = 0.4; /* thrown up: the rear wheel leaves the arm's */
    c->jobs[c->n - 1].options.qd0[2] = 40; /* reach at 0.855 s */
    vs_vehicle blow = step_case_vehicle(2, 0.4);
    vs_charac_linear(&blow.axle[1].damper.ch, 2e6, 3.0, NULL); /* RK4 unstable at dt = 1 ms */
    add_job(c, blow, road);
    add_job(c, step_case_vehicle(2, 0.6), road);
    c->jobs[c->n - 1].options.q0[1] = 0.3; /* pitched beyond the series: libm's sin/cos */
    int differ = compare_batch(c);
    CHECK(differ == 0);
    /* the failing lanes did fail, each with its own error */
    vs_sim_result r;
    scalar_result(&c->jobs[c->n - 5], &r);
    CHECK(r.status == VS_ERR_INPUT && r.run == NULL);
    scalar_result(&c->jobs[c->n - 4], &r);
    CHECK(r.status != VS_OK && r.run == NULL);
    CHECK_CONTAINS(r.err.message, "equilibrium");
    scalar_result(&c->jobs[c->n - 3], &r);
    CHECK(r.status == VS_ERR_DIVERGED && r.run && r.run->n_out == 86);
    CHECK_CONTAINS(r.err.message, "t = 0.855 s: the wheel of axle 2 is out of its arm's reach");
    vs_run_free(r.run);
    scalar_result(&c->jobs[c->n - 2], &r);
    CHECK(r.status == VS_ERR_DIVERGED && r.run && r.run->n_out == 2);
    CHECK_CONTAINS(r.err.message, "t = 0.019 s: the wheel of axle 2 is out of its arm's reach");
    vs_run_free(r.run);
    free(c);
    vs_route_free(road);
}

/* vs_lockstep_run itself (not only through the batch's grouping): one group
 * of 8 lanes, results in the slots of their jobs. */
static void test_lockstep_direct(void)
{
    vs_route *road = step_case_road();
    batch_case *c = calloc(1, sizeof *c);
    add_group(c, 3, 8, road);
    int idx[8] = {7, 0, 6, 1, 5, 2, 4, 3};
    for (int i = 0; i < 8; i++)
        CHECK(vs_lockstep_compatible(&c->jobs[0], &c->jobs[i]));
    vs_sim_result got[8], want[8];
    for (int i = 0; i < 8; i++) {
        got[i].run = NULL;
        got[i].status = VS_OK;
        scalar_result(&c->jobs[i], &want[i]);
    }
    vs_lockstep_run(c->jobs, idx, 8, got);
    int same = 0;
    for (int i = 0; i < 8; i++)
        same += same_result(&want[i], &got[i]);
    CHECK(same == 8);
    vs_sim_results_free(got, 8);
    vs_sim_results_free(want, 8);
    /* what may not share lanes */
    c->jobs[1].options.tyre = VS_TYRE_SECTOR;
    c->jobs[2].route = NULL;
    c->jobs[3].options.dt = 5e-4;
    c->v[4] = step_case_vehicle(2, 0);
    CHECK(!vs_lockstep_compatible(&c->jobs[0], &c->jobs[1]));
    CHECK(!vs_lockstep_compatible(&c->jobs[0], &c->jobs[2]));
    CHECK(!vs_lockstep_compatible(&c->jobs[0], &c->jobs[3]));
    CHECK(!vs_lockstep_compatible(&c->jobs[0], &c->jobs[4]));
    c->jobs[5].options.q0[0] = 0.01; /* another start: still the same lanes */
    CHECK(vs_lockstep_compatible(&c->jobs[0], &c->jobs[5]));
    free(c);
    vs_route_free(road);
}

int main(void)
{
    /* every instruction set this processor has: the same runs from each */
    const char *isas[] = {"avx512", "avx2", "default"};
    int tried = 0;
    for (int k = 0; k < 3; k++) {
        if (!vs_lanes_use_isa(isas[k]))
            continue;
        CHECK(strcmp(vs_lanes_isa(), isas[k]) == 0);
        printf("lanes run with: %s\n", vs_lanes_isa());
        tried++;
        test_lockstep_direct();
        test_groups();
        test_mixed();
    }
    CHECK(tried >= 1 && vs_lanes_use_isa("default"));
    CHECK(!vs_lanes_use_isa("sse9"));
    return check_summary("test_batch_lockstep");
}
