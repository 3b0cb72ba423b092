/* test_model.c — the equations of motion against independent truths:
 *  - the eigenfrequencies of the textbook linear 4-DOF half car (bounce,
 *    pitch, two wheel hops), measured from free vibration in each mode,
 *    within 0.2 % (docs/theory/model.md);
 *  - static wheel loads that sum to the total weight, for every equilibrium
 *    option, 2-4 axles, trailing and leading arms;
 *  - "reset bump stops" leaving the bump stops at their prescribed clearance,
 *    "equal springs" giving equal spring forces;
 *  - fourth-order convergence of RK4 on a smooth road;
 *  - bounded energy without damping. */
#include "check.h"
#include "run.h"
#include "vehicles.h"

#include <stdlib.h>

#define PI 3.14159265358979323846

/* ---- a small symmetric eigen-solver (cyclic Jacobi) ------------------------ */
static void jacobi(int n, double a[4][4], double vec[4][4], double val[4])
{
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            vec[i][j] = i == j;
    for (int sweep = 0; sweep < 100; sweep++) {
        double off = 0;
        for (int p = 0; p < n; p++)
            for (int q = p + 1; q < n; q++)
                off += a[p][q] * a[p][q];
        if (off < 1e-30)
            break;
        for (int p = 0; p < n; p++)
            for (int q = p + 1; q < n; q++) {
                if (a[p][q] == 0)
                    continue;
                double th = 0.5 * atan2(2 * a[p][q], a[q][q] - a[p][p]);
                double c = cos(th), s = sin(th);
                for (int k = 0; k < n; k++) { /* A <- A J */
                    double akp = a[k][p], akq = a[k][q];
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for (int k = 0; k < n; k++) { /* A <- J^T A */
                    double apk = a[p][k], aqk = a[q][k];
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                for (int k = 0; k < n; k++) {
                    double vkp = vec[k][p], vkq = vec[k][q];
                    vec[k][p] = c * vkp - s * vkq;
                    vec[k][q] = s * vkp + c * vkq;
                }
            }
    }
    for (int i = 0; i < n; i++)
        val[i] = a[i][i];
}

/* Frequency (Hz) of signal x sampled every dt, from its upward zero crossings. */
static double zero_crossing_frequency(const double *x, size_t n, double dt)
{
    double first = -1, last = -1;
    int crossings = 0;
    for (size_t k = 1; k < n; k++)
        if (x[k - 1] < 0 && x[k] >= 0) {
            double t = (k - 1 + x[k - 1] / (x[k - 1] - x[k])) * dt;
            if (first < 0)
                first = t;
            last = t;
            crossings++;
        }
    return crossings > 1 ? (crossings - 1) / (last - first) : NAN;
}

static void half_car_eigenfrequencies(vs_wheel_equation form)
{
    const double k = 2.0e5, kt = 1.2e6;
    vs_vehicle v = test_vehicle(2, k, 0.0, kt, 0.8, 0.0); /* horizontal arms at CG height */
    /* textbook half car: q = (z, θ nose-down, w1, w2); deflection δi = z − xi θ − wi */
    double x[2] = {vs_vehicle_wheel_ahead(&v, 0), vs_vehicle_wheel_ahead(&v, 1)};
    double mass[4] = {v.mass, v.pitch_inertia, v.axle[0].unsprung_mass, v.axle[1].unsprung_mass};
    double K[4][4] = {{0}};
    for (int i = 0; i < 2; i++) {
        double b[4] = {1, -x[i], 0, 0}; /* ∂δi/∂q */
        b[2 + i] = -1;
        for (int r = 0; r < 4; r++)
            for (int c = 0; c < 4; c++)
                K[r][c] += k * b[r] * b[c];
        K[2 + i][2 + i] += kt;
    }
    double A[4][4], vec[4][4], lam[4];
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++)
            A[r][c] = K[r][c] / sqrt(mass[r] * mass[c]);
    jacobi(4, A, vec, lam);

    for (int mode = 0; mode < 4; mode++) {
        double f_exact = sqrt(lam[mode]) / (2 * PI);
        vs_sim_options o;
        vs_sim_options_default(&o);
        o.speed = 0;
        o.equilibrium = VS_EQ_RESET;
        o.wheel_equation = form;
        o.dt = 2.5e-4;
        o.output_dt = 2.5e-4;
        o.t_end = fmin(30.0, 40.0 / f_exact); /* about 40 cycles */
        double phi[4], scale = 0;
        for (int r = 0; r < 4; r++) {
            phi[r] = vec[r][mode] / sqrt(mass[r]); /* mode shape in q */
            scale = fmax(scale, fabs(phi[r]));
        }
        for (int r = 0; r < 4; r++)
            o.q0[r] = 1e-4 * phi[r] / scale; /* 0.1 mm (or rad): linear range */
        vs_run *run;
        vs_error err;
        CHECK(vs_simulate(&v, NULL, &o, &run, &err) == VS_OK);
        /* modal coordinate η = φᵀ M (q − q_eq) */
        double *eta = malloc(run->n_out * sizeof *eta);
        const char *names[4] = {"cg.z", "pitch.angle", "wheel1.z", "wheel2.z"};
        for (size_t s = 0; s < run->n_out; s++)
            eta[s] = 0;
        for (int r = 0; r < 4; r++) {
            const double *c = vs_run_channel(run, vs_run_channel_index(run, names[r]));
            for (size_t s = 0; s < run->n_out; s++)
                eta[s] += phi[r] * mass[r] * (c[s] - run->equilibrium.q[r]);
        }
        double f = zero_crossing_frequency(eta, run->n_out, o.output_dt);
        printf("mode %d: textbook %.5f Hz, vehsim (%s 2.46) %.5f Hz (%+.4f %%)\n", mode, f_exact,
               form == VS_WHEEL_THESIS ? "thesis" : "corrected", f, 100 * (f / f_exact - 1));
        if (form == VS_WHEEL_CORRECTED)
            CHECK_REL(f, f_exact, 0.002); /* docs/theory/model.md: better than 0.2 % */
        else if (mode < 2)
            CHECK(fabs(f / f_exact - 1) > 0.002); /* the printed form counts the body twice */
        free(eta);
        vs_run_free(run);
    }
}

static void check_wheel_loads(const vs_vehicle *v, vs_equilibrium_option opt, const char *label)
{
    vs_model m;
    vs_equilibrium_result res;
    vs_error err;
    CHECK(vs_model_init(&m, v, NULL, 0, VS_TYRE_POINT, &err) == VS_OK);
    vs_status s = vs_equilibrium(&m, opt, &res, &err);
    CHECK(s == VS_OK);
    if (s != VS_OK) {
        fprintf(stderr, "%s: %s\n", label, err.message);
        return;
    }
    double sum = 0;
    for (int i = 0; i < v->n_axles; i++)
        sum -= res.eval.axle[i].wheel_force;
    CHECK_REL(sum, vs_vehicle_weight(v), 1e-6);
    CHECK(res.residual <= VS_EQ_TOLERANCE);
    if (opt == VS_EQ_EQUAL_SPRINGS_RESET || opt == VS_EQ_RESET)
        for (int i = 0; i < v->n_axles; i++) { /* bump stops at their prescribed clearance */
            const vs_element *b = &m.veh.axle[i].bumpstop;
            CHECK_NEAR(b->ratio * res.eval.axle[i].deflection + b->initial, b->initial, 1e-9);
        }
}

static void test_static_wheel_loads(void)
{
    for (int n = 2; n <= 4; n++)
        for (int leading = 0; leading <= 1; leading++)
            for (int opt = VS_EQ_EQUAL_SPRINGS_RESET; opt <= VS_EQ_EQUILIBRIUM; opt++) {
                vs_vehicle v = test_vehicle(n, 2.5e5, 1.5e4, 1.1e6, leading ? -0.6 : 0.9, 0.12);
                v.cg_h = 1.1; /* pivots above the wheel centres, CG higher still */
                char label[64];
                snprintf(label, sizeof label, "%d axles, %s, option %d", n,
                         leading ? "leading" : "trailing", opt);
                check_wheel_loads(&v, (vs_equilibrium_option)opt, label);
            }
}

static void test_equal_springs(void)
{
    /* springs far too soft for the weight: refused, not a kilometre preload */
    vs_vehicle soft = test_vehicle(2, 1.0, 1.5e4, 1.1e6, 0.9, 0.1);
    vs_model ms;
    vs_equilibrium_result rs;
    vs_error es;
    CHECK(vs_model_init(&ms, &soft, NULL, 0, VS_TYRE_POINT, &es) == VS_OK);
    CHECK(vs_equilibrium(&ms, VS_EQ_EQUAL_SPRINGS_RESET, &rs, &es) == VS_ERR_INPUT);
    CHECK_CONTAINS(es.message, "axle1.spring needs an initial deflection of");

    vs_vehicle v = test_vehicle(3, 2.5e5, 1.5e4, 1.1e6, 0.9, 0.1);
    vs_model m;
    vs_equilibrium_result res;
    vs_error err;
    CHECK(vs_model_init(&m, &v, NULL, 0, VS_TYRE_POINT, &err) == VS_OK);
    /* with the body held in the prescribed position (option none after the
     * equal-springs step would move it), the springs' forces at δ = 0 are
     * equal: m1·g / n each */
    CHECK(vs_equilibrium(&m, VS_EQ_EQUAL_SPRINGS, &res, &err) == VS_OK);
    for (int i = 0; i < 3; i++) {
        const vs_element *sp = &m.veh.axle[i].spring;
        double f0 = vs_charac_eval(&sp->ch, sp->initial) * sp->count * sp->ratio;
        CHECK_REL(f0, -v.mass * VS_GRAVITY / 3, 1e-12);
    }
}

/* A smooth road: y = A (1 − cos(2πx/λ))², C3 at its start (level before). */
static vs_route *smooth_road(void)
{
    enum { N = 8001 };
    static double x[N], y[N];
    for (int i = 0; i < N; i++) {
        x[i] = 0.01 * i;
        double c = 1 - cos(2 * PI * x[i] / 7.0);
        y[i] = 0.01 * c * c;
    }
    vs_route *r;
    vs_route_new(x, y, N, VS_ROUTE_REFUSE, "smooth road", &r, NULL);
    return r;
}

static double state_error(const vs_vehicle *v, const vs_route *road, double dt,
                          const double *ref, double *out_state)
{
    vs_sim_options o;
    vs_sim_options_default(&o);
    o.dt = dt;
    o.output_dt = 0.1;
    o.t_end = 3.0;
    vs_run *run;
    vs_error err;
    if (vs_simulate(v, road, &o, &run, &err) != VS_OK) {
        fprintf(stderr, "%s\n", err.message);
        return NAN;
    }
    const char *names[8] = {"cg.z", "pitch.angle", "wheel1.z", "wheel2.z",
                            "cg.vz", "pitch.rate", "wheel1.vz", "wheel2.vz"};
    double worst = 0;
    for (int j = 0; j < 8; j++) {
        double value = vs_run_channel(run, vs_run_channel_index(run, names[j]))[run->n_out - 1];
        if (out_state)
            out_state[j] = value;
        if (ref)
            worst = fmax(worst, fabs(value - ref[j]));
    }
    vs_run_free(run);
    return worst;
}

static void test_rk4_order(void)
{
    vs_vehicle v = test_vehicle(2, 2.0e5, 1.2e4, 1.2e6, 0.8, 0.1);
    v.cg_h = 1.0;
    vs_route *road = smooth_road();
    double ref[8];
    const double dt = 4e-3;
    state_error(&v, road, dt / 16, NULL, ref);
    double e1 = state_error(&v, road, dt, ref, NULL);
    double e2 = state_error(&v, road, dt / 2, ref, NULL);
    double e4 = state_error(&v, road, dt / 4, ref, NULL);
    printf("RK4 errors at t = 3 s: dt %.3g: %.3g, dt/2: %.3g, dt/4: %.3g (ratios %.2f, %.2f)\n", dt,
           e1, e2, e4, e1 / e2, e2 / e4);
    /* against a dt/16 reference the reference's own error is 16^-4 of e1's:
     * negligible; the ratio of a fourth-order method is 2^4 */
    CHECK_NEAR(e1 / e2, 16.0, 16.0 * 0.2);
    CHECK_NEAR(e2 / e4, 16.0, 16.0 * 0.2);
    vs_route_free(road);
}

/* Mechanical energy of the vertical motion: kinetic + springs + tyres + gravity. */
static double energy(const vs_run *run, const vs_vehicle *v, size_t s)
{
    const char *z[6] = {"cg.z", "pitch.angle", "wheel1.z", "wheel2.z"};
    const char *vz[6] = {"cg.vz", "pitch.rate", "wheel1.vz", "wheel2.vz"};
    double m[4] = {v->mass, v->pitch_inertia, v->axle[0].unsprung_mass, v->axle[1].unsprung_mass};
    double e = 0;
    for (int j = 0; j < 4; j++) {
        double speed = vs_run_channel(run, vs_run_channel_index(run, vz[j]))[s];
        e += 0.5 * m[j] * speed * speed;
        if (j != 1)
            e += m[j] * VS_GRAVITY * vs_run_channel(run, vs_run_channel_index(run, z[j]))[s];
    }
    for (int i = 0; i < 2; i++) {
        const vs_axle *a = &run->vehicle.axle[i];
        char name[32];
        snprintf(name, sizeof name, "axle%d.deflection", i + 1);
        double d = vs_run_channel(run, vs_run_channel_index(run, name))[s];
        double D = a->spring.ratio * d + a->spring.initial; /* linear: F = c·D */
        e += 0.5 * a->spring.ch.c[0] * D * D * a->spring.count;
        snprintf(name, sizeof name, "wheel%d.tyre_deflection", i + 1);
        double t = vs_run_channel(run, vs_run_channel_index(run, name))[s];
        e += 0.5 * a->tyre.stiffness.c[0] * t * t * a->tyre.count;
    }
    return e;
}

static void test_energy_bounded(void)
{
    vs_vehicle v = test_vehicle(2, 2.0e5, 0.0, 1.2e6, 0.8, 0.0);
    vs_sim_options o;
    vs_sim_options_default(&o);
    o.speed = 0;
    o.equilibrium = VS_EQ_RESET;
    o.t_end = 100;
    o.q0[0] = 0.01;
    o.q0[1] = 0.005;
    o.q0[2] = -0.003;
    vs_run *run;
    vs_error err;
    CHECK(vs_simulate(&v, NULL, &o, &run, &err) == VS_OK);
    double e0 = energy(run, &v, 0), amplitude = 0, early = 0, late = 0;
    size_t n = run->n_out;
    for (size_t s = 0; s < n; s++) {
        double d = fabs(energy(run, &v, s) - e0);
        if (s < n / 10) early = fmax(early, d);
        if (s > n - n / 10) late = fmax(late, d);
    }
    /* the oscillation's energy, from the perturbation: ½ k δ² scale */
    amplitude = 0.5 * 2.0e5 * 0.01 * 0.01 * 2;
    printf("energy: oscillation %.4g J, max deviation first 10 s %.3g J, last 10 s %.3g J\n",
           amplitude, early, late);
    CHECK(late < 1e-3 * amplitude);  /* no drift: RK4's dissipation at dt = 1 ms is tiny */
    CHECK(late < 3 * early + 1e-9 * amplitude);
    vs_run_free(run);
}

int main(void)
{
    half_car_eigenfrequencies(VS_WHEEL_CORRECTED);
    half_car_eigenfrequencies(VS_WHEEL_THESIS);
    test_static_wheel_loads();
    test_equal_springs();
    test_rk4_order();
    test_energy_bounded();
    return check_summary("test_model");
}
