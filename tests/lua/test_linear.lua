-- vs.linearise, vs.modes, vs.frf, vs.ride_spectrum and their plots on the demo 4x4:
-- relations that hold independently of the code (static gain 1, a = −ω²z, r.m.s. ∝ √G_d,
-- a route's own PSD against its class, eVDV's formula), naming and sorting of modes,
-- the damping option, and errors that name the field and value.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"

local v = vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua")
local lin = vs.linearise(v)
T.eq(#lin.a, 8, "8 states")
T.eq(lin.states[1], "cg.z", "state names")
T.eq(lin.inputs[3], "road1.rate", "input names")
T.eq(#lin.b_height[1], 2, "one road input per wheel")
T.eq(#lin.kinks, 0, "the demo's springs, bump stops and tyres sit on no break point")
-- the kinematic rows of A: q̇ = q̇
for r = 1, 4 do for c = 1, 8 do T.near(lin.a[r][c], c == r + 4 and 1 or 0, 1e-9, "A kinematic rows") end end

-- modes: sorted, named by the dominant motion, printable
local ms = vs.modes(lin)
T.ok(#ms >= 2, "oscillatory body modes")
for i = 2, #ms do T.ok(ms[i].frequency >= ms[i - 1].frequency, "sorted by frequency") end
local names = {}
for _, m in ipairs(ms) do
  names[m.name] = true
  T.near(m.shape[m.dominant], 1, 1e-12, "shape normalised on the dominant DOF")
  T.rel(m.damped_frequency, m.frequency * math.sqrt(1 - m.damping ^ 2), 1e-9, "fd = f·sqrt(1 - ζ²)")
end
T.ok(names.bounce and names.pitch, "bounce and pitch")
T.ok(#ms.overdamped == 4, "the demo's wheel hops are overdamped at zero damper rate (4 real roots)")
T.ok(tostring(ms):find "bounce" and tostring(ms):find "overdamped", "tostring prints the table")
-- the demo's dampers: rebound (55 kN·s/m) stiffer than compression (45): more damping
local comp, reb = vs.modes(v, { damping = "compression" }), vs.modes(v, { damping = "rebound" })
T.ok(reb[1].damping > ms[1].damping and ms[1].damping > comp[1].damping, "damping option c3 < mean < c4")

-- FRF: the body follows a very slow road (gain 1, phase 0), and a = −ω²·z
local low = vs.frf(lin, { speed = 30, output = "cg.z", frequencies = { 0.002 } })
T.rel(low.amplitude[1], 1, 1e-3, "static gain of cg.z")
T.near(low.phase[1], 0, 0.5, "static phase")
local fs = { 0.5, 1.5, 4, 11 }
local z = vs.frf(v, { speed = 30, output = "mp1.z", frequencies = fs })
local a = vs.frf(v, { speed = 30, output = "mp1.az", frequencies = fs })
for k, f in ipairs(fs) do
  local w2 = (2 * math.pi * f) ^ 2
  T.rel(a.real[k], -w2 * z.real[k], 1e-5, "a = -w^2 z (real)")
  T.rel(a.imag[k], -w2 * z.imag[k], 1e-5, "a = -w^2 z (imag)")
end
local range = vs.frf(v, { speed = 30, frequencies = { from = 0.5, to = 20, count = 5 } })
T.eq(#range.frequency, 5, "from/to/count")
T.rel(range.frequency[3], math.sqrt(0.5 * 20), 1e-12, "log-spaced")

-- spectral ride values: r.m.s. ∝ √G_d (class D = 4 x class C's G_d), eVDV's formula
local c = vs.ride_spectrum(v, { speed = 40, road = "C" })
local d = vs.ride_spectrum(v, { speed = 40, road = "D" })
T.rel(d.rms, 2 * c.rms, 1e-9, "class D r.m.s. = 2 x class C")
T.rel(c.vdv_estimate, 1.4 * c.rms * 14400 ^ 0.25, 1e-12, "eVDV = 1.4 a_w T^1/4")
T.eq(c.weighting, "Wb", "Wb for a vertical acceleration")
T.rel(c.band[1], 0.011 * 40 / 3.6, 1e-12, "band in Hz")
local g = vs.ride_spectrum(v, { speed = 40, road = { gd = 256e-6 } })
T.rel(g.rms, c.rms, 1e-12, "class C = gd 256e-6")
-- a route's own PSD (Welch) against the class it was generated for
local rt = vs.route.iso8608 { class = "C", length = 3000, seed = 7, n_min = 0.011, n_max = 2.83 }
local r = vs.ride_spectrum(v, { speed = 40, road = rt })
T.rel(r.rms, c.rms, 0.05, "ISO class C route by Welch vs the class's PSD")
print(string.format("ride spectrum over class C: %.4f m/s^2 (formula), %.4f (route, Welch: %+.2f %%)",
                    c.rms, r.rms, 100 * (r.rms / c.rms - 1)))

-- errors name the field and the value
T.raises(function() vs.frf(v, { speed = 0 }) end, "speed = 0", "speed")
T.raises(function() vs.frf(v, { speed = 30, output = "cg.bz" }) end, "cg.bz", "output")
T.raises(function() vs.ride_spectrum(v, { speed = 30, road = "Q" }) end, "road = \"Q\"", "class")
T.raises(function() vs.ride_spectrum(v, { speed = 30 }) end, "road is missing", "road")
T.raises(function() vs.modes(v, { dampng = "mean" }) end, "unknown option 'dampng'", "typo")
T.raises(function() vs.linearise(v, { damping = "soft" }) end, "damping = \"soft\"", "damping")
T.raises(function() vs.modes(42) end, "expects a vehicle", "not a vehicle")

-- plots: real files
local dir = T.outdir("linear")
T.ok(vs.plot.frf({ a, z }, dir .. "/frf.png") == dir .. "/frf.png", "plot.frf")
T.ok(vs.plot.modes(v, dir .. "/modes.png") == dir .. "/modes.png", "plot.modes")
T.ok(vs.plot.ride_spectrum({ c, r }, dir .. "/ride.png", { titles = { "class C", "route" } }) == dir .. "/ride.png",
     "plot.ride_spectrum")
T.raises(function() vs.plot.frf({}, dir .. "/x.png") end, "vs.plot.frf", "empty list")
T.done()
