-- bench/bench_vehicle_studies.lua — simulations each optimiser needs on the
-- vehicle studies, to get within 1 % of the best objective known and in all:
--   2      the thesis's demo study (§4.2: demo 4x4, Belgian paving, 30 km/h,
--          mean of the four VDV(4h)), two damper variables;
--   7      the same with seven variables (springs and the six damper slopes);
--   7r     the realistic seven-variable study of scripts/optimise_demo.lua
--          (static deflection and bounce frequency constrained);
--   okapi  the Okapi 6x6 on Belgian paving at 30 km/h, six damper variables
--          (scripts/okapi_case_study.lua's belgian30).
-- Every method runs with its DEFAULT options ("dynamic-q:spherical" names
-- Dynamic-Q with options.curvature = "spherical"); NLopt methods are capped at
-- 1 500 simulations (with ΔX = 0.05 differences of simulated VDVs their own
-- tolerances are not met). "best known" is the lowest F any method reached
-- in this run, or REF=<F> from the environment (e.g. the best of earlier
-- runs). A point counts when it is feasible (every constraint g <= 1e-4).
-- Prints a table; never fails on time.
-- Run: build/vehsim bench/bench_vehicle_studies.lua [2|7|7r|okapi|all] [method ...]
local which = arg and arg[1] or "all"
local methods = {}
for i = 2, #(arg or {}) do methods[#methods + 1] = arg[i] end
if #methods == 0 then methods = { "lfopc", "dynamic-q", "nlopt.slsqp", "nlopt.cobyla", "nlopt.bobyqa" } end
local tmp = os.tmpname()
os.remove(tmp)

local demo = vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua")
-- the demo studies' variables, scenarios and criteria: bench/lib/demo_studies.lua
local here = debug.getinfo(1, "S").source:match "^@(.*)/[^/]*$" or "bench"
local demo_studies = dofile(here .. "/lib/demo_studies.lua")
local belgian30, mean_vdv, demo_variables = demo_studies.scenarios, demo_studies.criteria,
  demo_studies.variables

local studies = {
  ["2"] = function() return { vehicle = demo, variables = demo_variables(2), scenarios = belgian30, criteria = mean_vdv } end,
  ["7"] = function() return { vehicle = demo, variables = demo_variables(7), scenarios = belgian30, criteria = mean_vdv } end,
  ["7r"] = function()
    local here = (debug.getinfo(1, "S").source:match "^@(.*/)") or "./"
    local realistic = dofile(here .. "../scripts/demo_realistic.lua")
    return realistic.study(demo)
  end,
  okapi = function()
    local okapi = vs.vehicle.load(vs.data_dir .. "/vehicles/okapi6x6.lua")
    return {
      vehicle = okapi,
      scenarios = { { route = "belgian_paving", speed = 30, options = { tyre = "point" } } },
      variables = { { links = { 20, 83, 146 }, min = 0.2, max = 8 }, { links = { 21, 84, 147 }, min = 0.2, max = 2.5 },
                    { links = { 25, 88, 151 }, min = 0.2, max = 5 }, { links = { 26, 89, 152 }, min = 0.2, max = 5 },
                    { links = { 27, 90, 153 }, min = 0.2, max = 5 }, { links = { 28, 91, 154 }, min = 0.2, max = 5 } },
      criteria = mean_vdv,
    }
  end,
}
local order = { "2", "7", "7r", "okapi" }

-- history rows: evaluation index, F, feasible?
local function trace(r, n, m)
  local out = {}
  for _, line in ipairs(r.history) do
    local cells = {}
    for c in (line .. ","):gmatch "([^,]*)," do cells[#cells + 1] = c end
    local feasible = true
    for j = 1, m do
      local g = tonumber(cells[4 + n + 1 + j])
      if g and g > 1e-4 then feasible = false end
    end
    out[#out + 1] = { ev = tonumber(cells[1]), f = tonumber(cells[4 + n + 1]), feasible = feasible }
  end
  return out
end

for _, key in ipairs(which == "all" and order or { which }) do
  if not studies[key] then error("usage: bench_vehicle_studies.lua [2|7|7r|okapi|all] [method ...]", 0) end
  local results, best = {}, tonumber(os.getenv "REF") or math.huge
  for _, method in ipairs(methods) do
    local t0 = vs.wall_clock()
    local dir = string.format("%s-%s-%s", tmp, key, method)
    local study = studies[key]()
    -- "dynamic-q:spherical": a method with options.curvature
    local name, curvature = method:match "^([^:]+):?(.*)$"
    study.method, study.progress, study.output = name, false, dir
    study.options = name:find "^nlopt" and { max_evaluations = 1500 } or nil
    if curvature ~= "" then study.options = { curvature = curvature } end
    local ok, r = pcall(vs.optimise, study)
    if ok then
      results[method] = { f = r.f, x = r.x, trace = trace(r, #study.variables, #(study.constraints or {})),
                          simulations = r.simulations, seconds = vs.wall_clock() - t0,
                          converged = r.result.converged }
      if r.result.feasible then best = math.min(best, r.f) end
    else
      results[method] = { error = tostring(r) }
    end
    os.execute("rm -rf '" .. dir .. "'")
  end
  print(string.format("\nstudy %s (best known objective: %.4f)", key, best))
  print(string.format("%-14s %10s %12s %12s %8s %5s  %s", "method", "final F", "sims to 1 %", "sims in all", "wall s",
                      "conv", "X"))
  for _, method in ipairs(methods) do
    local r = results[method]
    if r.error then
      print(string.format("%-14s %s", method, r.error:sub(1, 100)))
    else
      local reach = "never"
      for _, t in ipairs(r.trace) do
        if t.feasible and t.f <= best * 1.01 then reach = tostring(t.ev); break end
      end
      local xs = {}
      for k = 1, #r.x do xs[k] = string.format("%.2f", r.x[k]) end
      print(string.format("%-14s %10.4f %12s %12d %8.1f %5s  (%s)", method, r.f, reach, r.simulations, r.seconds,
                          r.converged and "yes" or "no", table.concat(xs, " ")))
    end
  end
end
print("\n(thesis: LFOPC, 210 simulations for two variables, 920 for seven)")
