-- Hostile inputs, second round (issue 13), Lua half: untrusted files in the
-- sandbox (vehicle and outline files: time, memory, one library call, what
-- crosses back), physically impossible vehicles and runs, sizes. Each row
-- says what it attacks and asserts the error's class (e.class: "memory" for
-- the memory rows, "io" for a missing file, else "input"), that the message
-- names the file and the limit (or the field and value) — and, where it
-- matters, how fast it was stopped.
-- The C half is tests/c/test_hostile2.c; signals: tests/cli/test_hostile_signals.sh.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"

local dir = T.outdir("hostile_limits")
local write = T.writer(dir)
local tally = T.row_table()
local function count(category) tally:add(category) end
-- fn must fail within `seconds` with a message containing every fragment. The
-- bounds are what an unloaded machine needs with a wide margin, times SLACK for
-- a loaded CI machine and the sanitizer builds: they separate "stopped" from
-- "waited for" (the old attacks ran 8.6 s to over 11 minutes), not benchmarks.
local SLACK = 5
-- The error class each row must raise (e.class): its category's, or its own.
local CLASS = { ["sandbox: memory"] = "memory" }
local ROW_CLASS = { missing = "io" }
local function row(category, name, fn, seconds, ...)
  seconds = seconds * SLACK
  count(category)
  local t0 = vs.wall_clock()
  local ok, err = pcall(fn)
  local took = vs.wall_clock() - t0
  if ok then return T.ok(false, string.format("[%s] %s: no error raised", category, name)) end
  local want = ROW_CLASS[name] or CLASS[category] or "input"
  T.ok(vs.is(err, "error") and err.class == want,
       string.format("[%s] %s: class %s, got %s (%q)", category, name, want,
                     vs.is(err, "error") and err.class or type(err), tostring(err)))
  err = tostring(err)
  for _, frag in ipairs { ... } do
    T.ok(err:find(frag, 1, true), string.format("[%s] %s: %q does not contain %q", category, name, err, frag))
  end
  T.ok(took < seconds, string.format("[%s] %s: stopped after %.2f s (want < %g s)", category, name, took, seconds))
end
local function good(category, name, fn)
  count(category)
  local ok, err = pcall(fn)
  T.ok(ok, string.format("[%s] %s: %s", category, name, tostring(err)))
end

-- ---- the sandbox: time and one library call ----------------------------------------------
local VEHICLE = [[
local function A(s)
  return { unsprung_mass = 360, spacing = s, arm = { d = 0.8, e = 0.05 },
    spring = { count = 2, initial = -0.12, characteristic = vs.characteristic.linear(280e3, 0.3) },
    tyre = { radius = 0.6, initial = -0.058, stiffness = vs.characteristic.linear(600e3, 0.2) } }
end
return { body = { mass = 13600, pitch_inertia = 45000, cg = { x = 1.5, h = 1.3 } },
  axles = { A(), A(3.4) } }
]]
local function vfile(name, code) return write(name, code .. "\n" .. VEHICLE) end
local function load(name, code) return function() vs.vehicle.load(vfile(name, code)) end end

local cat = "sandbox: one library call"
local attacks = {
  { "find .-.-.-.-.-b on 5000 a", "string.find(string.rep('a', 5000), '.-.-.-.-.-b')", "string.find" },
  { "find with captures", "('a'):rep(2000):find('(a*)(a*)(a*)b')", "string.find" },
  { "match anchored, nested stars", "string.match(('a'):rep(400), '^a*a*a*a*b')", "string.match" },
  { "gmatch on a long subject", "for w in ('ab'):rep(1e5):gmatch('a.-b.-a.-b') do end", "string.gmatch" },
  { "gsub with back-references", "(('x'):rep(3e4)):gsub('(x+)%1$', '')", "string.gsub" },
  { "gsub with %b", "(('('):rep(3e4)):gsub('%b()x*', '')", "string.gsub" },
  { "method call on a string", "local s = ('a'):rep(9000); s:match('.-.-.-b')", "string.match" },
  { "table.move 3e8", "table.move({}, 1, 3e8, 1)", "table.move: moving 300000000 elements" },
  { "table.move to a second table", "table.move({}, -2e9, 2e9, 1, {})", "table.move" },
  { "table.sort of 2e6", "local t = {} for i = 1, 2e6 do t[i] = -i end table.sort(t)", "table.sort: sorting 2000000" },
}
for _, a in ipairs(attacks) do
  row(cat, a[1], load("call.lua", a[2]), 1.5, "call.lua:1:", a[3], "over the sandbox's limit")
