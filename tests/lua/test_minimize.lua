-- vs.minimize from Lua: Hock–Schittkowski problems written as Lua functions
-- (x0 and f* from the collection, see tests/c/hs_problems.h), the result
-- table, progress and clean stop, and every argument error.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"

local function pass(r, fstar, what)
  T.near(r.f, fstar, 1e-3 * math.max(1, math.abs(fstar)), what .. ": f")
  T.ok(r.max_violation < 1e-3, what .. ": feasible")
end

-- HS35 (OPTI nlp_HS.m case 35): f* = 1/9 at (4/3, 7/9, 4/9)
local hs35 = {
  f = function(x)
    return 9 - 8 * x[1] - 6 * x[2] - 4 * x[3] + 2 * x[1] ^ 2 + 2 * x[2] ^ 2 + x[3] ^ 2
           + 2 * x[1] * x[2] + 2 * x[1] * x[3]
  end,
  x0 = { 0.5, 0.5, 0.5 }, lower = { 0, 0, 0 },
  inequality = { function(x) return x[1] + x[2] + 2 * x[3] - 3 end },
}
local r = vs.minimize(hs35)
pass(r, 1 / 9, "HS35 lfopc")
T.near(r.x[1], 4 / 3, 0.02, "HS35 x1")
T.ok(r.converged, "HS35 converged")
T.eq(#r.constraints, 1, "one constraint value")
T.ok(r.evaluations > 0 and r.evaluations % 4 == 0, "evaluations in batches of n + 1")
T.ok(#r.history > 3 and r.history[1].phase == 0 and r.history[#r.history].phase == 2,
     "history through the three phases")
T.eq(#r.phases, 3, "three phases")
T.ok(tostring(r):find("lfopc: f = ", 1, true), "printable")
local out = vs.minimize.lfopc_out(r)
T.ok(out:find("START OF PHASE : 2", 1, true) and out:find("C(1) = ", 1, true), "lfopc.out text")

hs35.gradient = function(x)
  return { -8 + 4 * x[1] + 2 * x[2] + 2 * x[3], -6 + 4 * x[2] + 2 * x[1], -4 + 2 * x[3] + 2 * x[1] }
end
pass(vs.minimize(hs35), 1 / 9, "HS35 analytic gradient")
hs35.gradient = nil
for _, m in ipairs { "nlopt.slsqp", "nlopt.cobyla", "nlopt.ccsaq" } do
  hs35.method = m
  pass(vs.minimize(hs35), 1 / 9, "HS35 " .. m)
end
hs35.method = nil
-- Dynamic-Q: registered, and far fewer evaluations than LFOPC on HS35
local listed = false
for _, m in ipairs(vs.minimize.methods) do listed = listed or m == "dynamic-q" end
T.ok(listed, "dynamic-q in the method list")
hs35.method = "dynamic-q"
local dq = vs.minimize(hs35)
pass(dq, 1 / 9, "HS35 dynamic-q")
T.ok(dq.converged and dq.method == "dynamic-q", "dynamic-q converged")
T.ok(dq.evaluations % 4 == 0 and dq.evaluations < r.evaluations, "dynamic-q: batches of n + 1, fewer than lfopc")
T.ok(#dq.history >= 2 and dq.history[#dq.history].phase == 0, "dynamic-q history, phase 0")
hs35.method = nil

-- HS6 (case 6): an equality, f* = 0 at (1, 1)
pass(vs.minimize { f = function(x) return (1 - x[1]) ^ 2 end, x0 = { -1.2, 1 },
                   equality = { function(x) return 10 * (x[2] - x[1] ^ 2) end } }, 0, "HS6")
-- HS5 (case 5): bounds only, f* = -sqrt(3)/2 - pi/3
local hs5 = { f = function(x) return math.sin(x[1] + x[2]) + (x[1] - x[2]) ^ 2 - 1.5 * x[1] + 2.5 * x[2] + 1 end,
              x0 = { 0, 0 }, lower = { -1.5, -3 }, upper = { 4, 3 } }
pass(vs.minimize(hs5), -math.sqrt(3) / 2 - math.pi / 3, "HS5")
hs5.method = "nlopt.bobyqa"
pass(vs.minimize(hs5), -math.sqrt(3) / 2 - math.pi / 3, "HS5 bobyqa")
-- HS71 (CUTE hs071): f* = 17.0140173
pass(vs.minimize {
  f = function(x) return x[1] * x[4] * (x[1] + x[2] + x[3]) + x[3] end,
  x0 = { 1, 5, 5, 1 }, lower = { 1, 1, 1, 1 }, upper = { 5, 5, 5, 5 },
  inequality = { function(x) return 25 - x[1] * x[2] * x[3] * x[4] end },
  equality = { function(x) return x[1] ^ 2 + x[2] ^ 2 + x[3] ^ 2 + x[4] ^ 2 - 40 end },
}, 17.0140173, "HS71")

-- progress: every step, and a clean stop
local seen = 0
local stopped = vs.minimize { f = hs35.f, x0 = hs35.x0, lower = hs35.lower, inequality = hs35.inequality,
  progress = function(info)
    seen = seen + 1
    T.ok(type(info.x) == "table" and info.grad_norm >= 0 and info.evaluations > 0 or seen > 1, "info")
    return info.step >= 4
  end }
T.ok(stopped.stopped and not stopped.converged, "stopped by progress")
T.eq(seen, 5, "progress called per step")
local capped = vs.minimize { f = hs35.f, x0 = hs35.x0, options = { max_evaluations = 20 } }
T.ok(capped.evaluations <= 20 and capped.reason:find("max_evaluations = 20", 1, true), "evaluation limit")
-- the floor: never evaluated below it
local low = math.huge
local fl = vs.minimize { f = function(x) low = math.min(low, x[1]); return (x[1] + 1) ^ 2 end,
                         x0 = { 1 }, options = { floor = 0.1, fd_step = 0.05 } }
T.ok(low >= 0.1, "never below the floor")
T.near(fl.x[1], 0.1, 1e-12, "held at the floor")

-- argument errors
local f = function(x) return x[1] ^ 2 end
T.raises(function() vs.minimize { x0 = { 1 } } end, "f must be a function, got nil", "no f")
T.raises(function() vs.minimize { f = f } end, "x0 must be a table of numbers", "no x0")
T.raises(function() vs.minimize { f = f, x0 = { 1, "a" } } end, "x0[2]: expected a number, got a", "x0 entry")
T.raises(function() vs.minimize { f = f, x0 = { 1, 2 }, lower = { 0, 0, 0 } } end,
         "lower has 3 values but x0 has 2", "bounds length")
T.raises(function() vs.minimize { f = f, x0 = { 1, 2 }, lower = { 0, 3 }, upper = { 2, 1 } } end,
         "variables[2]: lower 3 > upper 1", "lower > upper")
T.raises(function() vs.minimize { f = f, x0 = { 1, 5 }, lower = { 0, 0 }, upper = { 2, 2 } } end,
         "x0[2] = 5 is outside [lower 0, upper 2]", "x0 outside")
T.raises(function() vs.minimize { f = function() return nil end, x0 = { 1, 2 } } end,
         "f returned nil at x = {1, 2}", "f returns nil")
T.raises(function() vs.minimize { f = function() return 0 / 0 end, x0 = { 1 } } end,
         "f returned nan at x = {1}", "f returns NaN")
T.raises(function() vs.minimize { f = f, x0 = { 1 }, inequality = { function() return "x" end } } end,
         "inequality[1] returned string at x = {1}", "g returns a string")
T.raises(function() vs.minimize { f = f, x0 = { 1 }, equality = { 3 } } end,
         "equality[1] must be a function, got number", "equality not a function")
T.raises(function() vs.minimize { f = function() error "boom" end, x0 = { 1 } } end, "boom", "f raises")
T.raises(function() vs.minimize { f = f, x0 = { 1 }, options = { dleta = 1 } } end,
         "unknown option 'dleta' (options: delta, xmu", "unknown option")
T.raises(function() vs.minimize { f = f, x0 = { 1 }, options = { delta = "big" } } end,
         "option 'delta' must be a number", "option type")
T.raises(function() vs.minimize { f = f, x0 = { 1 }, method = "simplex" } end,
         "method = \"simplex\": expected one of lfopc, nlopt.slsqp, nlopt.ccsaq, nlopt.mma, nlopt.cobyla, nlopt.bobyqa",
         "unknown method")
T.raises(function() vs.minimize { f = f, x0 = { 1 }, method = "nlopt.bobyqa", inequality = { f } } end,
         "handles bounds only", "bobyqa with constraints")
T.raises(function() vs.minimize { f = f, x0 = { 1 }, gradient = function() return { 1, 2 } end } end,
         "gradient returned a table of the wrong length", "gradient length")
T.raises(function() vs.minimize { f = f, x0 = { 1 }, start = { 1 } } end, "unknown field 'start'", "unknown field")
T.raises(function() vs.minimize { f = f, x0 = { 1 }, options = { delta = -1 } } end, "delta = -1", "bad delta")
T.raises(function() vs.minimize(3) end, "expected a table", "not a table")

-- check = true: the checks alone, the function never called
local calls = 0
local counted = function(x) calls = calls + 1; return x[1] ^ 2 end
T.eq(vs.minimize { f = counted, x0 = { 1 }, lower = { 0 }, upper = { 2 }, check = true }, true, "check = true returns true")
T.eq(calls, 0, "check = true evaluates nothing")
T.raises(function() vs.minimize { f = counted, x0 = { 1 }, check = true, options = { max_steps = 1e300 } } end,
         "max_steps", "check = true refuses an option out of range")
T.raises(function() vs.minimize { f = counted, x0 = { 3 }, upper = { 2 }, check = true } end,
         "outside", "check = true refuses x0 outside the bounds")
T.eq(calls, 0, "nor when it refuses")

T.done()
