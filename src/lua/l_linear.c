/* l_linear.c — Lua binding of the linearised vehicle (linear.h):
 *
 *   core.linear.linearise(vehicle [, { equilibrium =, wheel_equation =, damping = }]) -> lin
 *   lin:matrices() -> { a =, b_height =, b_rate =, c =, d_height =, d_rate = (row tables),
 *                       states =, outputs =, y0 =, contact_x =, kinks = { "..." } }
 *   lin:modes() -> oscillatory, overdamped (lists of { re, im, frequency, damped_frequency,
 *                  damping, dominant (1-based DOF), shape = {...}, phase = {...} } by DOF)
 *   lin:dofs() -> { "cg.z", "pitch.angle", "wheel1.z", ... }
 *   lin:frf(output, speed m/s, { f1, f2, ... }) -> real, imag
 *   lin:ride(output, speed m/s, road, weighting, n_low, n_high, count) -> f, psd, rms
 *     road: { gd =, n0 =, w = } or { n = {...}, g = {...} } (m³ against cycle/m)
 *   core.linear.class_gd("C") -> G_d(n0) (m³);  core.linear.evdv(rms, duration)
 * The friendly face (km/h, names, printing, plots) is lua/vehsim/linear.lua. */
#include <stdlib.h>
#include <string.h>

#include "comfort.h"
#include "linear.h"
#include "road_gen.h"
#include "vs_lua.h"

#define VS_LINEAR_MT "vehsim.linear"

static vs_linear *check_linear(lua_State *L, int index)
{
    return vs_lua_check_udata(L, index, VS_LINEAR_MT);
}

static const char *const linearise_options[] = {"equilibrium", "wheel_equation", "damping", NULL};

static int l_linearise(lua_State *L)
{
    const vs_vehicle *v = vs_lua_check_vehicle(L, 1);
    vs_linear_options o;
    vs_linear_options_default(&o);
    vs_error err;
    if (!lua_isnoneornil(L, 2)) {
        vs_lua_check_table(L, 2);
        vs_lua_check_keys(L, 2, "linearise", "option", linearise_options);
        if (lua_getfield(L, 2, "equilibrium") != LUA_TNIL &&
            vs_equilibrium_option_parse(vs_lua_check_string(L, -1), &o.equilibrium, &err) != VS_OK)
            return vs_lua_raise(L, &err);
        if (lua_getfield(L, 2, "damping") != LUA_TNIL &&
            vs_linear_damping_parse(vs_lua_check_string(L, -1), &o.damping, &err) != VS_OK)
            return vs_lua_raise(L, &err);
        if (lua_getfield(L, 2, "wheel_equation") != LUA_TNIL) {
            const char *w = vs_lua_check_string(L, -1);
            if (strcmp(w, "thesis") == 0)
                o.wheel_equation = VS_WHEEL_THESIS;
            else if (strcmp(w, "corrected") != 0)
                return vs_lua_error(L, "linearise: wheel_equation = \"%s\": expected \"corrected\" "
                                    "or \"thesis\"", w);
        }
        lua_pop(L, 3);
    }
    vs_linear *lin = lua_newuserdatauv(L, sizeof *lin, 0);
    luaL_setmetatable(L, VS_LINEAR_MT);
    if (vs_linearise(v, &o, lin, &err) != VS_OK)
        return vs_lua_raise(L, &err);
    return 1;
}

/* Push rows × cols (row-major) as a table of row tables. */
static void push_matrix(lua_State *L, const double *m, int rows, int cols)
{
    lua_createtable(L, rows, 0);
    for (int r = 0; r < rows; r++) {
        vs_lua_push_array(L, m + (size_t)r * (size_t)cols, (size_t)cols);
        lua_rawseti(L, -2, r + 1);
    }
}

static void push_names(lua_State *L, const char (*names)[VS_CHANNEL_NAME_MAX], int n)
{
    lua_createtable(L, n, 0);
    for (int k = 0; k < n; k++) {
        lua_pushstring(L, names[k]);
        lua_rawseti(L, -2, k + 1);
    }
}

