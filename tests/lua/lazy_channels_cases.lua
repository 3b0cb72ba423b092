-- lazy_channels_cases — the runs whose every channel test_lazy_channels.lua
-- compares, bit for bit, with what main recorded before channels became lazy
-- (lazy_channels_reference.lua, written by lazy_channels_record.lua).
-- Each case: a name and a function returning the run. M.weightings(fn): the
-- weighted records and spectra test_weighting_bits.lua compares the same way.
local M = {}

-- The fingerprint of a channel: its length, FNV-1a (32 bit) over the %a
-- text of every sample, and three samples as %a (first, middle, last).
function M.fingerprint(x)
  local h = 2166136261
  for i = 1, #x do
    local s = string.format("%a", x[i])
    for j = 1, #s do h = ((h ~ s:byte(j)) * 16777619) & 0xffffffff end
    h = ((h ~ 59) * 16777619) & 0xffffffff -- a separator between samples
  end
  local mid = #x > 0 and x[(#x + 1) // 2] or 0
  return string.format("%d %08x %a %a %a", #x, h, x[1] or 0, mid, x[#x] or 0)
end

local function axle(spacing, radius)
  return { unsprung_mass = 360, spacing = spacing, arm = { d = 0.8, e = 0.05 },
           spring = { count = 2, initial = -0.12, characteristic = vs.characteristic.linear(280e3, 0.3) },
           damper = { count = 2, x = { -5, -2.5, -0.2, 0.55, 2.5, 5 },
                      c = { 2000, 3310, 16175, 11818, 37368, 20000 } },
           tyre = { radius = radius or 0.6, initial = -0.058, count = 2,
                    stiffness = vs.characteristic.linear(600e3, 0.2) } }
end

local function vehicle(n_axles)
  local axles = { axle() }
  for i = 2, n_axles do axles[i] = axle(i == 2 and 3.4 or 1.5, 0.55) end
  return vs.vehicle { name = n_axles .. "-axle test", body = { mass = 6800 * n_axles, pitch_inertia = 22500 * n_axles,
                                                              cg = { x = 1.5, h = 1.3 } },
                      points = { { name = "driver", x = -0.3, h = 1.9 }, { name = "rear", x = 3.6, h = 1.7 },
                                 { name = "mid", x = 1.0, h = 1.5 } },
                      axles = axles }
end

-- a half-round bump high enough for the bump stops, then a short sine
local function road()
  return vs.route.half_round { lead_in = 3, radius = 0.25, run_out = 15 }
end

M.cases = {
  { name = "2 axles, point follower", run = function()
      return vs.simulate(vehicle(2), road(), { speed = 30, t_end = 3 }) end },
  { name = "2 axles, sector tyre", run = function()
      return vs.simulate(vehicle(2), road(), { speed = 30, t_end = 3, tyre = "sector" }) end },
  { name = "4 axles, point follower", run = function()
      return vs.simulate(vehicle(4), road(), { speed = 40, t_end = 3, output_dt = 0.005 }) end },
  { name = "4 axles, sector tyre", run = function()
      return vs.simulate(vehicle(4), road(), { speed = 40, t_end = 3, tyre = "sector" }) end },
  { name = "okapi 6x6, ditch bump, sector tyre", run = function()
      local v = vs.vehicle.load(vs.data_dir .. "/vehicles/okapi6x6.lua")
      return vs.simulate(v, vs.route.named "ditch_bump", { speed = 30, tyre = "sector" }) end },
}

function M.weightings(fn)
  local core = require "vehsim.core"
  for _, n in ipairs { 1, 7, 100, 2001, 20071 } do
    local x = {}
    for i = 1, n do x[i] = math.sin(i * 0.37) + 0.3 * math.cos(i * 1.1) + 0.01 * i end
    for _, w in ipairs { "Wb", "Wk", "Wd", "Wc", "We", "Wj", "Wf" } do
      for _, dt in ipairs { 0.01, 0.001 } do
        fn(string.format("%s n=%d dt=%g", w, n, dt), M.fingerprint(core.comfort.weight(x, dt, w)))
      end
    end
    if n > 2 then fn(string.format("amplitude n=%d", n), M.fingerprint(core.spectrum.amplitude(x, 0.01, {}).value)) end
  end
end

return M
