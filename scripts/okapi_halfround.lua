-- scripts/okapi_halfround.lua — the thesis's qualification (§3.18): the Okapi 6x6
-- over the 200 mm half-round bump at 20 km/h, with both tyre models.
--
-- What the thesis compared: Vehsim2d (sector tyre), the multibody code DADS and
-- measurements on the real vehicle, for the body's pitch rate and the front and
-- second axles' suspension deflections; the three agreed (Vehsim2d ≈ DADS ≈
-- measured). We have no measured data and no DADS results to compare against
-- (docs/theory/cases.md: the thesis's figures are not available), and our Okapi is a
-- reconstruction (vehicles/okapi6x6.lua says how each value was made), so this
-- script can only compare our two tyre models with each other: the point
-- follower, which feels the bump only once the wheel centre is over it, and the
-- sector model (docs/theory/sector-tyre.md), which feels it as soon as the tyre's circle
-- reaches it.
--
-- Writes (into out/, which must exist or is created here):
--   out/okapi_halfround_pitch.png       pitch rate, point follower vs sector
--   out/okapi_halfround_deflection.png  front and second axle suspension deflections
--   out/okapi_halfround_tyre_force.png  front and second wheel forces
--   out/okapi_halfround_sweep.png       rig test: tyre force and φ over the bump
--   out/okapi_halfround_spokes.png      the front tyre's spokes as it climbs the bump
-- and prints the peak values of both models side by side.
-- Run: build/vehsim scripts/okapi_halfround.lua
local lfs = require "lfs"
local out = "out"
lfs.mkdir(out)

local vehicle = vs.vehicle.load(vs.data_dir .. "/vehicles/okapi6x6.lua")
local road = vs.route.named "halfround_200mm"   -- 10 m level, bump on [10, 10.4] m, 30 m level
local speed = 20                                 -- km/h
local bump_from, bump_to = 10, 10.4

local runs = {}
for _, model in ipairs { "point", "sector" } do
  runs[model] = vs.simulate(vehicle, road, { speed = speed, t_end = 6, tyre = model })
end

-- the wheels reach the bump at (bump_from + distance behind the front axle) / speed
local v = speed / 3.6
local behind = vehicle:wheel_positions()
local arrive = {}
for i = 1, #behind do arrive[i] = (bump_from + behind[i]) / v end
local window = { from = arrive[1] - 0.4, to = arrive[#arrive] + 2.5 }

-- Time histories of both runs, one panel per channel (plot.xy directly, for the
-- markers where each wheel reaches the bump and per-panel ranges).
local COLORS = { point = "#1f77b4", sector = "#d62728" }
local TITLES = { point = "point follower", sector = "sector (40 spokes)" }
local function compare(panels_in, file, title)
  local panels = {}
  for p, c in ipairs(panels_in) do
    local series = {}
    for _, model in ipairs { "point", "sector" } do
      local t, y = runs[model]:channel "time", runs[model]:channel(c.name)
      local xs, ys = {}, {}
      for k = 1, #t do
        if t[k] >= window.from and t[k] <= window.to then xs[#xs + 1], ys[#ys + 1] = t[k], y[k] * (c.scale or 1) end
      end
      series[#series + 1] = { x = xs, y = ys, color = COLORS[model], title = p == 1 and TITLES[model] or nil }
    end
    panels[p] = { series = series, ylabel = c.label, yrange = c.yrange, key = p == 1 and "bottom right" or false }
  end
  return vs.plot.xy { file = file, title = title, xlabel = "time (s)", panels = panels,
                      size = { 900, math.max(420, 260 * #panels) },
                      vlines = { arrive[1], arrive[2], arrive[3], title = "a wheel centre reaches the bump (axles 1, 2, 3)" } }
end
local head = string.format("Okapi 6x6, 200 mm half-round at %d km/h", speed)
local files = {
  compare({ { name = "pitch.rate", label = "pitch rate (rad/s)" } }, out .. "/okapi_halfround_pitch.png",
          head .. ": pitch rate"),
  compare({ { name = "axle1.deflection", label = "front axle deflection (mm)", scale = 1e3 },
            { name = "axle2.deflection", label = "second axle deflection (mm)", scale = 1e3 } },
          out .. "/okapi_halfround_deflection.png", head .. ": suspension deflections (extension +)"),
}
local peak1 = runs.point:min "wheel1.force"
files[#files + 1] = compare({
  { name = "wheel1.force", label = "front wheel force (kN)", scale = 1e-3, yrange = { -400, 10 } },
  { name = "wheel2.force", label = "second wheel force (kN)", scale = 1e-3, yrange = { -400, 10 } } },
  out .. "/okapi_halfround_tyre_force.png",
  string.format("%s: wheel forces (compression -); the point follower's front peak, %.0f kN, is off the scale",
                head, peak1 * 1e-3))

-- peaks, both models side by side
local channels = {
  { "pitch.rate", "rad/s", 1 },
  { "axle1.deflection", "mm", 1e3 }, { "axle2.deflection", "mm", 1e3 }, { "axle3.deflection", "mm", 1e3 },
  { "wheel1.force", "kN", 1e-3 }, { "wheel2.force", "kN", 1e-3 }, { "wheel3.force", "kN", 1e-3 },
  { "cg.az", "m/s^2", 1 }, { "mp1.az", "m/s^2", 1 },
}
local function peaks(run, name)
  local t, y = run:channel "time", run:channel(name)
  local lo, hi, tlo, thi = math.huge, -math.huge, 0, 0
  for k = 1, #t do
    if y[k] < lo then lo, tlo = y[k], t[k] end
    if y[k] > hi then hi, thi = y[k], t[k] end
  end
  return lo, tlo, hi, thi
end
print(string.format("Okapi 6x6 over the 200 mm half-round at %d km/h: peaks (min / max, time in s)", speed))
print(string.format("  %-18s %-6s  %-34s %-34s", "channel", "unit", "point follower", "sector"))
for _, c in ipairs(channels) do
  local cells = {}
  for _, model in ipairs { "point", "sector" } do
    local lo, tlo, hi, thi = peaks(runs[model], c[1])
    cells[#cells + 1] = string.format("%8.3f (%.2f) / %8.3f (%.2f)", lo * c[3], tlo, hi * c[3], thi)
  end
  print(string.format("  %-18s %-6s  %-34s %-34s", c[1], c[2], cells[1], cells[2]))
end
for _, model in ipairs { "point", "sector" } do
  local s = runs[model]:summary()
  print(string.format("  %-6s: %d RK4 steps", model, s.steps))
end

-- the tyre on its own: a rig test at the static deflection, with the tyre rate
-- linearised at the static point (two tyres of 0.8 MN/m)
local tyre = vehicle.axles[1].tyre
local k = tyre.count * 0.8e6
files[#files + 1] = vs.plot.tyre_sweep(road, out .. "/okapi_halfround_sweep.png", {
  radius = tyre.radius, height = "rest", deflection = tyre.initial, from = 9, to = 11.4, k = k,
  vlines = { bump_from, bump_to, title = "bump edges" },
  title = string.format("Okapi tyre (r = %.2f m, k = %.1f MN/m linearised) moved over the 200 mm half-round at its static height",
                        tyre.radius, k * 1e-6) })
local sw = vs.tyre.sweep(road, { radius = tyre.radius, height = "rest", deflection = tyre.initial,
                                 from = 9, to = 11.4, k = k })
local onset
for i = 1, #sw.x do
  if sw.force[i] > sw.force[1] * (1 + 1e-6) then onset = sw.x[i]; break end
end
print(string.format("rig test: the sector tyre's force starts rising with its centre at x = %.3f m, "
                    .. "%.3f m before the bump's leading edge", onset, bump_from - onset))

-- the front tyre's spokes as it climbs: its centre 0.15 m before the leading edge
local t_climb = (bump_from - 0.15) / v
files[#files + 1] = vs.plot.tyre_spokes_run(runs.sector, 1, { t_climb }, out .. "/okapi_halfround_spokes.png",
                                            { route = road })
for _, f in ipairs(files) do print("wrote " .. f) end
