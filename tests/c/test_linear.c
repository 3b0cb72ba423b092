/* test_linear.c — the linearised vehicle against independent truths:
 *  - modes of the textbook linear half car (mass, damping and stiffness
 *    matrices assembled here, eigenvalues of its own state matrix), within
 *    0.1 % in frequency and damping ratio, for the mean, compression and
 *    rebound slopes of an asymmetric damper, and a progressive spring at the
 *    tangent slope of its static stage;
 *  - the FRF against the steady-state response of vs_simulate over small
 *    sinusoidal roads at five frequencies (amplitude within 1 %, phase 1°), on
 *    the half car and on a vehicle with inclined leading arms and a pitched
 *    equilibrium (the geometry the textbook leaves out);
 *  - the spectral r.m.s. against long simulations over ISO 8608 class C
 *    roads (three seeds) within 3 %;
 *  - damping ratios against the logarithmic decrement of a simulated free
 *    decay started in each mode, within 1 %, damped frequencies from its
 *    peaks within 0.1 %, on both vehicles. */
#include "check.h"
#include "linear.h"
#include "road_gen.h"
#include "vehicles.h"

#include <complex.h>
#include <stdlib.h>

#define PI 3.14159265358979323846

extern void dgeev_(const char *jobvl, const char *jobvr, const int *n, double *a, const int *lda,
                   double *wr, double *wi, double *vl, const int *ldvl, double *vr,
                   const int *ldvr, double *work, const int *lwork, int *info);

/* The test's linear half car: springs k, dampers with compression slope c3 and
 * rebound slope c4, tyres with damping ct; horizontal arms at CG height. Each
 * tyre's stiffness is its static load over its prescribed deflection, so that
 * the equilibrium (bump stops reset) is the prescribed position: level body,
 * arms horizontal, as the textbook half car assumes. */
static vs_vehicle half_car(double k, double c3, double c4, double ct, double kt[2])
{
    vs_vehicle v = test_vehicle(2, k, 1000.0, 1e6, 0.8, 0.0);
    double x0 = vs_vehicle_wheel_ahead(&v, 0), x1 = vs_vehicle_wheel_ahead(&v, 1);
    double share[2] = {-x1 / (x0 - x1), x0 / (x0 - x1)}; /* of the body's weight */
    for (int i = 0; i < 2; i++) {
        double x[6] = {-3, -2, -1, 1, 2, 3}, c[6] = {c3, c3, c3, c4, c4, c4};
        vs_error err;
        vs_charac_init(&v.axle[i].damper.ch, x, c, "damper", &err);
        vs_charac_linear(&v.axle[i].tyre.damping, ct, 3.0, NULL);
        double load = (v.mass * share[i] + v.axle[i].unsprung_mass) * VS_GRAVITY;
        kt[i] = load / -v.axle[i].tyre.initial;
        vs_charac_linear(&v.axle[i].tyre.stiffness, kt[i], 0.2, NULL);
    }
    return v;
}

/* The linear half car most checks use (symmetric dampers 8 kN·s/m), linearised
 * with the default options. */
static void standard_half_car(vs_vehicle *v, vs_linear *lin)
{
    double kt[2];
    *v = half_car(2.0e5, 8000, 8000, 1500, kt);
    vs_linear_options o;
    vs_linear_options_default(&o);
    vs_error err;
    CHECK(vs_linearise(v, &o, lin, &err) == VS_OK);
}

/* Eigenvalues of the textbook half car q = (z, θ nose-down, w1, w2) with
 * suspension deflection δi = z − xi·θ − wi: M q̈ + C q̇ + K q = 0, as the
 * first-order system's eigenvalues with Im >= 0, sorted by |λ|. */
