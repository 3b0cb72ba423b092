-- Study checkpoints you can trust (lua/vehsim/checkpoint.lua, identity.lua, src/core/checkpoint.c):
-- the fingerprint of Lua values; the manifest read as data, never run; a resume
-- refused, naming the component, when any input that decides a number changed;
-- the probe; sealed rows (an edited digit is refused, a row cut by a kill is
-- dropped); output directories (refusal, restart, "nothing to resume"); the
-- lock; a write failure that stops the study naming the file and leaves a
-- checkpoint that resumes to the uninterrupted result.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"
local lfs = require "lfs"
local checkpoint = require "vehsim.checkpoint"
local identity = require "vehsim.identity"

local root = T.outdir("checkpoint")
os.execute("rm -rf '" .. root .. "'/*")
local function slurp(path) local f = assert(io.open(path, "rb")); local s = f:read "a"; f:close(); return s end
local function spit(path, text) local f = assert(io.open(path, "wb")); f:write(text); f:close() end

-- ---- fingerprints ---------------------------------------------------------------------------
local fp = identity.fingerprint
T.eq(fp { a = 1, b = { 2, 3 } }, fp { b = { 2, 3 }, a = 1 }, "tables: the order of insertion does not matter")
T.ok(fp(0.1) ~= fp(0.1 + 2 ^ -56), "numbers: one bit apart differ")
T.ok(fp(1) ~= fp(1.0), "an integer and a float differ")
T.ok(fp { 1, 2 } ~= fp { 1, 2, 3 } and fp { x = "a" } ~= fp { x = "b" }, "contents differ")
local cyc = { 1 }
cyc.self = cyc
T.eq(fp(cyc), fp(cyc), "a table that holds itself: finite and stable")
local function maker(limit, weights)
  return function(runs) return runs[1]:vdv4h "mp1" * weights.front - limit end
end
local w1, w2 = { front = 1 }, { front = 1 }
T.eq(fp(maker(2, w1)), fp(maker(2, w2)), "two closures of the same code and equal upvalues")
T.ok(fp(maker(2, w1)) ~= fp(maker(3, w1)), "an upvalue's number")
w2.front = 1.5
T.ok(fp(maker(2, w1)) ~= fp(maker(2, w2)), "a number inside a table an upvalue holds")
local function nested(k) local inner = function() return k end; return function() return inner() end end
T.ok(fp(nested(1)) ~= fp(nested(2)), "an upvalue of a nested function")
T.ok(fp(function(r) return r[1]:vdv4h "mp1" end) ~= fp(function(r) return r[1]:vdv4h "mp2" end),
     "the body of a function (a constant in it)")
local abs = math.abs
T.eq(fp(function(x) return abs(x) end), fp(function(x) return abs(x) end), "library functions by name")
T.ok(fp(vs.route.half_round { lead_in = 2, radius = 0.1, run_out = 3 })
     ~= fp(vs.route.half_round { lead_in = 2, radius = 0.11, run_out = 3 }), "routes by their content")
local v = vs.vehicle.load(T.source_dir .. "/vehicles/demo4x4.lua")
local v2 = v:copy()
T.eq(fp(v), fp(v2), "vehicles: a copy is the same")
v2:set("axle2.tyre.radius", v:get "axle2.tyre.radius" * (1 + 2 ^ -50))
T.ok(fp(v) ~= fp(v2), "vehicles: one parameter, a few bits apart")
T.ok(fp { channel = "wheel1.force", stat = "max", max = 2e5 } ~= fp { channel = "wheel1.force", stat = "max", max = 2.1e5 },
     "constraints given as tables")

-- ---- the manifest is data ------------------------------------------------------------------------
local data = { s = "quote \" back \\ nl \n nul \0 high \255", n = -0.1, i = 42, big = 1e300, inf = math.huge,
               list = { 1, 2.5, "x", true, false }, nested = { a = { b = { c = "deep" } } }, ["key with space"] = 1 }
