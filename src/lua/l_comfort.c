/* l_comfort.c — Lua binding of ride comfort and spectra (comfort.h, spectrum.h).
 *
 *   core.comfort.weight(samples, dt, w)          -> weighted samples
 *   core.comfort.rms / vdv / crest / peak (samples, dt [, w])
 *   core.comfort.mtvv(samples, dt [, w [, { tau = 1, integration = "exponential"|"linear" }]])
 *   core.comfort.running_rms(samples, dt [, w [, opts]]) -> array
 *   core.comfort.evdv(samples, dt [, w])  or  evdv(rms, duration)
 *   core.comfort.vdv_exposure(vdv, t1 [, t0 = 14400])
 *   core.comfort.combine{ v1, v2, ... }
 *   core.comfort.response(w, f | {f...}) -> |W|, phase (rad) (numbers or tables)
 *   core.comfort.weightings() -> { "Wb", ... }
 *   core.spectrum.amplitude(samples, dt [, { window = "none"|"hann", detrend = "none"|"mean" }])
 *   core.spectrum.psd(samples, dt [, { segment =, overlap = 0.5, window = "hann", detrend = "mean" }])
 *     -> { f = {...}, value = {...}, df =, enbw =, segment =, overlap =, averages =, window = }
 * w is a weighting name or nil/"none" (no weighting). Errors name the
 * function and the argument, at the user's line. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "comfort.h"
#include "spectrum.h"
#include "vs_lua.h"

static double check_number_arg(lua_State *L, int arg, const char *fname, const char *what)
{
    int isnum;
    double v = lua_tonumberx(L, arg, &isnum);
    if (!isnum)
        vs_lua_argerror_in(L, arg, fname, "%s: number expected, got %s", what,
                           luaL_typename(L, arg));
    return v;
}

static vs_weighting check_weighting(lua_State *L, int arg, const char *fname)
{
    if (lua_isnoneornil(L, arg))
        return VS_WEIGHTING_NONE;
    if (lua_type(L, arg) != LUA_TSTRING)
        vs_lua_argerror_in(L, arg, fname, "weighting: name expected, got %s",
                           luaL_typename(L, arg));
    vs_weighting w;
    vs_error err;
    if (vs_weighting_parse(vs_lua_check_text(L, arg, "weighting"), &w, &err) != VS_OK)
        vs_lua_argerror_in(L, arg, fname, "%s", err.message);
    return w;
}

static int raise_in(lua_State *L, const char *fname, vs_error *err)
{
    vs_error_prefix(err, "%s: ", fname);
    return vs_lua_raise(L, err);
}

/* samples (arg 1), dt (arg 2), checked; the buffer is pushed as a userdata. */
static double *check_record(lua_State *L, const char *fname, size_t *n, double *dt)
{
    lua_settop(L, 4); /* samples, dt, w, opts: the buffer goes above them */
    char what[64];
    snprintf(what, sizeof what, "%s: samples", fname);
    double *x = vs_lua_check_array(L, 1, n, what);
    *dt = check_number_arg(L, 2, fname, "dt");
    vs_error err;
    if (vs_comfort_check(x, *n, *dt, &err) != VS_OK)
        raise_in(L, fname, &err);
    return x;
}

/* Weighted copy of the record (a userdata on the stack). */
static double *weighted_record(lua_State *L, const char *fname, size_t *n, double *dt)
{
    double *x = check_record(L, fname, n, dt);
    vs_weighting w = check_weighting(L, 3, fname);
    vs_error err;
    if (vs_weight(x, *n, *dt, w, x, &err) != VS_OK)
        raise_in(L, fname, &err);
    return x;
}

static int l_weight(lua_State *L)
{
    size_t n;
    double dt;
    if (lua_isnoneornil(L, 3))
        return vs_lua_argerror_in(L, 3, "weight", "weighting: name expected, got no value; "
                                  "use Wb, Wk, Wd, Wc, We, Wj, Wf or none");
    double *a = weighted_record(L, "weight", &n, &dt);
    vs_lua_push_array(L, a, n);
    return 1;
}