end
good(cat, "small patterns still work", function()
  local v = vs.vehicle.load(vfile("patterns.lua", [[
local name = ("  demo 4x4  "):match("^%s*(.-)%s*$")
assert(name == "demo 4x4" and ("a,b,c"):gsub(",", ";") == "a;b;c")
assert(string.find(("x"):rep(1e6), "y", 1, true) == nil)  -- a plain search is linear
local t = {} for i = 1, 1000 do t[i] = -i end table.sort(t); assert(t[1] == -1000)
for k, x in ("m=1 n=2"):gmatch("(%w+)=(%w+)") do assert(tonumber(x)) end]]))
  assert(v.body.mass == 13600)
end)

cat = "sandbox: time"
row(cat, "an endless loop", load("loop.lua", "while true do end"), 3, "loop.lua: the vehicle file ran for more than 1e+08 Lua instructions")
do -- few instructions, much work in C per instruction: the wall clock stops it
  local saved = vs.sandbox.limits.seconds
  vs.sandbox.limits.seconds = 0.3
  row(cat, "wall-clock deadline (0.3 s): pattern calls", load("slow.lua",
      "local s = ('a'):rep(200) while true do s:find('a-b') end"), 2, "slow.lua: the vehicle file ran for more than 0.3 s of wall-clock time")
  row(cat, "wall-clock deadline (0.3 s): allocations", load("loopc.lua",
      "while true do local _ = ('x'):rep(1000) end"), 2, "loopc.lua: the vehicle file ran for more than 0.3 s")
  row(cat, "wall-clock deadline (0.3 s): quadratic concatenation", load("pieces.lua",
      "local s = '' for i = 1, 1e7 do s = s .. 'abcdefghij' end"), 2, "pieces.lua: the vehicle file ran for more than 0.3 s")
  vs.sandbox.limits.seconds = saved
end
row(cat, "endless recursion", load("recurse.lua", "local function f() return 1 + f() end f()"), 3, "recurse.lua:1:", "stack overflow")

cat = "sandbox: memory"
row(cat, "rep 2^30 three times", load("rep.lua", "local t = {} for i = 1, 3 do t[i] = ('x'):rep(2^30) end"), 1, "rep.lua:1: string.rep", "over the 256 MB left")
row(cat, "rep with a separator", load("repsep.lua", "local s = (''):rep(2^28, 'ab')"), 1, "repsep.lua:1: string.rep")
row(cat, "doubling a string", load("double.lua", "local s = 'x' while true do s = s .. s end"), 5, "double.lua: the vehicle file needs more than 256 MB of memory")
do -- the same bound at a lower cap, to keep the suite quick
  local saved = vs.sandbox.limits.memory
  vs.sandbox.limits.memory = 32 * 2 ^ 20
  row(cat, "a table of tables (32 MB cap)", load("tables.lua", "local t = {} for i = 1, 1e8 do t[i] = { i } end"), 2, "tables.lua: the vehicle file needs more than 32 MB")
  row(cat, "table.concat of many pieces (32 MB cap)", load("concat.lua", "local t = {} for i = 1, 3e6 do t[i] = 'abcdefgh' end local s = table.concat(t)"), 2, "concat.lua", "more than 32 MB")
  vs.sandbox.limits.memory = saved
end
do
  local saved = vs.sandbox.limits.memory
  vs.sandbox.limits.memory = 4 * 2 ^ 20
  row(cat, "a lowered cap (4 MB)", load("four.lua", "local t = {} for i = 1, 1e6 do t[i] = i end"), 2, "four.lua: the vehicle file needs more than 4 MB")
  vs.sandbox.limits.memory = saved
end
good(cat, "the host is fine afterwards", function() assert(("x"):rep(1e6):len() == 1e6) end)

cat = "sandbox: the file itself"
do
  local saved = vs.sandbox.limits.bytes
  vs.sandbox.limits.bytes = 1000
  row(cat, "larger than the size limit", function() vs.vehicle.load(vfile("big.lua", ("-- padding\n"):rep(200))) end, 1, "big.lua: ", "bytes, over the limit of 1000")
  vs.sandbox.limits.bytes = saved
end
row(cat, "a directory", function() vs.vehicle.load(dir) end, 1, "must be a regular file")
row(cat, "a character device", function() vs.vehicle.load("/dev/zero") end, 1, "/dev/zero: a vehicle file must be a regular file")
row(cat, "missing", function() vs.vehicle.load(dir .. "/none.lua") end, 1, "cannot open", "No such file")
row(cat, "a binary chunk", function() vs.vehicle.load(write("bin.lua", string.dump(function() return {} end))) end, 1, "bin.lua", "binary chunk")