static int textbook_eigenvalues(const vs_vehicle *v, double k, double c, const double *kt,
                                double ct, double complex *lam)
{
    double x[2] = {vs_vehicle_wheel_ahead(v, 0), vs_vehicle_wheel_ahead(v, 1)};
    double mass[4] = {v->mass, v->pitch_inertia, v->axle[0].unsprung_mass, v->axle[1].unsprung_mass};
    double K[4][4] = {{0}}, C[4][4] = {{0}};
    for (int i = 0; i < 2; i++) {
        double b[4] = {1, -x[i], 0, 0};
        b[2 + i] = -1;
        for (int r = 0; r < 4; r++)
            for (int s = 0; s < 4; s++) {
                K[r][s] += k * b[r] * b[s];
                C[r][s] += c * b[r] * b[s];
            }
        K[2 + i][2 + i] += kt[i];
        C[2 + i][2 + i] += ct;
    }
    int n = 8, one = 1, lwork = 512, info;
    double a[64] = {0}, wr[8], wi[8], work[512], dummy;
    for (int r = 0; r < 4; r++) {
        a[(4 + r) * 8 + r] = 1; /* column-major: a[col*8 + row]; q̇ rows */
        for (int s = 0; s < 4; s++) {
            a[s * 8 + 4 + r] = -K[r][s] / mass[r];
            a[(4 + s) * 8 + 4 + r] = -C[r][s] / mass[r];
        }
    }
    dgeev_("N", "N", &n, a, &n, wr, wi, &dummy, &one, &dummy, &one, work, &lwork, &info);
    int m = 0;
    for (int j = 0; j < 8; j++)
        if (wi[j] > 0)
            lam[m++] = wr[j] + I * wi[j];
    for (int i = 0; i < m; i++) /* sort by |λ| */
        for (int j = i + 1; j < m; j++)
            if (cabs(lam[j]) < cabs(lam[i])) {
                double complex t = lam[i];
                lam[i] = lam[j];
                lam[j] = t;
            }
    return m;
}

/* progressive 1: springs of 200 / 300 / 500 kN/m stages (knees at -0.2 and -0.3 m)
 * whose static deflections (-0.246 m front, -0.214 m rear) lie in the 300 kN/m stage:
 * the tangent slope there is the textbook's k. progressive 2: bump stops of 1 MN/m in
 * compression, none in extension, just touching at equilibrium (initial deflection 0,
 * bump stops reset): a kink at the equilibrium, so the mean, 0.5 MN/m, adds to k. */
static void check_modes(double c3, double c4, vs_linear_damping d, const char *label, int progressive)
{
    const double k = progressive == 1 ? 3.0e5 : progressive == 2 ? 7.0e5 : 2.0e5, ct = 1500;
    double kt[2];
    vs_vehicle v = half_car(2.0e5, c3, c4, ct, kt);
    if (progressive == 2)
        for (int i = 0; i < 2; i++) {
            double x[6] = {-0.3, -0.2, -0.1, 0.1, 0.2, 0.3}, c[6] = {1e6, 1e6, 1e6, 0, 0, 0};
            vs_error err;
            CHECK(vs_charac_init(&v.axle[i].bumpstop.ch, x, c, "bump stop", &err) == VS_OK);
            v.axle[i].bumpstop.initial = 0;
        }
    if (progressive == 1)
        for (int i = 0; i < 2; i++) {
            double x[6] = {-0.5, -0.3, -0.2, 0.1, 0.2, 0.3}, c[6] = {5e5, 3e5, 2e5, 2e5, 2e5, 2e5};
            vs_error err;
            CHECK(vs_charac_init(&v.axle[i].spring.ch, x, c, "spring", &err) == VS_OK);
        }
    double c = d == VS_LINEAR_COMPRESSION ? c3 : d == VS_LINEAR_REBOUND ? c4 : 0.5 * (c3 + c4);
    double complex lam[4];
    int m = textbook_eigenvalues(&v, k, c, kt, ct, lam);
    CHECK(m == 4);

    vs_linear_options o;
    vs_linear_options_default(&o);
    o.equilibrium = VS_EQ_RESET; /* arms horizontal at equilibrium */
    o.damping = d;
    static vs_linear lin;
    vs_error err;
    CHECK(vs_linearise(&v, &o, &lin, &err) == VS_OK);
    for (int j = 0; j < lin.n_dof; j++) /* the prescribed position, as intended */
        CHECK_NEAR(lin.equilibrium.q[j], 0.0, 1e-9);
    CHECK(lin.n_kinks == (progressive == 2 ? 2 : 0)); /* the touching bump stops, said */
    for (int j = 0; j < lin.n_kinks; j++) {
        printf("%s: %s\n", label, lin.kinks[j]);
        CHECK_CONTAINS(lin.kinks[j], "bumpstop");
    }
    vs_mode osc[VS_LINEAR_MAX_STATES], real[VS_LINEAR_MAX_STATES];
    int n_osc, n_real;
    CHECK(vs_linear_modes(&lin, osc, &n_osc, real, &n_real, &err) == VS_OK);
    CHECK(n_osc == 4);
    for (int j = 0; j < m && j < n_osc; j++) {
        double f = cabs(lam[j]) / (2 * PI), z = -creal(lam[j]) / cabs(lam[j]);
        printf("%s mode %d: textbook %.5f Hz zeta %.5f, linearised %.5f Hz zeta %.5f "
               "(%+.1e %%, %+.1e %%), dominant DOF %d\n", label, j + 1, f, z, osc[j].frequency,
               osc[j].damping, 100 * (osc[j].frequency / f - 1), 100 * (osc[j].damping / z - 1),
               osc[j].dominant);
        CHECK_REL(osc[j].frequency, f, 1e-3);
        CHECK_REL(osc[j].damping, z, 1e-3);
    }
    /* named by the dominant motion: two body modes then the wheel hops */
    CHECK(osc[0].dominant <= 1 && osc[1].dominant <= 1 && osc[0].dominant != osc[1].dominant);
    CHECK(osc[2].dominant >= 2 && osc[3].dominant >= 2 && osc[2].dominant != osc[3].dominant);
}

