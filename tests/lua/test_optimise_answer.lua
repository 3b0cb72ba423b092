-- What vs.optimise returns and shows: no evaluation outside the design
-- variables' bounds for any method; constraints in engineering form, scaled
-- by their limits (checked against runs simulated here, independently);
-- the answer is feasible or says "no feasible point found"; lfopc.out,
-- lfopc.grf and compare_<k> report the answer and the study's own
-- objective; options and variables that cannot work are refused by name.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"

local v = vs.vehicle.load(T.source_dir .. "/vehicles/demo4x4.lua")
local bump = vs.route.half_round { lead_in = 2, radius = 0.1, run_out = 5 }
local dir = T.outdir("optimise_answer")
local scen = { route = bump, speed = 20, name = "bump", options = { t_end = 1.5 } }

local function study(changes)
  local s = {
    vehicle = v, output = dir .. "/bad", progress = false, scenarios = { scen },
    variables = { { links = { "axle*.damper.c1", "axle*.damper.c2", "axle*.damper.c3" }, min = 0.5, max = 1.6 },
                  { links = { "axle*.damper.c4", "axle*.damper.c5", "axle*.damper.c6" }, min = 0.5, max = 1.6 } },
    objective = function(runs) return runs.bump:vdv4h "cg" end,
  }
  for k, val in pairs(changes) do s[k] = val end
  return s
end