local bytes = {}
for b = 0, 255 do bytes[#bytes + 1] = string.char(b) end
data.bytes = table.concat(bytes)
local back = checkpoint.parse_data("-- comment\nreturn " .. checkpoint.serialize(data) .. "\n", "m.lua")
T.ok(back.s == data.s and back.n == data.n and back.i == data.i and math.type(back.i) == "integer" and
     back.big == data.big and back.inf == math.huge and back.bytes == data.bytes and back.list[3] == "x" and
     back.list[5] == false and back.nested.a.b.c == "deep" and back["key with space"] == 1,
     "serialize and parse_data round-trip every byte and number")
local t0 = vs.wall_clock()
T.raises(function() checkpoint.parse_data("return (function() while true do end end)()", "m.lua") end,
         "m.lua: byte 8", "code is refused, not run (an endless loop)")
T.raises(function() checkpoint.parse_data("while true do end", "m.lua") end, "expected 'return'", "a bare loop")
T.raises(function() checkpoint.parse_data("return { x = os.exit(1) }", "m.lua") end, "is not a value", "a call")
T.raises(function() checkpoint.parse_data("return { ('x'):rep(1e10) }", "m.lua") end, "expected a value", "a method call")
T.ok(vs.wall_clock() - t0 < 1, "refusing code takes no time")

-- ---- a small study to resume ------------------------------------------------------------------------
local bump = vs.route.half_round { lead_in = 2, radius = 0.1, run_out = 3 }
local limit = { force = 2e5 }
local function study(dir, change)
  local s = {
    vehicle = v, output = root .. "/" .. dir, progress = false,
    scenarios = { { route = bump, speed = 20, name = "bump", options = { t_end = 0.6 } } },
    variables = { { links = { "axle*.damper.c1" }, min = 0.2, max = 4, name = "c1" },
                  { links = { "axle*.damper.c4" }, min = 0.2, max = 4, name = "c4" } },
    objective = function(runs) return runs.bump:vdv4h "mp1" end,
    constraints = { { function(runs) return math.abs(runs.bump:min "wheel1.force") - limit.force end, name = "force" } },
    options = { max_steps = 3 },
  }
  for k, x in pairs(change or {}) do s[k] = x end
  return s
end
local base = vs.optimise(study "base")
local base_history = slurp(root .. "/base/history.csv")
T.ok(base.simulations > 5, "the base study ran (" .. base.simulations .. " simulations)")

-- every component of the identity, changed in turn: refused, naming it
local function resume(change) change = change or {}; change.resume = true; return vs.optimise(study("base", change)) end
local other_bump = vs.route.half_round { lead_in = 2, radius = 0.1, run_out = 3.1 }
local heavier = v:copy()
heavier:set("body.mass", v:get "body.mass" + 1)
local cases = {
  { "the objective's body (mp1 -> mp2)", { objective = function(runs) return runs.bump:vdv4h "mp2" end }, "the objective" },
  { "a value an upvalue holds", function() limit.force = 2.1e5 end, "constraints[1]" },
  { "a constraint replaced", { constraints = { { function(runs) return runs.bump:max "wheel1.force" - 3e5 end,
                                                 name = "force" } } }, "constraints[1]" },
  { "a constraint added", { constraints = { study("base").constraints[1], function() return -1 end } },
    "the number of constraints" },
  { "the route", { scenarios = { { route = other_bump, speed = 20, name = "bump", options = { t_end = 0.6 } } } },
    "scenarios[1]'s route" },
  { "the speed", { scenarios = { { route = bump, speed = 21, name = "bump", options = { t_end = 0.6 } } } },
    "scenarios[1]'s speed or simulation options" },
  { "a simulation option", { scenarios = { { route = bump, speed = 20, name = "bump", options = { t_end = 0.6, dt = 5e-4 } } } },
    "scenarios[1]'s speed or simulation options" },
  { "a vehicle field", { vehicle = heavier }, "the vehicle's parameters" },
  { "an optimiser option", { options = { max_steps = 4 } }, "the optimiser's options" },
  { "the method", { method = "dynamic-q" }, "the method" },
  { "the bounds", { variables = { { links = { "axle*.damper.c1" }, min = 0.2, max = 3.9, name = "c1" },
                                  { links = { "axle*.damper.c4" }, min = 0.2, max = 4, name = "c4" } } }, "the bounds" },
  { "the start", { variables = { { links = { "axle*.damper.c1" }, min = 0.2, max = 4, start = 1.1, name = "c1" },
                                 { links = { "axle*.damper.c4" }, min = 0.2, max = 4, name = "c4" } } }, "the start" },
  { "a variable's parameters", { variables = { { links = { "axle*.damper.c2" }, min = 0.2, max = 4, name = "c1" },
                                               { links = { "axle*.damper.c4" }, min = 0.2, max = 4, name = "c4" } } },
    "the variables" },
}
local identity_rows = 0
for _, case in ipairs(cases) do
  local name, change, fragment = case[1], case[2], case[3]
  local undo
  if type(change) == "function" then
    local saved = limit.force
    change()
    change, undo = {}, function() limit.force = saved end
  end
  T.raises(function() resume(change) end, fragment, "resume refused: " .. name)
  T.raises(function() resume(change) end, "resume = \"restart\"", "the refusal says what to do: " .. name)
  if undo then undo() end
  identity_rows = identity_rows + 1
end
-- the script's text: the study reads arg[0]
local script = root .. "/script.lua"
spit(script, "-- version 1\n")
local saved_arg = arg
arg = { [0] = script }
vs.optimise(study("scripted"))
spit(script, "-- version 2\n")
T.raises(function() vs.optimise(study("scripted", { resume = true })) end, "the script's text", "resume refused: the script")
arg = saved_arg
identity_rows = identity_rows + 1
T.eq(slurp(root .. "/base/history.csv"), base_history, "a refused resume leaves the checkpoint as it was")

-- the intact checkpoint resumes: nothing simulated, the same result and files
local again = resume()
T.ok(again.f == base.f and again.x[1] == base.x[1] and again.x[2] == base.x[2], "resumed: the same result")
T.eq(again.simulations, 0, "resumed: every point from the checkpoint (the probe aside)")
T.eq(slurp(root .. "/base/history.csv"), base_history, "resumed: history.csv unchanged")
local manifest = checkpoint.parse_data(slurp(root .. "/base/manifest.lua"), "manifest.lua")
T.ok(manifest.probe and manifest.probe.seconds >= 0, "the manifest records the probe")
T.ok(manifest.identity.components.objective and manifest.identity.components["constraints[1]"],
     "the manifest keeps each component's hash")

-- the probe: the same identity, other numbers (the objective reads a file)
local weight_file = root .. "/weight.txt"
spit(weight_file, "1.0")
local function file_objective(runs)
  local f = assert(io.open(weight_file)); local w = tonumber(f:read "a"); f:close()
  return w * runs.bump:vdv4h "mp1"
end
vs.optimise(study("probe", { objective = file_objective, constraints = {} }))
spit(weight_file, "1.000001")
T.raises(function() vs.optimise(study("probe", { objective = file_objective, constraints = {}, resume = true })) end,
         "the checkpoint's first point X = {1, 1} evaluates to F = ", "the probe refuses other numbers")

-- a manifest that is code: read as data, refused at once (never run)
os.execute(string.format("rm -rf '%s/code' && cp -r '%s/base' '%s/code'", root, root, root))
spit(root .. "/code/manifest.lua", "return (function() while true do end end)()\n")
t0 = vs.wall_clock()
T.raises(function() vs.optimise(study("code", { resume = true })) end, "the checkpoint manifest in '" .. root ..
         "/code' is unreadable", "a manifest with an endless loop is refused")
T.ok(vs.wall_clock() - t0 < 2, "at once")
spit(root .. "/code/manifest.lua", "return { identity = { study = 'optimise' } }\n")
T.raises(function() vs.optimise(study("code", { resume = true })) end, "is unreadable", "single quotes are not data")

-- ---- sealed rows ---------------------------------------------------------------------------------
local function tamper(dir, edit)
  os.execute(string.format("rm -rf '%s/%s' && cp -r '%s/base' '%s/%s'", root, dir, root, root, dir))
  local path = root .. "/" .. dir .. "/history.csv"
  spit(path, edit(slurp(path)))
  return function() return vs.optimise(study(dir, { resume = true })) end
end
local lines = {}
for line in base_history:gmatch "[^\n]+" do lines[#lines + 1] = line end
-- one exponent digit of F in row 3 (the exact hex value, cell 3)
T.raises(tamper("t1", function(text)
  local row = lines[4]
  local edited = row:gsub("^(%d+,[^,]*,[^,]*p[+-])(%d)", function(head, d) return head .. ((tonumber(d) + 1) % 10) end)
  assert(edited ~= row)
  return (text:gsub(row:gsub("%p", "%%%0"), (edited:gsub("%%", "%%%%"))))
end), "history.csv line 4: the row's seal does not verify", "an edited exponent digit of F is refused")
T.raises(tamper("t2", function(text)
  return (text:gsub(lines[3]:gsub("%p", "%%%0") .. "\n", ""))
end), "history.csv line 3: the evaluation number is out of sequence", "a deleted row is refused")
T.raises(tamper("t3", function(text) return text:gsub("\n", "\n" .. lines[2] .. "\n", 1) end),
         "out of sequence", "a duplicated row is refused")
T.raises(tamper("t4", function(text) return text:gsub(",check\n", ",seal\n") end), "line 1: the header",
         "another header is refused")
-- a row cut mid-line (a kill or a full disk): dropped, the study resumes to the same end
local cut = tamper("t5", function(text) return text:sub(1, #text - 20) end)()
T.ok(cut.f == base.f and cut.x[1] == base.x[1], "a cut last row is dropped and re-evaluated: the same result")
T.eq(slurp(root .. "/t5/history.csv"), base_history, "the same history.csv as the uninterrupted study")

-- ---- output directories and the lock --------------------------------------------------------------
T.raises(function() vs.optimise(study "base") end, "holds another study's files (manifest.lua, history.csv)",
         "no resume: another study's files are refused")
T.raises(function() vs.optimise(study("base", { resume = "yes" })) end, "resume must be true, false or \"restart\"",
         "a resume value that says nothing")
local restarted = vs.optimise(study("t1", { resume = "restart" }))
T.eq(restarted.f, base.f, "resume = \"restart\" starts afresh")
local previous
for name in lfs.dir(root .. "/t1") do if name:find "^previous%-" then previous = name end end
T.ok(previous and lfs.attributes(root .. "/t1/" .. previous .. "/history.csv"), "the old files were moved aside")
T.eq(slurp(root .. "/t1/history.csv"), base_history, "the restarted study's history")
-- resume = true on a missing directory: starts (and says so on stderr)
local fresh = vs.optimise(study("missing", { resume = true }))
T.eq(fresh.f, base.f, "resume = true on a missing directory starts")
-- a busy directory
local lock = assert(vs.core.lock.acquire(root .. "/base/.lock"))
T.raises(function() vs.optimise(study("base", { resume = true })) end, "output directory '" .. root ..
         "/base' is in use by another study (process ", "a locked directory is refused, naming it")
lock:release()
T.ok(pcall(resume), "released: the directory resumes")

-- ---- sweeps and multistarts: the same promises ---------------------------------------------------
local function sweep(change)
  local s = { vehicle = v, output = root .. "/sweep", progress = false,
              scenarios = { { route = bump, speed = 20, options = { t_end = 0.6 } } },
              objective = function(runs) return runs[1]:vdv4h "mp1" end,
              variables = { { links = { "axle*.damper.c1" }, values = { 0.5, 1, 2 }, name = "c1" } } }
  for k, x in pairs(change or {}) do s[k] = x end
  return vs.sweep(s)
end
local grid = sweep()
T.eq(sweep({ resume = true }).f[3], grid.f[3], "a sweep resumes its own checkpoint")
T.raises(function() sweep { resume = true, objective = function(runs) return runs[1]:vdv4h "mp2" end } end,
         "sweep: resume: the checkpoint in '" .. root .. "/sweep' was made by a different study: the objective",
         "a sweep with another objective is refused")
T.raises(function() sweep() end, "holds another study's files (manifest.lua, sweep.csv)", "a sweep without resume")
local sweep_csv = slurp(root .. "/sweep/sweep.csv")
spit(root .. "/sweep/sweep.csv", (sweep_csv:gsub("(\n0x1p%-1,[^,]*p[+-])(%d)", function(h, d) return h .. (d + 1) % 10 end, 1)))
T.raises(function() sweep { resume = true } end, "sweep.csv line 3: the row's seal does not verify", "an edited sweep row (X = 0.5, after the baseline)")
spit(root .. "/sweep/sweep.csv", sweep_csv)
local function multi(change)
  local s = study("multi", { starts = { { 0.5, 0.5 }, { 2, 2 } }, options = { max_steps = 1 } })
  for k, x in pairs(change or {}) do s[k] = x end
  return vs.multistart(s)
end
local ms = multi()
T.eq(#ms.runs, 2, "a multistart ran")
local ms2 = multi { resume = true }
T.ok(ms2.runs[1].simulations == 0 and ms2.runs[2].f == ms.runs[2].f, "a multistart resumes every start")
T.raises(function() multi { resume = true, objective = function(runs) return runs.bump:vdv4h "mp2" end } end,
         "start_1' was made by a different study: the objective", "a multistart with another objective is refused")
local mlock = assert(vs.core.lock.acquire(root .. "/multi/.lock"))
T.raises(function() multi { resume = true } end, "multistart: output directory '" .. root .. "/multi' is in use",
         "a busy multistart directory")
mlock:release()

-- ---- write failures ------------------------------------------------------------------------------
-- lfopc.grf on a full disk (/dev/full: every write fails with ENOSPC)
local full = root .. "/full"
lfs.mkdir(full)
assert(lfs.link("/dev/full", full .. "/lfopc.grf", true))
T.raises(function() vs.optimise(study "full") end, "cannot write '" .. full .. "/lfopc.grf': No space left on device",
         "a full disk stops the study naming the file")
local m = checkpoint.parse_data(slurp(full .. "/manifest.lua"), "manifest.lua")
T.eq(m.status, "failed", "the manifest says failed")
os.remove(full .. "/lfopc.grf")
local after = vs.optimise(study("full", { resume = true }))
T.ok(after.f == base.f and after.x[2] == base.x[2], "room again: it resumes to the uninterrupted result")
T.eq(slurp(full .. "/history.csv"), base_history, "and the same history.csv")
-- a history.csv that cannot be opened (a dangling link into a missing directory)
local nowhere = root .. "/nowhere"
lfs.mkdir(nowhere)
assert(lfs.link(root .. "/no/such/dir/file", nowhere .. "/history.csv", true))
T.raises(function() vs.optimise(study "nowhere") end, "cannot open '" .. nowhere .. "/history.csv' for writing",
         "an unopenable history.csv is named")

print(string.format("checkpoint rows: %d identity components refused by name", identity_rows))
T.done()