/* Least-squares phasor of x at angular frequency w over samples k0..k1: x ≈ Re(X e^{jwt}). */
static double complex phasor(const double *x, const double *t, size_t k0, size_t k1, double w)
{
    double s[3][3] = {{0}}, r[3] = {0};
    for (size_t k = k0; k < k1; k++) {
        double b[3] = {cos(w * t[k]), sin(w * t[k]), 1};
        for (int i = 0; i < 3; i++) {
            r[i] += b[i] * x[k];
            for (int j = 0; j < 3; j++)
                s[i][j] += b[i] * b[j];
        }
    }
    /* solve the 3x3 normal equations (Cramer) */
    double det = s[0][0] * (s[1][1] * s[2][2] - s[1][2] * s[2][1]) -
                 s[0][1] * (s[1][0] * s[2][2] - s[1][2] * s[2][0]) +
                 s[0][2] * (s[1][0] * s[2][1] - s[1][1] * s[2][0]);
    double a = (r[0] * (s[1][1] * s[2][2] - s[1][2] * s[2][1]) -
                s[0][1] * (r[1] * s[2][2] - s[1][2] * r[2]) +
                s[0][2] * (r[1] * s[2][1] - s[1][1] * r[2])) / det;
    double b = (s[0][0] * (r[1] * s[2][2] - s[1][2] * r[2]) -
                r[0] * (s[1][0] * s[2][2] - s[1][2] * s[2][0]) +
                s[0][2] * (s[1][0] * r[2] - r[1] * s[2][0])) / det;
    return a - I * b; /* a cos + b sin = Re((a − jb) e^{jwt}) */
}

