-- Ride comfort and spectra through the Lua API: plain data against closed forms,
-- run methods against the plain-data computation, criteria 1-4, error messages.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"
local vs = require "vehsim"

-- ---- plain data ----------------------------------------------------------------------

-- |W| at 100 rad/s (docs/theory/ride-comfort.md, 4 significant figures)
local f100 = 100 / (2 * math.pi)
T.near((vs.comfort.response("Wb", f100)), 0.8126, 5e-5, "|Wb| at 100 rad/s")
T.near((vs.comfort.response("Wd", f100)), 0.1261, 5e-5, "|Wd| at 100 rad/s")
T.near((vs.comfort.response("We", f100)), 0.06287, 5e-6, "|We| at 100 rad/s")
T.eq(#vs.comfort.weightings(), 7, "seven weightings")

-- a sinusoid over whole cycles: closed forms (unweighted: exact)
local dt, A = 0.01, 1.5
local x = {}
for i = 0, 1999 do x[#x + 1] = A * math.sin(2 * math.pi * 2 * i * dt) end -- 2 Hz, 20 s
local T20 = #x * dt
T.rel(vs.comfort.rms(x, dt), A / math.sqrt(2), 1e-12, "rms, no weighting")
T.rel(vs.comfort.vdv(x, dt, nil), A * (3 * T20 / 8) ^ 0.25, 1e-12, "VDV, no weighting")
do -- 2.5 Hz: the samples hit the peaks (t = 0.1 s + k/2.5)
  local p = {}
  for i = 0, 1999 do p[#p + 1] = A * math.sin(2 * math.pi * 2.5 * i * dt) end
  T.rel(vs.comfort.crest(p, dt), math.sqrt(2), 1e-12, "crest factor of a sinusoid")
end
T.rel(vs.comfort.evdv(x, dt), 1.4 * A / math.sqrt(2) * T20 ^ 0.25, 1e-12, "eVDV from samples")
T.rel(vs.comfort.evdv(0.5, 16), 1.4, 1e-15, "eVDV = 1.4 a T^1/4")
T.rel(vs.comfort.vdv4h(x, dt), A * (3 * T20 / 8) ^ 0.25 * (14400 / T20) ^ 0.25, 1e-12, "VDV(4h), plain data")
T.rel(vs.comfort.vdv_exposure(2, 25), 2 * math.sqrt(24), 1e-14, "VDV 25 s -> 4 h")
T.rel(vs.comfort.vdv_exposure(2, 25, 400), 4, 1e-14, "VDV 25 s -> 400 s")
T.rel(vs.comfort.combine { 1, 2, 3 }, 98 ^ 0.25, 1e-14, "combined VDV")
-- MTVV, linear integration over 1 s = two periods: no ripple
T.rel(vs.comfort.mtvv(x, dt, nil, { integration = "linear" }), A / math.sqrt(2), 1e-9, "MTVV linear")
-- exponential: ripple of the mean square g = gain of the discrete averager at 4 Hz
local alpha, w2 = math.exp(-dt), 2 * 2 * math.pi * 2 * dt
local g = (1 - alpha) / math.sqrt((1 - alpha * math.cos(w2)) ^ 2 + (alpha * math.sin(w2)) ^ 2)
T.rel(vs.comfort.mtvv(x, dt), A / math.sqrt(2) * math.sqrt(1 + g), 1e-3, "MTVV exponential (ripple " .. string.format("%.3f", g) .. ")")

-- weighted steady sinusoid: amplitude |W(f)| within 1 % (the spec), measured after the
-- start transient (a 10 s fade-in, then 10 s of settling, then 20 s of whole cycles)
for _, case in ipairs { { "Wb", 5 }, { "Wk", 0.5 }, { "We", 20 }, { "Wd", 1.25 } } do
  local w, f = case[1], case[2]
  local y = {}
  for i = 0, 4499 do
    local t = i * dt
    local env = t < 10 and 0.5 * (1 - math.cos(math.pi * t / 10)) or 1
    y[#y + 1] = env * math.sin(2 * math.pi * f * t)
  end
  local aw = vs.comfort.weight(y, dt, w)
  local steady = table.move(aw, 2001, 4000, 1, {})
  local mag = vs.comfort.response(w, f)
  T.rel(vs.comfort.rms(steady, dt), mag / math.sqrt(2), 0.01, w .. " weighted rms at " .. f .. " Hz")
  T.rel(vs.comfort.vdv(steady, dt), mag * (3 * 20 / 8) ^ 0.25, 0.01, w .. " weighted VDV at " .. f .. " Hz")
end

-- spectra
local sp = vs.spectrum.amplitude(x, dt)
T.rel(sp.df, 1 / T20, 1e-12, "amplitude spectrum df")
T.rel(sp.value[41], A, 1e-12, "amplitude of the 2 Hz bin")
T.near(sp.f[41], 2, 1e-12, "its frequency")
local ps = vs.spectrum.psd(x, dt, { segment = 500, overlap = 0.5 })
T.eq(ps.averages, 7, "psd averages")
T.rel(ps.enbw, 1.5 * ps.df, 1e-12, "Hann ENBW")
local power = 0
for k = 1, #ps.value do power = power + ps.value[k] * ps.df end
T.rel(power, A * A / 2, 1e-9, "Parseval for a bin-centred sinusoid")

-- errors name the argument
T.raises(function() vs.comfort.weight(x, dt, "Wz") end, "unknown weighting 'Wz'", "bad weighting")
T.raises(function() vs.comfort.rms(x, 0, "Wb") end, "dt = 0", "dt = 0")
T.raises(function() vs.comfort.vdv(x, -1, "Wb") end, "dt = -1", "dt < 0")
T.raises(function() vs.comfort.vdv({}, 0.01, "Wb") end, "samples: empty", "empty array")
T.raises(function() vs.comfort.rms({ 1, "a", 3 }, 0.01) end, "samples[2]: expected a number", "non-number")
T.raises(function() vs.comfort.rms(x, "fast") end, "dt: number expected", "dt not a number")
T.raises(function() vs.comfort.weight(x, dt) end, "weighting: name expected", "weight needs a weighting")
T.raises(function() vs.comfort.mtvv(x, dt, nil, { integration = "box" }) end, "integration = box", "bad integration")
T.raises(function() vs.comfort.combine { 1, -2 } end, "value 2 = -2", "negative VDV")
T.raises(function() vs.comfort.vdv_exposure(1, 0) end, "t1 = 0", "zero duration")
T.raises(function() vs.spectrum.psd(x, dt, { segment = 5000 }) end, "segment = 5000", "segment too long")
T.raises(function() vs.spectrum.amplitude(x, dt, { window = "hamming" }) end, "window = 'hamming'", "bad window")
do -- the message points at the user's line
  local ok, err = pcall(function() vs.comfort.rms(x, 0) end)
  T.ok(not ok and err:find("test_comfort.lua:%d+:") ~= nil, "error at the caller's line: " .. tostring(err))
end

-- ---- a run ----------------------------------------------------------------------------

local spring_x = { -0.3, -0.2, -0.1, 0.1, 0.2, 0.3 }
local damper_x = { -5, -2.5, -0.2, 0.55, 2.5, 5 }
local tyre_x = { -0.2, -0.1, -0.05, 0.05, 0.1, 0.2 }
local function axle(extra)
  local a = { unsprung_mass = 600, arm = { d = 0.8, e = 0.05 },
    spring = { ratio = 1, count = 2, initial = -0.12, x = spring_x, c = { 150e3, 140e3, 130e3, 130e3, 140e3, 150e3 } },
    damper = { ratio = 0.9, count = 2, x = damper_x, c = { 2000, 3310, 16175, 11818, 37368, 20000 } },
    bumpstop = { ratio = 1, count = 1, initial = 0.024, x = spring_x, c = { 1e6, 5e5, 0, 0, 0, 0 } },
    tyre = { radius = 0.6, initial = -0.058, count = 2,
             stiffness = { x = tyre_x, c = { 1.2e6, 1.1e6, 1e6, 1e6, 1e6, 1e6 } },
             damping = { x = damper_x, c = { 3000, 3000, 3000, 3000, 3000, 3000 } } } }
  for k, v in pairs(extra or {}) do a[k] = v end
  return a
end
local v = vs.vehicle {
  name = "Demo 4x4",
  body = { mass = 13600, pitch_inertia = 45000, cg = { x = 1.7, h = 1.3 } },
  points = { { name = "mp1", x = -0.3, h = 1.9 }, { name = "mp2", x = 3.6, h = 1.7 } },
  axles = { axle(), axle { spacing = 3.4, unsprung_mass = 800 } },
}
local run = vs.simulate(v, vs.route.named "belgian_paving", { speed = 30, t_end = 10 })
local rdt = run:channel("time")[2] - run:channel("time")[1]
local n = run:count()

local want_cg = vs.comfort.vdv_exposure(vs.comfort.vdv(run:channel "cg.az", rdt, "Wb"), n * rdt, 14400)
T.rel(run:vdv4h "cg", want_cg, 1e-12, "run:vdv4h 'cg' = plain-data Wb VDV(4h) of cg.az")
T.rel(run:vdv4h "cg", vs.comfort.vdv4h(run:channel "cg.az", rdt, "Wb"), 1e-12, "... = vs.comfort.vdv4h")
T.ok(run:vdv4h "cg" > 0, "a rough road gives a VDV")
T.rel(run:vdv "pitch", vs.comfort.vdv(run:channel "pitch.acc", rdt, "We"), 1e-12, "run:vdv 'pitch' uses We")
T.rel(run:vdv "mp1", vs.comfort.vdv(run:channel "mp1.az", rdt, "Wb"), 1e-12, "run:vdv of a point uses Wb")
T.rel(run:vdv "cg.az", run:vdv "cg", 1e-15, "cg.az takes the cg default")
T.rel(run:vdv("wheel1.az", nil, nil, "Wk"), vs.comfort.vdv(run:channel "wheel1.az", rdt, "Wk"), 1e-12, "explicit weighting")
T.rel(run:vdv("wheel1.az", { weighting = "none" }), vs.comfort.vdv(run:channel "wheel1.az", rdt), 1e-12, "options form, none")
T.rel(run:rms_weighted "cg", vs.comfort.rms(run:channel "cg.az", rdt, "Wb"), 1e-12, "run:rms_weighted")
T.rel(run:mtvv "cg", vs.comfort.mtvv(run:channel "cg.az", rdt, "Wb"), 1e-12, "run:mtvv")
-- criteria 1-4 (docs/legacy-numbers.md): VDV(4h) of cg, pitch, mp1, mp2
for i, target in ipairs { "cg", "pitch", "mp1", "mp2" } do
  T.rel(run:criterion(i), run:vdv4h(target), 1e-15, "criterion " .. i .. " = vdv4h " .. target)
end
-- a window: weighted over the whole run, measured on [2, 8] s, extrapolated from its duration
local aw, t = run:weighted "cg", run:channel "time"
local part = {}
for i = 1, n do if t[i] >= 2 - 1e-9 and t[i] <= 8 + 1e-9 then part[#part + 1] = aw[i] end end
T.eq(#part, 601, "window samples")
T.rel(run:vdv4h("cg", 2, 8), vs.comfort.vdv_exposure(vs.comfort.vdv(part, rdt), #part * rdt), 1e-12, "windowed VDV(4h)")
T.rel(run:criterion(1, 2, 8), run:vdv4h("cg", 2, 8), 1e-15, "criterion 1 on a window")
local rs = run:psd("cg.az", { segment = 256 })
T.rel(rs.df, 1 / (256 * rdt), 1e-9, "run:psd resolution")
T.eq(#run:spectrum("cg.az").value, n // 2 + 1, "run:spectrum bins")

T.raises(function() run:vdv "wheel1.az" end, "give a weighting for channel 'wheel1.az'", "channel needs a weighting")
T.raises(function() run:vdv "nowhere" end, "unknown target 'nowhere'", "unknown target")
T.raises(function() run:vdv("cg", nil, nil, "Wq") end, "unknown weighting 'Wq'", "bad weighting on a run")
T.raises(function() run:vdv("cg", 30, 40) end, "no output instant", "window outside the run")
T.raises(function() run:vdv("cg", { t2 = 1 }) end, "unknown option 't2'", "bad option")

T.done()
