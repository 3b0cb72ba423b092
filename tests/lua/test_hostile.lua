-- The hostile-input table, Lua half: one row per case, each asserting the error
-- class and a fragment that names the file and line, or the field or option.
-- The C half (tests/c/test_hostile.c) asserts the core's vs_status exactly.
--
-- Each row names the kind of refusal; the error it raises must be an error
-- value (vs.is(e, "error")) of the Lua class that kind maps to, checked on
-- e.class, not on the text:
--   format      a file was read but is malformed       -> "input", and the
--               message names the file and a line or byte
--   io          a file could not be read               -> "io"
--   input       a value, table or option is refused    -> "input"
--   diverged    a simulation stopped                   -> "divergence"
--   noconverge  no static equilibrium                  -> "divergence"
--   sandbox     a vehicle file did what data may not   -> "input", and the
--               message names "path:line:" of that file
-- Each row is { category, name, function, kind, fragment [, fragment2] }: the
-- fragments name the field, option or file the row is about.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"

local dir = T.outdir("hostile")
local write = T.writer(dir)

local CLASS = { format = "input", io = "io", input = "input", diverged = "divergence",
                noconverge = "divergence", sandbox = "input" }
-- the kinds whose message must also carry the data file's position
local POSITION = {
  format = function(m) return m:find("%.%w+:%d+:") or m:find("line %d+") or m:find("byte %d+") end,
  sandbox = function(m) return m:find("%.lua:%d+:") end,
}

local tally = T.row_table()
local function row(category, name, fn, class, frag1, frag2)
  tally:add(category)
  local ok, err = pcall(fn)
  if ok then return T.ok(false, string.format("[%s] %s: no error raised (want %s)", category, name, class)) end
  local want = assert(CLASS[class], class)
  T.ok(vs.is(err, "error") and err.class == want,
       string.format("[%s] %s: class %s, got %s (%q)", category, name, want,
                     vs.is(err, "error") and err.class or type(err), tostring(err)))
  err = tostring(err)
  if POSITION[class] then
    T.ok(POSITION[class](err), string.format("[%s] %s: no file position in %q", category, name, err))
  end
  T.ok(err:find(frag1, 1, true), string.format("[%s] %s: %q does not contain %q", category, name, err, frag1))
  if frag2 then
    T.ok(err:find(frag2, 1, true), string.format("[%s] %s: %q does not contain %q", category, name, err, frag2))
  end
end
local function good(category, name, fn) -- a row that must succeed
  tally:add(category)
  local ok, err = pcall(fn)
  T.ok(ok, string.format("[%s] %s: %s", category, name, tostring(err)))
end

-- ---- characteristics ------------------------------------------------------------------
local X = { -0.3, -0.2, -0.1, 0.1, 0.2, 0.3 }
local C = { 1e5, 1e5, 1e5, 1e5, 1e5, 1e5 }
local ch = vs.characteristic
local cat = "characteristics"
row(cat, "5 abscissas", function() ch{ x = { -0.3, -0.2, -0.1, 0.1, 0.2 }, c = C } end, "input", "characteristic.x: expected 6 numbers, got 5")
row(cat, "7 slopes", function() ch{ x = X, c = { 1, 2, 3, 4, 5, 6, 7 } } end, "input", "characteristic.c: expected 6 numbers, got 7")
row(cat, "no slopes", function() ch{ x = X } end, "input", "characteristic.c: expected a table of 6 numbers")
row(cat, "a word among the numbers", function() ch{ x = { -0.3, -0.2, "a", 0.1, 0.2, 0.3 }, c = C } end, "input", "characteristic.x[3]: expected a number, got a")
row(cat, "a boolean slope", function() ch{ x = X, c = { 1, 2, true, 4, 5, 6 } } end, "input", "characteristic.c[3]: expected a number, got boolean")
row(cat, "NaN abscissa", function() ch{ x = { -0.3, -0.2, 0 / 0, 0.1, 0.2, 0.3 }, c = C } end, "input", "x[3]", "not a finite number")
row(cat, "inf slope", function() ch{ x = X, c = { 1, 2, 3, math.huge, 5, 6 } } end, "input", "c[4]", "not a finite number")
row(cat, "unordered", function() ch{ x = { -0.3, -0.1, -0.2, 0.1, 0.2, 0.3 }, c = C, name = "damper" } end, "input", "damper: abscissas out of order", "x2 = -0.1 >= x3 = -0.2")
row(cat, "x4 negative", function() ch{ x = { -0.3, -0.2, -0.1, -0.05, 0.2, 0.3 }, c = C } end, "input", "x4 = -0.05 must be > 0")
row(cat, "linear with span 0", function() ch.linear(1e5, 0) end, "input", "span = 0")

