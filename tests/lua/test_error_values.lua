-- The error model (issue 14): every error vehsim raises is an error value
-- { class, message, file, line, field } whose tostring is the one line
-- "file:line: message" vehsim always printed. Each row raises through a
-- different layer (a C binding's argument check, the core's vs_error, the Lua
-- layer's util.fail, a file, a diverging run, an optimiser callback) and
-- asserts the class, the position (this file's line, read from debug.getinfo,
-- not from vehsim) and the text.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"
local util = require "vehsim.util"
local interrupt = require "vehsim.interrupt"

local here = debug.getinfo(1, "S").short_src
local dir = T.outdir("error_values")

-- fn is a one-line closure around the call: the error must be at its line
local function caught(fn)
  local ok, e = pcall(fn)
  assert(not ok, "no error raised")
  return e, debug.getinfo(fn, "S").linedefined
end

local function value(e, class, what)
  T.ok(vs.is(e, "error"), what .. ": an error value, got " .. type(e))
  T.eq(e.class, class, what .. ": class")
  T.eq(tostring(e), string.format("%s:%d: %s", e.file, e.line, e.message), what .. ": tostring is file:line: message")
end

-- ---- a C argument check, the core's vs_error, the Lua layer ------------------------------
local e, line = caught(function() vs.simulate(1) end)
value(e, "input", "argument error")
T.eq(e.file, here, "argument error: the user's file")
T.eq(e.line, line, "argument error: the user's line")
T.eq(e.message, "bad argument #1 to 'simulate' (vehsim.vehicle expected, got number)", "argument error: message")

e, line = caught(function() vs.route.load(dir .. "/none.txt") end)
value(e, "io", "missing road file")
T.eq(e.line, line, "missing road file: the user's line")
T.ok(e.message:find("none.txt", 1, true), "missing road file: names the file")

e = caught(function() vs.characteristic{ x = { -0.3, -0.2, -0.1, 0.1, 0.2 }, c = { 1, 1, 1, 1, 1, 1 } } end)
value(e, "input", "characteristic")
T.eq(e.field, "characteristic.x", "characteristic: the field")
T.eq(e.message, "characteristic.x: expected 6 numbers, got 5", "characteristic: message")

-- the core's vehicle validation names the field it refused (vehicle.c, through the binding)
local function demo() return dofile(vs.data_dir .. "/vehicles/demo4x4.lua") end
local t = demo()
t.axles[1].tyre.initial = 0.01
e, line = caught(function() vs.vehicle(t) end)
value(e, "input", "vehicle validation")
T.eq(e.line, line, "vehicle validation: the user's line")
T.eq(e.field, "axle1.tyre.initial", "vehicle validation: the field")
T.eq(e.message, "axle1.tyre.initial = 0.01: the static tyre deflection is a compression, <= 0",
     "vehicle validation: message")
t = demo()
t.axles[2].spacing = -1
e = caught(function() vs.vehicle(t) end)
T.eq(e.field, "axle2.spacing", "vehicle validation: an axle's field")
t = demo()
t.axles[2].damper = { x = { -0.2, -0.1, -0.05, 0.05, 0.1, 0.2 }, c = { 1, 1, -1, 1, 1, 1 } }
e = caught(function() vs.vehicle(t) end)
T.eq(e.field, "axle2.damper", "vehicle validation: a characteristic names its component")
T.ok(e.message:find("axle2.damper.c3 = -1 is negative", 1, true), "vehicle validation: ... and its slope")

e, line = caught(function() vs.route.named "no_such_road" end)
value(e, "input", "Lua layer (util.fail)")
T.eq(e.line, line, "Lua layer: the user's line")
T.eq(e.field, nil, "Lua layer: no field")

-- ---- compatibility: scripts written when errors were strings -----------------------------
T.ok(e:find("no route 'no_such_road'", 1, true), "e:find works on the text")
T.eq(("x: " .. e):sub(1, 3 + #here), "x: " .. here, "'text' .. e is a string")
T.eq(type(e .. ""), "string", "e .. '' is a string")
T.eq(string.format("%s", e), tostring(e), "string.format %s gives the line")

-- ---- divergence: a run that became non-finite ---------------------------------------------
local v = T.test_vehicle()
v.axles[1].tyre.stiffness = vs.characteristic.linear(3e8, 0.2)
local flat = vs.route.level{ length = 10 }
local UNSTABLE = { t_end = 5, dt = 0.01, output_dt = 0.01, initial = { q = { 0.01 } } }
e = caught(function() vs.simulate(v, flat, UNSTABLE) end)
value(e, "divergence", "diverged run")
local runs, errors = vs.simulate_many{ { v, flat, UNSTABLE } }
T.ok(runs[1] == false and vs.is(errors[1], "error"), "simulate_many: a failed job gives an error value")
T.eq(errors[1].class, "divergence", "simulate_many: its class")
T.eq(tostring(errors[1]), errors[1].message, "simulate_many: no position, tostring is the message")

-- ---- an optimiser callback's class goes through the core ----------------------------------
e = caught(function() vs.core.optim.minimize{ f = function() vs.core.raise("io", "disk gone") end, x0 = { 1 } } end)
value(e, "io", "objective's io error")
T.ok(e.message:find("disk gone", 1, true), "objective's error: its message kept")

-- ---- context added by the Lua layer keeps the class (util.reraise) ------------------------
e = caught(function() util.reraise(select(2, pcall(vs.route.load, dir .. "/none.txt")), "loading: %s", "x") end)
T.eq(e.class, "io", "reraise keeps the class")
local report = vs.simulate(T.test_vehicle(), flat, { t_end = 0.5 }):report()
e = caught(function() report:write(dir .. "/no_such_dir/r") end)
value(e, "io", "report:write into a missing folder")
T.ok(e.message:find("^report:write: "), "report:write: its context")

-- ---- interruptions: the class, and the plain text of another host's hook ------------------
e = caught(function() vs.core.raise("interrupted", "interrupted") end)
T.ok(interrupt.is(e), "an interrupted error value is an interruption")
T.ok(interrupt.is("script.lua:3: interrupted"), "a plain string ending ': interrupted' is one")
T.ok(not interrupt.is(select(2, pcall(vs.simulate, 1))), "an input error is not")
T.ok(not interrupt.is("the road was interrupted by a ditch"), "nor is a string that merely says so")

-- a study stopped by an interruption says so as class "interrupted" (its
-- evaluations kept), whatever raised it inside the objective
e = caught(function()
  vs.optimise { vehicle = T.test_vehicle(), progress = false, output = dir .. "/stopped",
                scenarios = { { route = flat, speed = 20, name = "flat", options = { t_end = 0.2 } } },
                variables = { { links = { "axle*.damper.c1" }, min = 0.5, max = 2 } },
                objective = function() vs.core.raise("interrupted", "interrupted") end }
end)
T.eq(e.class, "interrupted", "optimise stopped: class")
T.ok(e.message:find("^optimise: interrupted after %d+ evaluations"), "optimise stopped: message " .. tostring(e))
T.ok(interrupt.is(e), "optimise stopped: an interruption to interrupt.pcall")

-- ---- the type table --------------------------------------------------------------------
T.ok(vs.is(flat, "route") and not vs.is(flat, "run") and not vs.is({}, "route"), "vs.is: routes")
T.ok(vs.is(v, "vehicle") and vs.is(vs.characteristic.linear(1e5, 0.2), "characteristic"), "vs.is: vehicles, characteristics")
T.ok(vs.is(vs.simulate(T.test_vehicle(), flat, { t_end = 0.2 }), "run"), "vs.is: runs")
e = caught(function() vs.is(flat, "rout") end)
value(e, "input", "vs.is: unknown kind")
T.ok(e.message:find("kinds: ", 1, true), "vs.is: unknown kind lists the kinds")
e = caught(function() vs.core.raise("bogus", "x") end)
T.ok(tostring(e):find("invalid option 'bogus'", 1, true), "core.raise refuses an unknown class")

T.done()