local function history_x(path, n)
  local rows = {}
  local f = assert(io.open(path))
  f:read "l"
  for line in f:lines() do
    local cells = {}
    for c in (line .. ","):gmatch "([^,]*)," do cells[#cells + 1] = c end
    local x = {}
    for k = 1, n do x[k] = tonumber(cells[4 + k]) end
    rows[#rows + 1] = { x = x, F = tonumber(cells[5 + n]), g = tonumber(cells[6 + n]) }
  end
  f:close()
  return rows
end

-- ---- no evaluation outside the bounds, for every method ------------------------------
-- The comfort optimum wants softer dampers than min = 0.5 allows, so the
-- lower bounds are active: the case where penalty bounds were crossed.
for _, method in ipairs(vs.minimize.methods) do
  local out = dir .. "/box_" .. method
  local best = vs.optimise(study { method = method, output = out, options = { max_evaluations = 45, max_steps = 30 } })
  local rows, outside = history_x(out .. "/history.csv", 2), 0
  for _, r in ipairs(rows) do
    for k = 1, 2 do if r.x[k] < 0.5 or r.x[k] > 1.6 then outside = outside + 1 end end
  end
  T.ok(#rows > 3, method .. ": evaluations recorded (" .. #rows .. ")")
  T.eq(outside, 0, method .. ": no evaluation outside [0.5, 1.6] in history.csv")
  T.ok(best.x[1] >= 0.5 and best.x[2] >= 0.5 and best.x[1] <= 1.6 and best.x[2] <= 1.6, method .. ": answer inside")
  T.ok(best.f <= best.baseline_f, method .. ": the answer is no worse than the start")
end

-- ---- constraints in engineering form -------------------------------------------------
local base = vs.simulate(v, bump, { speed = 20, t_end = 1.5 })
local s = base:stats "axle1.deflection"
local travel = math.max(math.abs(s.max), math.abs(s.min))
local force = base:stats "wheel1.force"

local function first_g(constraints, extra)
  local out = dir .. "/g"
  local spec = study { output = out, constraints = constraints, options = { max_evaluations = 3 } }
  for k, val in pairs(extra or {}) do spec[k] = val end
  pcall(vs.optimise, spec) -- the limit ends it before a first step: only row 1 (X = start = 1) matters
  local f = assert(io.open(out .. "/history.csv"))
  f:read "l"
  local cells = {}
  for c in (f:read "l" .. ","):gmatch "([^,]*)," do cells[#cells + 1] = c end
  f:close()
  local g = {}
  for j = 1, #constraints do g[j] = tonumber(cells[7 + j]) end
  return g
end

local g = first_g { { channel = "axle1.deflection", stat = "absmax", max = 0.8 * travel },
                    { channel = "wheel1.force", stat = "min", min = 1.1 * force.min },
                    { channel = "wheel1.force", stat = "rms", max = 2 * force.rms, scale = 1e3 },
                    function(runs) return runs[1]:max "cg.az" - 1 end }
T.rel(g[1], travel / (0.8 * travel) - 1, 1e-8, "max: g = value/limit - 1 (0.25 here)")
T.rel(g[2], (1.1 * force.min - force.min) / math.abs(1.1 * force.min), 1e-8, "min: g = (limit - value)/|limit|")
T.rel(g[3], (force.rms - 2 * force.rms) / 1e3, 1e-8, "scale: g = (value - limit)/scale")
T.rel(g[4], base:max "cg.az" - 1, 1e-8, "a function is used as given")

-- scenarios: by default the worst of them; scenario = picks one
local fast = { route = bump, speed = 40, name = "fast", options = { t_end = 1 } }
local run_fast = vs.simulate(v, bump, { speed = 40, t_end = 1 })
local tf = run_fast:stats "axle1.deflection"
local travel_fast = math.max(math.abs(tf.max), math.abs(tf.min))
local two = { scenarios = { scen, fast } }
g = first_g({ { channel = "axle1.deflection", stat = "absmax", max = 0.02 },
              { channel = "axle1.deflection", stat = "absmax", max = 0.02, scenario = "bump" },
              { channel = "axle1.deflection", stat = "absmax", max = 0.02, scenario = 2 } }, two)
T.rel(g[1], math.max(travel, travel_fast) / 0.02 - 1, 1e-8, "every scenario: the worst")
T.rel(g[2], travel / 0.02 - 1, 1e-8, "scenario = name")
T.rel(g[3], travel_fast / 0.02 - 1, 1e-8, "scenario = index")
g = first_g { { criterion = 1, max = 2, abs = true } }
T.rel(g[1], math.abs(base:criterion(1)) / 2 - 1, 1e-8, "criterion = n")

-- errors name the field and the value
local function bad(c, fragment, what)
  T.raises(function() vs.optimise(study { constraints = { c } }) end, fragment, what)
end
bad({ channel = "axle1.deflection", stat = "p95", max = 1 }, "constraints[1].stat = 'p95': one of max, min, absmax", "stat")
bad({ channel = "axle1.deflection", max = 1 }, "constraints[1].stat = nil", "stat missing")
bad({ channel = "axle1.deflection", stat = "max", max = "a lot" }, "constraints[1].max must be a finite number, got a lot", "limit")
bad({ channel = "axle1.deflection", stat = "max", max = 0 }, "constraints[1].max = 0 cannot scale", "zero limit")
bad({ channel = "axle1.deflection", stat = "max", max = 1, min = 0 }, "give max = limit or min = limit", "two limits")
bad({ channel = "axle1.deflection", stat = "max", max = 1, scenario = "slow" },
    "constraints[1].scenario = 'slow': no such scenario (give an index 1-1 or a name: bump)", "scenario")
bad({ criterion = 400, max = 1 }, "constraints[1].criterion = 400: criteria run from 1 to", "criterion")
bad({ channel = "axle1.deflection", stat = "max", mx = 1 }, "constraints[1]: unknown field 'mx'", "typo")
bad({ stat = "max", max = 1 }, "constraints[1]: give channel", "nothing to measure")
bad(42, "constraints[1] must be a table", "not a table")
T.raises(function()
  vs.optimise(study { output = dir .. "/badch", constraints = { { channel = "axle1.deflecton", stat = "max", max = 1 } } })
end, "constraints[1] (max axle1.deflecton)", "an unknown channel named at the first evaluation")

-- ---- the answer: feasible, and what the files say ---------------------------------------
local out = dir .. "/travel"
local best = vs.optimise(study {
  output = out, variables = { { links = { "axle*.damper.c1", "axle*.damper.c2", "axle*.damper.c3" }, min = 0.2, max = 3 },
                              { links = { "axle*.damper.c4", "axle*.damper.c5", "axle*.damper.c6" }, min = 0.2, max = 3 } },
  constraints = { { channel = "axle1.deflection", stat = "absmax", max = travel * 1.02, name = "travel" } },
  options = { max_steps = 40 } })
local check = vs.simulate(best.vehicle, bump, { speed = 20, t_end = 1.5 })
local cs = check:stats "axle1.deflection"
local travel_opt = math.max(math.abs(cs.max), math.abs(cs.min))
T.ok(travel_opt <= travel * 1.02 * (1 + 1e-4), string.format("the answer keeps the travel limit (%.5g <= %.5g)",
                                                              travel_opt, travel * 1.02))
T.ok(best.result.feasible, "result.feasible")
T.ok(best.f < best.baseline_f, string.format("and improves the objective: %.4g -> %.4g", best.baseline_f, best.f))
T.ok(tostring(best):find("absmax axle1.deflection = ", 1, true), "print(best) shows the constraint's value")
-- lfopc.out's last FINAL X-VALUES and lfopc.grf's last record are the answer
local text = io.open(out .. "/lfopc.out"):read "a"
local last_x
for line in text:gmatch "FINAL X%-VALUES FOR CURRENT PHASE FOLLOW\nX%-values:\n([^\n]*)" do last_x = line end
local xs = {}
for w in last_x:gmatch "%S+" do xs[#xs + 1] = tonumber(w) end
T.rel(xs[1], best.x[1], 1e-6, "lfopc.out: the last FINAL X-VALUES are the answer (X1)")
T.rel(xs[2], best.x[2], 1e-6, "lfopc.out: (X2)")
local grf = {}
for line in io.lines(out .. "/lfopc.grf") do grf[#grf + 1] = line end
T.rel(tonumber(grf[#grf]), best.x[2], 1e-6, "lfopc.grf: the last record ends with the answer's X2")
T.rel(tonumber(grf[#grf - 1]), best.x[1], 1e-6, "lfopc.grf: and X1")
-- compare_1: the study's own objective and constraint, baseline and optimum
local cmp = io.open(out .. "/compare_1.txt"):read "a"
local fa, fb = cmp:match "study objective F%s+(%S+)%s+(%S+)"
T.rel(tonumber(fa), best.baseline_f, 1e-5, "compare_1.txt: the study's objective at the baseline")
T.rel(tonumber(fb), best.f, 1e-5, "compare_1.txt: the study's objective at the optimum")
local ta, tb = cmp:match "constraint 1: absmax axle1.deflection %(max [^)]*%)%s+(%S+)%s+(%S+)"
T.rel(tonumber(ta), travel, 1e-5, "compare_1.txt: the constraint's value at the baseline")
T.rel(tonumber(tb), travel_opt, 1e-5, "compare_1.txt: at the optimum")
T.ok(cmp:find("VDV(4 h)", 1, true), "the thesis's table stays beside them")
local csv = io.open(out .. "/compare_1.csv"):read "a"
T.ok(csv:find("\nstudy objective F,,study,", 1, true), "compare_1.csv: the study's objective row")

-- nothing feasible: said so, never "converged"
local none = vs.optimise(study { output = dir .. "/none", options = { max_steps = 15 },
                                 constraints = { { channel = "axle1.deflection", stat = "absmax", max = 1e-5 } } })
T.eq(none.result.feasible, false, "an impossible limit: not feasible")
T.eq(none.result.converged, false, "and not converged")
T.ok(none.result.reason:find("no feasible point found", 1, true), "the reason says so: " .. none.result.reason)
T.ok(tostring(none):find("NO FEASIBLE POINT FOUND", 1, true), "print(best) says so")

local ms = vs.multistart(study { output = dir .. "/ms_none", count = 2, options = { max_steps = 5 },
                                constraints = { { channel = "axle1.deflection", stat = "absmax", max = 1e-5 } } })
T.eq(#ms.optima, 0, "multistart: no optimum from starts that found nothing feasible")
T.eq(#ms.infeasible, 2, "multistart: both starts listed as infeasible")

-- ---- options and variables that cannot work ------------------------------------------------
local function refused(changes, fragment, what)
  T.raises(function() vs.optimise(study(changes)) end, fragment, what)
end
refused({ options = { max_step = math.huge } }, "options.max_step = inf must be a finite number > 0", "δ = inf")
refused({ options = { max_steps = 1e300 } }, "options.max_steps = 1e+300 must be an integer from 1 to 2147483647",
        "max_steps out of range")
refused({ options = { max_steps = 2.5 } }, "options.max_steps = 2.5 must be an integer", "max_steps not an integer")
refused({ options = { eps_x = -1 } }, "options.eps_x = -1 must be a finite number >= 0", "negative eps_x")
refused({ options = { feasibility = 0 } }, "options.feasibility = 0 must be a finite number > 0", "feasibility")
refused({ options = { dx = math.huge } }, "options.dx (ΔX) = inf must be a finite number > 0", "ΔX = inf")
refused({ variables = { { links = { "axle1.bumpstop.c4" }, min = 0.5, max = 2 } } },
        "variables[1] (X1) cannot act: axle1.bumpstop.c4 (0 in the baseline)", "a zero-baseline parameter")
refused({ variables = { { links = { "axle*.spring.initial" }, min = 0.5, max = 2 } } },
        "axle1.spring.initial (set by the equilibrium 'equal_springs_reset_bumpstops' before every run)",
        "a preload the equilibrium resets")
T.ok(pcall(vs.optimise, study { output = dir .. "/preload", equilibrium = "equilibrium",
                                 variables = { { links = { "axle*.spring.initial" }, min = 0.5, max = 2 } },
                                 options = { max_evaluations = 3 } }) ~= nil,
     "a preload without the reset is accepted")

-- ---- the progress table carries the answer so far ------------------------------------------
local seen_best, ok_best = math.huge, true
vs.minimize { f = function(x) return (x[1] - 2) ^ 2 + x[2] ^ 2 end, x0 = { 0, 1 },
              inequality = { function(x) return x[1] - 1 end },
              progress = function(info)
                if info.max_violation <= 1e-4 then seen_best = math.min(seen_best, info.f) end
                if seen_best < math.huge then
                  ok_best = ok_best and info.best_feasible and info.best_f == seen_best
                end
              end }
T.ok(ok_best and seen_best < math.huge, "progress: best_f is the lowest feasible f of the steps so far")

T.done()
