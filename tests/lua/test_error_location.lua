-- Errors name the user's line: every public function family, called from this
-- script, must raise "THIS_FILE:LINE: message" where LINE is the line of the
-- call (never a file of lua/vehsim), in one line. The expected line is the
-- line where the one-line closure holding the call is defined (linedefined),
-- or, for direct pcalls, the line the pcall is on (currentline); neither is
-- computed by vehsim.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"
local lfs = require "lfs"

local here = debug.getinfo(1, "S").short_src
local function line() return debug.getinfo(2, "l").currentline end

-- err must start with "here:line: " and contain fragment, on one line
local function check_message(err, at, fragment, what)
  err = tostring(err)
  local prefix = string.format("%s:%d: ", here, at)
  T.ok(err:sub(1, #prefix) == prefix, string.format("%s: %q starts with %q", what, err, prefix))
  T.ok(err:find(fragment, 1, true) ~= nil, string.format("%s: %q contains %q", what, err, fragment))
  T.ok(not err:find("vehsim/[%w_]+%.lua:%d+:"), string.format("%s: no vehsim module position in %q", what, err))
  T.ok(not err:find("\n", 1, true), what .. ": one line")
end

-- at(fn, fragment, what): fn is a one-line closure around the call
local counts = {}
local family
local function at(fn, fragment, what)
  local ok, err = pcall(fn)
  counts[family] = (counts[family] or 0) + 1
  if ok then return T.ok(false, what .. ": no error raised") end
  check_message(err, debug.getinfo(fn, "S").linedefined, fragment, family .. ": " .. what)
end

local v = T.test_vehicle()
local bump = vs.route.half_round{ lead_in = 2, radius = 0.1, run_out = 5 }
local run = vs.simulate(v, bump, { speed = 20, t_end = 1 })
local dir = T.outdir("error_location")

-- ---- vehicles --------------------------------------------------------------------------
family = "vehicle"
at(function() vs.vehicle{ name = 1 } end, "name: expected a string, got number", "constructor, bad field")
at(function() vs.vehicle(42) end, "vehicle: expected a table, got number", "constructor, not a table")
at(function() vs.vehicle.load(dir .. "/no_such_vehicle.lua") end, "no_such_vehicle.lua", "load, missing file")
at(function() v:set("axle1.damper.c1", "x") end, "axle1.damper.c1: expected a number, got string", "v:set")
at(function() v:get("axle1.dampr.c1") end, "unknown vehicle parameter 'axle1.dampr.c1'", "v:get")
at(function() v.axles[1].damper.count = 2.5 end, "axle1.damper.count = 2.5 must be a positive integer", "property")
at(function() v:save(3) end, "save: expected a file name, got number", "v:save")
at(function() vs.characteristic.linear("stiff") end, "bad argument #1 to 'linear' (number expected, got string)",
   "characteristic.linear")
at(function() vs.characteristic{ x = { 1, 2 }, c = { 1, 2 } } end, "expected 6 numbers", "characteristic{}")

-- a vehicle FILE's own error keeps the file's line, after the user's
local vf = dir .. "/broken_vehicle.lua"
local f = assert(io.open(vf, "w"))
f:write("-- a broken vehicle file\nlocal x = 1\nerror('the file says no')\nreturn {}\n")
f:close()
at(function() vs.vehicle.load(vf) end, vf:match "[^/]+$" .. ":3: the file says no", "vehicle file's own line")

-- ---- routes ----------------------------------------------------------------------------
family = "route"
at(function() vs.route{ x = { 0 }, y = { 0 } } end, "route: 1 point, a road needs at least 3", "constructor")
at(function() vs.route.named "belgian" end, "no route 'belgian'", "named")
at(function() vs.route.named(3) end, "vs.route.named: give a route name", "named, not a name")
at(function() vs.route.load(dir .. "/no_such_road.txt") end, "no_such_road.txt", "load")
at(function() bump:height "x" end, "bad argument #1 to 'height' (number expected, got string)", "rt:height")
at(function() vs.route.half_round{ radius = 0.1, lead_in = 2, runout = 5 } end, "unknown option 'runout'", "generator")
at(function() vs.route.crg(dir .. "/none.crg") end, "none.crg", "crg")
at(function() vs.route{ x = { 0, 1, 2 }, y = { 0, 0, 0 }, duplicates = "merge" } end, "invalid option 'merge'",
   "duplicates option")

-- ---- simulations -------------------------------------------------------------------------
family = "simulate"
at(function() vs.simulate(v, "belgian") end, "bad argument #2 to 'simulate' (vehsim.route expected, got string)",
   "route not a route")
at(function() vs.simulate("v", bump) end, "bad argument #1 to 'simulate' (vehsim.vehicle expected, got string)",
   "vehicle not a vehicle")
at(function() vs.simulate(v, bump, { sped = 20 }) end, "simulate: unknown option 'sped'", "unknown option")
at(function() vs.simulate(v, bump, { speed = "fast" }) end, "option 'speed' must be a number", "option type")
at(function() vs.simulate(v, bump, { t_end = -1 }) end, "t_end = -1", "core refusal")
at(function() vs.simulate_many{ 1 } end, "simulate_many: job 1 must be a table", "simulate_many, job")
at(function() vs.simulate_many(3) end, "simulate_many: expected a list of jobs", "simulate_many, not a list")
at(function() vs.simulate_many{ { v, bump, { sped = 1 } } } end, "simulate: unknown option 'sped'", "simulate_many, opts")
at(function() vs.simulate_many{ { v, "x" } } end, "vehsim.route expected", "simulate_many, route")
at(function() vs.equilibrium(v, "bogus") end, "equilibrium = \"bogus\"", "equilibrium")
at(function() vs.workers(-1) end, "workers = -1", "workers")

-- direct pcalls: the line of the pcall
do
  local l, ok, err = line(), pcall(vs.simulate, v, "belgian")
  T.ok(not ok, "pcall(vs.simulate, ...) fails")
  check_message(err, l, "vehsim.route expected, got string", "pcall(vs.simulate)")
  l, ok, err = line(), pcall(run.rms, run, "nope")
  check_message(err, l, "no channel 'nope'", "pcall(run.rms)")
  l, ok, err = line(), pcall(vs.route.named, "nope")
  check_message(err, l, "no route 'nope'", "pcall(vs.route.named)")
  l, ok, err = line(), pcall(vs.optimise, 3)
  check_message(err, l, "optimise: expected a table", "pcall(vs.optimise)")
  counts.pcall = 4
end

-- ---- run methods ---------------------------------------------------------------------------
family = "run"
at(function() run:rms "nope" end, "no channel 'nope' in this run", "run:rms (Lua wrapper of stats)")
at(function() run:channel(3) end, "no channel '3'", "run:channel")
at(function() run:stats("cg.az", 5, 1) end, "stats: window", "run:stats window")
at(function() run:max("cg.az", "a") end, "bad argument #2 to 'stats' (number expected, got string)", "run:max arg")
at(function() run:criterion(999) end, "criterion 999: numbers run from 1 to 172", "run:criterion")
at(function() run:csv(dir .. "/no/such/dir/x.csv") end, "cannot write", "run:csv")
at(function() run:csv(dir .. "/x.csv", { "time", "nope" }) end, "no channel 'nope'", "run:csv channel")
at(function() run:csv(3) end, "run:csv: expected a file name, got number", "run:csv path")
at(function() run:csv(dir .. "/x.csv", "cg.az") end, "run:csv: names must be a list", "run:csv names")
at(function() run:rcd {} end, "run:rcd: expected a file name, got table", "run:rcd path")
local bare = vs.simulate(T.test_vehicle { points = {} }, bump, { speed = 20, t_end = 0.1 })
at(function() bare:rcd(dir .. "/x.rcd") end, "rcd: the vehicle needs two measuring points", "run:rcd")
at(function() run.summary(3) end, "bad argument #1 to 'summary' (vehsim.run expected, got number)", "not a run")
at(function() run:vdv4h("cg", 5, 1) end, "window [5, 1] is empty", "run:vdv4h window")

-- ---- ride comfort ----------------------------------------------------------------------------
family = "comfort"
at(function() run:vdv4h "driver" end, "run:vdv4h: unknown target 'driver'", "run:vdv4h target")
at(function() run:vdv("cg", "a") end, "run:vdv: t0 must be a number", "run:vdv window")
at(function() run:vdv("cg", 5, 1) end, "window [5, 1] is empty", "run:vdv empty window")
at(function() run:psd("nope") end, "run:psd: no channel 'nope'", "run:psd")
at(function() vs.comfort.vdv("x") end, "vdv: samples: expected a table of numbers", "vs.comfort.vdv")
at(function() vs.comfort.vdv4h({ 1, 2, 3 }, 0.01, "Wz") end, "Wz", "vs.comfort.vdv4h weighting")
at(function() vs.spectrum.psd("x", 0.01) end, "expected a table of numbers", "vs.spectrum.psd")

-- ---- reports ---------------------------------------------------------------------------------
family = "report"
local rep = run:report()
at(function() vs.report.of(run, 3) end, "report: opts must be a table", "vs.report.of opts")
at(function() vs.report.of(3) end, "report: give a simulation run", "vs.report.of run")
at(function() run:report { channels = { "nope" } } end, "report: no channel 'nope'", "run:report channel")
at(function() vs.report.compare(run) end, "vs.report.compare: give two runs", "compare, one run")
at(function() vs.report.compare(3, run) end, "run_a (baseline) must be a run or a report", "compare, not a run")
at(function() rep:row "nope" end, "report: no channel 'nope' in this report", "rep:row")
at(function() rep:write "" end, "report:write: basename must be a path", "rep:write")
at(function() rep:write(dir .. "/no/such/dir/r") end, "report:write: cannot write", "rep:write, no folder")
local cmp = vs.report.compare(run, run)
at(function() cmp:write "" end, "compare:write: basename must be a path", "cmp:write")

-- ---- plots (all refused before gnuplot runs) -------------------------------------------------------
family = "plot"
at(function() vs.plot.xy(3) end, "vs.plot.xy: expects a table of options", "xy")
at(function() vs.plot.xy { series = {} } end, "vs.plot.xy: series must be a non-empty list", "xy series")
at(function() vs.plot.run(3) end, "vs.plot.run: give a run or a list of runs", "run")
at(function() vs.plot.run(run, "nope", dir .. "/x.png") end, "no channel 'nope'", "run channel")
at(function() vs.plot.run(run, {}, dir .. "/x.png") end, "channels must be a name or a list", "run channels")
at(function() vs.plot.characteristic(3) end, "vs.plot.characteristic: characteristic must be", "characteristic")
at(function() vs.plot.route(3) end, "vs.plot.route: ", "route")
at(function() vs.plot.map(3) end, "vs.plot.map: expects a table", "map")
at(function() vs.plot.operating_range(run, 9, "spring", dir .. "/x.png") end, "axle must be 1..2, got 9",
   "operating_range")
at(function() vs.plot.operating_range(3, 1, "spring") end, "vs.plot.operating_range: run must be", "operating_range run")
at(function() vs.plot.spectrum(run, {}, dir .. "/x.png") end, "vs.plot.spectrum: channel must be a name", "spectrum")
at(function() vs.plot.set_program(3) end, "vs.plot.set_program: path must be a string", "set_program")

-- ---- tyres -----------------------------------------------------------------------------------
family = "tyre"
at(function() vs.tyre.sweep(3) end, "vs.tyre.sweep: route must be a route or nil", "sweep route")
at(function() vs.tyre.sweep(nil, { radius = -1, height = 0.5 }) end, "option 'radius' = -1 must be > 0", "sweep radius")
at(function() vs.tyre.sweep(bump, { radius = 0.5, height = 0.5, stp = 1 }) end, "unknown option 'stp'", "sweep option")
at(function() vs.tyre.contact(nil, {}) end, "option 'radius' is required", "contact")
at(function() vs.plot.tyre_sweep(bump, dir .. "/x.png", { radius = 0.5, height = 0.4, model = "point" }) end,
   "the plot draws both models", "plot.tyre_sweep")
at(function() vs.plot.tyre_spokes_run(3) end, "vs.plot.tyre_spokes_run: give a run", "plot.tyre_spokes_run")
at(function() vs.plot.tyre_sweep(bump, dir .. "/x.png", 0.5) end, "vs.plot.tyre_sweep: options must be a table",
   "plot.tyre_sweep opts")
at(function() vs.plot.tyre_spokes_run(run, 9, 0.5, dir .. "/x.png") end, "axle must be 1..2, got 9", "spokes axle")
at(function() vs.plot.tyre_spokes_run(run, 1, 99, dir .. "/x.png") end, "times[1] = 99 is outside the run", "spokes time")

-- ---- animations --------------------------------------------------------------------------------
family = "animate"
at(function() vs.animate(3, dir .. "/x.gif") end, "vs.animate: run must be a simulation run", "run")
at(function() vs.animate(run, dir .. "/x.mp4") end, "must end in .gif", "file type")
at(function() vs.animate(run, dir .. "/x.gif", { fps = -1 }) end, "vs.animate: opts.fps must be a positive", "opts")
at(function() vs.animate(run, dir .. "/x.gif", { geometry = dir .. "/none.geo.lua" }) end, "none.geo.lua",
   "geometry file")
at(function() vs.animate(run, dir .. "/x.gif", { geometry = { 1 } }) end, "opts.geometry", "geometry table")
at(function() vs.animation.load_geometry(3) end, "vs.animation.load_geometry: path must be a string", "load_geometry")
at(function() vs.animation.check_geometry(3) end, "geometry: must be a list of line sets", "check_geometry")
at(function() vs.animation.frame_geometry(run, 0) end, "frame_geometry: k = 0 must be an output instant", "frame_geometry")

-- ---- optimisers ----------------------------------------------------------------------------------
family = "optimise"
local studies = 0
local function study(changes)
  studies = studies + 1 -- a directory each: a study refuses another study's files
  local s = { vehicle = v, output = dir .. "/study" .. studies, progress = false,
              scenarios = { { route = bump, speed = 20, options = { t_end = 0.5 } } },
              variables = { { links = { "axle1.damper.c1" }, min = 0.2, max = 4 } },
              objective = function(runs) return runs[1]:rms "cg.az" end,
              options = { max_steps = 2 } }
  for k, x in pairs(changes) do s[k] = x end
  return s
end
at(function() vs.optimise(3) end, "optimise: expected a table", "not a table")
at(function() vs.optimise(study { vehicel = v }) end, "study: unknown field 'vehicel'", "unknown field")
at(function() vs.optimise(study { variables = { { links = { "axle1.dampr.c1" }, min = 0.2, max = 4 } } }) end,
   "unknown vehicle parameter 'axle1.dampr.c1'", "unknown parameter")
at(function() vs.optimise(study { scenarios = { { route = "no_such_road", speed = 30 } } }) end,
   "no route 'no_such_road'", "unknown route")
at(function() vs.optimise(study { objective = function() return nil end }) end,
   "the objective returned nil at X = {1}", "objective returning nil (raised by vehsim during the run)")
at(function() vs.sweep(3) end, "sweep: expected a table", "sweep")
at(function() vs.sweep { vehicle = v, scenarios = {}, objective = function() return 0 end, output = dir,
                           variables = { { links = { 24 }, values = { 1, 2 } } } } end,
   "scenarios: give at least one", "sweep scenarios")
at(function() vs.multistart(3) end, "multistart: expected a table", "multistart")
at(function() vs.minimize(3) end, "vs.minimize: expected a table", "minimize")
at(function() vs.minimize { f = 3, x0 = { 1 } } end, "minimize: f must be a function, got number", "minimize f")
at(function() vs.minimize { f = function(x) return x[1] ^ 2 end, x0 = { 1 }, method = "simplex" } end,
   "method = \"simplex\"", "minimize method")

-- errors inside the user's objective, called by the optimiser through C, keep
-- the objective's own line (after the line of the vs.optimise / vs.minimize call).
-- Not through a tail call (`return runs[1]:rms "nope"`): Lua drops the frame of a
-- function that returns a call, so the error names the vs.optimise line instead.
local function inner(fn, call_line, inner_line, fragment, what)
  local ok, err = pcall(fn)
  counts[family] = counts[family] + 1
  T.ok(not ok, what .. ": raises")
  err = tostring(err)
  if call_line then check_message(err, call_line, fragment, what) end
  local want = string.format("%s:%d: ", here, inner_line)
  T.ok(err:find(want, 1, true) ~= nil, string.format("%s: %q names the objective's line %q", what, err, want))
  T.ok(err:find(fragment, 1, true) ~= nil, string.format("%s: %q contains %q", what, err, fragment))
end
local obj_error = line() + 1
local function bad_objective(runs) error("my objective failed") end
inner(function() vs.optimise(study { objective = bad_objective }) end, nil, obj_error, "my objective failed",
      "an error() in the objective")
local obj_call = line() + 1
local function wrong_call(runs) local r = runs[1]:rms "nope"; return r end
inner(function() vs.optimise(study { objective = wrong_call }) end, nil, obj_call, "no channel 'nope'",
      "a vehsim error inside the objective")
local con_line = line() + 1
local function bad_constraint(runs) local g = runs[1]:criterion(500); return g end
inner(function() vs.optimise(study { constraints = { bad_constraint } }) end, nil, con_line,
      "criterion 500: numbers run from 1 to 172", "a vehsim error inside a constraint")
local min_line = line() + 1
inner(function() vs.minimize { f = function(x) return vs.simulate(v, "x") end, x0 = { 1 } } end, min_line, min_line,
      "vehsim.route expected, got string", "vs.minimize, vehsim error in f")
local f_line = line() + 1
local function f_raises(x) error("f says no") end
inner(function() vs.minimize { f = f_raises, x0 = { 1 } } end, nil, f_line, "f says no", "vs.minimize, error in f")

-- the objective's message is first when it comes through vs.optimise: the study
-- passes it on as raised
do
  local ok, err = pcall(vs.optimise, study { objective = bad_objective })
  T.ok(not ok and tostring(err):sub(1, #here) == here, "the objective's error starts with this file: " .. tostring(err))
end

-- ---- module recognition: a user's file in a folder called "vehsim" is the user's -------------
family = "folder"
local own = dir .. "/vehsim"
lfs.mkdir(own)
local uf = own .. "/mine.lua"
f = assert(io.open(uf, "w"))
f:write("local v, rt = ...\n\nlocal run = vs.simulate(v, rt, { sped = 1 })\nreturn run\n")
f:close()
do
  local ok, err = pcall(assert(loadfile(uf)), v, bump)
  counts.folder = 1
  T.ok(not ok and tostring(err):find("mine.lua:3: simulate: unknown option 'sped'", 1, true) ~= nil,
       "a user file under .../vehsim/ is named: " .. tostring(err))
end

local total, names = 0, {}
for name in pairs(counts) do names[#names + 1] = name end
table.sort(names)
for _, name in ipairs(names) do
  total = total + counts[name]
  print(string.format("  %-10s %3d calls", name, counts[name]))
end
print(string.format("  %-10s %3d calls", "total", total))
T.done()
