-- Vehicles through the Lua API: the vehicle file, the parameter registry (paths and
-- the legacy numbers of docs/legacy-numbers.md), property access, copies, files, and the
-- messages bad input gets.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"

-- ---- two test vehicles ------------------------------------------------------------

local spring_x = { -0.3, -0.2, -0.1, 0.1, 0.2, 0.3 }
local damper_x = { -5, -2.5, -0.2, 0.55, 2.5, 5 }
local tyre_x = { -0.2, -0.1, -0.05, 0.05, 0.1, 0.2 }

local function two_axle()
  return {
    name = "Demo 4x4",
    body = { mass = 13600, pitch_inertia = 45000, cg = { x = 1.7, h = 1.3 } },
    points = { { name = "mp1", x = -0.3, h = 1.9 }, { name = "mp2", x = 3.6, h = 1.7 } },
    axles = {
      { unsprung_mass = 600,
        arm = { d = 0.8, e = 0.05 },
        spring = { ratio = 1, count = 2, initial = -0.12, x = spring_x,
                   c = { 150e3, 140e3, 130e3, 130e3, 140e3, 150e3 } },
        damper = { ratio = 0.9, count = 2, x = damper_x,
                   c = { 2000, 3310, 16175, 11818, 37368, 20000 } },
        bumpstop = { ratio = 1, count = 1, initial = 0.024, x = spring_x,
                     c = { 1e6, 5e5, 0, 0, 0, 0 } },
        tyre = { radius = 0.6, initial = -0.058, count = 2,
                 stiffness = { x = tyre_x, c = { 1.2e6, 1.1e6, 1e6, 1e6, 1e6, 1e6 } },
                 damping = { x = damper_x, c = { 3000, 3000, 3000, 3000, 3000, 3000 } } } },
      { unsprung_mass = 800, spacing = 3.4,
        arm = { d = -0.7, e = 0.1 },
        spring = { count = 2, initial = -0.15, x = spring_x,
                   c = { 200e3, 190e3, 180e3, 180e3, 190e3, 200e3 } },
        damper = vs.characteristic{ x = damper_x, c = { 2500, 3500, 17000, 12000, 38000, 21000 } },
        tyre = { radius = 0.62, initial = -0.06, count = 2,
                 stiffness = vs.characteristic.linear(1.1e6, 0.2) } },
    },
  }
end

-- axle i of the 4-axle vehicle: every value distinct, so a wrong mapping shows
local function axle4(i)
  local k = i * 1000
  local function cs(base) local c = {} for j = 1, 6 do c[j] = base + k + j end return c end
  local function xs(scale) return { -3 * scale, -2 * scale, -1 * scale, 1 * scale, 2 * scale, 3 * scale } end
  return { unsprung_mass = 500 + i, spacing = i > 1 and 1.2 + i / 10 or nil,
           arm = { d = 0.5 + i / 100, e = 0.02 * i },
           spring = { ratio = 1 + i / 100, count = 2, initial = -0.1 - i / 100, x = xs(0.1 + i / 1000), c = cs(1e5) },
           damper = { ratio = 1 - i / 100, count = 1 + i, x = xs(1 + i / 100), c = cs(2e4) },
           bumpstop = { ratio = 1, count = 2, initial = 0.02 + i / 1000, x = xs(0.05 + i / 1000), c = cs(3e5) },
           tyre = { radius = 0.5 + i / 100, initial = -0.05 - i / 1000, count = 2,
                    stiffness = { x = xs(0.07 + i / 1000), c = cs(1e6) },
                    damping = { x = xs(2 + i / 100), c = cs(500) } } }
end

local function four_axle()
  return { name = "Four axles",
           body = { mass = 20000, pitch_inertia = 90000, cg = { x = 2.9, h = 1.4 } },
           points = { { name = "driver", x = -0.5, h = 2.2 } },
           axles = { axle4(1), axle4(2), axle4(3), axle4(4) } }
end