/* A measure of the weighted record a[0..n): finite, or an error saying why (a
 * record of 1e100 m/s² overflows a VDV's fourth powers; a zero record has no
 * crest factor) — never a NaN or inf handed back as a number. */
static int push_measure(lua_State *L, const char *fname, double value, const double *a, size_t n)
{
    if (isfinite(value)) {
        lua_pushnumber(L, value);
        return 1;
    }
    double peak = vs_comfort_peak(a, n);
    char msg[200];
    if (peak == 0)
        snprintf(msg, sizeof msg, "%s: the (weighted) signal is zero everywhere: %s is undefined",
                 fname, fname);
    else
        snprintf(msg, sizeof msg, "%s: the result overflows a double (the weighted signal reaches "
                 "%g): give the samples in sensible units", fname, peak);
    return vs_lua_error(L, "%s", msg);
}

static int l_rms(lua_State *L)
{
    size_t n;
    double dt, *a = weighted_record(L, "rms", &n, &dt);
    return push_measure(L, "rms", vs_comfort_rms(a, n), a, n);
}

static int l_vdv(lua_State *L)
{
    size_t n;
    double dt, *a = weighted_record(L, "vdv", &n, &dt);
    return push_measure(L, "vdv", vs_comfort_vdv(a, n, dt), a, n);
}

static int l_crest(lua_State *L)
{
    size_t n;
    double dt, *a = weighted_record(L, "crest", &n, &dt);
    return push_measure(L, "crest", vs_comfort_crest(a, n), a, n);
}

static int l_peak(lua_State *L)
{
    size_t n;
    double dt, *a = weighted_record(L, "peak", &n, &dt);
    return push_measure(L, "peak", vs_comfort_peak(a, n), a, n);
}

static void running_options(lua_State *L, int arg, const char *fname, double *tau, vs_running *kind)
{
    *tau = 1.0;
    *kind = VS_RUNNING_EXPONENTIAL;
    if (lua_isnoneornil(L, arg))
        return;
    if (!lua_istable(L, arg))
        vs_lua_argerror_in(L, arg, fname, "options: table expected, got %s",
                           luaL_typename(L, arg));
    *tau = vs_lua_opt_number_field(L, arg, "tau", 1.0, fname);
    int t = lua_getfield(L, arg, "integration");
    if (t != LUA_TNIL) {
        const char *s = t == LUA_TSTRING ? vs_lua_check_text(L, -1, "integration") : NULL;
        if (t == LUA_TSTRING && strcmp(s, "exponential") == 0)
            *kind = VS_RUNNING_EXPONENTIAL;
        else if (t == LUA_TSTRING && strcmp(s, "linear") == 0)
            *kind = VS_RUNNING_LINEAR;
        else
            vs_lua_error(L, "%s: option integration = %s: use \"exponential\" or \"linear\"", fname,
                         t == LUA_TSTRING ? s : luaL_typename(L, -1));
    }
    lua_pop(L, 1);
}

static int running(lua_State *L, const char *fname, int whole)
{
    size_t n;
    double dt, tau;
    vs_running kind;
    running_options(L, 4, fname, &tau, &kind);
    double *a = weighted_record(L, fname, &n, &dt);
    vs_error err;
    if (!whole) {
        double m;
        if (vs_comfort_mtvv(a, n, dt, tau, kind, &m, &err) != VS_OK)
            return raise_in(L, fname, &err);
        lua_pushnumber(L, m);
        return 1;
    }
    double *r = lua_newuserdatauv(L, n * sizeof *r, 0);
    if (vs_comfort_running_rms(a, n, dt, tau, kind, r, &err) != VS_OK)
        return raise_in(L, fname, &err);
    vs_lua_push_array(L, r, n);
    return 1;
}

static int l_mtvv(lua_State *L) { return running(L, "mtvv", 0); }
static int l_running_rms(lua_State *L) { return running(L, "running_rms", 1); }

