-- scripts/optimise_travel.lua — a constrained version of the thesis's demonstration
-- study (§4.2): the demo 4x4's compression (X1) and rebound (X2) damping over
-- Belgian paving at 30 km/h, minimising the driver's (MP1) 4-hour VDV subject
-- to |axle 1 suspension travel| <= 30 mm. The constraint is given in
-- engineering form, so the optimisers see it scaled by its limit
-- (g = travel/0.030 − 1, docs/optimisation.md). For each method it prints F,
-- the travel at the answer (simulated again here) and whether it is feasible.
-- Run: build/vehsim scripts/optimise_travel.lua [METHOD ...] [--out DIR]
--      (default: lfopc dynamic-q nlopt.cobyla; output in out/optimise_travel/METHOD)
local methods, out = {}, "out/optimise_travel"
local i = 1
while arg and arg[i] do
  if arg[i] == "--out" then out, i = arg[i + 1], i + 1 else methods[#methods + 1] = arg[i] end
  i = i + 1
end
if #methods == 0 then methods = { "lfopc", "dynamic-q", "nlopt.cobyla" } end
local vehicle = vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua")
local limit = 0.030

print(string.format("%-13s %9s %9s %11s %9s %10s %6s  %s", "method", "baseline", "F", "travel mm", "feasible",
                    "converged", "sims", "X"))
for _, method in ipairs(methods) do
  local best = vs.optimise {
    vehicle = vehicle, scenarios = { { route = "belgian_paving", speed = 30, name = "belgian30" } },
    variables = { { links = { 24, 25, 26, 87, 88, 89 }, min = 0.12, max = 5, name = "X1 compression" },
                  { links = { 27, 28, 29, 90, 91, 92 }, min = 0.12, max = 5, name = "X2 rebound" } },
    objective = function(runs) return runs[1]:vdv4h "mp1" end,
    constraints = { { channel = "axle1.deflection", stat = "absmax", max = limit, name = "travel" } },
    method = method, output = out .. "/" .. method, resume = true,
  }
  local s = best.scenarios[1]
  local st = vs.simulate(best.vehicle, s.route, s.options):stats "axle1.deflection"
  local travel = math.max(math.abs(st.max), math.abs(st.min))
  print(string.format("%-13s %9.4f %9.4f %11.2f %9s %10s %6d  (%.4f, %.4f)", method, best.baseline_f, best.f,
                      1000 * travel, tostring(travel <= limit * (1 + 1e-4)), tostring(best.result.converged),
                      best.simulations, best.x[1], best.x[2]))
  print("  " .. best.result.reason)
end
