/* simulate_vdv.c — vehsim from C: load a vehicle file, drive it over a
 * measured road at one or several speeds, print the four vibration dose
 * values VDV(4h) of the thesis's objective (CG vertical, CG pitch, measuring
 * points 1 and 2) at each.
 *
 *   cc simulate_vdv.c $(pkg-config --cflags --libs vehsim-lua) -o simulate_vdv
 *   ./simulate_vdv VEHICLE.lua ROAD.crg [SPEED_KMH ...]
 *
 * e.g. with the files a default install puts in /usr/local/share/vehsim:
 *   ./simulate_vdv /usr/local/share/vehsim/vehicles/demo4x4.lua \
 *                  /usr/local/share/vehsim/data/roads/belgian_block.crg 30
 *
 * Vehicle files are Lua chunks; vehsim_load_vehicle_file (libvehsim_lua)
 * reads them with a private Lua state, so this program needs no Lua itself.
 * Everything else is the plain C core (libvehsim, all of it declared by
 * <vehsim/vehsim.h>): the OpenCRG reader, the road generators, the
 * simulations — the speeds run as one batch on a pool of worker threads
 * (vs_simulate_many), each run bit-identical to simulating it alone — and
 * the ride-comfort measures. */
#include <stdio.h>
#include <stdlib.h>

#include <vehsim/vehicle_file.h>
#include <vehsim/vehsim.h>

#define MAX_SPEEDS 16

static int fail(const vs_error *err)
{
    fprintf(stderr, "simulate_vdv: %s\n", err->message);
    return 1;
}

/* A pitch-plane road from an OpenCRG file: the mean of two wheel tracks
 * 1.6 m apart about the centre line, with 10 m of level road before it (the
 * vehicle starts at rest) and 20 m after it (it settles). */
static vs_status make_road(const char *path, vs_route **route, vs_error *err)
{
    vs_crg *crg = NULL;
    vs_profile road = {0}, lead = {0}, tail = {0};
    vs_status s = vs_crg_load(path, &crg, err);
    if (s == VS_OK)
        s = vs_crg_section_mean(crg, -0.8, 0.8, &road, err);
    if (s == VS_OK)
        s = vs_road_level(10.0, 0.01, &lead, err);
    if (s == VS_OK)
        s = vs_road_level(20.0, 0.01, &tail, err);
    if (s == VS_OK)
        s = vs_road_concat(&lead, &road, &road, err);
    if (s == VS_OK)
        s = vs_road_concat(&road, &tail, &road, err);
    if (s == VS_OK)
        s = vs_route_from_profile(&road, VS_ROUTE_NUDGE, path, route, err);
    vs_profile_free(&road);
    vs_profile_free(&lead);
    vs_profile_free(&tail);
    vs_crg_free(crg);
    return s;
}

/* VDV of channel `name` weighted by w, extrapolated to 4 hours. */
static vs_status vdv4h(const vs_run *run, const char *name, vs_weighting w, double *out,
                       vs_error *err)
{
    int idx = vs_run_channel_index(run, name);
    if (idx < 0)
        return vs_error_set(err, VS_ERR_INPUT, "the run has no channel '%s'", name);
    vs_comfort_measures m;
    vs_status s = vs_comfort_measure(vs_run_channel(run, idx), run->n_out,
                                     run->options.output_dt, w, &m, err);
    if (s != VS_OK)
        return s;
    return vs_comfort_vdv_exposure(m.vdv, m.duration, VS_COMFORT_4H, out, err);
}