cat = "sandbox: isolation"
good(cat, "math.randomseed does not reseed the host", function()
  math.randomseed(11); local want = { math.random(1 << 40), math.random(1 << 40) }
  math.randomseed(11); local first = math.random(1 << 40)
  vs.vehicle.load(vfile("seed.lua", "math.randomseed(42); local x = math.random()"))
  assert(first == want[1] and math.random(1 << 40) == want[2], "the host's generator moved")
end)
good(cat, "the strings' metatable is the file's own", function()
  vs.vehicle.load(vfile("strmeta.lua", "string.upper = nil; string.rep = function() return 'gotcha' end"))
  assert(("x"):rep(3) == "xxx" and ("a"):upper() == "A")
end)
row(cat, "no getmetatable", load("gm.lua", "getmetatable('').__index.rep = nil"), 1, "gm.lua:1:", "getmetatable")
row(cat, "no collectgarbage, print, load, io, os", load("io.lua", "collectgarbage()"), 1, "io.lua:1:", "collectgarbage")
row(cat, "no coroutines (they would escape the hook)", load("co.lua", "coroutine.wrap(function() end)()"), 1, "co.lua:1:", "coroutine")

cat = "sandbox: what comes back"
local function returns(name, code) return function() vs.vehicle.load(write(name, code)) end end
row(cat, "a function in the data", returns("fn.lua", "return { name = 'x', body = { mass = function() end } }"), 1, "fn.lua: the vehicle file returns a function (at body.mass)")
row(cat, "a function at the top", returns("fntop.lua", "return print or function() end"), 1, "fntop.lua", "returns a function (at the top)")
row(cat, "a table as a key", returns("tkey.lua", "return { [{}] = 1 }"), 1, "tkey.lua", "a table as a table key")
row(cat, "nesting 200 deep", returns("deep.lua", "local t = {} for i = 1, 200 do t = { t } end return t"), 1, "deep.lua", "nested more than 100 deep")
good(cat, "a table shared 2^60 ways is copied once", function()
  local ok, t = vs.sandbox.load(write("dag.lua", "local t = {} for i = 1, 60 do t = { t, t } end return t"), "data file")
  assert(ok and t[1] == t[2] and t[1][1] == t[2][2], "sharing kept")
end)
good(cat, "a cycle is copied as a cycle", function()
  local ok, t = vs.sandbox.load(write("cycle.lua", "local t = { n = 1 } t.self = t return t"), "data file")
  assert(ok and t.self == t and t.n == 1)
end)
good(cat, "characteristics, integers and strings come back intact", function()
  local ok, t = vs.sandbox.load(write("ch.lua", "return { k = vs.characteristic.linear(5e4, 0.3), n = 3, s = 'a\\0b', f = 0.5, b = false }"), "data file")
  assert(ok and t.k == vs.characteristic.linear(5e4, 0.3) and math.type(t.n) == "integer" and t.s == "a\0b" and t.b == false)
  assert(getmetatable(t) == nil, "plain data: no metatable")
end)

cat = "outline files"
local GEO = "return { { x = { 0, 1, 1, 0 }, y = { 0, 0, 1, 0 } } }"
local sentinel = dir .. "/outline_sentinel"
os.remove(sentinel)
row(cat, "os.execute", function() vs.animation.load_geometry(write("a.geo.lua", "os.execute('touch " .. sentinel .. "')\n" .. GEO)) end, 1, "a.geo.lua:1:", "global 'os'")
row(cat, "io.open", function() vs.animation.load_geometry(write("b.geo.lua", "io.open('" .. sentinel .. "', 'w')\n" .. GEO)) end, 1, "b.geo.lua:1:", "global 'io'")
row(cat, "require", function() vs.animation.load_geometry(write("c.geo.lua", "require 'lfs'\n" .. GEO)) end, 1, "c.geo.lua:1:", "global 'require'")
do
  local saved = vs.sandbox.limits.instructions
  vs.sandbox.limits.instructions = 1e7
  row(cat, "an endless loop (1e7 instructions)", function() vs.animation.load_geometry(write("d.geo.lua", "while true do end")) end, 1, "d.geo.lua: the outline file ran for more than 1e+07 Lua instructions")
  vs.sandbox.limits.instructions = saved
