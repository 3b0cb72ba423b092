-- The tyre contact from Lua (vs.tyre, core.tyre): on level road the sector model is
-- the point follower; a rig sweep over the 200 mm half-round feels the bump early and
-- leans the force the right way; spoke lengths against geometry; a whole simulation
-- with tyre = "sector" on level road equals tyre = "point"; the pictures; bad arguments.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"

local r = 0.5
local flat = vs.route{ x = { -50, 0, 50, 200 }, y = { 0, 0, 0, 0 } }

-- ---- level road: the point follower's deflection, φ = 0, A = 1 --------------------------
for _, road in ipairs { { nil, "no route" }, { flat, "level route" } } do
  for _, d in ipairs { 0.001, 0.01, 0.04, 0.08, 0.15 } do
    for _, spokes in ipairs { 40, 41, 64 } do
      local what = string.format("%s, d = %g, %d spokes", road[2], d, spokes)
      local args = { radius = r, x = 3.3, y = r - d, vx = 8.3, vy = -0.2, spokes = spokes }
      local s = vs.tyre.contact(road[1], args)
      args.model = "point"
      local p = vs.tyre.contact(road[1], args)
      T.near(s.deflection, -d, 1e-12, what .. ": deflection")
      T.near(s.deflection, p.deflection, 1e-12, what .. ": = point follower")
      T.near(s.rate, p.rate, 1e-12, what .. ": rate = point follower")
      -- through the map: φ is interpolated from d·sin φ, whose slopes at the contact's
      -- start carry the rounding of a micrometre-deep contact's direction (1e-9 rad)
      T.near(s.phi, 0, road[1] and 1e-8 or 1e-12, what .. ": phi")
      T.near(s.area, 1, 1e-9, what .. ": A")
      T.near(s.force_direction[2], 1, 1e-12, what .. ": cos phi")
      T.eq(s.airborne, false, what .. ": in contact")
    end
  end
end
local up = vs.tyre.contact(nil, { radius = r, x = 0, y = r + 0.01 })
T.ok(up.airborne and up.deflection == 0 and up.area == 1, "above the road: airborne")
T.eq(vs.tyre.contact(nil, { radius = r, x = 0, y = 0.45 }).road_height, 0, "road height without a route")