static void check_frf_against_simulation(const vs_vehicle *vp, const char *label)
{
    const double speed = 10.0, amp = 1e-3, lead = 5.0;
    const vs_vehicle v = *vp;
    static vs_linear lin;
    vs_error err;
    vs_linear_options o;
    vs_linear_options_default(&o);
    CHECK(vs_linearise(&v, &o, &lin, &err) == VS_OK);
    const double freqs[5] = {0.7, 1.6, 3.5, 8.0, 14.0};
    const char *outputs[3] = {"cg.az", "axle2.damper_force", "wheel1.force"};
    for (int fi = 0; fi < 5; fi++) {
        double f = freqs[fi], wl = speed / f, w = 2 * PI * f;
        /* 40 s to settle (the pitch mode, ζ ≈ 0.06 at 0.54 Hz, decays by e^-8) then 10 cycles */
        double settle = 40.0, t_end = settle + 10.0 / f + 0.5;
        vs_profile p = {0};
        CHECK(vs_road_sine(lead, amp, wl, ceil((t_end * speed) / wl) + 2, 5.0, &p, &err) == VS_OK);
        vs_route *route;
        CHECK(vs_route_new(p.x, p.y, p.n, VS_ROUTE_REFUSE, "sine", &route, &err) == VS_OK);
        vs_profile_free(&p);
        vs_sim_options so;
        vs_sim_options_default(&so);
        so.speed = speed;
        so.dt = 2.5e-4;
        so.output_dt = 1e-3;
        so.t_end = t_end + lead / speed + 2.0;
        vs_run *run;
        CHECK(vs_simulate(&v, route, &so, &run, &err) == VS_OK);
        /* the road under the front wheel: amp·sin(2π(x − lead)/λ), x = x_c + v·t */
        double *t = malloc(run->n_out * sizeof *t), *r = malloc(run->n_out * sizeof *r);
        for (size_t s = 0; s < run->n_out; s++) {
            t[s] = (double)s * so.output_dt;
            r[s] = amp * sin(2 * PI * (lin.contact_x[0] + speed * t[s] - lead) / wl);
        }
        size_t k0 = (size_t)((lead / speed + settle) / so.output_dt);
        size_t k1 = k0 + (size_t)llround(10.0 / f / so.output_dt);
        CHECK(k1 <= run->n_out);
        double complex R = phasor(r, t, k0, k1, w);
        for (int oi = 0; oi < 3; oi++) {
            int ch = vs_run_channel_index(run, outputs[oi]);
            double complex Y = phasor(vs_run_channel(run, ch), t, k0, k1, w), Hs = Y / R;
            double re, im;
            CHECK(vs_linear_frf(&lin, vs_linear_output_index(&lin, outputs[oi]), speed, f, &re,
                                &im, &err) == VS_OK);
            double complex Hl = re + I * im;
            double dphase = carg(Hl / Hs) * 180 / PI;
            printf("frf %s, %-20s %5.1f Hz: simulated |H| %.6g, linear %.6g (%+.4f %%), phase "
                   "difference %+.4f deg\n", label, outputs[oi], f, cabs(Hs), cabs(Hl),
                   100 * (cabs(Hl) / cabs(Hs) - 1), dphase);
            CHECK_REL(cabs(Hl), cabs(Hs), 0.01);
            CHECK(fabs(dphase) < 1.0);
        }
        free(t);
        free(r);
        vs_run_free(run);
        vs_route_free(route);
    }
}

/* ISO 8608 road of one period `length` repeated twice (faded in over its
 * first 20 m) after a 10 m lead-in: the second period gives the periodic
 * steady state, whose mean square is the harmonic sum exactly. */
static vs_route *periodic_iso_road(double length, uint64_t seed, vs_error *err)
{
    vs_iso8608 prm = {.gd_n0 = 256e-6, .length = length, .dx = 0.02, .n_min = VS_ISO8608_N_LOW,
                      .n_max = VS_ISO8608_N_HIGH, .fade = 1, .lead_in = 0, .run_out = 0,
                      .seed = seed};
    vs_profile field = {0};
    if (vs_road_iso8608_field(&prm, &field, err) != VS_OK)
        return NULL;
    size_t n = 2 * field.n + 1, lead = 500;
    double *x = malloc((n + lead) * sizeof *x), *y = malloc((n + lead) * sizeof *y);
    double dx = length / (double)field.n;
    for (size_t k = 0; k < lead; k++) {
        x[k] = 10.0 * (double)k / (double)lead;
        y[k] = 0;
    }
    for (size_t k = 0; k < n; k++) {
        double s = (double)k * dx, w = s < 20 ? 0.5 * (1 - cos(PI * s / 20)) : 1;
        x[lead + k] = 10.0 + s;
        y[lead + k] = w * field.y[k % field.n];
    }
    vs_route *route = NULL;
    vs_route_new(x, y, n + lead, VS_ROUTE_REFUSE, "iso", &route, err);
    free(x);
    free(y);
    vs_profile_free(&field);
    return route;
}