static int lin_matrices(lua_State *L)
{
    const vs_linear *lin = check_linear(L, 1);
    const int ns = lin->n_states, na = lin->n_axles, no = lin->n_outputs;
    lua_createtable(L, 0, 10);
    const struct { const char *name; const double *m; int rows, cols; } mats[] = {
        {"a", lin->a, ns, ns},           {"b_height", lin->b_height, ns, na},
        {"b_rate", lin->b_rate, ns, na}, {"c", lin->c, no, ns},
        {"d_height", lin->d_height, no, na}, {"d_rate", lin->d_rate, no, na}};
    for (size_t i = 0; i < sizeof mats / sizeof *mats; i++) {
        push_matrix(L, mats[i].m, mats[i].rows, mats[i].cols);
        lua_setfield(L, -2, mats[i].name);
    }
    push_names(L, lin->state_names, ns);
    lua_setfield(L, -2, "states");
    push_names(L, lin->output_names, no);
    lua_setfield(L, -2, "outputs");
    vs_lua_push_array(L, lin->y0, (size_t)no);
    lua_setfield(L, -2, "y0");
    vs_lua_push_array(L, lin->contact_x, (size_t)na);
    lua_setfield(L, -2, "contact_x");
    lua_createtable(L, lin->n_kinks, 0);
    for (int k = 0; k < lin->n_kinks; k++) {
        lua_pushstring(L, lin->kinks[k]);
        lua_rawseti(L, -2, k + 1);
    }
    lua_setfield(L, -2, "kinks");
    return 1;
}

static int lin_dofs(lua_State *L)
{
    const vs_linear *lin = check_linear(L, 1);
    push_names(L, lin->state_names, lin->n_dof);
    return 1;
}

static void push_mode(lua_State *L, const vs_linear *lin, const vs_mode *m)
{
    lua_createtable(L, 0, 9);
    const struct { const char *k; double v; } f[] = {
        {"re", m->re}, {"im", m->im}, {"frequency", m->frequency},
        {"damped_frequency", m->damped_frequency}, {"damping", m->damping}};
    for (size_t i = 0; i < sizeof f / sizeof *f; i++) {
        lua_pushnumber(L, f[i].v);
        lua_setfield(L, -2, f[i].k);
    }
    lua_pushinteger(L, m->dominant + 1);
    lua_setfield(L, -2, "dominant");
    vs_lua_push_array(L, m->shape, (size_t)lin->n_dof);
    lua_setfield(L, -2, "shape");
    vs_lua_push_array(L, m->phase, (size_t)lin->n_dof);
    lua_setfield(L, -2, "phase");
}

static int lin_modes(lua_State *L)
{
    const vs_linear *lin = check_linear(L, 1);
    vs_mode osc[VS_LINEAR_MAX_STATES], real[VS_LINEAR_MAX_STATES];
    int n_osc, n_real;
    vs_error err;
    if (vs_linear_modes(lin, osc, &n_osc, real, &n_real, &err) != VS_OK)
        return vs_lua_raise(L, &err);
    lua_createtable(L, n_osc, 0);
    for (int j = 0; j < n_osc; j++) {
        push_mode(L, lin, &osc[j]);
        lua_rawseti(L, -2, j + 1);
    }
    lua_createtable(L, n_real, 0);
    for (int j = 0; j < n_real; j++) {
        push_mode(L, lin, &real[j]);
        lua_rawseti(L, -2, j + 1);
    }
    return 2;
}

static int output_arg(lua_State *L, const vs_linear *lin, int arg, const char *fn)
{
    const char *name = vs_lua_check_string(L, arg);
    int k = vs_linear_output_index(lin, name);
    if (k < 0)
        return vs_lua_error(L, "%s: output = \"%s\" is not a channel of this vehicle (e.g. "
                            "cg.az, pitch.acc, wheel1.force, axle1.damper_force)", fn, name);
    return k;
}

