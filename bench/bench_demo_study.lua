-- bench/bench_demo_study.lua — wall time of the thesis's demo studies (§4.2:
-- demo 4x4, Belgian paving, 30 km/h, LFOPC; two variables, and seven) on one
-- worker and on every core. The thesis: 210 simulations in 18 minutes for
-- the two-variable study. Prints figures; never fails on time.
-- Run: build/vehsim bench/bench_demo_study.lua [2|7|both] (default both)
local vehicle = vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua")
local out = os.tmpname()
os.remove(out)
local which = arg and arg[1] or "both"
-- the demo studies' variables, scenarios and criteria: bench/lib/demo_studies.lua
local here = debug.getinfo(1, "S").source:match "^@(.*)/[^/]*$" or "bench"
local demo_studies = dofile(here .. "/lib/demo_studies.lua")
local function study(n, workers, dir)
  local t0 = vs.wall_clock()
  local best = vs.optimise {
    vehicle = vehicle, workers = workers, progress = false, output = dir,
    scenarios = demo_studies.scenarios, variables = demo_studies.variables(n),
    criteria = demo_studies.criteria,
  }
  return best, vs.wall_clock() - t0
end
local cores = vs.core.run.set_workers(0)
vs.route.named "belgian_paving" -- built once, before the clocks start
for _, n in ipairs(which == "both" and { 2, 7 } or { tonumber(which) }) do
  local one, t1 = study(n, 1, out .. "-1")
  print(string.format("%d-variable demo study, 1 worker:  %d simulations in %.2f s (%.0f simulations/minute), F %.4f -> %.4f",
                      n, one.simulations, t1, 60 * one.simulations / t1, one.baseline_f, one.f))
  local all, tn = study(n, cores, out .. "-n")
  print(string.format("%d-variable demo study, %d workers: %d simulations in %.2f s (%.0f simulations/minute), speed-up %.2f",
                      n, cores, all.simulations, tn, 60 * all.simulations / tn, t1 / tn))
  print(string.format("same result on both: %s", tostring(one.f == all.f and one.x[1] == all.x[1] and one.x[2] == all.x[2])))
  os.execute("rm -rf '" .. out .. "-1' '" .. out .. "-n'")
end
print("thesis (800 MHz Pentium III): 210 simulations in 18 minutes")