/* The four VDV(4h) of one run and their mean; 0, or 1 after printing the error. */
static int print_vdvs(const vs_vehicle *vehicle, const vs_run *run, vs_error *err)
{
    char mp[2][VS_CHANNEL_NAME_MAX];
    snprintf(mp[0], sizeof mp[0], "%s.az", vehicle->point[0].name);
    snprintf(mp[1], sizeof mp[1], "%s.az", vehicle->point[1].name);
    const struct {
        const char *label, *channel, *unit;
        vs_weighting w;
    } criteria[4] = {
        {"CG vertical", "cg.az", "m/s^1.75", VS_WEIGHTING_WB},
        {"CG pitch", "pitch.acc", "rad/s^1.75", VS_WEIGHTING_WE},
        {"MP1", mp[0], "m/s^1.75", VS_WEIGHTING_WB},
        {"MP2", mp[1], "m/s^1.75", VS_WEIGHTING_WB},
    };
    double sum = 0;
    for (int i = 0; i < 4; i++) {
        double v;
        if (vdv4h(run, criteria[i].channel, criteria[i].w, &v, err) != VS_OK)
            return fail(err);
        sum += v;
        printf("VDV(4h) %-12s %-10s (%s) %8.3f %s\n", criteria[i].label, criteria[i].channel,
               vs_weighting_name(criteria[i].w), v, criteria[i].unit);
    }
    printf("mean of the four VDV(4h) = %.3f\n", sum / 4);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc < 3 || argc > 2 + MAX_SPEEDS) {
        fprintf(stderr, "usage: %s VEHICLE.lua ROAD.crg [SPEED_KMH ...] (at most %d speeds)\n",
                argv[0], MAX_SPEEDS);
        return 2;
    }
    int n = argc > 3 ? argc - 3 : 1;
    double kmh[MAX_SPEEDS] = {30.0};
    for (int i = 0; i < argc - 3; i++) {
        char *end;
        kmh[i] = strtod(argv[3 + i], &end);
        if (*end || !(kmh[i] > 0 && kmh[i] < 500)) {
            fprintf(stderr, "simulate_vdv: speed '%s' must be a number of km/h above 0\n",
                    argv[3 + i]);
            return 2;
        }
    }
    vs_error err = {0};
    vs_vehicle vehicle;
    if (vehsim_load_vehicle_file(argv[1], &vehicle, &err) != VS_OK)
        return fail(&err);
    if (vehicle.n_points < 2) {
        fprintf(stderr, "simulate_vdv: %s has %d measuring points; MP1 and MP2 are needed\n",
                argv[1], vehicle.n_points);
        return 1;
    }
    vs_route *route = NULL;
    if (make_road(argv[2], &route, &err) != VS_OK)
        return fail(&err);

    /* one job per speed, the whole road each (RK4 at 1 ms, output every
     * 10 ms, point tyres) */
    vs_sim_job jobs[MAX_SPEEDS];
    vs_sim_result runs[MAX_SPEEDS];
    for (int i = 0; i < n; i++) {
        jobs[i].vehicle = &vehicle;
        jobs[i].route = route;
        vs_sim_options_default(&jobs[i].options);
        jobs[i].options.speed = kmh[i] / 3.6;
        jobs[i].options.t_end = vs_route_end(route) / jobs[i].options.speed;
    }
    int workers; /* VEHSIM_WORKERS, as the vehsim program reads it (0: one per processor) */
    if (vs_pool_workers_parse("VEHSIM_WORKERS", getenv("VEHSIM_WORKERS"), &workers, &err) != VS_OK) {
        vs_route_free(route);
        return fail(&err);
    }
    vs_pool *pool = vs_pool_new(workers);
    if (!pool) {
        fprintf(stderr, "simulate_vdv: cannot start the worker threads\n");
        vs_route_free(route);
        return 1;
    }
    vs_status s = vs_simulate_many(jobs, n, pool, runs, &err);
    vs_pool_free(pool);
    int status = s == VS_OK ? 0 : fail(&err); /* err names the job that failed */
    for (int i = 0; i < n && status == 0; i++) {
        printf("%s%s over %s at %g km/h: %.1f m, %zu RK4 steps\n", i ? "\n" : "", vehicle.name,
               argv[2], kmh[i], vs_route_end(route), runs[i].run->steps);
        status = print_vdvs(&vehicle, runs[i].run, &err);
    }
    vs_sim_results_free(runs, n);
    vs_route_free(route);
    return status;
}