static int l_evdv(lua_State *L)
{
    if (lua_type(L, 1) == LUA_TNUMBER) {
        double rms = lua_tonumber(L, 1), T = check_number_arg(L, 2, "evdv", "duration");
        if (!(rms >= 0.0) || !isfinite(rms))
            return vs_lua_argerror_in(L, 1, "evdv", "rms = %f must be >= 0", rms);
        if (!(T > 0.0) || !isfinite(T))
            return vs_lua_argerror_in(L, 2, "evdv", "duration = %f must be > 0 s", T);
        lua_pushnumber(L, vs_comfort_evdv(rms, T));
        return 1;
    }
    size_t n;
    double dt, *a = weighted_record(L, "evdv", &n, &dt);
    lua_pushnumber(L, vs_comfort_evdv(vs_comfort_rms(a, n), (double)n * dt));
    return 1;
}

static int l_vdv_exposure(lua_State *L)
{
    double vdv = check_number_arg(L, 1, "vdv_exposure", "vdv");
    double t1 = check_number_arg(L, 2, "vdv_exposure", "t1");
    double t0 = lua_isnoneornil(L, 3) ? VS_COMFORT_4H : check_number_arg(L, 3, "vdv_exposure", "t0");
    double out;
    vs_error err;
    if (vs_comfort_vdv_exposure(vdv, t1, t0, &out, &err) != VS_OK)
        return raise_in(L, "vdv_exposure", &err);
    lua_pushnumber(L, out);
    return 1;
}

static int l_combine(lua_State *L)
{
    size_t n;
    lua_settop(L, 1);
    double *v = vs_lua_check_array(L, 1, &n, "combine: values"), out;
    vs_error err;
    if (vs_comfort_combine(v, n, &out, &err) != VS_OK)
        return vs_lua_raise(L, &err);
    lua_pushnumber(L, out);
    return 1;
}

static int l_response(lua_State *L)
{
    if (lua_isnoneornil(L, 1))
        return vs_lua_argerror_in(L, 1, "response", "weighting: name expected, got no value");
    vs_weighting w = check_weighting(L, 1, "response");
    if (lua_istable(L, 2)) {
        size_t n;
        lua_settop(L, 2);
        double *f = vs_lua_check_array(L, 2, &n, "response: f");
        lua_createtable(L, (int)n, 0);
        lua_createtable(L, (int)n, 0);
        for (size_t i = 0; i < n; i++) {
            lua_pushnumber(L, vs_weighting_magnitude(w, f[i]));
            lua_rawseti(L, -3, (lua_Integer)i + 1);
            lua_pushnumber(L, vs_weighting_phase(w, f[i]));
            lua_rawseti(L, -2, (lua_Integer)i + 1);
        }
        return 2;
    }
    double f = check_number_arg(L, 2, "response", "f");
    lua_pushnumber(L, vs_weighting_magnitude(w, f));
    lua_pushnumber(L, vs_weighting_phase(w, f));
    return 2;
}

static int l_weightings(lua_State *L)
{
    lua_createtable(L, VS_WEIGHTING_COUNT - 1, 0);
    for (int i = 1; i < VS_WEIGHTING_COUNT; i++) {
        lua_pushstring(L, vs_weighting_name((vs_weighting)i));
        lua_rawseti(L, -2, i);
    }
    return 1;
}

/* ---- spectra ---------------------------------------------------------------- */

static const char *string_option(lua_State *L, int arg, const char *key, const char *dflt,
                                 const char *fname)
{
    if (lua_isnoneornil(L, arg))
        return dflt;
    int t = lua_getfield(L, arg, key);
    const char *s = dflt;
    if (t == LUA_TSTRING)
        s = vs_lua_check_text(L, -1, key); /* the options table keeps it alive */
    else if (t != LUA_TNIL)
        vs_lua_error(L, "%s: option '%s' must be a string, got %s", fname, key, luaL_typename(L, -1));
    lua_pop(L, 1);
    return s;
}

static void spectrum_options(lua_State *L, const char *fname, const char *window_dflt,
                             const char *detrend_dflt, vs_window *window, int *remove_mean)
{
    if (!lua_isnoneornil(L, 3) && !lua_istable(L, 3))
        vs_lua_argerror_in(L, 3, fname, "options: table expected, got %s", luaL_typename(L, 3));
    vs_error err;
    if (vs_window_parse(string_option(L, 3, "window", window_dflt, fname), window, &err) != VS_OK)
        raise_in(L, fname, &err);
    const char *d = string_option(L, 3, "detrend", detrend_dflt, fname);
    if (strcmp(d, "none") != 0 && strcmp(d, "mean") != 0)
        vs_lua_error(L, "%s: detrend = '%s': use \"none\" or \"mean\"", fname, d);
    *remove_mean = strcmp(d, "mean") == 0;
}

