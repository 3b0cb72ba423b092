-- vehsim.animation — a side view of a run as an animated GIF (thesis §3.14), drawn by gnuplot.
--
--   vs.animate(run, "out/run.gif", opts)  -> file, info { frames =, delay =, size =, width =,
--                                                         from =, to = }
--   vs.animate(run, "out/frame.png", { at = 1.2, ... })   one frame (the same drawing) as PNG
--   vs.animation.load_geometry(path)      -> geometry (validated; errors name set and point)
--   vs.animation.check_geometry(t [, where]) -> t (the same checks on a table)
--   vs.animation.frame_geometry(run, k, opts) -> { body = {...}, wheels = {...} } the world
--                                         coordinates drawn in frame k (for tests and tools)
--
-- Geometry (the thesis's .geo, §3.7): up to 20 line sets, each a polyline of 2 to 100
-- (x, y) points in metres in the VEHICLE FRAME: point (0, 0) on the road surface below the
-- front axle centre (vehicle standing in its prescribed position), x horizontal and positive
-- to the right, y up. vehsim draws the vehicle driving to the right (road distance grows to
-- the right, as in every route plot), so +x is FORWARD: the front bumper is at x > 0, the
-- rear axle at x = -wheelbase. (Vehicle files measure body.cg.x and points[].x positive
-- BEHIND the front axle: a point there is at geometry x = -point.x.)
-- A file is a Lua chunk: return { { x = {...}, y = {...} [, fill = "#rrggbb"] [, color =
-- "#rrggbb"] [, width = 2] }, ... }; a set whose first and last points coincide is closed and
-- is filled with `fill` when given. The wheels are not part of the geometry: they are drawn
-- from the axle positions and tyre radii of the vehicle, as in the thesis.
-- Default geometry: vehicles/<name>.geo.lua for the vehicle's name in lower case without
-- spaces or punctuation ("Demo 4x4" -> vehicles/demo4x4.geo.lua), else a plain box.
--
-- Drawing (docs/theory/model.md): the body is rigid; a geometry point (X, Y) is the body-frame point
-- x_b = X + L, y_b = Y - h (L = body.cg.x, h = body.cg.h) and is drawn at
--   Xw = c_x + x_b·cosθ + y_b·sinθ,  Yw = c_y - x_b·sinθ + y_b·cosθ,
--   c_x = v·t - L, c_y = h + cg.z, θ = pitch.angle (nose-down positive).
-- Wheel i: centre height wheel<i>.z + r_i + δt_i (2.14) above the road datum, its x from the
-- equivalent trailing arm (the wheel lies on the circle about the arm pivot; the pitch- and
-- arm-induced x shifts are included), a circle of the unloaded radius r_i; spokes turn with
-- the distance rolled. The arm (pivot to wheel centre) is drawn as a grey bar.
--
-- opts:
--   geometry   = a path or a table of line sets (default: see above)
--   route      = the run's route (default: the route the run was simulated over)
--   from, to   = time window (s; default the whole run)
--   every      = use every n-th output instant (default: about 25 frames per second of run)
--   fps        = frames per second of the GIF; or delay = 1/100 s per frame
--                (default: real time, delay = every·output_dt·100)
--   width      = metres of road in view (default 1.8 × the vehicle's length, at least 8 m);
--   zoom       = factor on that default width (2: twice as close)
--   follow     = true (the view scrolls with the vehicle) | false (a fixed view of the
--                whole stretch travelled, zoom/width ignored)
--   exaggerate = scale factor on vertical motion (road heights, bounce, pitch, wheel
--                displacements; static deflections unscaled), default 1
--   size       = { w, h } pixels (default { 800, 400 })
--   title      = text (default the vehicle's name, road speed)
--   arms       = false; true draws the equivalent trailing arms (pivot to wheel centre)
--   at         = time of the single frame when file ends in .png (default the middle)
--   max_frames = 1500 (refuse bigger GIFs)
local plot = require "vehsim.plot"
local G = require "vehsim.gnuplot"
local gif = require "vehsim.gif"
local util = require "vehsim.util"
local sandbox = require "vehsim.sandbox"
local files = require "vehsim.files"
local interrupt = require "vehsim.interrupt"

local M = {}

local MAX_SETS, MAX_POINTS = 20, 100
local SET_FIELDS = { x = true, y = true, fill = true, color = true, width = true, name = true }

-- ---- geometry ------------------------------------------------------------------------------

local function gerr(where, fmt, ...)
  util.fail("%s: " .. fmt, where, ...)
end

function M.check_geometry(g, where)
  where = where or "geometry"
  if type(g) ~= "table" then gerr(where, "must be a list of line sets { x = {...}, y = {...} }") end
  for k in pairs(g) do
    if math.type(k) ~= "integer" or k < 1 or k > #g then
      gerr(where, "unexpected field '%s' (a geometry is a plain list of line sets)", tostring(k))
    end
  end
  if #g == 0 then gerr(where, "has no line sets") end
  if #g > MAX_SETS then gerr(where, "has %d line sets, at most %d are allowed", #g, MAX_SETS) end
  for s, set in ipairs(g) do
    local name = string.format("line set %d", s)
    if type(set) ~= "table" then gerr(where, "%s must be a table { x = {...}, y = {...} }", name) end
    for k in pairs(set) do
      if not SET_FIELDS[k] then
        gerr(where, "%s: unknown field '%s' (fields: x, y, fill, color, width, name)", name, tostring(k))
      end
    end
    if type(set.x) ~= "table" then gerr(where, "%s: x must be a list of numbers (m)", name) end
    if type(set.y) ~= "table" then gerr(where, "%s: y must be a list of numbers (m)", name) end
    if #set.x ~= #set.y then gerr(where, "%s: x and y differ in length (%d and %d points)", name, #set.x, #set.y) end
    if #set.x < 2 then gerr(where, "%s has %d point%s, at least 2 are needed", name, #set.x, #set.x == 1 and "" or "s") end
    if #set.x > MAX_POINTS then gerr(where, "%s has %d points, at most %d are allowed", name, #set.x, MAX_POINTS) end
    for i = 1, #set.x do
      for _, c in ipairs { "x", "y" } do
        local v = set[c][i]
        if type(v) ~= "number" or v ~= v or v == math.huge or v == -math.huge then
          gerr(where, "%s, point %d: %s = %s is not a finite number", name, i, c, tostring(v))
        end
      end
    end
    for _, c in ipairs { "fill", "color" } do
      local v = set[c]
      if v ~= nil and v ~= false and (type(v) ~= "string" or not v:match "^#%x%x%x%x%x%x$") then
        gerr(where, "%s: %s must be a colour \"#rrggbb\"", name, c)
      end
    end
    if set.width ~= nil and (type(set.width) ~= "number" or set.width <= 0) then
      gerr(where, "%s: width must be a positive number", name)
    end
  end
  return g
end

function M.load_geometry(path)
  if type(path) ~= "string" then util.fail("vs.animation.load_geometry: path must be a string") end
  -- an outline is data written by others: read in the same sandbox as vehicle files
  local ok, g, class = sandbox.load(path, "outline file")
  if not ok then util.fail_as(class, nil, "vs.animation.load_geometry: %s", g) end
  local ok2, e2 = pcall(M.check_geometry, g, path)
  if not ok2 then util.reraise(e2, "vs.animation.load_geometry: %s", util.message(e2)) end
  return g
end

-- A plain box over the wheels, when there is no geometry file.
local function box_geometry(v, stations)
  local last = stations[#stations]
  local r = v.axles[1].tyre.radius
  local h = v.body.cg.h
  local x0, x1 = r + 0.3, -last - r - 0.3
  local y0, y1 = 2 * r * 0.75, math.max(h * 1.7, 2 * r + 0.8)
  return { { x = { x0, x0, x1, x1, x0 }, y = { y0, y1, y1, y0, y0 }, fill = "#9aa57a" } }
end

local function default_geometry(v, stations)
  local slug = (v.name or ""):lower():gsub("[^%w]", "")
  if slug ~= "" then
    local vs = package.loaded.vehsim -- vs.data_dir: init.lua's (nil when loaded on its own)
    local dir = vs and vs.data_dir or "."
    local path = dir .. "/vehicles/" .. slug .. ".geo.lua"
    local f = io.open(path, "r")
    if f then f:close(); return M.load_geometry(path), path end
  end
  return box_geometry(v, stations), nil
end

-- The vehicle's line sets and the file they came from (nil: the plain box); stations are
-- the axles' distances behind the front axle. Also used by vs.plot.modes.
M.default_geometry = default_geometry

-- ---- kinematics -------------------------------------------------------------------------------

local function num(v) return string.format("%.4f", v) end

-- Everything the frames need from the run, once.
local function prepare(run, opts)
  local v = run:vehicle()
  local n = #v.axles
  local stations, s = { 0 }, 0
  for i = 2, n do s = s + v.axles[i].spacing; stations[i] = s end
  local axles = {}
  for i = 1, n do
    local a = v.axles[i]
    axles[i] = { r = a.tyre.radius, dt = a.tyre.initial, d = a.arm.d, e = a.arm.e, station = stations[i],
                 z = run:channel("wheel" .. i .. ".z") }
  end
  local summary = run:summary()
  return {
    vehicle = v, axles = axles, stations = stations, L = v.body.cg.x, h = v.body.cg.h,
    speed = summary.speed / 3.6, time = run:channel "time", q1 = run:channel "cg.z",
    theta = run:channel "pitch.angle", k = opts.exaggerate or 1,
  }
end

local function to_world(P, cx, cy, c, s, X, Y)
  local xb, yb = X + P.L, Y - P.h
  return cx + xb * c + yb * s, cy - xb * s + yb * c
end

-- World coordinates of frame k: body line sets, wheels {x, y, r, angle}, arms.
local function frame(P, geometry, k)
  local t = P.time[k]
  local kx = P.k
  local th = kx * P.theta[k]
  local c, s = math.cos(th), math.sin(th)
  local cx, cy = P.speed * t - P.L, P.h + kx * P.q1[k]
  local body = {}
  for i, set in ipairs(geometry) do
    local xs, ys = {}, {}
    for j = 1, #set.x do xs[j], ys[j] = to_world(P, cx, cy, c, s, set.x[j], set.y[j]) end
    body[i] = { x = xs, y = ys }
  end
  local wheels, arms = {}, {}
  for i, a in ipairs(P.axles) do
    local dw = P.L - a.station
    local wy = kx * a.z[k] + a.r + a.dt
    local px, py = dw + a.d, -(P.h - a.r - a.dt) + a.e
    local ta = math.sqrt(a.d * a.d + a.e * a.e)
    local xb
    if ta > 0 then
      local rhs = (wy - cy + px * s - py * c) / ta
      rhs = math.max(-1, math.min(1, rhs))
      local beta = th + (a.d > 0 and (math.pi - math.asin(rhs)) or math.asin(rhs))
      xb = px + ta * math.cos(beta)
      local yb = py + ta * math.sin(beta)
      local wx = cx + xb * c + yb * s
      local pwx, pwy = cx + px * c + py * s, cy - px * s + py * c
      arms[i] = { pwx, pwy, wx, wy }
      wheels[i] = { x = wx, y = wy, r = a.r }
    else
      local wx = cx + dw * c + (-(P.h - a.r - a.dt)) * s
      wheels[i] = { x = wx, y = wy, r = a.r }
    end
    -- rolled distance over the radius: clockwise when driving to the right
    wheels[i].angle = -(P.speed * t) / a.r
  end
  return { body = body, wheels = wheels, arms = arms, t = t, x = P.speed * t }
end

-- ---- the gnuplot script ----------------------------------------------------------------------------

-- every string (the title holds the vehicle's name, from a data file) through the one quoting
local quote = G.quote

local function block(L, name, rows)
  L[#L + 1] = name .. " << EOD"
  L[#L + 1] = table.concat(rows, "\n")
  L[#L + 1] = "EOD"
end

local function is_closed(set)
  local n = #set.x
  return n >= 3 and math.abs(set.x[1] - set.x[n]) < 1e-9 and math.abs(set.y[1] - set.y[n]) < 1e-9
end

-- The road for every frame at once: sampled over all that comes into view at the density
-- a frame's own sampling had (1200 points a view's width), each point formatted once
-- (sampling and formatting each frame afresh was most of the script's making).
local ROAD_POINTS = 1200
local function road_rows(P, route, view, ks)
  local lo, hi = view.a, view.b
  if view.follow then
    lo = P.speed * P.time[ks[1]] + view.centre - view.width / 2
    hi = P.speed * P.time[ks[#ks]] + view.centre + view.width / 2
  end
  lo, hi = math.max(lo, route:start()), math.min(hi, route:finish())
  local road = { xs = {}, rows = {} }
  if not (lo < hi) then return road end
  local xs, ys = plot.route_samples(route, { from = lo, to = hi,
                                             max_points = math.max(10, math.ceil(ROAD_POINTS * (hi - lo) / view.width) + 2) })
  for i = 1, #xs do road.rows[i] = num(xs[i]) .. " " .. num(P.k * ys[i]) end
  road.xs = xs
  return road
end

-- the first index whose x is > a (binary search)
local function first_after(xs, a)
  local lo, hi = 1, #xs + 1
  while lo < hi do
    local mid = (lo + hi) // 2
    if xs[mid] > a then hi = mid else lo = mid + 1 end
  end
  return lo
end

local function frame_script(L, P, geometry, fr, view, route, road, opts)
  local a, b
  if view.follow then
    local centre = fr.x + view.centre
    a, b = centre - view.width / 2, centre + view.width / 2
  else
    a, b = view.a, view.b
  end
  -- the road: a closed polygon down to the bottom of the view; its ends where the view
  -- cuts it, the shared samples between them
  local a1, b1 = math.max(a, route:start()), math.min(b, route:finish())
  local rows = {}
  if a < route:start() then rows[#rows + 1] = num(a) .. " " .. num(P.k * route:height(route:start())) end
  rows[#rows + 1] = num(a1) .. " " .. num(P.k * route:height(a1))
  local i0, i1 = first_after(road.xs, a1), first_after(road.xs, b1) - 1
  if i1 >= i0 and road.xs[i1] == b1 then i1 = i1 - 1 end
  if i1 >= i0 then rows[#rows + 1] = table.concat(road.rows, "\n", i0, i1) end
  rows[#rows + 1] = num(b1) .. " " .. num(P.k * route:height(b1))
  if b > route:finish() then rows[#rows + 1] = num(b) .. " " .. num(P.k * route:height(route:finish())) end
  local road_line = table.concat(rows, "\n")
  block(L, "$road", { road_line })
  block(L, "$ground", { road_line, num(b) .. " " .. num(view.ylo), num(a) .. " " .. num(view.ylo),
                        rows[1] })
  local elements = {
    "$ground using 1:2 with filledcurves closed fc rgb '#d8c8a0' fs solid 1.0 noborder notitle",
    "$road using 1:2 with lines lc rgb '#5a4a30' lw 2 notitle",
  }
  for i, set in ipairs(fr.body) do
    local r = {}
    for j = 1, #set.x do r[j] = num(set.x[j]) .. " " .. num(set.y[j]) end
    block(L, "$b" .. i, r)
    local g = geometry[i]
    if g.fill and is_closed(g) then
      elements[#elements + 1] = string.format("$b%d using 1:2 with filledcurves closed fc rgb %s fs solid 1.0 noborder notitle", i, quote(g.fill))
    end
    elements[#elements + 1] = string.format("$b%d using 1:2 with lines lc rgb %s lw %s notitle", i,
                                            quote(g.color or "#1e2414"), num(g.width or 2))
  end
  if opts.arms and #fr.arms > 0 then
    local r = {}
    for _, arm in pairs(fr.arms) do
      r[#r + 1] = num(arm[1]) .. " " .. num(arm[2])
      r[#r + 1] = num(arm[3]) .. " " .. num(arm[4])
      r[#r + 1] = ""
    end
    block(L, "$arms", r)
    elements[#elements + 1] = "$arms using 1:2 with linespoints lc rgb '#606060' lw 4 pt 7 ps 0.6 notitle"
  end
  local tyres, hubs, spokes = {}, {}, {}
  for _, w in ipairs(fr.wheels) do
    tyres[#tyres + 1] = string.format("%s %s %s", num(w.x), num(w.y), num(w.r))
    hubs[#hubs + 1] = string.format("%s %s %s", num(w.x), num(w.y), num(0.62 * w.r))
    for j = 0, 4 do
      local ang = w.angle + j * 2 * math.pi / 5
      spokes[#spokes + 1] = num(w.x + 0.12 * w.r * math.cos(ang)) .. " " .. num(w.y + 0.12 * w.r * math.sin(ang))
      spokes[#spokes + 1] = num(w.x + 0.6 * w.r * math.cos(ang)) .. " " .. num(w.y + 0.6 * w.r * math.sin(ang))
      spokes[#spokes + 1] = ""
    end
  end
  block(L, "$tyres", tyres)
  block(L, "$hubs", hubs)
  block(L, "$spokes", spokes)
  elements[#elements + 1] = "$tyres using 1:2:3 with circles fc rgb '#262626' fs solid 1.0 border lc rgb '#000000' notitle"
  elements[#elements + 1] = "$hubs using 1:2:3 with circles fc rgb '#a8a8a8' fs solid 1.0 border lc rgb '#505050' notitle"
  elements[#elements + 1] = "$spokes using 1:2 with lines lc rgb '#404040' lw 2 notitle"
  L[#L + 1] = string.format("set xrange [%s:%s]", num(a), num(b))
  L[#L + 1] = string.format("set label 1 %s at graph 0.01, graph 0.96 left front",
                            quote(string.format("t = %.2f s   front axle at %.2f m", fr.t, fr.x)))
  L[#L + 1] = "plot " .. table.concat(elements, ", \\\n  ")
end

-- ---- vs.animate --------------------------------------------------------------------------------------


local function fail(fmt, ...) util.fail("vs.animate: " .. fmt, ...) end

local function positive(opts, key, integer)
  local v = opts[key]
  if v == nil then return nil end
  if type(v) ~= "number" or v <= 0 or (integer and math.type(v) ~= "integer") then
    fail("opts.%s must be a positive %s", key, integer and "integer" or "number")
  end
  return v
end

function M.frame_geometry(run, k, opts)
  opts = opts or {}
  if not util.is(run, "run") then util.fail("vs.animation.frame_geometry: run must be a simulation run") end
  if math.type(k) ~= "integer" or k < 1 or k > run:count() then
    util.fail("vs.animation.frame_geometry: k = %s must be an output instant 1..%d", tostring(k), run:count())
  end
  if type(opts) ~= "table" then util.fail("vs.animation.frame_geometry: opts must be a table") end
  local P = prepare(run, opts)
  local geometry = opts.geometry
  if type(geometry) == "string" then geometry = M.load_geometry(geometry) end
  if geometry == nil then geometry = default_geometry(P.vehicle, P.stations) end
  return frame(P, geometry, k)
end

-- M.animate in its phases: check the arguments, the outline, the output
-- instants to draw, the view (what is on screen), the gnuplot script, render.

-- The options of vs.animate: its own and, of the plot options, those a side view has.
local ANIMATE_OPTIONS = {}
for _, k in ipairs { "geometry", "route", "from", "to", "every", "fps", "delay", "width", "zoom", "follow",
                     "exaggerate", "arms", "at", "max_frames", "title", "size", "xlabel", "ylabel" } do
  ANIMATE_OPTIONS[k] = true
end

-- Phase 1: the arguments. Returns the file's extension, opts and the route.
local function check_animate(run, file, opts)
  if not util.is(run, "run") then fail("run must be a simulation run") end
  if type(file) ~= "string" then fail("file must be a .gif or .png path") end
  local ext = file:match "%.(%w+)$"
  ext = ext and ext:lower()
  if ext ~= "gif" and ext ~= "png" then fail("file %q must end in .gif (animation) or .png (one frame)", file) end
  opts = opts or {}
  if type(opts) ~= "table" then fail("opts must be a table") end
  util.check_options("vs.animate", opts, ANIMATE_OPTIONS)
  for _, key in ipairs { "width", "zoom", "exaggerate", "fps", "delay", "max_frames", "every" } do
    positive(opts, key, key == "every" or key == "max_frames")
  end
  local route = opts.route or debug.getuservalue(run, 1)
  if type(route) ~= "userdata" then fail("the run has no route (simulated without one?): give opts.route") end
  return ext, opts, route
end

-- Phase 2: the outline: a file's, the caller's table, or the default.
local function animation_geometry(P, opts)
  local geometry = opts.geometry
  if type(geometry) == "string" then
    local ok, g = pcall(M.load_geometry, geometry)
    if not ok then util.reraise(g, "vs.animate: %s", (util.message(g):gsub("^vs%.animation%.load_geometry: ", ""))) end
    return g
  elseif geometry ~= nil then
    local ok, e = pcall(M.check_geometry, geometry, "opts.geometry")
    if not ok then util.reraise(e, "vs.animate: %s", util.message(e)) end
    return geometry
  end
  return default_geometry(P.vehicle, P.stations)
end

-- Phase 3: the output instants to draw (one, nearest opts.at, for a .png),
-- their number checked, and the GIF's frame delay (1/100 s).
local function frame_instants(P, ext, opts)
  local time = P.time
  local dt_out = #time > 1 and (time[2] - time[1]) or 0.01
  local from, to = opts.from or time[1], opts.to or time[#time]
  local every = opts.every or math.max(1, math.floor(0.04 / dt_out + 0.5))
  local ks = {}
  if ext == "png" then
    local at = opts.at or (from + to) / 2
    local best = 1
    for k = 1, #time do if math.abs(time[k] - at) < math.abs(time[best] - at) then best = k end end
    ks[1] = best
  else
    local first
    for k = 1, #time do
      if time[k] >= from - 1e-9 and time[k] <= to + 1e-9 then
        first = first or k
        if (k - first) % every == 0 then ks[#ks + 1] = k end
      end
    end
  end
  if #ks == 0 then fail("no output instants between %g and %g s", from, to) end
  local max_frames = opts.max_frames or 1500
  if #ks > max_frames then
    fail("%d frames is more than max_frames = %d (raise it, or use every = n)", #ks, max_frames)
  end
  local delay = opts.delay or (opts.fps and 100 / opts.fps) or (every * dt_out * 100)
  delay = math.max(1, math.floor(delay + 0.5))
  return ks, every, delay
end

-- Phase 4: the view: the picture's size and margins, the window along the
-- road (following the vehicle or fixed) and the height range, wide enough
-- for the vehicle at equal scales on both axes.
local function animation_view(P, geometry, route, ks, opts)
  local time = P.time
  -- geometry extent along x and up
  local gx0, gx1, gy1 = math.huge, -math.huge, -math.huge
  for _, set in ipairs(geometry) do
    for j = 1, #set.x do
      gx0, gx1, gy1 = math.min(gx0, set.x[j]), math.max(gx1, set.x[j]), math.max(gy1, set.y[j])
    end
  end
  for _, a in ipairs(P.axles) do
    gx0, gx1 = math.min(gx0, -a.station - a.r), math.max(gx1, -a.station + a.r)
    gy1 = math.max(gy1, 2 * a.r)
  end
  local length = gx1 - gx0
  local size = opts.size or { 800, 400 }
  if type(size) ~= "table" or type(size[1]) ~= "number" or type(size[2]) ~= "number" or size[1] < 100 or size[2] < 80 then
    fail("opts.size must be { width, height } in pixels (at least 100 × 80)")
  end
  local W, H = math.floor(size[1] + 0.5), math.floor(size[2] + 0.5)
  -- margins in pixels (room for the tick labels, axis labels and title at any size)
  local lm, rm, bm, tm = 66 / W, 1 - 14 / W, 46 / H, 1 - 34 / H
  local pw, ph = (rm - lm) * W, (tm - bm) * H
  local x_start, x_end = P.speed * time[ks[1]], P.speed * time[ks[#ks]]
  local view = { follow = opts.follow ~= false, centre = (gx0 + gx1) / 2 }
  local width
  if view.follow then
    width = opts.width or math.max(8, 1.8 * length) / (opts.zoom or 1)
  else
    view.a = x_start + gx0 - 0.1 * length
    view.b = x_end + gx1 + 0.1 * length
    width = view.b - view.a
  end
  -- road heights over everything that comes into view
  local ra, rb = x_start + gx0 - width, x_end + gx1 + width
  local rxs, rys = plot.route_samples(route, { from = math.max(ra, route:start()), to = math.min(rb, route:finish()),
                                             max_points = 4000 })
  local rlo, rhi = math.huge, -math.huge
  for i = 1, #rys do rlo, rhi = math.min(rlo, P.k * rys[i]), math.max(rhi, P.k * rys[i]) end
  local zhi = -math.huge
  for _, k in ipairs(ks) do zhi = math.max(zhi, P.k * P.q1[k]) end
  local ylo = rlo - 0.5
  local need = (math.max(rhi, 0) + gy1 + math.max(zhi, 0) + 0.6) - ylo
  local yspan = width * ph / pw
  if yspan < need then
    -- widen the view until the vehicle fits (equal scales on both axes)
    width = need * pw / ph
    yspan = need
    if not view.follow then
      local mid = (view.a + view.b) / 2
      view.a, view.b = mid - width / 2, mid + width / 2
    end
  end
  view.width, view.ylo, view.yhi = width, ylo, ylo + yspan
  view.W, view.H, view.margins = W, H, { lm, rm, bm, tm }
  return view
end

-- Phase 5: the gnuplot script: its head (the terminal, its "set output" line left for
-- the renderer to fill, the fixed settings) and each frame's lines (data and plot).
-- Returns the head's lines, the index of that line and the frames' texts.
local function animation_script(P, geometry, route, ks, view, ext, delay, opts)
  local W, H = view.W, view.H
  local lm, rm, bm, tm = table.unpack(view.margins)
  local title = opts.title or string.format("%s, %g km/h%s", P.vehicle.name, P.speed * 3.6,
                                            P.k ~= 1 and string.format(" (vertical motion ×%g)", P.k) or "")
  local L = {}
  if ext == "gif" then
    -- butt: thick lines drawn by gd's thickness, not a brush stamped pixel by pixel (a
    -- quarter of the time; the ends are square, invisible at these widths)
    L[#L + 1] = string.format("set terminal gif animate delay %d loop 0 optimize butt size %d,%d noenhanced font 'sans,10'",
                              delay, W, H)
  else
    L[#L + 1] = string.format("set terminal png size %d,%d noenhanced font 'sans,10'", W, H)
  end
  L[#L + 1] = "set output"   -- G.render's temporary file, filled in below
  local output_line = #L
  L[#L + 1] = "set encoding utf8"
  L[#L + 1] = string.format("set lmargin at screen %.4f; set rmargin at screen %.4f; set bmargin at screen %.4f; set tmargin at screen %.4f",
                            lm, rm, bm, tm)
  L[#L + 1] = "set title " .. quote(title)
  L[#L + 1] = "set xlabel " .. quote(opts.xlabel or "distance along the road (m)")
  L[#L + 1] = "set ylabel " .. quote(opts.ylabel or (P.k ~= 1 and string.format("height (m; motion ×%g)", P.k) or "height (m)"))
  L[#L + 1] = string.format("set yrange [%s:%s]", num(view.ylo), num(view.yhi))
  L[#L + 1] = "set grid lc rgb '#e0e0e0'"
  L[#L + 1] = "set style fill solid 1.0"
  L[#L + 1] = "unset key"
  local frames = {}
  local road = road_rows(P, route, view, ks)
  for i, k in ipairs(ks) do
    local F = {}
    frame_script(F, P, geometry, frame(P, geometry, k), view, route, road, opts)
    frames[i] = table.concat(F, "\n")
  end
  return L, output_line, frames
end

-- Phase 6: gnuplot draws. A GIF of many frames is drawn in parts, by gnuplots side by side
-- (libgd's terminal spends ~15 ms a frame, the script's making ~3), each part a run of
-- consecutive frames, joined by vehsim.gif. Returns the picture's bytes, or nil, message.
local MIN_PART = 25 -- frames: below this a process's start-up (~30 ms) outweighs the gain
-- The most parts, whatever the machine: the parts depend on the frames alone, so a GIF's
-- bytes are the same on any number of cores (libgd's palette fills up as a part is drawn,
-- so another cut would shade a few anti-aliased pixels otherwise)
local MAX_PARTS = 4
local function render(L, output_line, frames, ext)
  local function script(output, from, to)
    L[output_line] = "set output " .. output
    return table.concat(L, "\n") .. "\n" .. table.concat(frames, "\n", from, to) .. "\nset output\n"
  end
  -- (a script file, not a pipe: gnuplot reads a pipe in small pieces, 0.5 s of system
  -- time for the 5 MB of a 6 s animation)
  local n = math.max(1, ext == "gif" and math.min(MAX_PARTS, #frames // MIN_PART) or 1)
  local builds = {}
  for p = 1, n do
    local from, to = (p - 1) * #frames // n + 1, p * #frames // n
    builds[p] = function(output) return script(output, from, to) end
  end
  local parts, why = G.render_all(builds)
  if not parts then return nil, why end
  if n == 1 then return parts[1] end
  local ok, bytes = pcall(gif.join, parts)
  if not ok then return nil, bytes end
  return bytes
end

function M.animate(run, file, opts)
  local ext, route
  ext, opts, route = check_animate(run, file, opts)
  local P = prepare(run, opts)
  local geometry = animation_geometry(P, opts)
  local ks, every, delay = frame_instants(P, ext, opts)
  local view = animation_view(P, geometry, route, ks, opts)
  local L, output_line, frames = animation_script(P, geometry, route, ks, view, ext, delay, opts)
  local bytes, why = render(L, output_line, frames, ext)
  if not bytes then fail("%s", util.message(why)) end
  local written, err = interrupt.pcall(files.write_string, file, bytes)
  if not written then fail("%s", util.message(err)) end
  return file, { frames = #ks, delay = delay, size = { view.W, view.H }, width = view.width,
                 from = P.time[ks[1]], to = P.time[ks[#ks]], every = every }
end

M.animate_run = M.animate
return M