static void check_spectral_rms(void)
{
    const double speed = 40 / 3.6, length = 1000;
    vs_vehicle v;
    static vs_linear lin;
    vs_error err;
    standard_half_car(&v, &lin);
    vs_road_psd psd = {.gd_n0 = 256e-6, .n0 = 0.1, .w = 2};
    const char *outputs[2] = {"cg.az", "axle1.deflection"};
    vs_weighting wt[2] = {VS_WEIGHTING_WB, VS_WEIGHTING_NONE};
    double spectral[2];
    for (int oi = 0; oi < 2; oi++)
        CHECK(vs_linear_ride(&lin, vs_linear_output_index(&lin, outputs[oi]), speed, &psd, wt[oi],
                             VS_ISO8608_N_LOW, VS_ISO8608_N_HIGH, 2000, NULL, &spectral[oi],
                             &err) == VS_OK);
    for (uint64_t seed = 1; seed <= 3; seed++) {
        vs_route *route = periodic_iso_road(length, seed, &err);
        CHECK(route != NULL);
        if (!route)
            return;
        vs_sim_options so;
        vs_sim_options_default(&so);
        so.speed = speed;
        so.dt = 1e-3;
        so.output_dt = 5e-3;
        double t1 = (10 + length) / speed, t2 = (10 + 2 * length) / speed;
        so.t_end = t2 + 0.1;
        vs_run *run;
        CHECK(vs_simulate(&v, route, &so, &run, &err) == VS_OK);
        CHECK(run->t_airborne[0] == 0 && run->t_airborne[1] == 0);
        size_t k1 = (size_t)llround(t1 / so.output_dt), k2 = (size_t)llround(t2 / so.output_dt);
        for (int oi = 0; oi < 2; oi++) {
            const double *x = vs_run_channel(run, vs_run_channel_index(run, outputs[oi]));
            double *wx = malloc(run->n_out * sizeof *wx), mean = 0, ms = 0;
            CHECK(vs_weight(x, run->n_out, so.output_dt, wt[oi], wx, &err) == VS_OK);
            for (size_t s = k1; s < k2; s++)
                mean += wx[s] / (double)(k2 - k1);
            for (size_t s = k1; s < k2; s++)
                ms += (wx[s] - mean) * (wx[s] - mean) / (double)(k2 - k1);
            printf("spectral rms %-18s seed %d: time domain %.6g, spectral %.6g (%+.3f %%)\n",
                   outputs[oi], (int)seed, sqrt(ms), spectral[oi],
                   100 * (spectral[oi] / sqrt(ms) - 1));
            CHECK_REL(spectral[oi], sqrt(ms), 0.03);
            free(wx);
        }
        vs_run_free(run);
        vs_route_free(route);
    }
}

/* Damping ratio from the logarithmic decrement of successive maxima of x
 * (sampled every dt), and the damped frequency from the maxima's times. */
static double log_decrement_damping(const double *x, size_t n, double dt, int *peaks, double *fd)
{
    double first = 0, last = 0, t_first = 0, t_last = 0;
    int count = 0;
    for (size_t k = 1; k + 1 < n; k++)
        if (x[k] > x[k - 1] && x[k] >= x[k + 1] && x[k] > 0) {
            /* parabolic interpolation of the peak's value and time */
            double a = x[k - 1], b = x[k], c = x[k + 1], den = a - 2 * b + c;
            double peak = den != 0 ? b - 0.125 * (a - c) * (a - c) / den : b;
            double t = ((double)k + (den != 0 ? 0.5 * (a - c) / den : 0)) * dt;
            if (count == 0) {
                first = peak;
                t_first = t;
            }
            last = peak;
            t_last = t;
            count++;
            if (last < 1e-3 * first)
                break;
        }
    *peaks = count;
    *fd = (count - 1) / (t_last - t_first);
    double delta = log(first / last) / (count - 1);
    return delta / sqrt(4 * PI * PI + delta * delta);
}

