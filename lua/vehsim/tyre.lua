-- vehsim.tyre — the tyre contact models on their own: rig tests and pictures.
--
--   local tyre = require("vehsim.tyre").tyre      (also vs.tyre)
--   require("vehsim.tyre").plot: the plot functions below, composed into vs.plot by init.lua
--
-- tyre.contact(route | nil, { radius =, x =, y =, vx = 0, vy = 0,
--                             model = "sector" | "sector_exact" | "point", spokes = 40 })
--   -> { deflection (m, <= 0), rate (m/s), phi (rad, + leaning back), area (the factor
--        on the force, 1), area_factor (diagnostic, docs/roads.md), depth (m, deepest
--        penetration), airborne, road_height, road_slope, off_profile,
--        force_direction = { sin_phi, cos_phi } }
--   The wheel centre at (x, y) moving at (vx, vy); nil route = level road at 0.
--   "sector" reads the route's contact map as simulations do; "sector_exact"
--   evaluates the contact anew. The ground's force on the wheel is
--   f·(−sin φ, cos φ) with f = −F(δ)·A >= 0.
-- tyre.spokes(route | nil, { radius =, x =, y =, spokes = 40 }) -> angles, lengths
--   spoke k at angle α_k = −π/2 + (k − 1)·2π/N (from +x, counter-clockwise: spoke 1
--   points straight down), its length ρ_k the first road crossing along it within the
--   radius (exact, vs_route_ray), else the radius. For pictures.
-- tyre.sweep(route, { radius =, height = h | "rest", deflection =, from =, to =,
--                     step = 0.001, model = "sector", spokes = 40, k = nil })
--   A kinematic rig test: the centre moved along the road at a fixed height — h above the
--   road's start level, or "rest": radius + deflection (deflection < 0, the static
--   tyre deflection, e.g. −0.04 m). Returns { x, force, horizontal, phi, area,
--   deflection, unit }: force = −δ·A·cos φ (vertical force per unit stiffness, m) and
--   horizontal = δ·A·sin φ (+ forward), or, with a linear stiffness k (N/m), those
--   times k (N).
--
-- Plots (returned apart, as .plot; init.lua composes them into vs.plot):
-- (each also takes the plot options, vs.plot.OPTIONS: title, xlabel, ylabel, ...)
-- plot.tyre_sweep(route, file, { radius =, height =, deflection =, from =, to =, step =,
--                               k =, spokes =, vlines = })
--   vertical force and φ against wheel position, point follower vs sector, two panels.
-- plot.tyre_spokes(route, file, { radius =, x =, y =, spokes = 40 })
--   the undeflected circle, the road, the spokes (shortened where they meet the road),
--   the contact's ground-force direction (−D, from φ) as an arrow; equal axis scales.
-- plot.tyre_spokes_run(run, axle, times, file, { route =, spokes = })
--   the same at instants of a run (all on one road): wheel centre x = speed·t − (the
--   axle's distance behind the front axle), height = wheel<i>.z + radius + tyre.initial
--   (docs/theory/model.md 2.14), interpolated between output instants. The run does not carry its
--   road: give it as opts.route (nil: level road).
local core = require "vehsim.core"
local plot = require "vehsim.plot"
local util = require "vehsim.util"
local fail = util.fail

local M = { default_spokes = core.tyre.default_spokes }

M.contact = core.tyre.contact
M.spokes = core.tyre.spokes



local function check_route(route, fn, level)
  if route ~= nil and not util.is(route, "route") then
    fail("%s: route must be a route or nil, got %s", fn, type(route))
  end
end

local function check_number(v, what, fn, level, positive)
  if type(v) ~= "number" or v ~= v or v == math.huge or v == -math.huge then
    fail("%s: option '%s' must be a finite number, got %s", fn, what, tostring(v))
  end
  if positive and not (v > 0) then
    fail("%s: option '%s' = %s must be > 0", fn, what, tostring(v))
  end
  return v
end

local function check_names(opts, known, fn, level)
  if type(opts) ~= "table" then fail("%s: options must be a table, got %s", fn, type(opts)) end
  util.check_options(fn, opts, known)
end

local function start_level(route)
  return route and route:height(route:start()) or 0
end

local SWEEP_OPTIONS = { radius = true, height = true, deflection = true, from = true, to = true,
                        step = true, model = true, spokes = true, k = true }

-- The centre height of a sweep (absolute), from opts.height / opts.deflection.
local function sweep_height(route, opts, fn, level)
  local r = opts.radius
  if opts.height == "rest" then
    local d = check_number(opts.deflection, "deflection", fn, level + 1)
    if d > 0 or -d >= 2 * r then
      fail("%s: option 'deflection' = %s must be in (−2·radius, 0]", fn, tostring(d))
    end
    return start_level(route) + r + d
  end
  if opts.deflection ~= nil then
    fail("%s: option 'deflection' goes with height = \"rest\"", fn)
  end
  return start_level(route) + check_number(opts.height, "height", fn, level + 1)
end

local function sweep(route, opts, fn, level)
  fn, level = fn or "vs.tyre.sweep", (level or 1) + 1
  check_route(route, fn, level)
  if type(opts) ~= "table" then fail("%s: give an options table", fn) end
  check_names(opts, SWEEP_OPTIONS, fn, level)
  local r = check_number(opts.radius, "radius", fn, level, true)
  local y = sweep_height(route, opts, fn, level)
  local from = check_number(opts.from or (route and route:start()), "from", fn, level)
  local to = check_number(opts.to or (route and route:finish()), "to", fn, level)
  if not (to > from) then fail("%s: 'to' = %s must be > 'from' = %s", fn, to, from) end
  local step = check_number(opts.step or 0.001, "step", fn, level, true)
  local n = math.floor((to - from) / step + 1e-9) + 1
  if n > 2e6 then fail("%s: %d positions is too many (raise 'step')", fn, n) end
  local k = opts.k
  if k ~= nil then check_number(k, "k", fn, level, true) end
  local scale = k or 1
  local args = { radius = r, y = y, model = opts.model, spokes = opts.spokes }
  local out = { x = {}, force = {}, horizontal = {}, phi = {}, area = {}, deflection = {},
                unit = k and "N" or "m", height = y }
  local ok, err = pcall(function()
    for i = 1, n do
      local x = from + (i - 1) * step
      if i == n then x = math.min(x, to) end
      args.x = x
      local c = core.tyre.contact(route, args)
      local f = -c.deflection * c.area * scale
      out.x[i], out.phi[i], out.area[i], out.deflection[i] = x, c.phi, c.area, c.deflection
      out.force[i] = f * c.force_direction[2]
      out.horizontal[i] = -f * c.force_direction[1]
    end
  end)
  if not ok then
    fail("%s", (tostring(err):gsub("^.-tyre%.contact", fn)))
  end
  return out
end

function M.sweep(route, opts) return sweep(route, opts, "vs.tyre.sweep", 1) end

---------------------------------------------------------------------------
-- Plots
---------------------------------------------------------------------------
local P = {} -- the plot functions, composed into vs.plot by init.lua

local POINT_COLOR, SECTOR_COLOR = "#1f77b4", "#d62728"

local PLOT_SWEEP_OPTIONS = { "vlines" }
for name in pairs(SWEEP_OPTIONS) do PLOT_SWEEP_OPTIONS[#PLOT_SWEEP_OPTIONS + 1] = name end

local function tyre_sweep(route, file, opts)
  local fn = "vs.plot.tyre_sweep"
  opts = plot.options(fn, opts, PLOT_SWEEP_OPTIONS)
  local sw = {}
  for name in pairs(SWEEP_OPTIONS) do sw[name] = opts[name] end
  if sw.height == nil and sw.deflection ~= nil then sw.height = "rest" end
  if sw.model ~= nil then fail("%s: option 'model': the plot draws both models", fn) end
  sw.model = "point"
  local p = sweep(route, sw, fn, 2)
  sw.model = "sector"
  local s = sweep(route, sw, fn, 2)
  local deg = {}
  local function degrees(list)
    local d = {}
    for i, v in ipairs(list) do d[i] = math.deg(v) end
    return d
  end
  deg.p, deg.s = degrees(p.phi), degrees(s.phi)
  local force_label = opts.k and "vertical tyre force (kN)" or "vertical force / stiffness, -δ·A·cosφ (m)"
  local h_title = opts.k and "sector, horizontal (kN, + forward)" or "sector, horizontal δ·A·sinφ (m, + forward)"
  if opts.k then -- kN
    for _, sweep_out in ipairs { p, s } do
      for _, list in ipairs { sweep_out.force, sweep_out.horizontal } do
        for i = 1, #list do list[i] = list[i] * 1e-3 end
      end
    end
  end
  local r = sw.radius
  local title = string.format("tyre on the road at a fixed centre height: r = %g m, centre %.3f m above the start level%s",
                                            r, s.height - start_level(route),
                                            opts.k and string.format(", k = %g N/m", opts.k) or "")
  return plot.xy(plot.apply({
    file = file, title = title, xlabel = "wheel centre position x (m)", size = { 900, 620 },
    vlines = opts.vlines,
    panels = {
      { ylabel = force_label, series = {
        { x = p.x, y = p.force, title = "point follower", color = POINT_COLOR },
        { x = s.x, y = s.force, title = "sector (" .. (sw.spokes or M.default_spokes) .. " spokes)", color = SECTOR_COLOR },
        { x = s.x, y = s.horizontal, title = h_title, color = SECTOR_COLOR, dash = 2, width = 1 },
      } },
      { ylabel = "force direction φ (°, + leaning back)", series = {
        { x = p.x, y = deg.p, title = "point follower", color = POINT_COLOR },
        { x = s.x, y = deg.s, title = "sector", color = SECTOR_COLOR },
      } },
    },
  }, opts, fn))
end

-- Series and arrows for one wheel: circle, spokes, force arrow. Adds to `series`
-- and `commands`; returns the contact and the extent of the drawing.
local function wheel_drawing(route, r, x, y, n, series, commands, first)
  local angles, lengths = core.tyre.spokes(route, { radius = r, x = x, y = y, spokes = n })
  local cx, cy = {}, {}
  for i = 0, 180 do
    local a = 2 * math.pi * i / 180
    cx[#cx + 1], cy[#cy + 1] = x + r * math.cos(a), y + r * math.sin(a)
  end
  series[#series + 1] = { x = cx, y = cy, color = "#909090", dash = 2, width = 1,
                          title = first and "undeflected tyre" or nil }
  local fx, fy, tx, ty = {}, {}, {}, {} -- free spokes, touching spokes (NaN-separated)
  for k = 1, #angles do
    local a, rho = angles[k], lengths[k]
    local ex, ey = x + rho * math.cos(a), y + rho * math.sin(a)
    local xs, ys = rho < r and tx or fx, rho < r and ty or fy
    xs[#xs + 1], ys[#ys + 1] = x, y
    xs[#xs + 1], ys[#ys + 1] = ex, ey
    xs[#xs + 1], ys[#ys + 1] = 0 / 0, 0 / 0
  end
  if #fx > 0 then
    series[#series + 1] = { x = fx, y = fy, color = "#7f7f7f", width = 1, title = first and "spokes" or nil }
  end
  if #tx > 0 then
    series[#series + 1] = { x = tx, y = ty, color = "#2ca02c", width = 1.5,
                            title = first and "spokes meeting the road (shortened)" or nil }
  end
  local c = core.tyre.contact(route, { radius = r, x = x, y = y, spokes = n })
  if not c.airborne then
    -- D (dashed, from the centre to the circle) and the ground's force on the wheel,
    -- along −D = (−sinφ, cosφ), as an arrow from the wheel centre
    local s, co = c.force_direction[1], c.force_direction[2]
    series[#series + 1] = { x = { x, x + r * s }, y = { y, y - r * co }, color = "#d62728", width = 1.5, dash = 3,
                            title = first and "resultant direction D (into the ground)" or nil }
    local len = 0.6 * r
    commands[#commands + 1] = string.format(
      "set arrow from %.9g,%.9g to %.9g,%.9g head filled size screen 0.02,20 lw 3 lc rgb '#d62728' front",
      x, y, x - len * s, y + len * co)
  end
  return c
end

local function road_series(route, a, b)
  local xs, ys = {}, {}
  local n = 400
  for i = 0, n do
    local x = a + (b - a) * i / n
    xs[#xs + 1], ys[#ys + 1] = x, route and route:height(x) or 0
  end
  if route then -- the knots in the window too, so corners are drawn sharp
    local kx, ky = route:points()
    for i = 1, #kx do
      if kx[i] > a and kx[i] < b then xs[#xs + 1], ys[#ys + 1] = kx[i], ky[i] end
    end
  end
  local order = {}
  for i = 1, #xs do order[i] = i end
  table.sort(order, function(i, j) return xs[i] < xs[j] end)
  local sx, sy = {}, {}
  for i, k in ipairs(order) do sx[i], sy[i] = xs[k], ys[k] end
  return { x = sx, y = sy, color = "#000000", width = 2, title = "road" }
end

local function spokes_picture(route, wheels, file, opts, fn)
  local series, commands = {}, { "set size ratio -1" }
  local xmin, xmax, ymin, ymax = math.huge, -math.huge, math.huge, -math.huge
  local notes = {}
  for i, w in ipairs(wheels) do
    local c = wheel_drawing(route, w.r, w.x, w.y, w.spokes, series, commands, i == 1)
    xmin, xmax = math.min(xmin, w.x - 1.25 * w.r), math.max(xmax, w.x + 1.25 * w.r)
    ymin, ymax = math.min(ymin, w.y - 1.25 * w.r), math.max(ymax, w.y + 1.15 * w.r)
    notes[#notes + 1] = c.airborne and string.format("%sairborne", w.label or "")
        or string.format("%sδ = %.1f mm, φ = %.1f°, A = %.2f", w.label or "", -1e3 * c.deflection, math.deg(c.phi), c.area)
  end
  local road = road_series(route, xmin, xmax)
  for _, h in ipairs(road.y) do ymin = math.min(ymin, h - 0.05) end
  table.insert(series, 1, road)
  series[#series + 1] = { x = { 0 / 0 }, y = { 0 / 0 }, color = "#d62728", width = 3,
                          title = "ground force on the wheel (along -D)" }
  return plot.xy(plot.apply({
    file = file, title = "tyre spokes: " .. table.concat(notes, "; "), series = series, commands = commands,
    xlabel = "x (m)", ylabel = "height (m)", size = { 860, 760 },
    xrange = { xmin, xmax }, yrange = { ymin, ymax }, key = "bmargin center horizontal",
  }, opts, fn))
end

local function tyre_spokes(route, file, opts)
  local fn = "vs.plot.tyre_spokes"
  check_route(route, fn, 2)
  opts = plot.options(fn, opts, { "radius", "x", "y", "spokes" })
  local r = check_number(opts.radius, "radius", fn, 2, true)
  local w = { r = r, x = check_number(opts.x, "x", fn, 2), y = check_number(opts.y, "y", fn, 2),
              spokes = opts.spokes or M.default_spokes }
  return spokes_picture(route, { w }, file, opts, fn)
end

local function interpolate(t, y, at)
  if at <= t[1] then return y[1] end
  for k = 2, #t do
    if at <= t[k] then
      local u = (at - t[k - 1]) / (t[k] - t[k - 1])
      return y[k - 1] + u * (y[k] - y[k - 1])
    end
  end
  return y[#y]
end

local function tyre_spokes_run(run, axle, times, file, opts)
  local fn = "vs.plot.tyre_spokes_run"
  opts = plot.options(fn, opts, { "route", "spokes" })
  if not util.is(run, "run") then fail("%s: give a run", fn) end
  check_route(opts.route, fn, 2)
  local v = run:vehicle()
  if math.type(axle) ~= "integer" or axle < 1 or axle > #v.axles then
    fail("%s: axle must be 1..%d, got %s", fn, #v.axles, tostring(axle))
  end
  if type(times) == "number" then times = { times } end
  if type(times) ~= "table" or #times == 0 then fail("%s: times must be a time or a list of times (s)", fn) end
  local t, z = run:channel "time", run:channel("wheel" .. axle .. ".z")
  local behind = v:wheel_positions()[axle]
  local speed = run:summary().speed / 3.6
  local ty = v.axles[axle].tyre
  local wheels = {}
  for i, at in ipairs(times) do
    check_number(at, "times[" .. i .. "]", fn, 2)
    if at < t[1] or at > t[#t] then
      fail("%s: times[%d] = %g is outside the run (%g .. %g s)", fn, i, at, t[1], t[#t])
    end
    wheels[i] = { r = ty.radius, x = speed * at - behind, y = interpolate(t, z, at) + ty.radius + ty.initial,
                  spokes = opts.spokes or M.default_spokes,
                  label = #times > 1 and string.format("t = %.2f s: ", at) or string.format("t = %.3f s: ", at) }
  end
  return spokes_picture(opts.route, wheels, file, opts, fn)
end

P.tyre_sweep = plot.wrap("vs.plot.tyre_sweep", tyre_sweep)
P.tyre_spokes = plot.wrap("vs.plot.tyre_spokes", tyre_spokes)
P.tyre_spokes_run = plot.wrap("vs.plot.tyre_spokes_run", tyre_spokes_run)

return { tyre = M, plot = P }