-- ---- roads --------------------------------------------------------------------------
cat = "roads"
row(cat, "empty tables", function() vs.route{ x = {}, y = {} } end, "input", "route: 0 points, a road needs at least 3")
row(cat, "one point", function() vs.route{ x = { 0 }, y = { 0 } } end, "input", "route: 1 point")
row(cat, "x and y of different lengths", function() vs.route{ x = { 0, 1, 2 }, y = { 0, 1 } } end, "input", "x has 3 points but y has 2")
row(cat, "a word in x", function() vs.route{ x = { 0, "a", 2 }, y = { 0, 0, 0 } } end, "input", "route.x[2]: expected a number, got a")
row(cat, "NaN height", function() vs.route{ x = { 0, 1, 2 }, y = { 0, 0 / 0, 0 } } end, "input", "point 2", "not finite")
row(cat, "unsorted duplicates refused", function() vs.route{ x = { 3, 1, 2, 1 }, y = { 0, 0, 0, 0.1 }, duplicates = "error" } end, "input", "x = 1 appears more than once", "(point 2) and y = 0.1 (point 4)")
row(cat, "unknown duplicates option", function() vs.route{ x = { 0, 1, 2 }, y = { 0, 0, 0 }, duplicates = "maybe" } end, "input", "invalid option 'maybe'")
row(cat, "huge values", function() vs.route{ x = { 0, 1e9, 2e9 }, y = { 0, 0, 0 } } end, "input", "beyond", "not a road")
row(cat, "missing road file", function() vs.route.load(dir .. "/none.txt") end, "io", "none.txt", "No such file")
row(cat, "empty road file", function() vs.route.load(write("empty.txt", "")) end, "input", "empty.txt: no road points")
row(cat, "non-numeric line", function() vs.route.load(write("words.txt", "0 0\n1 0\n2 two\n")) end, "format", "words.txt:3:", "\"2 two\"")
row(cat, "one point in a file", function() vs.route.load(write("one.txt", "0 0\n")) end, "input", "one.txt: 1 point")
row(cat, "unsorted duplicates in a file, refused", function() vs.route.load(write("dups.txt", "2 0\n0 0\n1 0\n0 1\n"), { duplicates = "error" }) end, "input", "dups.txt: x = 0 appears more than once")
good(cat, "unsorted duplicates in a file, nudged", function()
  local r = vs.route.load(dir .. "/dups.txt", { duplicates = "nudge" })
  assert(r:nudged() == 1 and r:start() == 0 and r:finish() == 2, "sorted and nudged")
end)
row(cat, "huge values in a file", function() vs.route.load(write("huge.txt", "0 0\n1 1e300\n2 0\n")) end, "input", "huge.txt: point 2", "not a road")
good(cat, "10^6 points in a file", function()
  local f = assert(io.open(dir .. "/million.txt", "w"))
  local buf = {}
  for i = 0, 999999 do
    buf[#buf + 1] = string.format("%.2f %.5f", i * 0.01, 0.01 * math.sin(i * 0.05))
    if #buf == 10000 then f:write(table.concat(buf, "\n"), "\n"); buf = {} end
  end
  f:close()
  local r = vs.route.load(dir .. "/million.txt")
  assert(#r == 1000000 and math.abs(r:height(5000.005) - 0.01 * math.sin(500000.5 * 0.05)) < 2e-5)
  os.remove(dir .. "/million.txt")
end)

-- ---- CRG files ----------------------------------------------------------------------
cat = "CRG files"
local HEAD = "$ROAD_CRG\nREFERENCE_LINE_INCREMENT = 1.0\nLONG_SECTION_V_INCREMENT = 1.0\n" ..
             "$KD_DEFINITION\n#:LRFI\nD:long section 1,m\nD:long section 2,m\nD:long section 3,m\n$$$$\n"
local ROWS = " 1.0000000 2.0000000 3.0000000\n 4.0000000 5.0000000 6.0000000\n 1.0000000 1.0000000 1.0000000\n"
good(cat, "a valid small file", function() assert(#vs.route.crg(write("ok.crg", HEAD .. ROWS)) == 3) end)
row(cat, "missing file", function() vs.route.crg(dir .. "/none.crg") end, "io", "none.crg", "cannot open")
row(cat, "truncated header", function() vs.route.crg(write("cut.crg", HEAD:sub(1, 90))) end, "format", "cut.crg", "line")
row(cat, "wrong column count", function() vs.route.crg(write("cols.crg", HEAD .. " 1.0000000 2.0000000\n" .. ROWS)) end, "format", "cols.crg' line 10", "expected 3 fields")
row(cat, "all-NaN cross section", function() vs.route.crg(write("nan.crg", HEAD .. ROWS .. " *missing* *missing* *missing*\n")) end, "format", "nan.crg", "cross section 4")
row(cat, "truncated binary data", function()
  local f = assert(io.open(T.shared_dir .. "/data/roads/halfround_8in.crg", "rb"))
  local text = f:read "a"
  f:close()
  vs.route.crg(write("halfround_cut.crg", text:sub(1, #text - 5000)))
end, "format", "halfround_cut.crg' byte", "truncated binary data")
row(cat, "little-endian binary data", function()
  local f = assert(io.open(T.shared_dir .. "/data/roads/halfround_8in.crg", "rb"))
  local text = f:read "a"
  f:close()
  local sep = text:find("\n[^$\n][^\n]*$") -- data start: after the last '$$$$' line
  local head_end = select(2, text:find("%$%$%$%$+[^\n]*\n"))
  local data = text:sub(head_end + 1)
  local swapped = data:gsub("(.)(.)(.)(.)", "%4%3%2%1") -- float32 in the other byte order
  assert(sep)
  vs.route.crg(write("halfround_le.crg", text:sub(1, head_end) .. swapped))
end, "format", "halfround_le.crg' byte", "big-endian")
row(cat, "section outside the road", function() vs.route.crg(dir .. "/ok.crg", { v = 5 }) end, "input", "v = 5")
row(cat, "unknown option", function() vs.route.crg(dir .. "/ok.crg", { w = 1 }) end, "input", "unknown option 'w'")
row(cat, "v = {one offset}", function() vs.route.crg(dir .. "/ok.crg", { v = { 1 } }) end, "input", "exactly two offsets")
row(cat, "a road file given as CRG", function() vs.route.crg(write("text.crg", "0 0\n1 0\n2 0\n")) end, "input", "text.crg", "$ROAD_CRG")

-- ---- vehicle tables -------------------------------------------------------------------
local function axle(spacing)
  return { unsprung_mass = 360, spacing = spacing, arm = { d = 0.8, e = 0.05 },
           spring = { count = 2, initial = -0.12, x = { -0.3, -0.2, -0.1, 0.1, 0.2, 0.3 },
                      c = { 280e3, 280e3, 280e3, 280e3, 280e3, 280e3 } },
           damper = { count = 2, x = { -5, -2.5, -0.2, 0.55, 2.5, 5 }, c = { 2000, 3310, 16175, 11818, 37368, 20000 } },
           tyre = { radius = 0.6, initial = -0.058, count = 2, stiffness = vs.characteristic.linear(600e3, 0.2) } }
end
local function vehicle_table()
  return { name = "hostile", body = { mass = 13600, pitch_inertia = 45000, cg = { x = 1.5, h = 1.3 } },
           points = { { name = "driver", x = -0.3, h = 1.9 } }, axles = { axle(), axle(3.4) } }
end
local function with(path, value) -- a copy of the table with t[path] = value ("axles.1.tyre.radius")
  local t = vehicle_table()
  local node, keys = t, {}
  for k in path:gmatch "[^.]+" do keys[#keys + 1] = tonumber(k) or k end
  for i = 1, #keys - 1 do node = node[keys[i]] end
  node[keys[#keys]] = value
  return t
end
cat = "vehicle tables"
good(cat, "the base table builds", function() vs.vehicle(vehicle_table()) end)
-- every required field missing in turn
for _, case in ipairs {
  { "body", "body: missing" }, { "body.mass", "body.mass: missing (required)" },
  { "body.pitch_inertia", "body.pitch_inertia: missing" }, { "body.cg", "body.cg: missing" },
  { "body.cg.x", "body.cg.x: missing" }, { "body.cg.h", "body.cg.h: missing" }, { "axles", "axles: missing" },
  { "axles.1.unsprung_mass", "axle1.unsprung_mass: missing" }, { "axles.2.spacing", "axle2.spacing: missing" },
  { "axles.1.arm", "axle1.arm: missing" }, { "axles.2.arm.d", "axle2.arm.d: missing" },
  { "axles.1.arm.e", "axle1.arm.e: missing" }, { "axles.1.spring", "axle1.spring: missing" },
  { "axles.2.spring.x", "axle2.spring.x: missing" }, { "axles.1.spring.c", "axle1.spring.c: missing" },
  { "axles.1.tyre", "axle1.tyre: missing" }, { "axles.2.tyre.radius", "axle2.tyre.radius: missing" },
  { "axles.1.tyre.initial", "axle1.tyre.initial: missing" }, { "axles.1.tyre.stiffness", "axle1.tyre.stiffness: missing" },
  { "points.1.name", "points[1].name: expected a string, got nil" }, { "points.1.x", "points[1].x: missing" },
} do
  row(cat, "missing " .. case[1], function() vs.vehicle(with(case[1], nil)) end, "input", case[2])
end
-- wrong types
row(cat, "mass as a word", function() vs.vehicle(with("body.mass", "heavy")) end, "input", "body.mass: expected a number, got string")
row(cat, "axles as a number", function() vs.vehicle(with("axles", 2)) end, "input", "axles: expected a table, got number")
row(cat, "name as a number", function() vs.vehicle(with("name", 3)) end, "input", "name: expected a string, got number")
row(cat, "count 1.5", function() vs.vehicle(with("axles.1.spring.count", 1.5)) end, "input", "axle1.spring.count = 1.5 must be a positive integer")
row(cat, "spring.x as a word", function() vs.vehicle(with("axles.1.spring.x", "abc")) end, "input", "axle1.spring.x: expected a table of 6 numbers, got string")
row(cat, "spring.x of 5", function() vs.vehicle(with("axles.2.spring.x", { 1, 2, 3, 4, 5 })) end, "input", "axle2.spring.x: expected 6 numbers, got 5")
row(cat, "tyre as a boolean", function() vs.vehicle(with("axles.1.tyre", true)) end, "input", "axle1.tyre: expected a table, got boolean")
row(cat, "point name with a space", function() vs.vehicle(with("points.1.name", "the driver")) end, "input", "points[1].name = \"the driver\"")
row(cat, "unknown field", function() vs.vehicle(with("axles.1.dampr", {})) end, "input", "axle1.dampr: unknown field (did you mean damper?)")
row(cat, "a spacing on the front axle", function() vs.vehicle(with("axles.1.spacing", 1)) end, "input", "axle1.spacing = 1: the front axle has no spacing")
-- values
row(cat, "zero mass", function() vs.vehicle(with("body.mass", 0)) end, "input", "body.mass = 0 must be a finite number > 0")
row(cat, "negative mass", function() vs.vehicle(with("body.mass", -13600)) end, "input", "body.mass = -13600")
row(cat, "NaN mass", function() vs.vehicle(with("body.mass", 0 / 0)) end, "input", "body.mass")
row(cat, "zero unsprung mass", function() vs.vehicle(with("axles.2.unsprung_mass", 0)) end, "input", "axle2.unsprung_mass = 0")
row(cat, "negative unsprung mass", function() vs.vehicle(with("axles.1.unsprung_mass", -1)) end, "input", "axle1.unsprung_mass = -1")
row(cat, "zero pitch inertia", function() vs.vehicle(with("body.pitch_inertia", 0)) end, "input", "body.pitch_inertia = 0")
row(cat, "negative tyre radius", function() vs.vehicle(with("axles.2.tyre.radius", -0.6)) end, "input", "axle2.tyre.radius = -0.6")
row(cat, "5 axles", function()
  local t = vehicle_table()
  for i = 3, 5 do t.axles[i] = axle(1.4) end
  vs.vehicle(t)
end, "input", "axles: 5 axles, a vehicle has 2 to 4")
row(cat, "1 axle", function() local t = vehicle_table(); t.axles[2] = nil; vs.vehicle(t) end, "input", "axles: 1 axles")
row(cat, "17 points", function()
  local t = vehicle_table()
  for i = 1, 17 do t.points[i] = { name = "p" .. i, x = 0, h = 1 } end
  vs.vehicle(t)
end, "input", "points: 17 measuring points, at most 16")
row(cat, "a point name twice", function()
  local t = vehicle_table()
  t.points[2] = { name = "driver", x = 1, h = 1 }
  vs.vehicle(t)
end, "input", "points[2].name = \"driver\" is used twice")
row(cat, "a measuring point 1e308 m away", function() vs.vehicle(with("points.1.x", 1e308)) end, "input", "points.driver.x = 1e+308")
row(cat, "setting a property to a word", function() vs.vehicle(vehicle_table()).body.mass = "x" end, "input", "body.mass: expected a number, got string")
row(cat, "setting a negative mass", function() vs.vehicle(vehicle_table()):set("body.mass", -5) end, "input", "body.mass = -5")

-- ---- vehicle files: data, not programs --------------------------------------------------
cat = "vehicle files"
local BODY = [[
return { body = { mass = 13600, pitch_inertia = 45000, cg = { x = 1.5, h = 1.3 } },
  axles = { A(), A(3.4) } }
]]
local PRE = [[
local function A(s)
  return { unsprung_mass = 360, spacing = s, arm = { d = 0.8, e = 0.05 },
    spring = { count = 2, initial = -0.12, characteristic = vs.characteristic.linear(280e3, 0.3) },
    tyre = { radius = 0.6, initial = -0.058, stiffness = vs.characteristic.linear(600e3, 0.2) } }
end
]]
local function vfile(name, code) return write(name, PRE .. code .. "\n" .. BODY) end
good(cat, "a plain vehicle file", function() assert(vs.vehicle.load(vfile("plain.lua", "")).body.mass == 13600) end)
good(cat, "math, string and table are there", function()
  vs.vehicle.load(vfile("libs.lua", "local k = math.sqrt(4) .. string.rep('x', 2) .. table.concat({1, 2})"))
end)
local sentinel = dir .. "/sentinel"
os.remove(sentinel)
row(cat, "os.execute", function() vs.vehicle.load(vfile("osexec.lua", "os.execute('touch " .. sentinel .. "')")) end, "sandbox", "osexec.lua:6:", "global 'os'")
row(cat, "io.open", function() vs.vehicle.load(vfile("ioopen.lua", "io.open('" .. sentinel .. "', 'w')")) end, "sandbox", "ioopen.lua:6:", "global 'io'")
row(cat, "require", function() vs.vehicle.load(vfile("require.lua", "local lfs = require 'lfs'")) end, "sandbox", "require.lua:6:", "global 'require'")
row(cat, "load", function() vs.vehicle.load(vfile("load.lua", "load('x = 1')()")) end, "sandbox", "load.lua:6:", "global 'load'")
row(cat, "dofile", function() vs.vehicle.load(vfile("dofile.lua", "dofile('/etc/passwd')")) end, "sandbox", "dofile.lua:6:", "global 'dofile'")
row(cat, "loadfile", function() vs.vehicle.load(vfile("loadfile.lua", "loadfile('x.lua')")) end, "sandbox", "loadfile.lua:6:", "global 'loadfile'")
row(cat, "string.dump then load", function()
  vs.vehicle.load(vfile("dump.lua", "local s = string.dump(function() return 1 end); load(s)"))
end, "sandbox", "dump.lua:6:", "global 'load'")
row(cat, "_G", function() vs.vehicle.load(vfile("globals.lua", "_G.os.exit(1)")) end, "sandbox", "globals.lua:6:", "global '_G'")
row(cat, "debug library", function() vs.vehicle.load(vfile("debug.lua", "debug.sethook()")) end, "sandbox", "debug.lua:6:", "global 'debug'")
row(cat, "setmetatable / getmetatable", function() vs.vehicle.load(vfile("meta.lua", "getmetatable('').__index = nil")) end, "sandbox", "meta.lua:6:", "global 'getmetatable'")
T.ok(io.open(sentinel) == nil, "no vehicle file could create a file")
good(cat, "a file changing math changes only its copy", function()
  vs.vehicle.load(vfile("mathpi.lua", "math.pi = 3; string.rep = nil"))
  assert(math.pi > 3.14 and string.rep, "the real libraries are untouched")
end)
row(cat, "returns a number", function() vs.vehicle.load(write("number.lua", "return 42")) end, "input", "number.lua: a vehicle file returns a table, got number")
row(cat, "returns nothing", function() vs.vehicle.load(write("nothing.lua", "local x = 1")) end, "input", "nothing.lua: a vehicle file returns a table, got nil")
row(cat, "returns a string", function() vs.vehicle.load(write("string.lua", "return 'vehicle'")) end, "input", "string.lua: a vehicle file returns a table, got string")
row(cat, "syntax error", function() vs.vehicle.load(write("syntax.lua", "return {\n body = \n")) end, "sandbox", "syntax.lua:3:")
row(cat, "a runtime error in the file", function() vs.vehicle.load(write("raises.lua", "\n\nlocal x = nil + 1")) end, "sandbox", "raises.lua:3:", "arithmetic on a nil value")
row(cat, "a precompiled chunk", function()
  vs.vehicle.load(write("binary.lua", string.dump(function() return {} end)))
end, "input", "binary.lua", "binary chunk")
row(cat, "missing file", function() vs.vehicle.load(dir .. "/nofile.lua") end, "io", "nofile.lua", "No such file")
row(cat, "an endless loop", function() vs.vehicle.load(write("loop.lua", "while true do end")) end, "input", "loop.lua: the vehicle file ran for more than", "endless loop")
row(cat, "endless recursion", function() vs.vehicle.load(write("recurse.lua", "local function f() return 1 + f() end\nreturn f()")) end, "sandbox", "recurse.lua:1:", "stack overflow")
row(cat, "a bad value names the file", function() vs.vehicle.load(write("negmass.lua", PRE .. BODY:gsub("13600", "-1"))) end, "input", "negmass.lua: body.mass = -1")
row(cat, "not a file name", function() vs.vehicle.load(42) end, "input", "vehicle.load: expected a file name, got number")

-- ---- run options ------------------------------------------------------------------------
cat = "run options"
local v = vs.vehicle(vehicle_table())
local short = vs.route.level{ length = 10 }
local function sim(opts) return function() vs.simulate(v, short, opts) end end
row(cat, "dt = 0", sim { dt = 0 }, "input", "dt = 0 must be a finite number > 0")
row(cat, "dt < 0", sim { dt = -0.001 }, "input", "dt = -0.001")
row(cat, "dt a word", sim { dt = "small" }, "input", "option 'dt' must be a number, got string")
row(cat, "output_dt not a multiple", sim { output_dt = 0.0015 }, "input", "output_dt = 0.0015 is not a whole multiple of dt = 0.001")
row(cat, "output_dt below dt", sim { dt = 0.01, output_dt = 0.001 }, "input", "output_dt = 0.001 is not a whole multiple")
row(cat, "t_end < 0", sim { t_end = -1 }, "input", "t_end = -1 must be a finite number >= 0")
row(cat, "t_end inf", sim { t_end = math.huge }, "input", "t_end = inf")
row(cat, "t_end 1e12", sim { t_end = 1e12 }, "input", "too many")
row(cat, "unknown tyre", sim { tyre = "balloon" }, "input", "tyre = balloon: expected \"point\", \"sector\" or \"sector_exact\"")
row(cat, "tyre a table", sim { tyre = {} }, "input", "tyre = table")
row(cat, "unknown equilibrium option", sim { equilibrium = "equal" }, "input", "equilibrium = \"equal\": expected one of")
row(cat, "equilibrium a number", sim { equilibrium = 5 }, "input", "equilibrium = \"5\"")
row(cat, "unknown option", sim { sped = 30 }, "input", "unknown option 'sped'")
row(cat, "initial not a table", sim { initial = 3 }, "input", "initial must be a table")
row(cat, "initial.q too long", sim { initial = { q = { 0, 0, 0, 0, 0 } } }, "input", "initial.q has 5 values, the vehicle has 4 DOF")
row(cat, "initial.qd NaN", sim { initial = { qd = { 0 / 0 } } }, "input", "initial perturbation of q1 is not finite")
row(cat, "speed NaN", sim { speed = 0 / 0 }, "input", "speed = ")

-- ---- diverging simulations ----------------------------------------------------------------
cat = "diverging simulations"
-- RK4 beyond its stability limit: a 3e8 N/m tyre at dt = 0.01 s, kicked (a negative
-- spring, the old way to diverge, is refused as input: test_hostile_limits.lua)
local unstable = with("axles.1.tyre.stiffness", vs.characteristic.linear(3e8, 0.2))
local uv = vs.vehicle(unstable)
local UNSTABLE = { t_end = 5, dt = 0.01, output_dt = 0.01, initial = { q = { 0.01 } } }
row(cat, "RK4 beyond its stability limit", function() vs.simulate(uv, short, UNSTABLE) end,
    "diverged", "at t = ", "cg.z = ")
good(cat, "partial run: finite numbers only", function()
  local run, msg = vs.simulate(uv, short, { t_end = 5, dt = 0.01, output_dt = 0.01, initial = { q = { 0.01 } }, partial = true })
  assert(msg and msg:find("t = ", 1, true), "a message")
  for _, name in ipairs(run:channels()) do
    for _, x in ipairs(run:channel(name)) do assert(x == x and math.abs(x) < math.huge, name .. " is not finite") end
  end
end)
row(cat, "200 m/s wheel kick", function() vs.simulate(v, short, { t_end = 2, initial = { qd = { 0, 0, 200 } } }) end,
    "diverged", "simulation stopped at t = ", "axle 1")
row(cat, "springs of 1 N/m, no preload adjustment", function()
  vs.simulate(vs.vehicle(with("axles.1.spring.c", { 1, 1, 1, 1, 1, 1 })), short, { equilibrium = "equilibrium", t_end = 1 })
end, "noconverge", "no static equilibrium found for 'hostile'")
local many = vs.simulate_many{ { uv, short, UNSTABLE }, { v, short, { t_end = 0.5 } } }
T.ok(many[1] == false and many[2], "simulate_many: the diverging job fails, the other runs")

-- ---- study definitions --------------------------------------------------------------------
cat = "study definitions"
local bump = vs.route.half_round{ lead_in = 2, radius = 0.1, run_out = 3 }
local function study(change)
  local s = { vehicle = v, output = dir .. "/study", progress = false,
              scenarios = { { route = bump, speed = 20, name = "bump", options = { t_end = 0.5 } } },
              variables = { { links = { "axle*.damper.c1" }, min = 0.2, max = 4 } },
              objective = function(runs) return runs.bump:rms "cg.az" end, options = { max_steps = 2 } }
  for k, x in pairs(change) do s[k] = x end
  return function() vs.optimise(s) end
end
row(cat, "no vehicle", study { vehicle = false }, "input", "optimise: vehicle must be a vehicle")
row(cat, "unknown field", study { scenaros = {} }, "input", "unknown field 'scenaros'")
row(cat, "inverted bounds", study { variables = { { links = { 24 }, min = 2, max = 1 } } }, "input", "variables[1]: bounds inverted")
row(cat, "min below 2·ΔX", study { variables = { { links = { 24 }, min = 0.05, max = 2 } } }, "input", "variables[1]: min 0.05 must exceed 2·ΔX")
row(cat, "start outside the bounds", study { variables = { { links = { 24 }, min = 0.5, max = 2, start = 3 } } }, "input", "start 3 is outside")
row(cat, "unknown parameter", study { variables = { { links = { "axle1.dampr.c1" }, min = 0.5, max = 2 } } }, "input", "variables[1]", "axle1.dampr.c1")
row(cat, "NaN bound", study { variables = { { links = { 24 }, min = 0 / 0, max = 2 } } }, "input", "must be a finite number")
row(cat, "unknown route name", study { scenarios = { { route = "no_such_road", speed = 20 } } }, "input", "no route 'no_such_road'", "no_such_road.lua")
row(cat, "zero speed", study { scenarios = { { route = bump, speed = 0 } } }, "input", "scenarios[1].speed must be a speed in km/h > 0")
row(cat, "objective not a function", study { objective = 3 }, "input", "objective must be a function")
row(cat, "no output", study { output = "" }, "input", "output must be a directory path")
row(cat, "unknown method", study { method = "magic" }, "input", "method 'magic'")
row(cat, "an objective returning NaN", study { output = dir .. "/nan_objective", objective = function() return 0 / 0 end },
    "input", "objective")
row(cat, "sweep values not increasing", function()
  vs.sweep{ vehicle = v, output = dir .. "/sw", objective = function() return 1 end, scenarios = { { route = bump, speed = 20 } },
            variables = { { links = { 24 }, values = { 1, 1 } } } }
end, "input", "values must increase")

-- ---- checkpoints: corrupt or mismatched ones are refused, never resumed ---------------------
cat = "checkpoints"
local cp = dir .. "/checkpoint"
os.execute("rm -rf '" .. cp .. "' '" .. dir .. "/sweep'") -- fresh outputs: a study refuses another's files
local base = study { output = cp }
base() -- a finished small study: its manifest.lua and history.csv are the checkpoint
local function resume(change) change = change or {}; change.output = cp; change.resume = true; return study(change) end
good(cat, "the intact checkpoint resumes", function() resume()() end)
local function save(name) local f = io.open(cp .. "/" .. name, "rb"); local s = f:read "a"; f:close(); return s end
local manifest, history = save "manifest.lua", save "history.csv"
local function restore() write("checkpoint/manifest.lua", manifest); write("checkpoint/history.csv", history) end
row(cat, "another study's checkpoint", resume { variables = { { links = { "axle*.damper.c2" }, min = 0.2, max = 4 } } },
    "input", "was made by a different study")
row(cat, "another vehicle", resume { vehicle = vs.vehicle(with("body.mass", 14000)) }, "input", "was made by a different study")
write("checkpoint/manifest.lua", "return { identity = ")
row(cat, "a truncated manifest", resume(), "format", "checkpoint manifest", "unreadable")
write("checkpoint/manifest.lua", "return 42")
row(cat, "a manifest returning a number", resume(), "input", "unreadable")
restore()
write("checkpoint/history.csv", history .. "9,0x1.8p+0,not-a-number,,1.5,1\n")
row(cat, "a damaged history line", resume(), "input", "history.csv line", "is damaged")
write("checkpoint/history.csv", history:gsub("[^\n]*\n$", function(last) return last:sub(1, 15) .. "\n" end))
row(cat, "a history cut mid-line", resume(), "input", "is damaged")
os.remove(cp .. "/history.csv")
row(cat, "no history.csv", resume(), "input", "no history.csv")
restore()
-- sweeps: sweep.csv is the checkpoint, sweep.id its identity
local sw = dir .. "/sweep"
local function sweep(vehicle, resume_it, links)
  return vs.sweep{ vehicle = vehicle, output = sw, resume = resume_it, progress = false,
                   objective = function(runs) return runs[1]:rms "cg.az" end,
                   scenarios = { { route = bump, speed = 20, options = { t_end = 0.5 } } },
                   variables = { { links = links or { 24 }, values = { 0.5, 1 } } } }
end
local first = sweep(v, false)
good(cat, "a sweep resumes its own checkpoint", function() assert(sweep(v, true).simulations == 0) end)
row(cat, "a sweep checkpoint of another vehicle", function() sweep(vs.vehicle(with("body.mass", 14000)), true) end,
    "input", "was made by a different study", "the vehicle's parameters")
row(cat, "a sweep checkpoint of other parameters", function() sweep(v, true, { 25 }) end,
    "input", "was made by a different study", "the variables")
os.remove(sw .. "/manifest.lua")
row(cat, "a sweep checkpoint without its manifest", function() sweep(v, true) end, "input", "but no manifest.lua")
good(cat, "a restarted sweep over it starts afresh", function() assert(sweep(v, "restart").f[1] == first.f[1]) end)

-- ---- summary ----------------------------------------------------------------------------
tally:report("hostile-input table (Lua):")
T.done()
