-- vehsim.study — vs.optimise: suspension optimisation over one or many scenarios.
--
-- local best = vs.optimise{
--   vehicle   = v,
--   scenarios = { { route = road | "belgian_paving", speed = 30 (km/h), weight = 1,
--                   name = "belgian 30", options = { t_end =, dt =, tyre =, ... } }, ... },
--   variables = { { links = {24, 25, 26, 87, 88, 89} | {"axle*.damper.c1", ...},
--                   min = 0.12, max = 5, start = 1, name = "compression" }, ... },
--   objective = function(runs, x) return number end,       -- runs[i] / runs[name]
--            | criteria = { { numbers = {1, 2, 3, 4}, weight = 0.25, abs = true }, ... },
--   constraints = { { channel = "axle1.deflection", stat = "absmax", max = 0.030 },  -- scaled:
--                   { criterion = 33, max = 110e3, scenario = "name" | k },      -- value/limit - 1
--                   function(runs, x) return g end, ... },  -- g <= 0 as given (vehsim.constraint)
--   equilibrium = "equal_springs_reset_bumpstops",          -- for every scenario
--   method = "lfopc" | "dynamic-q" | "nlopt.slsqp" | ...,
--   options = { dx = 0.05 (ΔX), max_step = 1 (δ), eps_x =, eps_g =, xmu =, xmumax =,
--               max_steps = 1000, max_evaluations = 0 (NLopt methods: 2 000),
--               feasibility = 1e-4 (a point is feasible when every g <= it) },
--   output = "out/opt", resume = false, progress = nil (on when stderr is a terminal),
--   workers = nil (all cores) }
--  -> { x =, f =, baseline_f =, vehicle = optimised copy, history = { rows }, simulations =,
--       result = the optimiser's result, output = dir }
-- x is the best FEASIBLE point evaluated (result.feasible; when no point met
-- every constraint, the least infeasible one and result.converged = false).
--
-- Design variables multiply baseline parameters (thesis 2.54): a variable's
-- links are parameter paths or legacy numbers, "axle*" standing for every
-- axle; new value = baseline × X. Bounds must exceed 2·ΔX, and no variable is
-- ever evaluated below 2·ΔX (thesis §6.3). The study is checked whole before
-- any simulation: unknown parameters, inverted bounds, lower bound <= 2·ΔX,
-- start outside the bounds, unknown fields.
--
-- Each gradient's n + 1 points times the scenarios are simulated at once on
-- all workers (vs.simulate_many); objectives and constraints are Lua
-- functions of the finished runs. Every evaluation is appended to
-- history.csv as it is made; that file is also the checkpoint: with resume =
-- true the optimiser runs again from the start and every point it has
-- already evaluated is answered from the file (bit-exact), so it reaches the
-- same result as an uninterrupted run. The output directory, its lock, the
-- identity a checkpoint must match and its sealed rows are
-- vehsim.checkpoint's. Ctrl-C or SIGTERM stops after the simulations in flight. The output directory also gets lfopc.out and
-- lfopc.grf (the thesis's formats), manifest.lua, optimised_vehicle.lua,
-- convergence plots, the characteristics and the Table 4.3 report of
-- baseline and optimum side by side (compare_<k>.txt/.csv per scenario).
local checkpoint = require "vehsim.checkpoint"
local core = require "vehsim.core"
local files = require "vehsim.files"
local identity = require "vehsim.identity"
local interrupt = require "vehsim.interrupt"
local legacy = require "vehsim.legacy"
local minimize = require "vehsim.minimize"
local progress = require "vehsim.progress"
local constraint = require "vehsim.constraint"
local distribute = require "vehsim.distribute" -- the points over MPI ranks (vs.mpi)
local simulation = require "vehsim.simulation"
local spectral = require "vehsim.linear_study" -- spectral scenarios (no simulation)
local util = require "vehsim.util"
local vehicle = require "vehsim.vehicle" -- vs.vehicle

local plot = require "vehsim.plot"
local report = require "vehsim.report"

-- vs.route.named lives in the `vs` namespace (init.lua), which is being built
-- while this module loads: looked up when a study runs
local function route_named(name) return package.loaded.vehsim.route.named(name) end

local M = {}

-- ---- errors -----------------------------------------------------------------------

local function fail(fmt, ...) util.fail("optimise: " .. fmt, ...) end

local function check_fields(t, allowed, what) util.check_options("optimise: " .. what, t, allowed, "field") end

local function set(list) local s = {} for _, k in ipairs(list) do s[k] = true end return s end

-- ---- the study definition --------------------------------------------------------------

-- Expand one link (a legacy number or a path, "axle*" for every axle) to paths.
local function expand_link(v, link, where)
  if math.type(link) == "integer" then
    local ok, path = pcall(v.path, v, link)
    if not ok then fail("%s: %s", where, tostring(path):gsub("^.-: ", "")) end
    return { path }
  end
  if type(link) ~= "string" then fail("%s: a link is a parameter path or a legacy number, got %s", where, type(link)) end
  local paths = {}
  if link:find("axle*", 1, true) then
    for i = 1, v:n_axles() do paths[#paths + 1] = (link:gsub("axle%*", "axle" .. i)) end
  else
    paths[1] = link
  end
  for _, p in ipairs(paths) do
    local ok, err = pcall(v.get, v, p)
    if not ok then fail("%s: %s", where, tostring(err):gsub("^.-:%d+: ", "")) end
  end
  return paths
end

local function parse_variables(spec, v, dx)
  if type(spec) ~= "table" or #spec == 0 then fail("variables: give at least one { links =, min =, max = }") end
  local vars, owner = {}, {}
  for k, var in ipairs(spec) do
    local where = string.format("variables[%d]", k)
    if type(var) ~= "table" then fail("%s must be a table", where) end
    check_fields(var, set { "links", "min", "max", "start", "name" }, where)
    if type(var.links) ~= "table" or #var.links == 0 then fail("%s: links must list parameters", where) end
    local lo, hi, start = var.min, var.max, var.start or 1
    for name, value in pairs { min = lo, max = hi, start = start } do
      if type(value) ~= "number" or value ~= value or math.abs(value) == math.huge then
        fail("%s.%s must be a finite number, got %s", where, name, tostring(value))
      end
    end
    if lo >= hi then fail("%s: bounds inverted, min %g >= max %g", where, lo, hi) end
    if lo <= 2 * dx then
      fail("%s: min %g must exceed 2·ΔX = %g (no variable is evaluated below it, thesis §6.3)", where, lo, 2 * dx)
    end
    if start < lo or start > hi then fail("%s: start %g is outside [%g, %g]", where, start, lo, hi) end
    local item = { name = var.name or ("X" .. k), min = lo, max = hi, start = start, paths = {}, base = {} }
    for j, link in ipairs(var.links) do
      for _, path in ipairs(expand_link(v, link, string.format("%s.links[%d]", where, j))) do
        if owner[path] then fail("%s: %s is already linked to %s", where, path, owner[path]) end
        owner[path] = item.name
        item.paths[#item.paths + 1] = path
        item.base[#item.base + 1] = v:get(path)
      end
    end
    vars[k] = item
  end
  return vars
end

local function parse_scenarios(spec, study)
  if type(spec) ~= "table" or #spec == 0 then fail("scenarios: give at least one { route =, speed = }") end
  local list, names = {}, {}
  for k, s in ipairs(spec) do
    local where = string.format("scenarios[%d]", k)
    if type(s) ~= "table" then fail("%s must be a table", where) end
    if s.spectral then list[k] = spectral.scenario(s, where, study, fail, names); goto next end -- linear_study.lua
    check_fields(s, set { "route", "speed", "weight", "name", "options" }, where)
    local route = s.route
    local route_name = type(route) == "string" and route or nil
    if route_name then route = route_named(route_name) end
    if not util.is(route, "route") then fail("%s.route must be a route or a route name", where) end
    if type(s.speed) ~= "number" or s.speed <= 0 then fail("%s.speed must be a speed in km/h > 0", where) end
    local weight = s.weight or 1
    if type(weight) ~= "number" or weight ~= weight then fail("%s.weight must be a number", where) end
    local opts = {}
    for key, value in pairs(s.options or {}) do opts[key] = value end
    opts.speed = s.speed
    -- by default the run lasts until the last axle has crossed the whole road (as vs.simulate)
    opts.t_end = opts.t_end or simulation.default_t_end(study.vehicle, route, opts)
    opts.equilibrium = opts.equilibrium or study.equilibrium
    local name = s.name or string.format("%s %g km/h", route_name or ("route " .. k), s.speed)
    if names[name] then fail("%s: name '%s' is used twice", where, name) end
    names[name] = true
    list[k] = { name = name, route = route, route_name = route_name, speed = s.speed, weight = weight,
                options = opts }
    ::next::
  end
  return list
end

-- The objective: a Lua function of the runs, or the thesis's weighted
-- criteria F = Σ_scenarios weight_s Σ_terms w_k Σ_j crit_j (|crit_j| with abs).
local function criteria_objective(spec, scenarios)
  if type(spec) ~= "table" or #spec == 0 then fail("criteria: give { { numbers = {...}, weight =, abs = } }") end
  for k, term in ipairs(spec) do
    local where = string.format("criteria[%d]", k)
    check_fields(term, set { "numbers", "weight", "abs" }, where)
    if type(term.numbers) ~= "table" or #term.numbers == 0 then fail("%s.numbers must list criteria 1-%d", where, legacy.count) end
    for j, n in ipairs(term.numbers) do
      if math.type(n) ~= "integer" or n < 1 or n > legacy.count then
        fail("%s.numbers[%d] = %s: criteria run from 1 to %d", where, j, tostring(n), legacy.count)
      end
    end
  end
  return function(runs)
    local total, terms = 0, {}
    for s, scenario in ipairs(scenarios) do
      for _, term in ipairs(spec) do
        local w = term.weight or 1
        for _, n in ipairs(term.numbers) do
          local value = runs[s]:criterion(n)
          if term.abs then value = math.abs(value) end
          terms[#terms + 1] = { weight = w * scenario.weight, value = value }
          total = total + scenario.weight * w * value
        end
      end
    end
    return total, terms
  end
end

-- ---- output files ----------------------------------------------------------------------

local function show_x(x)
  local t = {}
  for i, v in ipairs(x) do t[i] = string.format("%.6g", v) end
  return "{" .. table.concat(t, ", ") .. "}"
end

local function var_names(vars)
  local t = {}
  for k, var in ipairs(vars) do t[k] = var.name end
  return t
end

local function hexs(x)
  local t = {}
  for i, v in ipairs(x) do t[i] = string.format("%a", v) end
  return table.concat(t, " ")
end

-- ---- evaluating points ------------------------------------------------------------------

-- optimised_vehicle.lua must not pass for the baseline: the vehicle's name
-- gets "(optimised DATE)" (names are at most 63 bytes) and the file a comment
-- header with the study that made it: script, folder, method, X by variable
-- name, F and the date. Returns the renamed vehicle.
local function save_optimum(best_vehicle, path, manifest, vars, result)
  local date = os.date("!%Y-%m-%dT%H:%M:%SZ")
  local t = best_vehicle:table()
  local suffix = " (optimised " .. date:sub(1, 10) .. ")"
  local base = t.name or ""
  if #base > 63 - #suffix then -- cut, and not inside a UTF-8 character
    base = base:sub(1, 63 - #suffix):gsub("[\192-\255][\128-\191]*$", "")
  end
  t.name = base .. suffix
  local named = vehicle(t)
  named:save(path)
  local xs, args = {}, { tostring(manifest.script) }
  for k, var in ipairs(vars) do xs[k] = string.format("%s = %.10g", var.name, result.x[k]) end
  for _, a in ipairs(manifest.arguments) do args[#args + 1] = tostring(a) end
  local head = {
    string.format("-- the optimum of a vehsim study (vs.optimise), not the baseline %q", best_vehicle.name),
    string.format("-- study: %s, output %s", table.concat(args, " "), path:match "^(.*)/" or "."),
    string.format("-- method %s, vehsim %s, started %s, written %s", manifest.method, manifest.vehsim,
                  manifest.started, date),
    "-- X (factors on the baseline's values): " .. table.concat(xs, ", "),
    string.format("-- F = %.10g; %s (%s)%s", result.f, result.converged and "converged" or "NOT converged",
                  tostring(result.reason), result.feasible == false and "; NO FEASIBLE POINT (least infeasible)" or ""),
  }
  local f = assert(io.open(path, "rb"))
  local text = f:read "a"
  f:close()
  -- a newline in a script name or folder must not end the comment
  files.write_string(path, (table.concat(head, "\n"):gsub("[%c]", function(c) return c == "\n" and c or "?" end))
                           .. "\n" .. text)
  return named
end

-- The vehicle at design point x: each linked parameter = baseline × x_k.
local function vehicle_at(ctx, x)
  local w = ctx.vehicle:copy()
  for k, var in ipairs(ctx.vars) do
    for j, path in ipairs(var.paths) do
      local ok, err = pcall(w.set, w, path, var.base[j] * x[k])
      if not ok then
        util.reraise(err, "%s: %s = %g makes %s invalid: %s", ctx.label, var.name, x[k], path, util.message(err))
      end
    end
  end
  return w
end

-- Evaluate design points here: every point's scenarios simulated in one
-- parallel batch, then the objective and constraints (Lua, on the finished runs).
local function evaluate_here(ctx, points)
  local jobs, scenarios = {}, ctx.scenarios
  for _, x in ipairs(points) do
    local w = vehicle_at(ctx, x)
    for _, s in ipairs(scenarios) do jobs[#jobs + 1] = { w, s.route, s.options } end
  end
  local runs, errors = spectral.simulate_many(jobs) -- simulated, or spectral (linear_study.lua)
  local results = {}
  for t, x in ipairs(points) do
    local base = (t - 1) * #scenarios
    local set_runs = {}
    for s, scenario in ipairs(scenarios) do
      if not runs[base + s] then
        util.reraise(errors[base + s], "%s: scenario '%s' at X = %s: %s", ctx.label, scenario.name, show_x(x), tostring(errors[base + s]))
      end
      set_runs[s] = runs[base + s]
      set_runs[scenario.name] = set_runs[s]
    end
    local F, terms = ctx.objective(set_runs, x)
    if type(F) ~= "number" or F ~= F then
      util.fail("%s: the objective returned %s at X = %s (a number is needed)", ctx.label, tostring(F), show_x(x))
    end
    local g = {}
    for j, c in ipairs(ctx.constraints or {}) do
      g[j] = c.fn(set_runs, x)
      if type(g[j]) ~= "number" or g[j] ~= g[j] then
        util.fail("%s: constraint %s returned %s at X = %s", ctx.label, c.name, tostring(g[j]), show_x(x))
      end
    end
    results[t] = { f = F, g = g, terms = terms }
  end
  return results
end

-- Evaluate design points, here or (under MPI, ctx.pool) in chunks on
-- every rank (vehsim.distribute), the results in point order either way.
-- on_result(t, result), if given, sees each result in point order as soon as
-- it and every one before it are known. Returns
-- { { f =, g = {...}, terms = criteria terms or nil }, ... }.
function M.evaluate(ctx, points, on_result)
  if ctx.pool then return ctx.pool:map(points, function(xs) return evaluate_here(ctx, xs) end, on_result) end
  local results = evaluate_here(ctx, points)
  if on_result then for t = 1, #results do on_result(t, results[t]) end end
  return results
end

-- A rank other than 0 in a study: it evaluates the points rank 0 hands it
-- and returns rank 0's answer (vehsim.distribute).
local function serve(label, ctx)
  return distribute.serve(label, function(xs) return evaluate_here(ctx, xs) end)
end

-- ---- the checkpoint's files ---------------------------------------------------------------

-- history.csv: evaluation, the exact X, F and g (hex floats, what a resumed
-- study answers from), the same in decimal for people, the row's seal
local function history_layout(vars, constraints)
  local head = { "evaluation", "x_exact", "F", "g_exact" }
  for _, var in ipairs(vars) do head[#head + 1] = var.name end
  head[#head + 1] = "objective"
  for _, c in ipairs(constraints) do head[#head + 1] = c.name end
  head[#head + 1] = "check"
  return { header = table.concat(head, ","), counter = true, x_cell = 2, n_x = #vars, f_cell = 3, g_cell = 4,
           n_g = #constraints }
end

-- lfopc.grf (thesis §4.1.6), a record per evaluation: F; the number of F(i);
-- "weight value" pairs; n; X
local function grf_record(F, terms, x)
  terms = terms or { { weight = 1, value = F } }
  local rec = { string.format("%.7E", F), tostring(#terms) }
  for _, term in ipairs(terms) do rec[#rec + 1] = string.format("%.7E %.7E", term.weight, term.value) end
  rec[#rec + 1] = tostring(#x)
  for k = 1, #x do rec[#rec + 1] = string.format("%.7E", x[k]) end
  return table.concat(rec, "\n") .. "\n"
end

-- The bytes of lfopc.grf that hold its first `count` records (nil, why when
-- it holds fewer): on resume the file is cut to the rows history.csv keeps.
local function grf_keep(text, count)
  local pos = 1
  local function line()
    local nl = text:find("\n", pos, true)
    if not nl then return nil end
    local l = text:sub(pos, nl - 1)
    pos = nl + 1
    return l
  end
  for r = 1, count do
    local ok = line() and true
    local m = ok and math.tointeger(tonumber(line()))
    for _ = 1, m or 0 do ok = ok and line() ~= nil end
    local n = ok and m and math.tointeger(tonumber(line()))
    for _ = 1, n or 0 do ok = ok and line() ~= nil end
    if not (ok and m and n) then return nil, string.format("it holds %d complete records for %d rows", r - 1, count) end
  end
  return pos - 1
end

-- the progress callback, keeping every step for lfopc.out
local function steps_into(steps, report)
  return function(info)
    steps[#steps + 1] = info
    return report(info)
  end
end

-- ---- the study ---------------------------------------------------------------------------

local STUDY_FIELDS = set { "vehicle", "scenarios", "variables", "objective", "criteria", "constraints",
                           "equilibrium", "method", "options", "output", "resume", "progress", "workers" }
local OPTION_NAMES = { dx = "fd_step", max_step = "delta", eps_x = "eps_x", eps_g = "eps_g", xmu = "xmu",
                       xmumax = "xmumax", max_steps = "max_steps", max_evaluations = "max_evaluations",
                       feasibility = "feasibility", noise = "noise", eps_f = "eps_f", curvature = "curvature",
                       saddle = "saddle" }
local STUDY_NAME = {}
for study_name, core_name in pairs(OPTION_NAMES) do STUDY_NAME[core_name] = study_name end

-- The core checks every option and names it as the core does (delta,
-- fd_step): say it as the study does (max_step, dx).
local function study_option_names(message)
  local function name(core_name) return "options." .. (STUDY_NAME[core_name] or core_name) .. " =" end
  return (message:gsub("optimiser option ([%w_]+) =", name):gsub("options%.([%w_]+) =", name))
end

-- A variable that cannot act is refused, one that may not act everywhere is
-- warned about (issue 13: both "converged" at X = 1 after 2 simulations):
-- a parameter that is 0 in the baseline stays 0 at baseline × X, and the
-- spring preloads are set by the equilibrium (equal spring forces, the
-- bump-stop reset) before every run, whatever X made them.
local RESETS_PRELOADS = { equal_springs_reset_bumpstops = true, equal_springs = true, reset_bumpstops = true }

local function check_variables_act(vars, scenarios)
  for k, var in ipairs(vars) do
    local dead = {}
    for j, path in ipairs(var.paths) do
      if var.base[j] == 0 then
        dead[#dead + 1] = path .. " (0 in the baseline)"
      elseif path:match "^axle%d+%.spring%.initial$" then
        local reset = {}
        for _, s in ipairs(scenarios) do
          local eq = s.options.equilibrium or "equal_springs_reset_bumpstops" -- the simulation's default
          if RESETS_PRELOADS[eq] then reset[#reset + 1] = s.name end
        end
        if #reset == #scenarios then
          dead[#dead + 1] = path .. " (set by the equilibrium '" .. (scenarios[1].options.equilibrium or
                                     "equal_springs_reset_bumpstops") .. "' before every run)"
        elseif #reset > 0 then
          io.stderr:write(string.format("optimise: warning: variables[%d] (%s): %s is set by the equilibrium " ..
                                        "in scenario(s) %s, so X does not act there\n", k, var.name, path,
                                        table.concat(reset, ", ")))
        end
      end
    end
    if #dead == #var.paths then
      fail("variables[%d] (%s) cannot act: %s; baseline × X never changes it", k, var.name, table.concat(dead, ", "))
    elseif #dead > 0 then
      io.stderr:write(string.format("optimise: warning: variables[%d] (%s) does not act on %s\n", k, var.name,
                                    table.concat(dead, ", ")))
    end
  end
end

-- M.optimise in its phases: check the study (nothing touched yet), open the
-- output directory and its checkpoint, build the problem (the batch of
-- evaluations and the progress lines), run the optimiser, write the results.

-- Phase 1: every input checked, the optimiser's own checks included, before
-- the output directory is touched. Returns the study's plan.
local function check_study(study)
  if type(study) ~= "table" then fail("expected a table { vehicle =, scenarios =, variables =, ... }") end
  check_fields(study, STUDY_FIELDS, "study")
  local v = study.vehicle
  if not util.is(v, "vehicle") then fail("vehicle must be a vehicle (vs.vehicle{...})") end
  local opts = study.options or {}
  for key in pairs(opts) do
    if not OPTION_NAMES[key] then
      fail("options: unknown option '%s' (dx = ΔX, the finite-difference step; max_step = δ, LFOP's " ..
           "largest step; eps_x, eps_g, xmu, xmumax, max_steps, max_evaluations, feasibility, noise, eps_f, curvature, saddle)", tostring(key))
    end
  end
  local dx = opts.dx or 0.05
  if type(dx) ~= "number" or not (dx > 0 and dx < math.huge) then
    fail("options.dx (ΔX) = %s must be a finite number > 0", tostring(dx))
  end
  local method = study.method or "lfopc"
  local known = false
  for _, m in ipairs(core.optim.methods) do known = known or m == method end
  if not known then fail("method '%s': one of %s", tostring(method), table.concat(core.optim.methods, ", ")) end
  local vars = parse_variables(study.variables, v, dx)
  local scenarios = parse_scenarios(study.scenarios, study)
  check_variables_act(vars, scenarios)
  local objective
  if study.objective and study.criteria then fail("give objective or criteria, not both") end
  if study.criteria then
    objective = criteria_objective(study.criteria, scenarios)
  elseif type(study.objective) == "function" then
    objective = study.objective
  else
    fail("objective must be a function of the runs (or give criteria)")
  end
  local constraints = constraint.parse(study.constraints, scenarios, fail)
  if type(study.output) ~= "string" or study.output == "" then fail("output must be a directory path") end
  if study.workers then simulation.workers(study.workers) end
  local progress = study.progress
  if progress == nil then progress = core.is_terminal(2) end

  local x0, lower, upper = {}, {}, {}
  for k, var in ipairs(vars) do x0[k], lower[k], upper[k] = var.start, var.min, var.max end
  local core_opts = { fd_step = dx, floor = 2 * dx }
  -- NLopt's own tolerances are never met on ΔX = 0.05 differences of simulated
  -- VDVs (SLSQP ran past 21 000 simulations on the demo study): a cap unless
  -- the study sets one
  if method:find "^nlopt" then core_opts.max_evaluations = 2000 end
  for key, value in pairs(opts) do core_opts[OPTION_NAMES[key]] = value end
  core_opts.fd_step = dx
  local ok_opts, why = pcall(core.optim.minimize, { batch = function() end, check = true, x0 = x0,
                                                    lower = lower, upper = upper, method = method,
                                                    options = core_opts,
                                                    constraints = { inequality = #constraints } })
  if not ok_opts then fail("%s", study_option_names(tostring(why)):gsub("^.-minimize: ", "")) end
  return { vehicle = v, opts = opts, method = method, vars = vars, scenarios = scenarios,
           objective = objective, constraints = constraints, dir = study.output, progress = progress,
           x0 = x0, lower = lower, upper = upper, core_opts = core_opts,
           ctx = { vehicle = v, vars = vars, scenarios = scenarios, objective = objective,
                   constraints = constraints, label = "optimise" } }
end

-- Phase 2: the output directory and its checkpoint: the points already
-- evaluated, trusted only when every input is unchanged and the first one
-- re-evaluates to the same bits. Returns the checkpoint and the cache of
-- evaluated points (hexs(x) -> { f, g }).
local function open_output(study, plan)
  local ck = checkpoint.open {
    label = "optimise", dir = plan.dir, resume = study.resume,
    identity = identity.study { objective = study.criteria or study.objective,
                                           constraints = study.constraints or {}, vehicle = plan.vehicle,
                                           scenarios = plan.scenarios, variables = plan.vars, bounds = true, start = true,
                                           method = plan.method, options = plan.opts },
    table = "history.csv", layout = history_layout(plan.vars, plan.constraints),
    streams = { { name = "lfopc.grf", keep = grf_keep } },
  }
  local cache = {}
  for _, row in ipairs(ck.rows) do cache[hexs(row.x)] = { f = row.f, g = row.g } end
  ck:probe(function(x) return M.evaluate(plan.ctx, { x })[1] end)
  return ck, cache
end

-- The manifest of a running study (what, with which inputs, since when).
local function start_manifest(plan, ck)
  local var_desc, scen_desc = {}, {}
  for k, var in ipairs(plan.vars) do
    var_desc[k] = { name = var.name, min = var.min, max = var.max, start = var.start, paths = var.paths }
  end
  for k, s in ipairs(plan.scenarios) do
    scen_desc[k] = { name = s.name, route = s.route_name, route_hash = ck:component("scenarios[" .. k .. "].route"),
                     speed = s.speed, weight = s.weight, options = s.options }
  end
  local started = os.time()
  return {
    vehsim = core.version, script = arg and arg[0] or "(interactive)", arguments = arg and { table.unpack(arg) } or {},
    vehicle = { name = plan.vehicle.name, hash = identity.vehicle_hash(plan.vehicle) }, variables = var_desc,
    scenarios = scen_desc, method = plan.method, options = plan.opts, workers = simulation.workers(), status = "running",
    mpi = distribute.manifest(plan.ctx.pool), -- ranks, threads per rank, host names
    started = os.date("!%Y-%m-%dT%H:%M:%SZ", started), resumed = ck.resumed and #ck.rows or nil,
    probe = ck.probe_seconds and { x = ck.rows[1].x, seconds = ck.probe_seconds } or nil,
  }
end

-- Phase 3: the problem the optimiser sees. batch(points) evaluates points
-- (simulations for the new ones in one parallel batch; each recorded in
-- lfopc.grf and history.csv); report(info) updates the progress line. The counts
-- go in `count` (simulations, evaluations, cached_hits).
local function build_problem(plan, ck, cache, count, line)
  local vars, scenarios = plan.vars, plan.scenarios
  local function show_counts()
    line:update { evaluations = count.evaluations, simulations = count.simulations, cached = count.cached_hits }
  end

  local function batch(points)
    local out, todo, fresh = {}, {}, {}
    for i, x in ipairs(points) do
      local key = hexs(x)
      if cache[key] then
        out[i] = { f = cache[key].f, g = cache[key].g }
        count.cached_hits = count.cached_hits + 1
      else
        todo[#todo + 1] = i
        fresh[#fresh + 1] = x
      end
    end
    if #fresh == 0 then return out end
    local results = M.evaluate(plan.ctx, fresh)
    count.simulations = count.simulations + #fresh * #scenarios
    for t, i in ipairs(todo) do
      local x, F, g, terms = points[i], results[t].f, results[t].g, results[t].terms
      out[i] = { f = F, g = g, terms = terms }
      local key = hexs(x)
      cache[key] = out[i]
      count.evaluations = count.evaluations + 1
      -- lfopc.grf first, then the row of history.csv (the checkpoint): a kill
      -- between them leaves a record too many in lfopc.grf, cut on resume
      ck:write("lfopc.grf", grf_record(F, terms, x))
      local cells = { tostring(count.evaluations), key, string.format("%a", F), hexs(g) }
      for k = 1, #vars do cells[#cells + 1] = string.format("%.10g", x[k]) end
      cells[#cells + 1] = string.format("%.10g", F)
      for j = 1, #g do cells[#cells + 1] = string.format("%.10g", g[j]) end
      ck:append(table.concat(cells, ","))
    end
    show_counts() -- a step may take many batches: the counts move between steps too
    return out
  end

  -- the progress line at each optimiser step: phase and step, the answer so far
  -- (the best feasible F and its X, or the least violation while nothing is
  -- feasible). No ETA: an iterative method stops when it converges, which no
  -- count foretells; max_steps bounds each phase (and the phases are not
  -- counted beforehand), so the cap is shown instead, as a cap.
  local cap = plan.method:find "^nlopt" and plan.core_opts.max_evaluations
              and string.format(" (at most %d evaluations)", plan.core_opts.max_evaluations)
              or not plan.method:find "^nlopt" and string.format(" (at most %d%s)", plan.core_opts.max_steps or 1000,
                                                                  plan.method == "lfopc" and " a phase" or "")
              or ""
  local function report(info)
    local feasible -- nil before the first point
    if info.best_x then feasible = info.best_feasible == true end
    line:update { phase = string.format("phase %d step %d%s", info.phase, info.step, cap),
                  best_f = feasible and info.best_f or nil, best_x = feasible and info.best_x or nil,
                  feasible = feasible, violation = info.best_violation }
    show_counts()
  end
  return batch, report
end

-- Phase 4 on failure: what is known so far goes to disk (best effort: a full
-- disk must not hide the first failure), then the error goes on up.
local function record_failure(plan, ck, manifest, steps, count, result)
  local message = study_option_names(tostring(result))
  manifest.status = interrupt.is(result) and "interrupted" or "failed"
  manifest.error = message
  manifest.finished = os.date("!%Y-%m-%dT%H:%M:%SZ")
  manifest.simulations = count.simulations
  pcall(ck.close_files, ck)
  pcall(files.write, plan.dir .. "/lfopc.out", function(f)
    assert(f:write(minimize.lfopc_out { history = steps, inequality = {} }))
    assert(f:write(string.format("STOPPED (%s) AFTER %d EVALUATIONS: THE RUN IS INCOMPLETE\n",
                                 manifest.status, count.evaluations)))
  end)
  pcall(ck.write_manifest, ck, manifest)
  if manifest.status == "interrupted" then
    util.fail_as("interrupted", nil, "optimise: interrupted after %d evaluations; they are kept in %s — run again " ..
                                         "with resume = true to continue", count.evaluations, ck.table_path)
  end
  error(util.is(result, "error") and util.with_message(result, study_option_names(result.message)) or message, 0)
end

-- Phase 4: the optimiser over the problem. Returns its result (a minimize.Result).
local function run_optimiser(plan, ck, cache, manifest, count, outer)
  local steps = {}
  -- finished here when the optimiser is (the plots and the comparison come after it), or by
  -- <close> on an error or Ctrl-C
  local line <close> = progress.line { what = plan.method, names = var_names(plan.vars), enabled = plan.progress,
                                       parent = outer }
  local batch, report = build_problem(plan, ck, cache, count, line)
  local ok, result = pcall(core.optim.minimize, {
    batch = batch, constraints = { inequality = #plan.constraints }, x0 = plan.x0, lower = plan.lower,
    upper = plan.upper, method = plan.method, options = plan.core_opts, progress = steps_into(steps, report),
  })
  if not ok then
    line:finish(progress.why(result))
    record_failure(plan, ck, manifest, steps, count, result)
  end
  -- the last record of lfopc.grf is the answer (its F and X), as in lfopc.out
  -- (cut again on resume, which keeps only the evaluations' records)
  local answer = cache[hexs(result.x)]
  ck:write("lfopc.grf", grf_record(result.f, answer and answer.terms, result.x))
  ck:close_files() -- checked: the checkpoint is whole on disk
  line:update { best_f = result.feasible and result.f or nil, best_x = result.x, feasible = result.feasible,
                violation = result.max_violation }
  line:finish(result.converged and "converged" or "stopped: not converged")
  return setmetatable(result, minimize.Result)
end

-- Phase 5: the optimised vehicle, lfopc.out, the finished manifest, the
-- plots and the baseline-vs-optimum comparison. Returns the study's answer.
local function write_results(plan, ck, cache, manifest, count, result)
  local dir, v = plan.dir, plan.vehicle
  local best_vehicle = vehicle_at(plan.ctx, result.x)
  best_vehicle = save_optimum(best_vehicle, dir .. "/optimised_vehicle.lua", manifest, plan.vars, result)
  files.write(dir .. "/lfopc.out", function(f) f:write(minimize.lfopc_out(result)) end)
  local baseline_f = cache[hexs(plan.x0)] and cache[hexs(plan.x0)].f
  manifest.status = "finished"
  manifest.finished = os.date("!%Y-%m-%dT%H:%M:%SZ")
  manifest.simulations = count.simulations
  manifest.evaluations = count.evaluations
  manifest.result = { x = result.x, f = result.f, baseline_f = baseline_f, converged = result.converged,
                      feasible = result.feasible, reason = result.reason, constraints = result.inequality }
  ck:write_manifest(manifest)
  local best = { x = result.x, f = result.f, baseline_f = baseline_f, vehicle = best_vehicle, history = ck.lines,
                 simulations = count.simulations, evaluations = count.evaluations, result = result, output = dir,
                 variables = plan.vars, scenarios = plan.scenarios, objective = plan.objective,
                 constraints = plan.constraints }
  M.write_plots(best, v)
  setmetatable(best, M.Best)
  -- the final comparison: baseline vs optimum on every scenario (Table 4.3 report)
  -- (a failed plot or comparison is reported and the optimum kept; Ctrl-C still stops)
  local ok_cmp, err_cmp = interrupt.pcall(best.compare, best, v)
  if not ok_cmp then io.stderr:write("optimise: comparison not written: ", tostring(err_cmp), "\n") end
  return best
end

-- The answer of vs.optimise as data (rank 0 sends it to every rank) and
-- back (on the ranks that served the study).
local function pack_best(best)
  return { x = best.x, f = best.f, baseline_f = best.baseline_f, vehicle = best.vehicle:table(),
           history = best.history, simulations = best.simulations, evaluations = best.evaluations,
           result = best.result, output = best.output }
end

local function unpack_best(plan, data)
  data.vehicle = vehicle(data.vehicle)
  data.variables, data.scenarios = plan.vars, plan.scenarios
  data.objective, data.constraints = plan.objective, plan.constraints
  setmetatable(data.result, minimize.Result)
  return setmetatable(data, M.Best)
end

-- Rank 0's (or the one process's) optimisation, every phase.
local function optimise_here(study, plan, outer)
  local ck <close>, cache = open_output(study, plan)
  local manifest = start_manifest(plan, ck)
  ck:write_manifest(manifest)
  ck:start()
  local count = { simulations = 0, evaluations = #ck.lines, cached_hits = 0 }
  local result = run_optimiser(plan, ck, cache, manifest, count, outer)
  return write_results(plan, ck, cache, manifest, count, result)
end

-- outer: the progress line of a multistart running this study. Under MPI
-- rank 0 runs it and the other ranks serve its points (vehsim.distribute).
local function optimise(study, outer)
  local plan = check_study(study)
  if not distribute.root then return unpack_best(plan, serve("optimise", plan.ctx)) end
  plan.ctx.pool = distribute.begin("optimise") -- nil for one process
  return distribute.drive(plan.ctx.pool, function() return optimise_here(study, plan, outer) end, pack_best)
end

function M.optimise(study) return optimise(study) end

-- ---- after the optimisation: plots and comparisons -----------------------------------------

M.Best = {}
M.Best.__index = M.Best

function M.Best.__tostring(b)
  local xs = {}
  for k, var in ipairs(b.variables) do xs[k] = string.format("%s = %.4f", var.name, b.x[k]) end
  local change = b.baseline_f and string.format(" (baseline %.4g, %+.1f %%)", b.baseline_f,
                                                  100 * (b.f - b.baseline_f) / math.abs(b.baseline_f)) or ""
  local cons = {}
  for j, c in ipairs(b.constraints or {}) do cons[j] = constraint.describe(c, b.result.inequality[j]) end
  local r = b.result
  return string.format("%s F = %.4g%s at %s; %d simulations%s; %s (%s)",
                       r.feasible == false and "NO FEASIBLE POINT FOUND: least infeasible point" or "optimum",
                       b.f, change, table.concat(xs, ", "), b.simulations,
                       #cons > 0 and "; " .. table.concat(cons, "; ") or "",
                       r.converged and "converged" or "NOT converged", r.reason)
end

-- history rows back to numbers: evaluation index, x values, F
local function parse_rows(rows, n)
  local ev, xs, fs = {}, {}, {}
  for i, line in ipairs(rows) do
    local cells = {}
    for c in (line .. ","):gmatch "([^,]*)," do cells[#cells + 1] = c end
    ev[i] = tonumber(cells[1])
    fs[i] = tonumber(cells[4 + n + 1])
    for k = 1, n do
      xs[k] = xs[k] or {}
      xs[k][i] = tonumber(cells[4 + k])
    end
  end
  return ev, xs, fs
end

function M.write_plots(best, baseline_vehicle)
  local dir, n = best.output, #best.variables
  local ev, xs, fs = parse_rows(best.history, n)
  local ok, err = interrupt.pcall(function()
    plot.xy { file = dir .. "/convergence.png", title = "The study's objective per simulation (thesis Fig. 4.3)",
                 xlabel = "evaluation (finite-difference points included)", ylabel = "study objective F",
                 series = { { x = ev, y = fs, title = "F", style = "linespoints" } } }
    local series = {}
    for k, var in ipairs(best.variables) do series[k] = { x = ev, y = xs[k], title = var.name, style = "lines" } end
    plot.xy { file = dir .. "/variables.png", title = "Design variables per simulation",
                 xlabel = "evaluation", ylabel = "X (multiplies the baseline)", series = series }
    -- characteristics of the components the variables touch: baseline vs optimum
    local seen = {}
    for _, var in ipairs(best.variables) do
      for _, path in ipairs(var.paths) do
        local axle, part = path:match "^axle(%d+)%.(%a+)"
        if axle and not seen[axle .. part] and part ~= "unsprung_mass" and part ~= "spacing" and part ~= "arm" then
          seen[axle .. part] = true
          local function ch(w)
            local a = w.axles[tonumber(axle)][part]
            return a.characteristic or (a.stiffness and a.stiffness.characteristic)
          end
          local a, b = ch(baseline_vehicle), ch(best.vehicle)
          if a and b then
            plot.characteristic({ { a, title = "baseline" }, { b, title = "optimum" } },
                                   string.format("%s/axle%s_%s.png", dir, axle, part),
                                   { title = string.format("axle %s %s: baseline and optimum", axle, part),
                                     kind = require("vehsim.channels").components[part] and part or nil })
          end
        end
      end
    end
  end)
  if not ok then io.stderr:write("optimise: plots not written: ", tostring(err), "\n") end
end

-- The study's own objective and constraints for the baseline (X = 1) and the
-- optimum, from one run of each on every scenario: lines of text and CSV
-- rows (channel,unit,statistic,baseline,optimum,change_percent).
local function study_rows(best, runs_a, runs_b)
  local ones = {}
  for k = 1, #best.variables do ones[k] = 1 end
  local function pct(a, b) return a ~= 0 and 100 * (b - a) / math.abs(a) or 0 / 0 end
  local fa, fb = best.objective(runs_a, ones), best.objective(runs_b, best.x)
  local text = { string.format("%-40s %14s %14s %9s", "the study (all scenarios)", "baseline", "optimum", "%"),
                 string.format("%-40s %14.6g %14.6g %9.1f", "study objective F", fa, fb, pct(fa, fb)) }
  local csv = { table.concat({ "study objective F", "", "study", string.format("%.10g", fa), string.format("%.10g", fb),
                               string.format("%.4g", pct(fa, fb)) }, ",") }
  for j, c in ipairs(best.constraints or {}) do
    local ga, gb = c.fn(runs_a, ones), c.fn(runs_b, best.x)
    local label = c.value and string.format("%s (%s %.6g)", c.what, c.sense, c.limit) or c.name .. " g"
    local va, vb = c.value and c.value(ga) or ga, c.value and c.value(gb) or gb
    text[#text + 1] = string.format("%-40s %14.6g %14.6g %9.1f", "constraint " .. j .. ": " .. label, va, vb, pct(va, vb))
    text[#text + 1] = string.format("%-40s %14.4g %14.4g", "  scaled g (<= 0 feasible)", ga, gb)
    csv[#csv + 1] = table.concat({ '"constraint ' .. j .. ": " .. label:gsub('"', "'") .. '"', "", "study",
                                   string.format("%.10g", va), string.format("%.10g", vb),
                                   string.format("%.4g", pct(va, vb)) }, ",")
    csv[#csv + 1] = table.concat({ '"constraint ' .. j .. ' g"', "", "study_scaled", string.format("%.10g", ga),
                                   string.format("%.10g", gb), "" }, ",")
  end
  text[#text + 1] = "(the \"objective\" row of the VDV table below is the thesis's mean of four VDVs, not the study's)"
  return text, csv
end

-- Baseline vs optimum on every scenario: the study's own objective and
-- constraints first, then the Table 4.3 report side by side, written to
-- DIR/compare_<k>.{csv,txt}; returns the comparisons.
function M.Best:compare(baseline_vehicle)
  local out, runs_a, runs_b = {}, {}, {}
  for k, s in ipairs(self.scenarios) do
    runs_a[k] = spectral.run(baseline_vehicle, s) -- simulated, or spectral
    runs_b[k] = spectral.run(self.vehicle, s)
    runs_a[s.name], runs_b[s.name] = runs_a[k], runs_b[k]
    -- a spectral scenario has no Table 4.3 report: false, and no files
    out[k] = not spectral.skip(s) and report.compare(runs_a[k], runs_b[k], { titles = { "baseline", "optimum" } })
  end
  local text, csv = study_rows(self, runs_a, runs_b)
  for k, c in ipairs(out) do
    if not c then goto next end
    local base = string.format("%s/compare_%d", self.output, k)
    c:write(base)
    -- the study's rows before the thesis's table, in both files
    local f = io.open(base .. ".csv")
    local head, rest = f:read "l", f:read "a"
    f:close()
    files.write(base .. ".csv", function(w) w:write(head, "\n", table.concat(csv, "\n"), "\n", rest) end)
    f = io.open(base .. ".txt")
    local table_text = f:read "a"
    f:close()
    files.write(base .. ".txt", function(w) w:write(table.concat(text, "\n"), "\n\n", table_text) end)
    c.study = text
    ::next::
  end
  return out
end

-- ---- design-space studies ------------------------------------------------------------------

-- vs.sweep{ vehicle =, scenarios = {...}, variables = { { links =, values = {...} } or
--             { links =, from =, to =, count = }, ... (one or two) },
--           objective = | criteria =, output = dir, paths = { { x = {...}, y = {...},
--             title = } | an optimisation result, ... }, resume = false, workers = }
--  -> { axes = { values1, values2 }, f = grid (f[j][i] at values1[i], values2[j]),
--       baseline = F at X = 1, improvement = grid of 100·(F_base − F)/F_base,
--       best = { x =, f = }, files = { csv =, map = } }
-- Every grid point (its scenarios) is simulated in parallel, a row of the grid
-- at a time; sweep.csv grows a line per point as they finish (resume = true
-- skips the points already there). The map is the thesis's Fig. 1.23: the
-- percentage improvement over the baseline (X = 1), with optimisation paths
-- (e.g. LFOPC's and Dynamic-Q's) drawn on it.
local SWEEP_FIELDS = set { "vehicle", "scenarios", "variables", "objective", "criteria", "equilibrium",
                           "output", "paths", "resume", "workers", "progress", "title" }

local function sweep_values(var, where)
  if var.values then
    if type(var.values) ~= "table" or #var.values < 2 then fail("%s.values needs at least 2 numbers", where) end
    for i, x in ipairs(var.values) do
      if type(x) ~= "number" or x <= 0 then fail("%s.values[%d] = %s must be a number > 0", where, i, tostring(x)) end
      if i > 1 and x <= var.values[i - 1] then fail("%s.values must increase (entry %d)", where, i) end
    end
    return var.values
  end
  local from, to, count = var.from, var.to, var.count
  if type(from) ~= "number" or type(to) ~= "number" or from <= 0 or to <= from then
    fail("%s: give values = {...} or from < to (both > 0)", where)
  end
  if math.type(count) ~= "integer" or count < 2 then fail("%s.count must be an integer >= 2", where) end
  local values = {}
  for i = 1, count do values[i] = from + (to - from) * (i - 1) / (count - 1) end
  return values
end

-- M.sweep in its phases: check the spec, open sweep.csv (the checkpoint),
-- evaluate the grid a row at a time, then the map and its plot.

-- Phase 1: every input checked. Returns the sweep's plan.
local function check_sweep(spec)
  if type(spec) ~= "table" then fail("sweep: expected a table") end
  check_fields(spec, SWEEP_FIELDS, "sweep")
  local v = spec.vehicle
  if not util.is(v, "vehicle") then fail("sweep: vehicle must be a vehicle") end
  if type(spec.variables) ~= "table" or #spec.variables < 1 or #spec.variables > 2 then
    fail("sweep: give one or two variables")
  end
  local vars, axes = {}, {}
  for k, var in ipairs(spec.variables) do
    local where = string.format("variables[%d]", k)
    check_fields(var, set { "links", "values", "from", "to", "count", "name" }, where)
    axes[k] = sweep_values(var, where)
    local lo, hi = axes[k][1], axes[k][#axes[k]]
    local parsed = parse_variables({ { links = var.links, min = math.min(lo, 1) / 2, max = math.max(hi, 1) * 2,
                                       name = var.name or ("X" .. k) } }, v, 0)[1]
    vars[k] = parsed
  end
  local scenarios = parse_scenarios(spec.scenarios, spec)
  local objective
  if spec.criteria then objective = criteria_objective(spec.criteria, scenarios)
  elseif type(spec.objective) == "function" then objective = spec.objective
  else fail("sweep: objective must be a function of the runs (or give criteria)") end
  if type(spec.output) ~= "string" then fail("sweep: output must be a directory path") end
  if spec.workers then simulation.workers(spec.workers) end
  return { vehicle = v, vars = vars, axes = axes, scenarios = scenarios, dir = spec.output,
           ctx = { vehicle = v, vars = vars, scenarios = scenarios, objective = objective, label = "sweep" } }
end

-- Phase 2: sweep.csv is the checkpoint: the identity covers what decides the
-- numbers at a point X, not the grid, so a refined grid of the same sweep
-- reuses it. Returns the checkpoint and the points done (hexs(x) -> F).
local function open_sweep(spec, plan)
  local head = { "x_exact", "F_exact" }
  for _, var in ipairs(plan.vars) do head[#head + 1] = var.name end
  head[#head + 1] = "F"
  head[#head + 1] = "check"
  local ck = checkpoint.open {
    label = "sweep", dir = plan.dir, resume = spec.resume,
    identity = identity.study { objective = spec.criteria or spec.objective, vehicle = plan.vehicle,
                                           scenarios = plan.scenarios, variables = plan.vars },
    table = "sweep.csv", layout = { header = table.concat(head, ","), x_cell = 1, n_x = #plan.vars, f_cell = 2 },
  }
  local done = {}
  for _, row in ipairs(ck.rows) do done[hexs(row.x)] = row.f end
  ck:probe(function(x) return M.evaluate(plan.ctx, { x })[1] end)
  return ck, done
end

-- The grid's point (i, j) (j = 1 for one variable).
local function grid_point(plan, i, j)
  local axes = plan.axes
  return #plan.vars == 2 and { axes[1][i], axes[2][j] } or { axes[1][i] }
end

-- The sweep's progress line: the grid's distinct points done (from sweep.csv
-- or here) of all, the best F so far and its X. Returns the line and
-- show(evaluated), called after each row.
local function sweep_line(spec, plan, rows, done)
  local total, seen, counted, best = 0, {}, {}, nil
  for _, row in ipairs(rows) do
    for _, x in ipairs(row) do
      local key = hexs(x)
      if not seen[key] then seen[key], total = true, total + 1 end
    end
  end
  local n_done, r_next = 0, 1
  local line = progress.line { what = "sweep", total = total, unit = "points", names = var_names(plan.vars),
                               enabled = spec.progress }
  local function show(evaluated)
    for r = r_next, #rows do -- the rows finished since the last call
      local complete = true
      for _, x in ipairs(rows[r]) do
        local key = hexs(x)
        local F = done[key]
        if F == nil then complete = false
        elseif not counted[key] then
          counted[key], n_done = true, n_done + 1
          if not best or F < best.f then best = { f = F, x = x } end
        end
      end
      if not complete then break end
      r_next = r + 1
    end
    line:update { done = n_done, fresh = evaluated, evaluations = evaluated,
                  simulations = evaluated * #plan.scenarios, cached = n_done - evaluated,
                  best_f = best and best.f, best_x = best and best.x }
  end
  return line, show
end

-- Phase 3: the grid a row at a time (the baseline X = 1 first): each row in
-- parallel, sweep.csv growing as it goes. On failure the manifest says so and
-- the error goes on up. Returns the number of points evaluated here.
local function evaluate_grid(spec, plan, ck, done, manifest, ones)
  local axes, ny = plan.axes, #plan.vars == 2 and #plan.axes[2] or 1
  local rows = { { ones } }
  for j = 1, ny do
    local row = {}
    for i = 1, #axes[1] do row[i] = grid_point(plan, i, j) end
    rows[#rows + 1] = row
  end
  local line <close>, show = sweep_line(spec, plan, rows, done)
  local evaluated = 0
  show(evaluated)
  local function record(x, F)
    done[hexs(x)] = F
    local cells = { hexs(x), string.format("%a", F) }
    for k = 1, #x do cells[#cells + 1] = string.format("%.10g", x[k]) end
    cells[#cells + 1] = string.format("%.10g", F)
    ck:append(table.concat(cells, ","))
    evaluated = evaluated + 1
  end
  local queued = {} -- a point twice in the grid is evaluated once
  local function todo_of(points, todo)
    for _, x in ipairs(points) do
      local key = hexs(x)
      if done[key] == nil and not queued[key] then queued[key], todo[#todo + 1] = true, x end
    end
    return todo
  end
  local ok_loop, loop_err = pcall(function()
    if plan.ctx.pool then
      -- MPI: the whole grid in one queue, so every rank has work whatever the
      -- row length; sweep.csv is still written in point order as results come
      local todo = {}
      for _, row in ipairs(rows) do todo_of(row, todo) end
      M.evaluate(plan.ctx, todo, function(t, res) record(todo[t], res.f); show(evaluated) end)
    else
      -- one process: a row at a time (its points' scenarios fill the threads)
      for _, row in ipairs(rows) do
        local todo = todo_of(row, {})
        if #todo > 0 then M.evaluate(plan.ctx, todo, function(t, res) record(todo[t], res.f) end) end
        show(evaluated)
      end
    end
  end)
  if not ok_loop then -- interrupted or failed: the manifest says so, sweep.csv keeps the points
    line:finish(progress.why(loop_err))
    pcall(ck.close_files, ck)
    manifest.status = interrupt.is(loop_err) and "interrupted" or "failed"
    manifest.error = tostring(loop_err)
    pcall(ck.write_manifest, ck, manifest)
    error(loop_err, 0)
  end
  return evaluated
end

-- A sweep axis's name: the variable's own, else X<k> and what it scales
-- ("X1: scale of axle1.damper.c1, axle1.damper.c2, ...").
local function axis_name(spec, vars, k)
  if spec.variables[k].name then return spec.variables[k].name end
  local paths = vars[k].paths
  local shown = { table.unpack(paths, 1, math.min(3, #paths)) }
  return string.format("%s: scale of %s%s", vars[k].name, table.concat(shown, ", "), #paths > 3 and ", ..." or "")
end

-- Phase 4: the map (F and the improvement over the baseline per point, the
-- best point) and its plot: the thesis's Fig. 1.23, with the paths drawn on it.
local function sweep_result(spec, plan, done, ones, evaluated, csv_path)
  local axes, vars, dir = plan.axes, plan.vars, plan.dir
  local ny = #vars == 2 and #axes[2] or 1
  local baseline = done[hexs(ones)]
  local grid, improvement, best = {}, {}, { f = math.huge }
  for j = 1, ny do
    grid[j], improvement[j] = {}, {}
    for i = 1, #axes[1] do
      local x = grid_point(plan, i, j)
      local F = done[hexs(x)]
      grid[j][i] = F
      improvement[j][i] = 100 * (baseline - F) / math.abs(baseline)
      if F < best.f then best = { x = x, f = F } end
    end
  end
  local result = { axes = axes, f = #vars == 2 and grid or grid[1], baseline = baseline,
                   improvement = #vars == 2 and improvement or improvement[1], best = best,
                   files = { csv = csv_path }, variables = vars, simulations = evaluated * #plan.scenarios }
  local title = spec.title or "Improvement over the baseline (%)"
  if #vars == 2 then
    local paths = {}
    for p, path in ipairs(spec.paths or {}) do
      if path.result then -- an optimisation's result: the path of its iterates
        local xs, ys = {}, {}
        for _, step in ipairs(path.result.history) do xs[#xs + 1], ys[#ys + 1] = step.x[1], step.x[2] end
        paths[p] = { x = xs, y = ys, title = path.title or path.result.method }
      else
        paths[p] = path
      end
    end
    -- diverging colours centred on 0 % (the baseline's F): better blue, worse red
    result.files.map = plot.map { file = dir .. "/sweep_map.png", x = axes[1], y = axes[2], z = improvement,
                                  title = title, xlabel = axis_name(spec, vars, 1), ylabel = axis_name(spec, vars, 2),
                                  zlabel = "improvement over the baseline (%)", paths = paths,
                                  center = 0, better = "above" }
  else
    result.files.map = plot.xy { file = dir .. "/sweep.png", title = title, xlabel = axis_name(spec, vars, 1),
                                 ylabel = "improvement over the baseline (%)", zeroaxis = true,
                                 series = { { x = axes[1], y = improvement[1], style = "linespoints" } } }
  end
  return result
end

-- The sweep's answer as data for the other ranks (its variables are theirs).
local function pack_sweep(result)
  local data = {}
  for k, v in pairs(result) do if k ~= "variables" then data[k] = v end end
  return data
end

-- Rank 0's (or the one process's) sweep, every phase.
local function sweep_here(spec, plan)
  local ck <close>, done = open_sweep(spec, plan)
  local manifest = { vehsim = core.version, script = arg and arg[0] or "(interactive)", axes = plan.axes,
                     status = "running", started = os.date("!%Y-%m-%dT%H:%M:%SZ"),
                     resumed = ck.resumed and #ck.rows or nil,
                     mpi = distribute.manifest(plan.ctx.pool) } -- ranks, threads per rank, host names
  ck:write_manifest(manifest)
  ck:start()
  local ones = {}
  for k = 1, #plan.vars do ones[k] = 1 end
  local evaluated = evaluate_grid(spec, plan, ck, done, manifest, ones)
  ck:close_files()
  manifest.status, manifest.finished = "finished", os.date("!%Y-%m-%dT%H:%M:%SZ")
  ck:write_manifest(manifest)
  return sweep_result(spec, plan, done, ones, evaluated, ck.table_path)
end

function M.sweep(spec)
  local plan = check_sweep(spec)
  if not distribute.root then
    local data = serve("sweep", plan.ctx)
    data.variables = plan.vars
    return data
  end
  plan.ctx.pool = distribute.begin("sweep") -- nil for one process
  return distribute.drive(plan.ctx.pool, function() return sweep_here(spec, plan) end, pack_sweep)
end

-- vs.multistart{ <an optimise study>, starts = { {x...}, ... } | count = n, seed = 1 }:
-- the same optimisation from several starting points (thesis Fig. 4.7: local
-- and global minima), each in output/start_<k>, and the distinct optima found
-- (two optima are the same when every variable agrees within 2 % of its range);
-- starts that found no feasible point are listed in `infeasible`, not as optima.
function M.multistart(spec)
  if type(spec) ~= "table" then fail("multistart: expected a table") end
  local starts, count = spec.starts, spec.count
  local base = {}
  for k, val in pairs(spec) do
    if k ~= "starts" and k ~= "count" and k ~= "seed" then base[k] = val end
  end
  if type(base.variables) ~= "table" then fail("multistart: variables missing") end
  if not starts then
    if math.type(count) ~= "integer" or count < 1 then fail("multistart: give starts = {...} or count = n") end
    -- a Latin hypercube in the bounds, reproducible by seed
    local rng = spec.seed or 1
    local function random() rng = (rng * 1103515245 + 12345) % 2147483648; return rng / 2147483648 end
    starts = {}
    for s = 1, count do starts[s] = {} end
    for k, var in ipairs(base.variables) do
      local order = {}
      for s = 1, count do order[s] = s end
      for s = count, 2, -1 do local r = math.floor(random() * s) + 1; order[s], order[r] = order[r], order[s] end
      for s = 1, count do
        starts[s][k] = var.min + (var.max - var.min) * (order[s] - 1 + random()) / count
      end
    end
  end
  local out, runs = base.output, {}
  if type(out) ~= "string" or out == "" then fail("multistart: output must be a directory path") end
  -- one multistart per directory; each start_<k> is an optimisation with its own
  -- checkpoint, identity and lock (its start is part of its identity)
  -- (rank 0's: under MPI the other ranks serve each start's points, vehsim.distribute)
  local lock <close> = distribute.root and checkpoint.lock(out, "multistart") or nil
  -- not drawn itself: it heads each start's line ("[multistart 1/4 starts] [lfopc] ...") and
  -- gives it the ETA, from the starts done (each start's line ends with a newline: a record of it)
  local outer = progress.line { what = "multistart", total = #starts, unit = "starts", context = true }
  for s, x0 in ipairs(starts) do
    local study = {}
    for k, val in pairs(base) do study[k] = val end
    study.variables = {}
    for k, var in ipairs(base.variables) do
      local copy = {}
      for key, val in pairs(var) do copy[key] = val end
      copy.start = x0[k]
      study.variables[k] = copy
    end
    study.output = string.format("%s/start_%d", out, s)
    runs[s] = optimise(study, outer)
    outer:update { done = s }
  end
  local optima, infeasible = {}, {}
  for s, r in ipairs(runs) do
    local found
    if r.result.feasible == false then -- its f is not an optimum of the problem
      infeasible[#infeasible + 1] = s
      goto next_run
    end
    for _, o in ipairs(optima) do
      local same = true
      for k, var in ipairs(base.variables) do
        same = same and math.abs(o.x[k] - r.x[k]) <= 0.02 * (var.max - var.min)
      end
      if same then found = o end
    end
    if found then
      found.starts[#found.starts + 1] = s
      if r.f < found.f then found.f, found.x = r.f, r.x end
    else
      optima[#optima + 1] = { x = r.x, f = r.f, starts = { s } }
    end
    ::next_run::
  end
  table.sort(optima, function(a, b) return a.f < b.f end)
  return { runs = runs, starts = starts, optima = optima, infeasible = infeasible }
end

return M
