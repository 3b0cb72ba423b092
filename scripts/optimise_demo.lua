-- scripts/optimise_demo.lua — the thesis's demonstration optimisation (§4.2):
-- the demo 4x4's dampers over Belgian paving at 30 km/h, objective the mean of
-- the four 4-hour VDVs (criteria 1-4, abs), LFOPC with the thesis's defaults
-- (ΔX = 0.05, bounds 0.12..5, start 1), point-follower tyre.
--   two variables: X1 scales the compression slopes c1..c3 of both dampers
--     (parameters 24-26, 87-89), X2 the rebound slopes c4..c6 (27-29, 90-92);
--   seven variables: X1 every spring slope front and rear (12-17, 75-80),
--     X2..X7 each damper slope ci front and rear (24+i / 87+i);
--   7r: the seven variables with the constraints a designer would add (ride
--     frequency >= 1 Hz, body damping >= 0.25; scripts/demo_realistic.lua):
--     without them every variable runs to its 0.12 bound.
-- Prints baseline -> optimum, X and the simulations used beside the thesis's
-- published values, and writes out/optimise_demo_2var/ and _7var/ (lfopc.out,
-- lfopc.grf, history, plots, the optimised vehicle, baseline-vs-optimum report).
-- Run: build/vehsim scripts/optimise_demo.lua [2|7|7r|both|all] [output-dir] [method]
local which = arg and arg[1] or "both"
local out = arg and arg[2] or "out"
local method = arg and arg[3] or "lfopc"
local here = (debug.getinfo(1, "S").source:match "^@(.*/)") or "./"
local realistic = dofile(here .. "demo_realistic.lua")
local vehicle = vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua")
local scenario = { route = "belgian_paving", speed = 30, name = "belgian30" }
local criteria = { { numbers = { 1, 2, 3, 4 }, weight = 0.25, abs = true } }

local function range(a, b) local t = {} for i = a, b do t[#t + 1] = i end return t end

local studies = {
  ["2"] = {
    title = "two variables (thesis §4.2)",
    variables = { { links = { 24, 25, 26, 87, 88, 89 }, min = 0.12, max = 5, name = "X1 compression" },
                  { links = { 27, 28, 29, 90, 91, 92 }, min = 0.12, max = 5, name = "X2 rebound" } },
    thesis = { f0 = 18.60, f = 14.07, x = { 0.726, 0.12 }, steps = 70, simulations = 210, minutes = 18 },
  },
  ["7"] = {
    title = "seven variables (thesis §4.2, second run)",
    variables = (function()
      local vars = { { links = {}, min = 0.12, max = 5, name = "X1 springs" } }
      for _, n in ipairs(range(12, 17)) do table.insert(vars[1].links, n) end
      for _, n in ipairs(range(75, 80)) do table.insert(vars[1].links, n) end
      for i = 1, 6 do
        vars[i + 1] = { links = { 23 + i, 86 + i }, min = 0.12, max = 5, name = "X" .. (i + 1) .. " damper c" .. i }
      end
      return vars
    end)(),
    thesis = { f0 = 18.60, f = 13.85, x = { 0.865, 0.995, 0.129, 1.179, 0.121, 0.121, 1.00 }, steps = 115,
               simulations = 920, minutes = 79 },
  },
  ["7r"] = {
    title = "seven variables, ride frequency >= 1 Hz and body damping >= 0.25",
    variables = realistic.variables(),
    constraints = realistic.study(vehicle).constraints,
    -- the thesis's seven-variable run (it had no such constraints), for comparison
    thesis = { f0 = 18.60, f = 13.85, x = { 0.865, 0.995, 0.129, 1.179, 0.121, 0.121, 1.00 }, steps = 115,
               simulations = 920, minutes = 79 },
  },
}

local function run_study(key)
  local s = studies[key]
  local dir = string.format("%s/optimise_demo_%svar", out, key)
  local wall = vs.wall_clock()
  local best = vs.optimise {
    vehicle = vehicle, scenarios = { scenario }, variables = s.variables, criteria = criteria,
    constraints = s.constraints, method = method, output = dir,
    resume = true, -- run again unchanged: answered from the checkpoint
  }
  wall = vs.wall_clock() - wall
  local steps = #best.result.history
  print(string.format("\n== %s ==", s.title))
  print(string.format("%-22s %14s %14s", "", "vehsim", "thesis"))
  print(string.format("%-22s %14.2f %14.2f", "baseline F", best.baseline_f, s.thesis.f0))
  print(string.format("%-22s %14.2f %14.2f", "optimum F", best.f, s.thesis.f))
  print(string.format("%-22s %13.1f%% %13.1f%%", "change", 100 * (best.f / best.baseline_f - 1),
                      100 * (s.thesis.f / s.thesis.f0 - 1)))
  for k, var in ipairs(s.variables) do
    print(string.format("%-22s %14.3f %14.3f", var.name, best.x[k], s.thesis.x[k]))
  end
  if s.constraints then
    local f, z = realistic.measures(vehicle, s.variables, best.x)
    local f0, z0 = realistic.measures(vehicle, s.variables, { 1, 1, 1, 1, 1, 1, 1 })
    print(string.format("%-22s %14s %14s", "ride frequency (Hz)", string.format("%.3f (%.3f)", f, f0), "-"))
    print(string.format("%-22s %14s %14s", "body damping", string.format("%.3f (%.3f)", z, z0), "-"))
    print("(baseline in brackets; the thesis's run had no such constraints)")
  end
  print(string.format("%-22s %14d %14d", method == "lfopc" and "LFOP steps" or "iterations", steps, s.thesis.steps))
  print(string.format("%-22s %14d %14d", "simulations", best.simulations, s.thesis.simulations))
  print(string.format("%-22s %13.1fs %13dm", "wall time", wall, s.thesis.minutes))
  print(string.format("(%d workers; the thesis: an 800 MHz Pentium III)", vs.workers()))
  local cmp = best:compare(vehicle)[1]
  print(cmp)
  return best
end

local keys = which == "both" and { "2", "7" } or which == "all" and { "2", "7", "7r" } or { which }
for _, key in ipairs(keys) do
  if not studies[key] then error("usage: optimise_demo.lua [2|7|7r|both|all] [output-dir] [method]", 0) end
  run_study(key)
end
