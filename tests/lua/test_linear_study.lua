-- Spectral scenarios in studies: vs.sweep over { spectral = true, road = "C", speed = 40 }
-- against vs.ride_spectrum of vehicles scaled by hand, a study mixing a spectral and a
-- simulated scenario, vs.optimise on a spectral objective, and bad spectral scenarios.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"

local v = vs.vehicle.load(T.source_dir .. "/vehicles/demo4x4.lua")
local dir = T.outdir("linear_study")
for _, d in ipairs { "/sweep/sweep.csv", "/mixed/sweep.csv", "/opt/history.csv" } do os.remove(dir .. d) end
local links = { "axle*.damper.c1", "axle*.damper.c2", "axle*.damper.c3", "axle*.damper.c4",
                "axle*.damper.c5", "axle*.damper.c6" }

local spectral = { { spectral = true, road = "C", speed = 40, name = "class C 40" } }
local r = vs.sweep{ vehicle = v, scenarios = spectral, output = dir .. "/sweep", progress = false,
  objective = function(runs) return runs[1]:vdv4h "cg" end,
  variables = { { links = links, values = { 0.5, 1, 2 }, name = "dampers" } } }
T.eq(r.simulations ~= nil, true, "sweep ran")
-- an independent evaluation: scale by hand, vs.ride_spectrum, eVDV over 4 h
local w = v:copy()
for a = 1, 2 do for c = 1, 6 do
  local path = ("axle%d.damper.c%d"):format(a, c)
  w:set(path, v:get(path) * 2)
end end
local direct = vs.ride_spectrum(w, { speed = 40, road = "C", output = "cg.az", weighting = "Wb" })
T.rel(r.f[3], 1.4 * direct.rms * 14400 ^ 0.25, 1e-12, "grid point 2 = vs.ride_spectrum by hand")
T.rel(r.baseline, vs.ride_spectrum(v, { speed = 40, road = "C" }).vdv_estimate, 1e-12, "baseline eVDV (4 h)")

-- mixing: a spectral scenario and a simulated one in the same objective
local bump = vs.route.half_round{ lead_in = 2, radius = 0.1, run_out = 5 }
local mixed = {
  { spectral = true, road = { gd = 256e-6 }, speed = 40, name = "spectral" },
  { route = bump, speed = 20, options = { t_end = 3 }, name = "bump" },
}
local m = vs.sweep{ vehicle = v, scenarios = mixed, output = dir .. "/mixed", progress = false,
  objective = function(runs) return runs.spectral:rms_weighted "cg" + runs.bump:vdv4h "cg" end,
  variables = { { links = links, values = { 1, 1.5 } } } }
local want = vs.ride_spectrum(v, { speed = 40, road = "C" }).rms
           + vs.simulate(v, bump, { speed = 20, t_end = 3 }):vdv4h "cg"
T.rel(m.f[1], want, 1e-12, "spectral + simulated objective at X = 1")

-- run:rms of a force is about zero (static + dynamic), as a simulated run's
local study = require "vehsim.linear_study"
local scen = study.scenario({ spectral = true, road = "C", speed = 40 }, "s", {}, error, {})
local runs = study.simulate_many { { v, scen.route, scen.options } }
local sf = runs[1]:rms "axle1.spring_force"
local eq = vs.equilibrium(v)
local sigma = vs.ride_spectrum(v, { speed = 40, road = "C", output = "axle1.spring_force" }).rms
T.rel(sf, math.sqrt(eq.axles[1].spring_force ^ 2 + sigma ^ 2), 1e-9, "rms = sqrt(static^2 + sigma^2)")
T.rel(runs[1]:vdv "mp1", vs.ride_spectrum(v, { speed = 40, road = "C", output = "mp1.az" }).vdv_estimate, 1e-12,
      "a point's name is its Wb-weighted acceleration")
T.raises(function() runs[1]:criterion(1) end, "needs a simulation", "no criteria on spectral runs")
T.rel(study.run(v, scen):vdv4h "cg", runs[1]:vdv4h "cg", 1e-12, "study.run: the same spectral run")
local sim_scen = { route = bump, options = { speed = 20, t_end = 3 } }
T.eq(study.run(v, sim_scen):vdv4h "cg", vs.simulate(v, bump, { speed = 20, t_end = 3 }):vdv4h "cg",
     "study.run: a simulated scenario is simulated")

-- an optimisation on a spectral objective alone (no simulation at all)
local best = vs.optimise{ vehicle = v, scenarios = spectral, output = dir .. "/opt", progress = false,
  objective = function(rs) return rs[1]:vdv4h "cg" end, method = "dynamic-q",
  variables = { { links = links, min = 0.2, max = 3, start = 1 } }, options = { max_steps = 15 } }
T.ok(best.f < best.baseline_f, "the optimiser improves the spectral objective")
-- the optimum is a stationary point of the same function evaluated independently
local function f_at(x)
  local u = v:copy()
  for a = 1, 2 do for c = 1, 6 do
    local path = ("axle%d.damper.c%d"):format(a, c)
    u:set(path, v:get(path) * x)
  end end
  return vs.ride_spectrum(u, { speed = 40, road = "C" }).vdv_estimate
end
local x = best.x[1]
T.rel(best.f, f_at(x), 1e-12, "the optimum's value, evaluated independently")
local fx = f_at(x) * (1 - 1e-9)
T.ok(fx <= f_at(math.min(3, x * 1.02)) and fx <= f_at(math.max(0.2, x / 1.02)),
     "optimum: no better point 2 % either side within the bounds")
print(string.format("spectral optimum: damper scale %.3f, eVDV(4 h) %.4f -> %.4f m/s^1.75", x, best.baseline_f, best.f))

T.raises(function()
  vs.sweep{ vehicle = v, scenarios = { { spectral = true, road = "Z", speed = 40 } }, output = dir .. "/bad",
            objective = function() return 0 end, variables = { { links = links, values = { 1, 2 } } } }
end, "road = \"Z\"", "bad class")
T.raises(function()
  vs.sweep{ vehicle = v, scenarios = { { spectral = true, road = "C", speed = 40, t_end = 3 } }, output = dir .. "/bad",
            objective = function() return 0 end, variables = { { links = links, values = { 1, 2 } } } }
end, "unknown field 't_end'", "unknown field")
T.done()
