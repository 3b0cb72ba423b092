-- vs.animate: a real animated GIF (header, several frames, size), a PNG still, the drawn
-- kinematics, and geometry validation (vs.animation.load_geometry / check_geometry).
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"

local v = T.test_vehicle{ name = "Test vehicle", points = {} }
local road = vs.route.half_round{ lead_in = 2, radius = 0.2, run_out = 5 }
local run = vs.simulate(v, road, { speed = 20, t_end = 1.2 })
local dir = T.outdir("animation")

local function read(path)
  local f = assert(io.open(path, "rb"))
  local s = f:read "a"
  f:close()
  return s
end

-- GIF frames: the tests' own reader (gifread.lua): size, images, graphic controls
local gifread = require "gifread"
local function gif_info(s)
  local g = gifread.read(s)
  if not g then return nil end
  local controls = 0
  for _, f in ipairs(g.frames) do controls = controls + (f.delay and 1 or 0) end
  return { width = g.width, height = g.height, frames = #g.frames, controls = controls }
end

local file, info = vs.animate(run, dir .. "/halfround.gif", { size = { 480, 240 }, every = 5 })
local gif = gif_info(read(file))
T.ok(gif ~= nil, "a well-formed GIF89a")
T.eq(gif and gif.width, 480, "GIF width as requested")
T.eq(gif and gif.height, 240, "GIF height as requested")
T.ok(gif and gif.frames > 1, "more than one frame")
T.eq(gif and gif.frames, info.frames, "one image per frame")
T.eq(info.frames, 25, "every 5th of 121 output instants")
T.ok(gif and gif.controls >= gif.frames, "a graphic control extension (delay) per frame")
T.eq(info.delay, 5, "real-time delay: 5 × 0.01 s")

-- options: window, fps, zoom, exaggerate, a fixed view
local _, i2 = vs.animate(run, dir .. "/window.gif", { from = 0.2, to = 0.6, every = 2, fps = 10, zoom = 2,
                                                     exaggerate = 3, size = { 320, 200 } })
T.eq(i2.frames, 21, "from/to and every")
T.eq(i2.delay, 10, "fps = 10: 10/100 s per frame")
T.near(i2.from, 0.2, 1e-9, "first frame at from")
local _, i3 = vs.animate(run, dir .. "/fixed.gif", { follow = false, every = 20, size = { 400, 200 } })
T.ok(i3.width > 20 / 3.6 * 1.2 + 3.4 + 1.2, "fixed view covers the stretch travelled")
local still = vs.animate(run, dir .. "/still.png", { at = 0.6, size = { 400, 220 } })
T.eq(read(still):sub(1, 8), "\137PNG\r\n\26\n", "one frame as PNG")

-- what is drawn: the front axle reaches x = v·t; wheel centres at wheel.z + r + initial;
-- at t = 0 the geometry's (0, 0) is on the road under the front wheel
local g = { { x = { 0, 1, -3.4 }, y = { 0, 1, 1 } } }
local f0 = vs.animation.frame_geometry(run, 1, { geometry = g })
T.near(f0.body[1].x[1], 0, 1e-6, "geometry (0,0) under the front axle at t = 0 (x)")
T.near(f0.body[1].y[1], 0, 1e-3, "geometry (0,0) on the road at t = 0 (y, static sag only)")
T.near(f0.wheels[1].x, 0, 1e-6, "front wheel at x = 0")
T.near(f0.wheels[2].x, -3.4, 1e-6, "rear wheel one wheelbase behind")
local k = 61
local fk = vs.animation.frame_geometry(run, k, { geometry = g })
local t = run:channel("time")[k]
T.near(fk.x, 20 / 3.6 * t, 1e-9, "front axle distance v·t")
T.near(fk.wheels[1].y, run:channel("wheel1.z")[k] + 0.6 - 0.058, 1e-9, "wheel centre height (2.14)")
T.near(fk.wheels[1].x, 20 / 3.6 * t, 0.06, "front wheel x near v·t (pitch and arm swing only)")
local theta = run:channel("pitch.angle")[k]
-- a point 1 m ahead of the front axle: pitch nose-down positive lowers it
local dy = fk.body[1].y[2] - (1 + 1.3 + run:channel("cg.z")[k] - 1.3) -- relative to no pitch
T.near(dy, -(1 + 1.7) * math.sin(theta) + (1 - 1.3) * (math.cos(theta) - 1), 1e-9, "rigid-body pitch about the CG")

-- the shipped outlines are valid
for _, name in ipairs { "demo4x4", "okapi6x6" } do
  local path = T.source_dir .. "/vehicles/" .. name .. ".geo.lua"
  local ok, geo = pcall(vs.animation.load_geometry, path)
  T.ok(ok and #geo >= 3 and #geo <= 20, name .. ".geo.lua loads (" .. tostring(ok and #geo or geo) .. ")")
end

-- geometry validation
local check = vs.animation.check_geometry
T.raises(function() check({}) end, "has no line sets", "empty geometry")
local many = {}
for i = 1, 21 do many[i] = { x = { 0, 1 }, y = { 0, 1 } } end
T.raises(function() check(many) end, "21 line sets, at most 20", "too many sets")
T.raises(function() check({ { x = { 0, 1 }, y = { 0 } } }) end, "line set 1: x and y differ in length (2 and 1", "unequal lengths")
T.raises(function() check({ { x = { 0, 1 }, y = { 0, 1 } }, { x = { 0 }, y = { 0 } } }) end,
         "line set 2 has 1 point, at least 2", "one point")
T.raises(function() check({ { x = { 0, 1, 2 }, y = { 0, "a", 1 } } }) end, "line set 1, point 2: y = a is not a finite number", "not a number")
T.raises(function() check({ { x = { 0, 0 / 0 }, y = { 0, 1 } } }) end, "point 2: x = ", "NaN")
T.raises(function() check({ { x = { 0, 1 }, y = { 0, 1 }, colour = "#000000" } }) end, "unknown field 'colour'", "unknown field")
T.raises(function() check({ { x = { 0, 1 }, y = { 0, 1 }, fill = "red" } }) end, "fill must be a colour", "bad fill")
local bad = dir .. "/bad.geo.lua"
local f = assert(io.open(bad, "w"))
f:write "return { { x = { 0, 1 }, y = { 0, 1 } }, { x = { 0, 1 }, y = { 0 } } }\n"
f:close()
T.raises(function() vs.animation.load_geometry(bad) end, "bad.geo.lua: line set 2: x and y differ", "file error names file and set")
T.raises(function() vs.animation.load_geometry(dir .. "/none.geo.lua") end, "none.geo.lua", "missing file")
T.raises(function() vs.animate(run, dir .. "/x.gif", { geometry = bad }) end, "line set 2", "animate refuses a bad geometry")
T.raises(function() vs.animate(run, dir .. "/x.mp4") end, "must end in .gif", "bad extension")
T.raises(function() vs.animate(run, dir .. "/x.gif", { every = 0 }) end, "every must be a positive integer", "bad every")
T.raises(function() vs.animate(run, dir .. "/x.gif", { from = 5, to = 6 }) end, "no output instants", "empty window")
local leftovers = 0
for name in require("lfs").dir(dir) do if name:find("%.tmp") then leftovers = leftovers + 1 end end
T.eq(leftovers, 0, "no temporary files left")
T.done()
