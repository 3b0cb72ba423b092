-- bench/bench_demo_study.lua — wall time of the thesis's demo studies (§4.2:
-- demo 4x4, Belgian paving, 30 km/h, LFOPC; two variables, and seven) on one
-- worker and on every core. The thesis: 210 simulations in 18 minutes for
-- the two-variable study. Prints figures; never fails on time.
-- Run: build/vehsim bench/bench_demo_study.lua [2|7|both] (default both)
local vehicle = vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua")
local out = os.tmpname()
os.remove(out)
local which = arg and arg[1] or "both"
local function variables(n)
  if n == 2 then
    return { { links = { 24, 25, 26, 87, 88, 89 }, min = 0.12, max = 5 },
             { links = { 27, 28, 29, 90, 91, 92 }, min = 0.12, max = 5 } }
  end
  local vars = { { links = { 12, 13, 14, 15, 16, 17, 75, 76, 77, 78, 79, 80 }, min = 0.12, max = 5 } }
  for i = 1, 6 do vars[i + 1] = { links = { 23 + i, 86 + i }, min = 0.12, max = 5 } end
  return vars
end
local function study(n, workers, dir)
  local t0 = vs.wall_clock()
  local best = vs.optimise {
    vehicle = vehicle, workers = workers, progress = false, output = dir,
    scenarios = { { route = "belgian_paving", speed = 30 } },
    variables = variables(n),
    criteria = { { numbers = { 1, 2, 3, 4 }, weight = 0.25, abs = true } },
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