local v2, v4 = vs.vehicle(two_axle()), vs.vehicle(four_axle())

-- ---- every field reads back ----------------------------------------------------------

local t2 = two_axle()
T.eq(v2.name, "Demo 4x4", "name")
T.near(v2.body.mass, 13600, 0, "body.mass")
T.near(v2.body.pitch_inertia, 45000, 0, "body.pitch_inertia")
T.near(v2.body.cg.x, 1.7, 0, "body.cg.x")
T.near(v2.body.cg.h, 1.3, 0, "body.cg.h")
T.eq(#v2.axles, 2, "#v.axles")
T.eq(v2:n_axles(), 2, "n_axles")
T.eq(#v2.points, 2, "#v.points")
T.eq(v2.points[2].name, "mp2", "point name")
T.near(v2.points[1].x, -0.3, 0, "point x")
T.near(v2.points.mp2.h, 1.7, 0, "point by name")
T.near(v2:get "points.mp1.h", 1.9, 0, "point by path")
for i, a in ipairs(t2.axles) do
  local p = v2.axles[i]
  T.near(p.unsprung_mass, a.unsprung_mass, 0, "unsprung_mass " .. i)
  T.near(p.arm.d, a.arm.d, 0, "arm.d " .. i)
  T.near(p.arm.e, a.arm.e, 0, "arm.e " .. i)
  T.near(p.tyre.radius, a.tyre.radius, 0, "tyre.radius " .. i)
  T.near(p.tyre.initial, a.tyre.initial, 0, "tyre.initial " .. i)
  T.eq(p.tyre.count, 2, "tyre.count " .. i)
  T.near(p.spring.initial, a.spring.initial, 0, "spring.initial " .. i)
  T.eq(p.spring.count, 2, "spring.count " .. i)
  for j = 1, 6 do
    T.near(p.spring.x[j], spring_x[j], 0, "spring.x " .. i)
    T.near(p.spring.c[j], a.spring.c[j], 0, "spring.c " .. i)
    T.near(p.damper.x[j], damper_x[j], 0, "damper.x " .. i)
  end
end
T.near(v2.axles[2].spacing, 3.4, 0, "spacing")
T.near(v2.axles[1].damper.ratio, 0.9, 0, "damper.ratio")
T.near(v2.axles[2].damper.c[3], 17000, 0, "damper given as a characteristic object")
T.near(v2.axles[2].spring.ratio, 1, 0, "default ratio 1")
T.eq(v2.axles[2].damper.count, 1, "default count 1 (characteristic shorthand)")
T.near(v2.axles[1].bumpstop.initial, 0.024, 0, "bumpstop.initial")
T.ok(v2.axles[2].bumpstop.characteristic:is_zero(), "a missing bump stop is absent (zero)")
T.eq(v2.axles[2].bumpstop.count, 1, "absent bump stop: count 1")
T.ok(v2.axles[2].tyre.damping.characteristic:is_zero(), "missing tyre damping is zero")
T.near(v2.axles[2].tyre.stiffness.c[6], 1.1e6, 0, "tyre stiffness from a characteristic")
T.near(v2.axles[1].tyre.damping.c[1], 3000, 0, "tyre damping")
T.near(v2.axles[1].damper.characteristic:eval(-0.1), -1617.5, 1e-9, ".characteristic is usable")
T.near(v2:weight(), (13600 + 600 + 800) * 9.81, 1e-9, "weight")
local wp = v4:wheel_positions()
T.near(wp[1], 0, 0, "front axle at x = 0")
T.near(wp[4], (1.2 + 0.2) + (1.2 + 0.3) + (1.2 + 0.4), 1e-12, "last axle position")

-- ---- legacy numbers -----------------------------------------------------------------

local examples = {
  [1] = "body.mass", [2] = "body.pitch_inertia", [3] = "body.cg.x", [4] = "body.cg.h",
  [5] = "axle1.unsprung_mass", [6] = "axle1.spring.x1", [24] = "axle1.damper.c1",
  [30] = "axle1.bumpstop.initial", [66] = "axle1.tyre.damping.c6",
  [67] = "axle2.unsprung_mass", [68] = "axle2.spacing", [87] = "axle2.damper.c1",
  [146] = "axle3.damper.x3", [156] = "axle3.bumpstop.initial", [255] = "axle4.tyre.damping.c6",
}
for n, path in pairs(examples) do
  T.eq(v4:path(n), path, "legacy " .. n .. " -> path")
  T.eq(v4:legacy(path), n, path .. " -> legacy")
  T.near(v4:get(n), v4:get(path), 0, "get by number == get by path " .. n)
end
T.near(v4:get(24), 2e4 + 1000 + 1, 0, "24 = axle 1 damper c1")
T.near(v4:get(87), 2e4 + 2000 + 1, 0, "87 = axle 2 damper c1")
T.near(v4:get(146), -1 * (1 + 3 / 100), 1e-15, "146 = axle 3 damper x3")
T.near(v4:get(156), 0.02 + 3 / 1000, 1e-15, "156 = axle 3 bump-stop initial deflection")
T.near(v4:get(255), 500 + 4000 + 6, 0, "255 = axle 4 tyre-damping c6")
T.near(v4:get(68), 1.4, 1e-15, "68 = axle 2 spacing")
T.eq(v4:legacy "axle1.spring.initial", nil, "spring initial has no legacy number")
T.eq(v4:legacy "axle2.damper.count", nil, "counts have no legacy number")

local seen, distinct = {}, true
for n = 1, 255 do
  local path = v4:path(n)
  if seen[path] then distinct = false end
  seen[path] = true
  if v4:legacy(path) ~= n then T.eq(v4:legacy(path), n, "round trip of legacy " .. n) end
end
T.ok(distinct, "the 255 legacy numbers name 255 distinct paths")

-- Table 4.1 written out independently: body 1-4; axle 1 from 5 (62 numbers), axles 2-4
-- from 67, 130, 193 (63 numbers, with the spacing second)
local function table_4_1(n)
  local body = { "body.mass", "body.pitch_inertia", "body.cg.x", "body.cg.h" }
  if n <= 4 then return body[n] end
  local i, k = 1, n - 5
  if n >= 67 then i, k = 2 + (n - 67) // 63, (n - 67) % 63 end
  local a = "axle" .. i .. "."
  if k == 0 then return a .. "unsprung_mass" end
  if i > 1 then
    if k == 1 then return a .. "spacing" end
    k = k - 1
  end
  k = k - 1 -- 0-based from "spring x1"
  local blocks = { "spring.x", "spring.c", "damper.x", "damper.c" }
  if k < 24 then return a .. blocks[k // 6 + 1] .. (k % 6 + 1) end
  if k == 24 then return a .. "bumpstop.initial" end
  local rest = { "bumpstop.x", "bumpstop.c", "tyre.stiffness.x", "tyre.stiffness.c",
                 "tyre.damping.x", "tyre.damping.c" }
  return a .. rest[(k - 25) // 6 + 1] .. ((k - 25) % 6 + 1)
end
local mismatches = 0
for n = 1, 255 do
  if v4:path(n) ~= table_4_1(n) then
    mismatches = mismatches + 1
    T.eq(v4:path(n), table_4_1(n), "legacy " .. n)
  end
end
T.eq(mismatches, 0, "all 255 numbers map as Table 4.1 orders them")
T.eq(#v4:parameters(), 4 + 75 * 4 - 1 + 2, "v:parameters() lists every path")
local counted = 0
for _, p in ipairs(v4:parameters()) do if p.legacy then counted = counted + 1 end end
T.eq(counted, 255, "parameters() carries the 255 legacy numbers")

T.raises(function() v2:get(130) end, "belongs to axle 3, but the vehicle has 2 axles", "axle 3 missing")
T.raises(function() v2:get(255) end, "axle 4", "axle 4 missing")
T.raises(function() v2:set(200, 1) end, "axle 4", "set on a missing axle")
T.raises(function() v2:get "axle3.damper.c1" end, "the vehicle has 2 axles", "path of a missing axle")
T.raises(function() v2:get(256) end, "1 to 255", "number out of range")
T.raises(function() v2:get(2.5) end, "integers", "fractional legacy number")
T.raises(function() v2:get "axle1.damper.c7" end, "unknown vehicle parameter", "bad path")

-- ---- set validates -----------------------------------------------------------------

local w = v2:copy()
w:set("axle1.damper.c3", 20000)
T.near(w:get "axle1.damper.c3", 20000, 0, "set by path")
w:set(24, 1500)
T.near(w.axles[1].damper.c[1], 1500, 0, "set by number")
T.near(w.axles[1].damper.characteristic:eval(-6), -(20000 * 0.2 + 3310 * 2.3 + 1500 * 3.5), 1e-8,
       "set updates the precomputed break-point forces")
local before = w:copy()
T.raises(function() w:set("axle1.damper.x3", 0.1) end, "x3 = 0.1 must be < 0", "x3 >= 0 refused")
T.raises(function() w:set("axle1.damper.x3", 0) end, "must be < 0", "x3 = 0 refused")
T.ok(w == before, "refused set leaves the vehicle unchanged")
T.raises(function() w:set("body.mass", 0) end, "body.mass = 0 must be", "mass 0 refused")
T.raises(function() w:set("axle1.damper.count", 2.5) end, "must be a positive integer", "count 2.5 refused")
T.raises(function() w:set("axle1.damper.count", "4") end, "expected a number, got string", "set a string")
T.ok(w == before, "still unchanged")

-- ---- properties ---------------------------------------------------------------------

w.axles[1].damper.count = 4
T.eq(w:get "axle1.damper.count", 4, "v.axles[1].damper.count = 4 edits in place")
w.body.mass = 12000
T.near(w:get(1), 12000, 0, "v.body.mass = 12000")
w.body.cg.x = 1.6
T.near(w:get "body.cg.x", 1.6, 0, "v.body.cg.x")
w.axles[2].damper.c[3] = 15000
T.near(w:get "axle2.damper.c3", 15000, 0, "array entry write goes through set")
local new_x = { -0.4, -0.3, -0.2, 0.05, 0.2, 0.4 }
w.axles[1].spring.x = new_x
for j = 1, 6 do T.near(w:get("axle1.spring.x" .. j), new_x[j], 0, "whole array write") end
T.eq(w.axles[1].spring.count, 2, "array write keeps the count")
local soft = vs.characteristic{ x = damper_x, c = { 1, 2, 3, 4, 5, 6 } }
w.axles[1].damper = soft
T.ok(w.axles[1].damper.characteristic == soft, "replace a characteristic")
T.eq(w.axles[1].damper.count, 4, "replacing the characteristic keeps the count")
T.near(w.axles[1].damper.ratio, 0.9, 0, "and the ratio")
w.axles[2].bumpstop = { initial = 0.03, x = spring_x, c = { 1e6, 0, 0, 0, 0, 0 } }
T.near(w.axles[2].bumpstop.initial, 0.03, 0, "add a bump stop from a table")
w.axles[2].bumpstop = nil
T.ok(w.axles[2].bumpstop.characteristic:is_zero(), "remove it with nil")
w.axles[1].tyre.stiffness = vs.characteristic.linear(9e5, 0.2)
T.near(w.axles[1].tyre.stiffness.c[2], 9e5, 0, "replace the tyre stiffness")
w.name = "edited"
T.eq(w.name, "edited", "rename")
w.points[1].x = -0.4
T.near(w:get "points.mp1.x", -0.4, 0, "point write")
local snapshot = w:copy()
T.raises(function() w.axles[1].spring.x = { -0.4, -0.3, 0.2, 0.05, 0.2, 0.4 } end,
         "axle1.spring: abscissas out of order", "bad array write refused")
T.raises(function() w.axles[1].spring.x = { 1, 2, 3 } end, "axle1.spring.x: expected 6 numbers, got 3",
         "short array refused")
T.raises(function() w.body.mass = -1 end, "body.mass = -1 must be", "negative mass refused")
T.raises(function() w.axles[1].damper.count = 2.5 end, "positive integer", "count 2.5 by property")
T.raises(function() w.axles[1].damper = 3 end, "axle1.damper: expected a table, got number", "bad component")
T.raises(function() w.axles[1].spring = nil end, "axle1.spring: missing", "the spring is required")
T.ok(w == snapshot, "refused property writes leave the vehicle unchanged")
T.raises(function() return w.axles[1].dampr end, "axle1.dampr: unknown field (did you mean damper?)",
         "reading an unknown field")
T.raises(function() w.axles[1].damper.cuont = 1 end, "axle1.damper.cuont: unknown field (did you mean count?)",
         "writing an unknown field")
T.raises(function() return w.bdy end, "bdy: unknown field (did you mean body?)", "unknown root field")
T.raises(function() return w.axles[3] end, "axles[3]: the vehicle has 2 axles", "missing axle")
T.raises(function() return w.axles[1].spring.x[7] end, "entries 1 to 6", "array index out of range")
T.raises(function() return w.points.nobody end, "no measuring point 'nobody'", "missing point")
T.raises(function() return w.axles[1].damper.initial end, "unknown field", "dampers have no initial")
T.raises(function() return w.axles[1].spacing end, "the front axle has no spacing", "front spacing")
T.raises(function() w.body.mass = -1 end, "test_vehicle.lua:", "errors point at the user's line")

-- ---- copies, equality, tables ---------------------------------------------------------

local c = v2:copy()
T.ok(c == v2, "a copy is equal")
c.axles[1].damper.c[2] = 1234
T.near(v2.axles[1].damper.c[2], 3310, 0, "the copy is independent")
T.ok(c ~= v2, "and now differs")
T.ok(vs.vehicle(v2:table()) == v2, "v:table() round-trips (2 axles)")
T.ok(vs.vehicle(v4:table()) == v4, "v:table() round-trips (4 axles)")
T.eq(v2:table().axles[2].bumpstop, nil, "an absent bump stop is left out of the table")
T.eq(v2:table().axles[1].spacing, nil, "the front axle has no spacing in the table")
T.ok(vs.vehicle(two_axle()) == v2, "same table, equal vehicles")

-- ---- files -------------------------------------------------------------------------

local dir = T.outdir "vehicle"
for name, v in pairs { two = v2, four = v4 } do
  local path = dir .. "/" .. name .. ".lua"
  v:save(path)
  local back = vs.vehicle.load(path)
  T.ok(back == v, "save -> load is equal: " .. name)
  local bits_equal = true
  for _, p in ipairs(v:parameters()) do
    if string.pack("d", back:get(p.path)) ~= string.pack("d", p.value) then bits_equal = false end
  end
  T.ok(bits_equal, "save -> load is bit-equal: " .. name)
end
local text = io.open(dir .. "/two.lua"):read "a"
T.ok(text:find("-- kg", 1, true) and text:find("\n  body = {\n", 1, true), "the file is commented and indented")
T.ok(text:find("cg = { x = 1.7, h = 1.3 }", 1, true), "short numbers stay short")
local leftovers = 0
for f in require("lfs").dir(dir) do if f:find ".tmp" then leftovers = leftovers + 1 end end
T.eq(leftovers, 0, "no temporary file left behind")

local function write(name, body)
  local path = dir .. "/" .. name
  local f = assert(io.open(path, "w"))
  f:write(body)
  f:close()
  return path
end
local evil = write("evil.lua", "local t = {}\nos.execute('touch /tmp/pwned')\nreturn t\n")
T.raises(function() vs.vehicle.load(evil) end, "evil.lua:2:", "os.execute is not available")
local evil2 = write("evil2.lua", "return io.open('/etc/passwd')\n")
T.raises(function() vs.vehicle.load(evil2) end, "evil2.lua:1:", "io.open is not available")
local evil3 = write("evil3.lua", "require 'lfs'\n")
T.raises(function() vs.vehicle.load(evil3) end, "evil3.lua:1:", "require is not available")
local nontable = write("number.lua", "return 42\n")
T.raises(function() vs.vehicle.load(nontable) end, "number.lua: a vehicle file returns a table, got number",
         "a file returning a number")
local broken = write("broken.lua", "return {\n  name = 'x',\n  body = {\n}}}\n")
T.raises(function() vs.vehicle.load(broken) end, "broken.lua:4:", "syntax error with its line")
local bad = write("bad.lua", "local t = " .. "..." .. "\n")
T.raises(function() vs.vehicle.load(bad) end, "bad.lua", "vararg chunk")
local t_bad = two_axle()
t_bad.axles[2].tyre.radius = -0.6
v2:copy():save(dir .. "/ok.lua")
local src = io.open(dir .. "/ok.lua"):read "a"
local typo = write("typo.lua", (src:gsub("damper = {", "dampr = {", 1)))
T.raises(function() vs.vehicle.load(typo) end, "typo.lua: axle1.dampr: unknown field (did you mean damper?)",
         "content errors name the file")
T.raises(function() vs.vehicle.load(dir .. "/missing.lua") end, "missing.lua", "missing file")
local helpers = write("helpers.lua", "local k = math.sqrt(4)\nreturn { name = string.upper 'h', x = vs.characteristic.linear(k) }\n")
T.raises(function() vs.vehicle.load(helpers) end, "helpers.lua: x: unknown field",
         "math, string and vs.characteristic are available")
local tamper = write("tamper.lua", "string.rep = nil\nmath.pi = 3\nreturn 1\n")
pcall(vs.vehicle.load, tamper)
T.ok(string.rep ~= nil and math.pi > 3.14, "a vehicle file cannot change the real libraries")

-- ---- validation messages ------------------------------------------------------------

local function with(change)
  local t = two_axle()
  change(t)
  return function() return vs.vehicle(t) end
end
local cases = {
  { function(t) t.axles[2].tyre.radius = -0.6 end, "axle2.tyre.radius = -0.6 must be" },
  { function(t) t.body.mass = nil end, "body.mass: missing (required)" },
  { function(t) t.body.mass = 0 end, "body.mass = 0 must be" },
  { function(t) t.body.mass = "heavy" end, "body.mass: expected a number, got string" },
  { function(t) t.body.pitch_inertia = -5 end, "body.pitch_inertia = -5 must be" },
  { function(t) t.body.cg.h = nil end, "body.cg.h: missing" },
  { function(t) t.body.cg = 1 end, "body.cg: expected a table, got number" },
  { function(t) t.axles[1].unsprung_mass = 0 end, "axle1.unsprung_mass = 0 must be" },
  { function(t) t.axles[2].unsprung_mass = nil end, "axle2.unsprung_mass: missing" },
  { function(t) for i = 3, 5 do t.axles[i] = t.axles[2] end end, "5 axles, a vehicle has 2 to 4" },
  { function(t) t.axles[2] = nil end, "1 axles, a vehicle has 2 to 4" },
  { function(t) t.axles[1].damper.count = 2.5 end, "axle1.damper.count = 2.5 must be a positive integer" },
  { function(t) t.axles[1].tyre.count = 0 end, "axle1.tyre.count = 0 must be a positive integer" },
  { function(t) t.axles[1].spring.ratio = 0 end, "axle1.spring.ratio = 0 must be" },
  { function(t) t.axles[2].damper = { ratio = -1, x = damper_x, c = { 1, 1, 1, 1, 1, 1 } } end,
    "axle2.damper.ratio = -1 must be" },
  { function(t) t.axles[1].spacing = 1 end, "axle1.spacing = 1: the front axle has no spacing" },
  { function(t) t.axles[2].spacing = nil end, "axle2.spacing: missing" },
  { function(t) t.axles[2].spacing = -3.4 end, "axle2.spacing = -3.4 must be" },
  { function(t) t.axles[1].spring.x = { -0.3, -0.1, -0.2, 0.1, 0.2, 0.3 } end,
    "axle1.spring: abscissas out of order, x2 = -0.1 >= x3 = -0.2" },
  { function(t) t.axles[1].spring.c = { 1, 2, 3, 4, 5 } end, "axle1.spring.c: expected 6 numbers, got 5" },
  { function(t) t.axles[1].damper.x = { -5, -2, "a", 1, 2, 3 } end, "axle1.damper.x[3]: expected a number, got string" },
  { function(t) t.axles[1].spring.x = nil end, "axle1.spring.x: missing" },
  { function(t) t.axles[1].tyre.stiffness = nil end, "axle1.tyre.stiffness: missing" },
  { function(t) t.axles[1].tyre.initial = 0.01 end, "axle1.tyre.initial = 0.01: the static tyre deflection" },
  { function(t) t.axles[1].tyre.radius = nil end, "axle1.tyre.radius: missing" },
  { function(t) t.axles[1].arm.d = 0 end, "axle1.arm.d = 0" },
  { function(t) t.axles[1].arm = nil end, "axle1.arm: missing" },
  { function(t) t.axles[1].dampr = t.axles[1].damper end, "axle1.dampr: unknown field (did you mean damper?)" },
  { function(t) t.axles[2].tyre.stifness = 1 end, "axle2.tyre.stifness: unknown field (did you mean stiffness?)" },
  { function(t) t.body.cg.z = 1 end, "body.cg.z: unknown field" },
  { function(t) t.nmae = "x" end, "nmae: unknown field (did you mean name?)" },
  { function(t) t.axles[1].damper.initial = 0 end, "axle1.damper.initial: unknown field" },
  { function(t) t.axles[1].spring.characteristic = vs.characteristic.linear(1) end,
    "axle1.spring: give either x and c or a characteristic, not both" },
  { function(t) t.axles[2].damper = { characteristic = 5 } end, "axle2.damper.characteristic: expected a characteristic" },
  { function(t) t.name = 5 end, "name: expected a string, got number" },
  { function(t) t.points[2].name = "mp1" end, "points[2].name = \"mp1\" is used twice" },
  { function(t) t.points[1].name = "driver seat" end, "points[1].name = \"driver seat\": a point name is a word" },
  { function(t) t.points[1].x = nil end, "points[1].x: missing" },
  { function(t) for i = 1, 17 do t.points[i] = { name = "p" .. i, x = 0, h = 1 } end end,
    "17 measuring points, at most 16" },
  { function(t) t.axles.extra = 1 end, "axles.extra: unknown field" },
  { function(t) t.name = string.rep("n", 80) end, "at most 63 characters" },
}
for _, case in ipairs(cases) do T.raises(with(case[1]), case[2], case[2]) end
T.raises(function() vs.vehicle(nil) end, "vehicle: expected a table, got nil", "no table")
local t0 = two_axle()
t0.body.mass = 0
T.raises(function() local v = vs.vehicle(t0); return v end, "test_vehicle.lua:",
         "construction errors at the user's line")

-- ---- tostring -------------------------------------------------------------------------

local s = tostring(v2)
T.ok(s:find("Demo 4x4", 1, true), "tostring names the vehicle")
T.ok(s:find("15000 kg total", 1, true), "tostring gives the total mass")
T.ok(s:find("bump stop absent", 1, true) and s:find("mp2", 1, true), "components and points")
T.ok(tostring(v4):find("wheelbase", 1, true), "wheelbase")
T.ok(tostring(v2.axles[1].spring.x):find("{ -0.3,", 1, true), "arrays print")

T.done()