static int lin_frf(lua_State *L)
{
    const vs_linear *lin = check_linear(L, 1);
    int k = output_arg(L, lin, 2, "frf");
    double speed = vs_lua_check_number(L, 3);
    size_t n;
    double *f = vs_lua_check_array(L, 4, &n, "frequencies");
    lua_createtable(L, (int)n, 0);
    lua_createtable(L, (int)n, 0);
    vs_error err;
    for (size_t j = 0; j < n; j++) {
        double re, im;
        if (vs_linear_frf(lin, k, speed, f[j], &re, &im, &err) != VS_OK)
            return vs_lua_raise(L, &err);
        lua_pushnumber(L, re);
        lua_rawseti(L, -3, (lua_Integer)j + 1);
        lua_pushnumber(L, im);
        lua_rawseti(L, -2, (lua_Integer)j + 1);
    }
    return 2;
}

static int lin_ride(lua_State *L)
{
    const vs_linear *lin = check_linear(L, 1);
    int k = output_arg(L, lin, 2, "ride_spectrum");
    double speed = vs_lua_check_number(L, 3);
    vs_lua_check_table(L, 4);
    vs_road_psd p = {0};
    if (lua_getfield(L, 4, "n") != LUA_TNIL) {
        size_t nn, ng;
        p.n = vs_lua_check_array(L, lua_gettop(L), &nn, "road PSD n");
        lua_getfield(L, 4, "g");
        p.g = vs_lua_check_array(L, lua_gettop(L), &ng, "road PSD g");
        if (nn != ng || nn < 2)
            return vs_lua_error(L, "ride_spectrum: the road PSD table needs as many n as g "
                                "values, at least 2 (got %d and %d)", (int)nn, (int)ng);
        p.count = nn;
    } else {
        p.gd_n0 = vs_lua_opt_number_field(L, 4, "gd", 0, "road");
        p.n0 = vs_lua_opt_number_field(L, 4, "n0", VS_ISO8608_N0, "road");
        p.w = vs_lua_opt_number_field(L, 4, "w", 2, "road");
        if (!(p.gd_n0 > 0) || !(p.n0 > 0))
            return vs_lua_error(L, "ride_spectrum: road gd = %g and n0 = %g must be > 0", p.gd_n0,
                                p.n0);
    }
    vs_weighting w = VS_WEIGHTING_NONE;
    vs_error err;
    if (!lua_isnoneornil(L, 5) && vs_weighting_parse(vs_lua_check_string(L, 5), &w, &err) != VS_OK)
        return vs_lua_raise(L, &err);
    double n_low = vs_lua_opt_number(L, 6, VS_ISO8608_N_LOW), n_high = vs_lua_opt_number(L, 7, VS_ISO8608_N_HIGH);
    lua_Integer count = vs_lua_opt_integer(L, 8, 512);
    vs_ride_spectrum s;
    if (vs_linear_ride(lin, k, speed, &p, w, n_low, n_high, count > 0 ? (size_t)count : 0, &s, NULL,
                       &err) != VS_OK)
        return vs_lua_raise(L, &err);
    vs_lua_push_array(L, s.f, s.count);
    vs_lua_push_array(L, s.psd, s.count);
    lua_pushnumber(L, s.rms);
    vs_ride_spectrum_free(&s);
    return 3;
}

static int l_class_gd(lua_State *L)
{
    double gd;
    vs_error err;
    if (vs_iso8608_class_gd(vs_lua_check_string(L, 1), &gd, &err) != VS_OK)
        return vs_lua_raise(L, &err);
    lua_pushnumber(L, gd);
    return 1;
}

static int l_evdv(lua_State *L)
{
    lua_pushnumber(L, vs_comfort_evdv(vs_lua_check_number(L, 1), vs_lua_check_number(L, 2)));
    return 1;
}

int vs_lua_open_linear(lua_State *L)
{
    static const luaL_Reg methods[] = {{"matrices", lin_matrices}, {"modes", lin_modes},
                                       {"dofs", lin_dofs},         {"frf", lin_frf},
                                       {"ride", lin_ride},         {NULL, NULL}};
    static const luaL_Reg meta[] = {{NULL, NULL}};
    vs_lua_new_type(L, VS_LINEAR_MT, methods, meta);
    static const luaL_Reg functions[] = {{"linearise", l_linearise}, {"class_gd", l_class_gd},
                                         {"evdv", l_evdv}, {NULL, NULL}};
    luaL_newlib(L, functions);
    return 1;
}