/* Every oscillatory mode: simulate the free decay started exactly in it, compare. */
static void check_free_decay(const vs_vehicle *v, const char *label)
{
    static vs_linear lin;
    vs_error err;
    vs_linear_options o;
    vs_linear_options_default(&o);
    CHECK(vs_linearise(v, &o, &lin, &err) == VS_OK);
    vs_mode osc[VS_LINEAR_MAX_STATES], real[VS_LINEAR_MAX_STATES];
    int n_osc, n_real;
    CHECK(vs_linear_modes(&lin, osc, &n_osc, real, &n_real, &err) == VS_OK);
    CHECK(n_osc == lin.n_dof);
    for (int j = 0; j < n_osc; j++) {
        const vs_mode *md = &osc[j];
        vs_sim_options so;
        vs_sim_options_default(&so);
        so.speed = 0;
        so.dt = 2e-5;
        so.output_dt = 2e-5;
        so.t_end = 6 / md->damped_frequency;
        /* the mode's real solution Re(ε·v·e^{λt}) at t = 0 (linear dampers) */
        double scale = 1e-4;
        for (int k = 0; k < lin.n_dof; k++) {
            so.q0[k] = scale * md->vec_re[k];
            so.qd0[k] = scale * md->vec_re[lin.n_dof + k];
        }
        vs_run *run;
        CHECK(vs_simulate(v, NULL, &so, &run, &err) == VS_OK);
        const double *x = vs_run_channel(run, vs_run_channel_index(run, lin.state_names[md->dominant]));
        double *dx = malloc(run->n_out * sizeof *dx);
        for (size_t s = 0; s < run->n_out; s++)
            dx[s] = x[s] - run->equilibrium.q[md->dominant];
        int peaks;
        double fd, z = log_decrement_damping(dx, run->n_out, so.output_dt, &peaks, &fd);
        printf("free decay, %s, mode %d (%.4f Hz): log decrement zeta %.5f, damped %.5f Hz over %d "
               "peaks; modes %.5f, %.5f Hz (%+.3f %%, %+.3f %%)\n", label, j + 1, md->frequency, z,
               fd, peaks, md->damping, md->damped_frequency, 100 * (md->damping / z - 1),
               100 * (md->damped_frequency / fd - 1));
        CHECK(peaks >= 3);
        CHECK_REL(md->damping, z, 0.01);
        CHECK_REL(md->damped_frequency, fd, 0.001);
        free(dx);
        vs_run_free(run);
    }
}

static void check_errors(void)
{
    vs_vehicle v;
    static vs_linear lin;
    vs_error err;
    standard_half_car(&v, &lin);
    double re, im;
    CHECK(vs_linear_frf(&lin, 0, 0.0, 1.0, &re, &im, &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "speed = 0");
    CHECK(vs_linear_frf(&lin, lin.n_outputs, 10.0, 1.0, &re, &im, &err) == VS_ERR_INPUT);
    vs_linear_damping d;
    CHECK(vs_linear_damping_parse("rebond", &d, &err) == VS_ERR_INPUT);
    CHECK_CONTAINS(err.message, "rebond");
    /* the state matrix's kinematic rows are the identity */
    const int ns = lin.n_states;
    for (int r = 0; r < lin.n_dof; r++)
        for (int c = 0; c < ns; c++)
            CHECK_NEAR(lin.a[r * ns + c], c == r + lin.n_dof ? 1.0 : 0.0, 1e-9);
    /* the tyre channels see their own road input with gain -1 */
    int kd = vs_linear_output_index(&lin, "wheel2.tyre_deflection");
    int kr = vs_linear_output_index(&lin, "wheel2.tyre_rate");
    CHECK_NEAR(lin.d_height[kd * lin.n_axles + 1], -1.0, 1e-6);
    CHECK_NEAR(lin.d_rate[kr * lin.n_axles + 1], -1.0, 1e-12);
    CHECK_NEAR(lin.d_height[kd * lin.n_axles + 0], 0.0, 1e-9);
}

int main(void)
{
    check_modes(8000, 8000, VS_LINEAR_MEAN, "symmetric damper", 0);
    check_modes(4000, 12000, VS_LINEAR_MEAN, "mean slope", 0);
    check_modes(4000, 12000, VS_LINEAR_COMPRESSION, "compression slope", 0);
    check_modes(4000, 12000, VS_LINEAR_REBOUND, "rebound slope", 0);
    check_modes(8000, 8000, VS_LINEAR_MEAN, "progressive spring", 1);
    check_modes(8000, 8000, VS_LINEAR_MEAN, "touching bump stop", 2);
    check_errors();
    check_spectral_rms();
    vs_vehicle v;
    static vs_linear lin;
    standard_half_car(&v, &lin);
    check_free_decay(&v, "half car");
    /* leading arms inclined 0.12 m, unequal axle loads: a pitched equilibrium, arms
     * not horizontal, gravity and preloads acting through the geometry */
    vs_vehicle w = test_vehicle(2, 2.0e5, 8000, 1.2e6, -0.6, 0.12);
    for (int i = 0; i < 2; i++)
        vs_charac_linear(&w.axle[i].tyre.damping, 1500, 3.0, NULL);
    check_free_decay(&w, "inclined leading arms");
    check_frf_against_simulation(&v, "half car");
    check_frf_against_simulation(&w, "inclined leading arms");
    return check_summary("test_linear");
}