static int push_spectrum(lua_State *L, vs_spectrum *s)
{
    lua_createtable(L, 0, 8);
    vs_lua_push_array(L, s->f, s->count);
    lua_setfield(L, -2, "f");
    vs_lua_push_array(L, s->value, s->count);
    lua_setfield(L, -2, "value");
    lua_pushnumber(L, s->df);
    lua_setfield(L, -2, "df");
    lua_pushnumber(L, s->enbw);
    lua_setfield(L, -2, "enbw");
    lua_pushinteger(L, (lua_Integer)s->segment);
    lua_setfield(L, -2, "segment");
    lua_pushinteger(L, (lua_Integer)s->overlap);
    lua_setfield(L, -2, "overlap");
    lua_pushinteger(L, (lua_Integer)s->averages);
    lua_setfield(L, -2, "averages");
    lua_pushstring(L, vs_window_name(s->window));
    lua_setfield(L, -2, "window");
    vs_spectrum_free(s);
    return 1;
}

static double *spectrum_record(lua_State *L, const char *fname, size_t *n, double *dt)
{
    lua_settop(L, 3); /* samples, dt, opts: the buffer goes above them */
    char what[64];
    snprintf(what, sizeof what, "%s: samples", fname);
    double *x = vs_lua_check_array(L, 1, n, what);
    *dt = check_number_arg(L, 2, fname, "dt");
    return x;
}

static int l_amplitude(lua_State *L)
{
    size_t n;
    double dt, *x = spectrum_record(L, "amplitude", &n, &dt);
    vs_window window;
    int remove_mean;
    spectrum_options(L, "amplitude", "none", "none", &window, &remove_mean);
    vs_spectrum s;
    vs_error err;
    if (vs_spectrum_amplitude(x, n, dt, window, remove_mean, &s, &err) != VS_OK)
        return raise_in(L, "amplitude", &err);
    return push_spectrum(L, &s);
}

static int l_psd(lua_State *L)
{
    size_t n;
    double dt, *x = spectrum_record(L, "psd", &n, &dt);
    vs_window window;
    int remove_mean;
    spectrum_options(L, "psd", "hann", "mean", &window, &remove_mean);
    double seg = vs_lua_opt_number_field(L, 3, "segment", (double)vs_spectrum_default_segment(n), "psd");
    double overlap = vs_lua_opt_number_field(L, 3, "overlap", 0.5, "psd");
    if (!(seg >= 2.0) || seg != floor(seg) || seg > (double)n)
        return vs_lua_error(L, "psd: segment = %f must be a whole number of samples between 2 and %d",
                            seg, (int)n);
    vs_spectrum s;
    vs_error err;
    if (vs_spectrum_psd(x, n, dt, (size_t)seg, overlap, window, remove_mean, &s, &err) != VS_OK)
        return raise_in(L, "psd", &err);
    return push_spectrum(L, &s);
}

int vs_lua_open_comfort(lua_State *L)
{
    static const luaL_Reg functions[] = {
        {"weight", l_weight},       {"rms", l_rms},
        {"vdv", l_vdv},             {"crest", l_crest},
        {"peak", l_peak},           {"mtvv", l_mtvv},
        {"running_rms", l_running_rms}, {"evdv", l_evdv},
        {"vdv_exposure", l_vdv_exposure}, {"combine", l_combine},
        {"response", l_response},   {"weightings", l_weightings},
        {NULL, NULL}};
    lua_newtable(L);
    luaL_setfuncs(L, functions, 0);
    return 1;
}

int vs_lua_open_spectrum(lua_State *L)
{
    static const luaL_Reg functions[] = {{"amplitude", l_amplitude}, {"psd", l_psd}, {NULL, NULL}};
    lua_newtable(L);
    luaL_setfuncs(L, functions, 0);
    return 1;
}