-- ---- rig sweep over the 200 mm half-round on [10, 10.4] m ------------------------------
local bump = vs.route.named "halfround_200mm"
local opts = { radius = r, height = "rest", deflection = -0.04, from = 9, to = 11.4, step = 0.002 }
local s = vs.tyre.sweep(bump, opts)
opts.model = "point"
local p = vs.tyre.sweep(bump, opts)
T.eq(#s.x, 1201, "sweep: one sample per step, both ends")
T.near(s.x[#s.x], 11.4, 1e-12, "sweep ends at 'to'")
T.near(s.force[1], 0.04, 1e-12, "sweep: at rest height the force per stiffness is the static deflection")
local function onset(sw)
  for i = 1, #sw.x do
    if sw.force[i] > sw.force[1] * (1 + 1e-9) then return sw.x[i] end
  end
end
T.ok(onset(s) < 10 - 0.1, string.format("sector: force rises before the leading edge (at %.3f m)", onset(s)))
T.ok(onset(p) >= 10 - 1e-9, "point follower: only with the centre over the bump")
local peak, worst = 0, 0
for i = 1, #s.x do
  peak = math.max(peak, s.force[i])
  if i > 1 then worst = math.max(worst, math.abs(s.force[i] - s.force[i - 1])) end
end
T.ok(worst < 0.01 * peak, string.format("sector: no step above 1 %% of the peak (largest %.2g of %.3g)", worst, peak))
local function at(sw, x) return math.floor((x - 9) / 0.002 + 0.5) + 1 end
for _, x in ipairs { 9.8, 9.9, 10.1 } do
  local i = at(s, x)
  T.ok(s.phi[i] > 0, string.format("climbing at x = %g: phi > 0 (%.3f)", x, s.phi[i]))
  T.ok(s.horizontal[i] < 0, string.format("climbing at x = %g: the force opposes the motion", x))
end
for _, x in ipairs { 10.3, 10.5, 10.6 } do
  local i = at(s, x)
  T.ok(s.phi[i] < 0, string.format("descending at x = %g: phi < 0 (%.3f)", x, s.phi[i]))
  T.ok(s.horizontal[i] > 0, string.format("descending at x = %g: the force pushes", x))
end
local kN = vs.tyre.sweep(bump, { radius = r, height = 0.46, from = 9.9, to = 10, step = 0.01, k = 1e6 })
T.eq(kN.unit, "N", "with k: force in N")
T.near(kN.force[1], 1e6 * s.force[at(s, 9.9)], 1e-6, "with k: the force per stiffness times k")
T.eq(#kN.x, 11, "a sweep of 10 steps")

-- ---- spokes on level road: (r − d)/cos(angle from vertical) in contact, r otherwise ----
for _, road in ipairs { { nil, "no route" }, { flat, "level route" } } do
  for _, d in ipairs { 0.02, 0.08 } do
    local angles, lengths = vs.tyre.spokes(road[1], { radius = r, x = 2.7, y = r - d, spokes = 40 })
    T.eq(#angles, 40, "40 spokes")
    T.near(angles[1], -math.pi / 2, 1e-15, "spoke 1 points straight down")
    local bad, touching = 0, 0
    for k = 1, #angles do
      local c = math.cos(angles[k] + math.pi / 2)   -- cos of the angle from the downward vertical
      local want = (c > 0 and (r - d) / c < r) and (r - d) / c or r
      if want < r then touching = touching + 1 end
      bad = math.max(bad, math.abs(lengths[k] - want))
    end
    T.ok(bad <= 1e-9, string.format("%s, d = %g: spoke lengths (worst %.2g)", road[2], d, bad))
    T.ok(touching >= 3, string.format("%s, d = %g: some spokes touch (%d)", road[2], d, touching))
  end
end
local a8 = vs.tyre.spokes(nil, { radius = r, x = 0, y = 2 })
T.eq(#a8, 40, "default 40 spokes")
local _, free = vs.tyre.spokes(nil, { radius = r, x = 0, y = 2, spokes = 8 })
T.eq(free[1], r, "clear of the road: full length")

-- ---- a simulation on level road: sector = point ---------------------------------------
local v = T.test_vehicle{ points = { { name = "mp1", x = -0.3, h = 1.9 } } }
local sim = { speed = 30, t_end = 2, initial = { q = { 0.03, 0.01 }, qd = { 0, 0, 0.3, -0.2 } } }
sim.tyre = "point"
local run_p = vs.simulate(v, flat, sim)
sim.tyre = "sector"
local run_s = vs.simulate(v, flat, sim)
local worst_rel, worst_name = 0, "?"
local worst_phi, worst_area = 0, 0
for _, name in ipairs(run_p:channels()) do
  local a, b = run_p:channel(name), run_s:channel(name)
  if name:find "force_angle$" or name:find "area_factor$" then
    -- the point follower's are exactly 0 and 1: the sector's to rounding
    for k = 1, #a do
      if name:find "angle$" then worst_phi = math.max(worst_phi, math.abs(b[k] - a[k]))
      else worst_area = math.max(worst_area, math.abs(b[k] - a[k])) end
    end
    goto next
  end
  local scale = 0
  for k = 1, #a do scale = math.max(scale, math.abs(a[k])) end
  for k = 1, #a do
    local e = math.abs(a[k] - b[k]) / math.max(scale, 1e-300)
    if scale > 0 and e > worst_rel then worst_rel, worst_name = e, name end
    if scale == 0 and b[k] ~= 0 then worst_rel, worst_name = math.huge, name end
  end
  ::next::
end
T.ok(worst_phi < 1e-10 and worst_area < 1e-9,
     string.format("level road: force_angle %.2g rad, area_factor %.2g from the point follower's 0 and 1", worst_phi, worst_area))
T.ok(worst_rel <= 1e-9, string.format("level road: sector run = point run (worst %.2g in %s)", worst_rel, worst_name))
T.ok(math.abs(run_p:min "wheel1.tyre_deflection") > 0.01, "the comparison run moves (tyres deflected)")

-- ---- the contact map ("sector") against the exact evaluation ("sector_exact") --------------
do
  local worst, peak, worst_phi = 0, 0, 0
  for x = 9.3, 11.1, 0.0137 do
    local args = { radius = r, x = x, y = 0.46, vx = 5, vy = -0.2 }
    args.model = "sector_exact"
    local e = vs.tyre.contact(bump, args)
    args.model = "sector"
    local m = vs.tyre.contact(bump, args)
    local fe, fm = -e.deflection * e.force_direction[2], -m.deflection * m.force_direction[2]
    peak = math.max(peak, fe)
    worst = math.max(worst, math.abs(fe - fm))
    if fe > 0.05 then worst_phi = math.max(worst_phi, math.abs(e.phi - m.phi)) end
    T.ok(m.area == 1 and e.area == 1, "the force's area factor is 1")
    T.ok(e.area_factor > 0 and e.area_factor < 2, string.format("area_factor bounded at x = %.3f (%.3f)", x, e.area_factor))
  end
  T.ok(worst <= 0.005 * peak, string.format("map vs exact over the half-round: %.3f %% of the peak", 100 * worst / peak))
  T.ok(worst_phi <= math.rad(0.5), string.format("map vs exact: phi within %.3f deg", math.deg(worst_phi)))
  local lvl = vs.tyre.contact(flat, { radius = r, x = 3, y = r - 0.03, model = "sector_exact" })
  T.near(lvl.area_factor, 1, 1e-9, "level road: area_factor 1")
  T.near(lvl.depth, 0.03, 1e-12, "level road: the deepest penetration is the deflection")
end
-- a simulation with the exact evaluation records its tyre model and the new channels
local exact_run = vs.simulate(v, bump, { speed = 20, t_end = 2.3, tyre = "sector_exact" })
T.eq(exact_run:summary().tyre, "sector_exact", "summary names the tyre model")
T.ok(exact_run:max "wheel1.force_angle" > 0.1, "force_angle channel: the force leans back on the bump")
T.ok(exact_run:min "wheel1.area_factor" < 1, "area_factor channel: below 1 on the bump")

-- ---- pictures ------------------------------------------------------------------------
local dir = T.outdir("tyre")
local function is_png(path)
  local f = io.open(path, "rb")
  if not f then return false end
  local head = f:read(24)
  f:close()
  return head and head:sub(1, 8) == "\137PNG\r\n\26\n" and #head == 24
end
local f1 = vs.plot.tyre_sweep(bump, dir .. "/sweep.png", { radius = r, height = "rest", deflection = -0.04,
                                                          from = 9.3, to = 11, step = 0.005, k = 1e6 })
T.ok(is_png(f1), "tyre_sweep: a PNG")
local f2 = vs.plot.tyre_spokes(bump, dir .. "/spokes.png", { radius = r, x = 9.85, y = 0.46 })
T.ok(is_png(f2), "tyre_spokes: a PNG")
local f3 = vs.plot.tyre_spokes(nil, dir .. "/spokes_level.svg", { radius = r, x = 0, y = 0.45, spokes = 24 })
T.ok(io.open(f3):read("a"):find("</svg>", 1, true), "tyre_spokes: an SVG on level road")
local bump_run = vs.simulate(v, vs.route.half_round{ lead_in = 5, radius = 0.1, run_out = 20 },
                             { speed = 20, t_end = 2, tyre = "sector" })
local f4 = vs.plot.tyre_spokes_run(bump_run, 1, { 0.85 }, dir .. "/spokes_run.png",
                                   { route = vs.route.half_round{ lead_in = 5, radius = 0.1, run_out = 20 } })
T.ok(is_png(f4), "tyre_spokes_run: a PNG")
local text
vs.plot.tyre_sweep(bump, nil, { radius = r, height = 0.46, from = 9.5, to = 10.5, step = 0.01,
                                output = function(t) text = t end })
T.ok(text and text:find("vertical force", 1, true) and text:find("point follower", 1, true), "text sweep with its labels")

-- ---- bad arguments -------------------------------------------------------------------
T.raises(function() vs.tyre.contact(nil, { radius = 0, x = 0, y = 0 }) end, "option 'radius' = 0.0 must be > 0", "radius > 0")
T.raises(function() vs.tyre.contact(nil, { x = 0, y = 0 }) end, "option 'radius' is required", "radius required")
T.raises(function() vs.tyre.contact(nil, { radius = 1, x = 0 / 0, y = 0 }) end, "option 'x'", "finite x")
T.raises(function() vs.tyre.contact(nil, { radius = 1, x = 0, y = math.huge }) end, "option 'y'", "finite y")
T.raises(function() vs.tyre.contact(nil, { radius = 1, x = 0, y = "a" }) end, "option 'y' must be a number", "numeric y")
T.raises(function() vs.tyre.contact(nil, { radius = 1, x = 0, y = 0, vz = 1 }) end, "unknown option 'vz'", "unknown option")
T.raises(function() vs.tyre.contact(nil, { radius = 1, x = 0, y = 0, model = "disc" }) end,
         "option 'model' must be \"sector\", \"sector_exact\" or \"point\"", "unknown model")
T.raises(function() vs.tyre.contact(nil, { radius = 1, x = 0, y = 0, spokes = 3 }) end, "option 'spokes'", "too few spokes")
T.raises(function() vs.tyre.spokes(nil, { radius = 1, x = 0, y = 0, spokes = 2.5 }) end, "option 'spokes'", "integer spokes")
T.raises(function() vs.tyre.spokes(nil, { radius = 1, x = 0, y = 0, model = "point" }) end, "unknown option 'model'", "spokes: no model")
T.raises(function() vs.tyre.contact({}, { radius = 1, x = 0, y = 0 }) end, "vehsim.route expected", "not a route")
T.raises(function() vs.tyre.sweep(bump, { radius = r, from = 9, to = 10 }) end, "option 'height'", "sweep: height")
T.raises(function() vs.tyre.sweep(bump, { radius = r, height = "rest", from = 9, to = 10 }) end,
         "option 'deflection'", "sweep: rest needs a deflection")
T.raises(function() vs.tyre.sweep(bump, { radius = r, height = "rest", deflection = 0.1, from = 9, to = 10 }) end,
         "option 'deflection'", "sweep: compression is negative")
T.raises(function() vs.tyre.sweep(bump, { radius = r, height = 0.4, from = 10, to = 9 }) end, "must be > 'from'", "sweep: order")
T.raises(function() vs.tyre.sweep(bump, { radius = r, height = 0.4, from = 9, to = 10, step = 0 }) end,
         "option 'step'", "sweep: step")
T.raises(function() vs.tyre.sweep(bump, { radius = r, height = 0.4, from = 9, to = 10, model = "x" }) end,
         "vs.tyre.sweep: option 'model'", "sweep: model, named by the sweep")
T.raises(function() vs.tyre.sweep(bump, { radius = r, height = 0.4, from = 9, to = 10, colour = 1 }) end,
         "unknown option 'colour'", "sweep: unknown option")
T.raises(function() vs.plot.tyre_spokes(bump, dir .. "/x.png", { radius = r, x = 1 }) end, "option 'y'", "picture: y")
T.raises(function() vs.plot.tyre_spokes_run(bump_run, 3, { 1 }, dir .. "/x.png") end, "axle must be 1..2", "run: axle")
T.raises(function() vs.plot.tyre_spokes_run(bump_run, 1, { 9 }, dir .. "/x.png") end, "outside the run", "run: time")
T.done()
