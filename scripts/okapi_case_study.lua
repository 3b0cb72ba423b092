-- scripts/okapi_case_study.lua — the thesis's case study (§5): the Okapi 6x6's
-- dampers optimised for ride comfort, scenario by scenario, then one damper
-- for all seven scenarios at once (the thesis's "future work"), compared with
-- the thesis's compromise "Suggestion 1" (Table 5.3) on every scenario.
--
-- Six variables on the dampers of all three axles (§5.4): X1 scales x3
-- (parameters 20, 83, 146), X2 x4 (21, 84, 147), X3..X6 the slopes c2..c5
-- (25/88/151, 26/89/152, 27/90/153, 28/91/154); bounds X1 0.2..8, X2 0.2..2.5,
-- X3..X6 0.2..5; objective the mean of the four 4-hour VDVs (CG, pitch, MP1
-- driver, MP2 left-rear passenger). Tyres: the point follower on the dirt
-- road and the paving, the sector model over the ditch bump (thesis §3.6.2:
-- obstacles sharper than twice the tyre radius).
--
-- Our roads are stand-ins (routes/*.lua say how each was made), so the
-- improvements are ours, printed beside Table 5.1's. Every optimisation
-- checkpoints in out/okapi/<method>/<scenario>/: interrupt and run again to
-- resume.
-- Run: build/vehsim scripts/okapi_case_study.lua [all | combined | NAME ...] [METHOD]
--      NAME: dirt40 dirt60 dirt70 ditch20 ditch30 belgian30 belgian40
--      METHOD: lfopc (the thesis's, default) or dynamic-q (its "future work":
--      far fewer simulations) or any nlopt.* method
local out = "out/okapi"
local vehicle = vs.vehicle.load(vs.data_dir .. "/vehicles/okapi6x6.lua")

local scenarios = {
  { name = "dirt40", route = "dirt_road", speed = 40, thesis = { 18.9, { 1.81, 1.21, 1.24, 1.89, 1.00, 0.94 } } },
  { name = "dirt60", route = "dirt_road", speed = 60, thesis = { 28.5, { 2.46, 0.20, 2.69, 1.81, 0.82, 0.34 } } },
  { name = "dirt70", route = "dirt_road", speed = 70, thesis = { 36.5, { 6.02, 1.78, 0.21, 1.62, 1.44, 0.96 } } },
  { name = "ditch20", route = "ditch_bump", speed = 20, tyre = "sector", thesis = { 26.7, { 0.21, 1.83, 4.91, 2.30, 1.19, 0.38 } } },
  { name = "ditch30", route = "ditch_bump", speed = 30, tyre = "sector", thesis = { 40.6, { 2.10, 1.04, 3.57, 2.55, 0.20, 1.49 } } },
  { name = "belgian30", route = "belgian_paving", speed = 30, thesis = { 19.2, { 0.82, 2.50, 1.39, 0.78, 0.20, 0.21 } } },
  { name = "belgian40", route = "belgian_paving", speed = 40, thesis = { 19.8, { 0.90, 1.96, 1.08, 0.87, 0.20, 0.55 } } },
}

local variables = {
  { links = { 20, 83, 146 }, min = 0.2, max = 8, name = "X1 x3" },
  { links = { 21, 84, 147 }, min = 0.2, max = 2.5, name = "X2 x4" },
  { links = { 25, 88, 151 }, min = 0.2, max = 5, name = "X3 c2" },
  { links = { 26, 89, 152 }, min = 0.2, max = 5, name = "X4 c3" },
  { links = { 27, 90, 153 }, min = 0.2, max = 5, name = "X5 c4" },
  { links = { 28, 91, 154 }, min = 0.2, max = 5, name = "X6 c5" },
}

-- Suggestion 1 (Table 5.3) as multiples of Damper_new: x3 −0.40 / −0.20,
-- x4 0.83 / 0.55, c2 7 130 / 3 310, c3 27 310 / 16 175, c4 8 500 / 11 818,
-- c5 25 900 / 37 368
local suggestion1 = { 0.40 / 0.20, 0.83 / 0.55, 7130 / 3310, 27310 / 16175, 8500 / 11818, 25900 / 37368 }

-- Every method with its default options: LFOPC's bounds are walls and its
-- phases end when a step promises less than the measured noise of F
-- (belgian30: 231 simulations, where 9 429 once crept along the bounds).
local options = nil

local function scenario_entry(s)
  return { route = s.route, speed = s.speed, name = s.name, options = { tyre = s.tyre or "point" } }
end

local function objective(runs)
  local total, n = 0, 0
  for i = 1, #runs do
    for c = 1, 4 do total = total + runs[i]:criterion(c) end
    n = n + 1
  end
  return total / (4 * n)
end

local function vehicle_at(x)
  local v = vehicle:copy()
  for k, var in ipairs(variables) do
    for _, n in ipairs(var.links) do v:set(n, vehicle:get(n) * x[k]) end
  end
  return v
end

-- the mean VDV(4h) of each vehicle on each scenario: every run in one
-- parallel batch (runs are bit-identical whatever the worker count)
local function mean_vdvs(vehicles)
  local jobs = {}
  for _, v in ipairs(vehicles) do
    for _, s in ipairs(scenarios) do
      local e = scenario_entry(s)
      local road = vs.route.named(e.route)
      jobs[#jobs + 1] = { v, road, { speed = s.speed, tyre = e.options.tyre,
                                     t_end = road:finish() / (s.speed / 3.6) } }
    end
  end
  local runs, errors = vs.simulate_many(jobs)
  local table_ = {}
  for i, run in ipairs(runs) do
    if not run then error(errors[i], 0) end
    local k, j = (i - 1) // #scenarios + 1, (i - 1) % #scenarios + 1
    table_[k] = table_[k] or {}
    table_[k][j] = objective { run }
  end
  return table_
end

local wanted, method = {}, "lfopc"
for _, a in ipairs(arg or {}) do
  if a == "lfopc" or a == "dynamic-q" or a:find "^nlopt%." then method = a else wanted[a] = true end
end
local all = next(wanted) == nil or wanted.all

print(string.format("%-10s %9s %9s %7s %7s  %-40s %s", "scenario", "baseline", "optimum", "ours", "thesis",
                    "optimum X1..X6 (ours)", "thesis (Table 5.2)"))
for _, s in ipairs(scenarios) do
  if all or wanted[s.name] then
    local best = vs.optimise {
      vehicle = vehicle, scenarios = { scenario_entry(s) }, variables = variables, objective = objective,
      output = out .. "/" .. method .. "/" .. s.name, resume = true, options = options, method = method,
    }
    local xs, ts = {}, {}
    for k = 1, 6 do xs[k], ts[k] = string.format("%.2f", best.x[k]), string.format("%.2f", s.thesis[2][k]) end
    print(string.format("%-10s %9.2f %9.2f %6.1f%% %6.1f%%  %-40s %s", s.name, best.baseline_f, best.f,
                        100 * (1 - best.f / best.baseline_f), s.thesis[1], table.concat(xs, " "), table.concat(ts, " ")))
  end
end

if all or wanted.combined then
  -- one damper for all seven scenarios at once, each weighted equally
  local entries = {}
  for i, s in ipairs(scenarios) do entries[i] = scenario_entry(s) end
  local best = vs.optimise {
    vehicle = vehicle, scenarios = entries, variables = variables, objective = objective,
    output = out .. "/" .. method .. "/combined", resume = true, options = options, method = method,
  }
  local xs = {}
  for k = 1, 6 do xs[k] = string.format("%.2f", best.x[k]) end
  print(string.format("\none damper for all seven scenarios: X = %s, mean objective %.2f -> %.2f",
                      table.concat(xs, " "), best.baseline_f, best.f))
  print(string.format("\n%-10s %14s %14s %14s", "scenario", "Damper_new", "Suggestion 1", "combined opt."))
  local m = mean_vdvs { vehicle, vehicle_at(suggestion1), best.vehicle }
  for j, s in ipairs(scenarios) do
    print(string.format("%-10s %14.2f %14.2f %14.2f", s.name, m[1][j], m[2][j], m[3][j]))
  end
  print("(mean of the four VDV(4h); the thesis, Tables 5.4-5.6: dirt 60 km/h 22.45 -> 16.57 with Suggestion 1, " ..
        "ditch 30 km/h 65.07 -> 46.60, Belgian 40 km/h 22.28 -> 24.01)")
end