end
row(cat, "a backtracking pattern", function() vs.animation.load_geometry(write("e.geo.lua", "('a'):rep(5000):find('.-.-.-b')\n" .. GEO)) end, 1, "e.geo.lua:1: string.find")
T.ok(io.open(sentinel) == nil, "no outline file could create a file")
good(cat, "the shipped outlines still load", function()
  for _, name in ipairs { "demo4x4", "okapi6x6" } do
    local g = vs.animation.load_geometry(vs.data_dir .. "/vehicles/" .. name .. ".geo.lua")
    assert(#g >= 1)
  end
end)

-- ---- physically impossible input --------------------------------------------------------
cat = "passive components"
local base = dofile(vs.data_dir .. "/vehicles/demo4x4.lua")
local function edited(path, value)
  local t = vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua"):table()
  local node = t
  for key in path:gmatch("[^.]+") do
    local k = tonumber(key) or key
    if node[k] == nil then node[k] = {} end
    node = node[k]
  end
  node[value[1]] = value[2]
  return t
end
local negative = {
  { "axles.1.damper.c", { 3, -500 }, "axle1.damper.c3 = -500 is negative", "feeds energy" },
  { "axles.2.damper.c", { 6, -1e-6 }, "axle2.damper.c6 = -1e-06 is negative", "feeds energy" },
  { "axles.1.spring.c", { 1, -2e5 }, "axle1.spring.c1 = -200000 is negative", "no stable static state" },
  { "axles.2.bumpstop.c", { 5, -1 }, "axle2.bumpstop.c5 = -1 is negative", "no stable" },
  { "axles.1.tyre.stiffness.c", { 4, -6e5 }, "axle1.tyre.stiffness.c4 = -600000 is negative", "no stable" },
  { "axles.2.tyre.damping.c", { 2, -100 }, "axle2.tyre.damping.c2 = -100 is negative", "feeds energy" },
}
for _, n in ipairs(negative) do
  row(cat, n[1] .. " negative", function()
    local t = edited(n[1], n[2])
    if n[1]:find("tyre.damping", 1, true) then t.axles[2].tyre.damping.x = { -1, -0.5, -0.1, 0.1, 0.5, 1 } end
    for i = 1, 6 do t.axles[2].tyre.damping = t.axles[2].tyre.damping or nil end
    vs.vehicle(t)
  end, 1, n[3], n[4])
end
row(cat, "v:set of a negative damper slope", function()
  vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua"):set("axle1.damper.c3", -16175)
end, 1, "axle1.damper.c3 = -16175 is negative")
row(cat, "a scaled characteristic turned negative", function()
  local v = vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua")
  v.axles[1].damper = v.axles[1].damper.characteristic:scaled{ c = -1 }
end, 1, "is negative")
T.ok(base ~= nil, "the demo vehicle file is a plain Lua table too")

cat = "run sizes and speeds"
local v = vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua")
local road = vs.route.level{ length = 100 }
for _, speed in ipairs { 0, -30, -1e-9 } do
  row(cat, "speed " .. speed, function() vs.simulate(v, road, { speed = speed, t_end = 1 }) end, 1, "must be > 0: the vehicle drives forward")
end
good(cat, "speed 0 without a road (free vibration)", function() vs.simulate(v, nil, { speed = 0, t_end = 0.5 }) end)
row(cat, "t_end 1e5 s at 0.01 s", function() vs.simulate(v, road, { t_end = 1e5 }) end, 1, "need", "MB, over the cap of 1024 MB", "max_memory_mb")
row(cat, "t_end 1e6 s at 0.1 s", function() vs.simulate(v, road, { t_end = 1e6, output_dt = 0.1 }) end, 1, "10000001 output instants", "over the cap")
row(cat, "a lowered cap", function() vs.simulate(v, road, { t_end = 20, max_memory_mb = 0.01 }) end, 1, "over the cap of 0 MB")
row(cat, "a negative cap", function() vs.simulate(v, road, { max_memory_mb = -5 }) end, 1, "max_memory_mb = -5")
row(cat, "simulate_many checks every job", function()
  local _, errors = vs.simulate_many{ { v, road, { t_end = 1 } }, { v, road, { t_end = 1e5 } } }
  error(errors[2])
end, 1, "over the cap")
good(cat, "a raised cap lets a long run start", function()
  local r = vs.simulate(v, road, { t_end = 2, output_dt = 0.001, dt = 0.001, max_memory_mb = 2000 })
  assert(r:count() == 2001)
end)
row(cat, "vs.workers above the limit", function() vs.workers(5000) end, 1, "workers = 5000: give 1..1024")

cat = "huge keys"
local long = ("q"):rep(4e6)
for _, case in ipairs {
  { "a vehicle field", function() local t = dofile(vs.data_dir .. "/vehicles/demo4x4.lua"); t.body[long] = 1; vs.vehicle(t) end, "body.qqqq" },
  { "an axle field", function() local t = dofile(vs.data_dir .. "/vehicles/demo4x4.lua"); t.axles[1][long .. "x"] = 1; vs.vehicle(t) end, "(4000001 characters)" },
  { "a run option", function() vs.simulate(v, road, { [long] = 1 }) end, "unknown option 'qqqq" },
  { "a near-miss 65 characters long", function() vs.simulate(v, road, { [("s"):rep(65)] = 1 }) end, "(65 characters)" },
} do
  row(cat, case[1], case[2], 0.5, case[3])
  local _, err = pcall(case[2])
  T.ok(#tostring(err) < 600, case[1] .. ": the message shows the key's start only (" .. #tostring(err) .. " characters)")
end
row(cat, "a short typo still gets its suggestion", function() local t = dofile(vs.data_dir .. "/vehicles/demo4x4.lua"); t.body.mas = t.body.mass; vs.vehicle(t) end, 0.5, "did you mean mass?")
T.eq(vs.core.key_shown(("k"):rep(64)), ("k"):rep(64), "64 characters are shown whole")

cat = "NUL bytes"
local demo_path = vs.data_dir .. "/vehicles/demo4x4.lua"
local run = vs.simulate(v, nil, { speed = 0, t_end = 0.1 })
local nul_rows = {
  { "a route path", function() vs.route.load(vs.data_dir .. "/routes/x.txt\0.crg") end, "route.load: path: the string holds a NUL byte at position" },
  { "a CRG path", function() vs.route.crg(vs.data_dir .. "/data/roads/belgian_block.crg\0x") end, "crg: path: the string holds a NUL byte" },
  { "a vehicle file path", function() vs.vehicle.load(demo_path .. "\0.bak") end, "sandbox: path: the string holds a NUL byte" },
  { "a vehicle name", function() local t = dofile(demo_path); t.name = "demo\0evil"; vs.vehicle(t) end, "name: the string holds a NUL byte at position 5" },
  { "a point name", function() local t = dofile(demo_path); t.points[1].name = "dr\0iver"; vs.vehicle(t) end, "points[1].name = \"dr\\0iver\": a point name is a word" },
  { "a channel name", function() run:channel "cg.az\0junk" end, "channel: the string holds a NUL byte at position 6 of 10" },
  { "a statistic's channel", function() run:rms "cg.az\0" end, "NUL byte" },
  { "a parameter path", function() v:get "body.mass\0x" end, "vehicle parameter: the string holds a NUL byte" },
  { "a tyre model", function() vs.simulate(v, nil, { speed = 0, tyre = "point\0x" }) end, "simulate: tyre: the string holds a NUL byte" },
  { "an equilibrium option", function() vs.simulate(v, nil, { speed = 0, equilibrium = "none\0" }) end, "simulate: equilibrium: the string holds a NUL byte" },
  { "a weighting", function() vs.comfort.rms({ 1, 2, 3 }, 0.01, "Wk\0") end, "weighting: the string holds a NUL byte" },
  { "a characteristic name", function() vs.characteristic{ x = { -3, -2, -1, 1, 2, 3 }, c = { 1, 1, 1, 1, 1, 1 }, name = "d\0" } end, "characteristic.name: the string holds a NUL byte" },
}
for _, r in ipairs(nul_rows) do row(cat, r[1], r[2], 1, r[3]) end

cat = "comfort measures"
local sig = {}
for i = 1, 200 do sig[i] = math.sin(i / 3) end
for _, w in ipairs { "Wk", "Wb", "Wd", "Wf" } do
  row(cat, "crest, dt = 1e300, " .. w, function() vs.comfort.crest(sig, 1e300, w) end, 1, "dt = 1e+300 s: the record's Nyquist frequency", "nothing of the signal would pass")
end
row(cat, "crest of a zero signal", function() vs.comfort.crest({ 0, 0, 0, 0 }, 0.01) end, 1, "crest: the (weighted) signal is zero everywhere")
row(cat, "vdv overflowing", function() vs.comfort.vdv({ 1e100, 1 }, 0.01) end, 1, "vdv: the result overflows", "1e+100")
row(cat, "rms overflowing", function() vs.comfort.rms({ 1e200, -1e200 }, 0.01) end, 1, "rms: the result overflows")
good(cat, "ordinary records still measure", function()
  local c = vs.comfort.crest(sig, 0.01, "Wk")
  assert(c > 1 and c < 3, "crest " .. c) -- a sine's crest factor is sqrt(2); weighting keeps it near
end)

tally:report("hostile-input table, second round (Lua):")
T.done()
