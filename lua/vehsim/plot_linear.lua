-- vehsim.plot_linear — pictures of the linearised vehicle, through plot.xy (composed into vs.plot by init.lua).
--
-- plot.frf(results, file, opts) -> file
--   Amplitude and phase (degrees) against frequency, one panel each; results is
--   one vs.frf result or a list of them (several outputs or vehicles overlaid; each titled
--   "<vehicle>: <output>" unless opts.titles = { ... }). The gain is in decibels (20·log10)
--   unless opts.linear = true. opts: titles, linear and the plot options (vs.plot.OPTIONS;
--   ylabel and yrange one value or a list for the two panels; logscale default "x").
-- plot.modes(vehicle | { vehicle =, modes = }, file, opts) -> file, modes
--   Each oscillatory mode (vs.modes) drawn on the vehicle's side-view outline (the
--   animation's geometry: vehicles/<name>.geo.lua, else a box), at rest (grey) and
--   displaced by the mode shape scaled so that the largest vertical displacement of the
--   outline or a wheel is opts.scale (default 12 % of the vehicle's length); one panel a
--   mode, frequency and damping in its legend. opts: the linearisation options (equilibrium,
--   damping, wheel_equation), modes = (a vs.modes result), scale, geometry and the plot options.
-- plot.ride_spectrum(results, file, opts) -> file
--   Weighted response PSD against frequency (log-log) of one vs.ride_spectrum result or a
--   list of them, each legend with its r.m.s.; opts: titles and the plot options
--   (logscale default "xy").
-- Every text goes to gnuplot through plot.xy's quoting (titles, labels).
local plot = require "vehsim.plot"
local wrap = plot.wrap -- errors at the caller's line, named after the function
local channels = require "vehsim.channels"
local animation = require "vehsim.animation"
local linear = require "vehsim.linear"

local M = {} -- composed into vs.plot by init.lua

local function list_of(results, field, what)
  if type(results) ~= "table" then error(what .. " must be a result or a list of results", 0) end
  if results[field] then return { results } end
  if #results == 0 then error(what .. " must be a result or a list of results", 0) end
  for i, r in ipairs(results) do
    if type(r) ~= "table" or not r[field] then error(string.format("%s[%d] is not a result", what, i), 0) end
  end
  return results
end

local function title_of(r, i, opts, several_vehicles)
  if opts.titles then return opts.titles[i] end
  return several_vehicles and string.format("%s: %s", r.vehicle or "vehicle", r.output) or r.output
end

local function several(rs)
  for i = 2, #rs do if rs[i].vehicle ~= rs[1].vehicle then return true end end
  return false
end

-- ---- plot.frf -------------------------------------------------------------------------------

-- "PSD ((m/s²)²/Hz)" of an output channel
local function psd_label(output)
  local unit = channels.unit(output)
  if unit == "" or unit == "1" then return "PSD (1/Hz)" end
  return string.format("PSD ((%s)²/Hz)", channels.unit_text(unit))
end

local function frf(results, file, opts)
  opts = plot.options("vs.plot.frf", opts, { "titles", "linear" })
  local rs = list_of(results, "amplitude", "results")
  local amp, ph = {}, {}
  local sv = several(rs)
  for i, r in ipairs(rs) do
    local t = title_of(r, i, opts, sv)
    local y = r.amplitude
    if not opts.linear then -- decibels: gnuplot's log scale would reach the phase panel too
      y = {}
      for k, a in ipairs(r.amplitude) do y[k] = a > 0 and 20 * math.log(a, 10) or 0 / 0 end
    end
    amp[i] = { x = r.frequency, y = y, title = t }
    ph[i] = { x = r.frequency, y = r.phase }
  end
  local unit = channels.unit(rs[1].output)
  local gain = (unit ~= "" and unit ~= "1") and string.format("(%s)/m", channels.unit_text(unit)) or "1/m"
  local spec = {
    file = file, size = { 800, 650 }, logscale = "x",
    title = string.format("Frequency response to the road at %g km/h", rs[1].speed),
    xlabel = "frequency (Hz)",
    panels = {
      { series = amp, ylabel = opts.linear and string.format("gain (%s)", gain) or string.format("gain (dB re 1 %s)", gain) },
      { series = ph, ylabel = "phase (°)", yrange = { -180, 180 }, key = false },
    },
  }
  return plot.xy(plot.apply(spec, opts, "vs.plot.frf"))
end

M.frf = wrap("vs.plot.frf", frf)

-- ---- plot.modes -------------------------------------------------------------------------------

local function circle(cx, cy, r)
  local x, y = {}, {}
  for k = 0, 48 do
    local a = 2 * math.pi * k / 48
    x[k + 1], y[k + 1] = cx + r * math.cos(a), cy + r * math.sin(a)
  end
  return x, y
end

-- The outline and wheels displaced by `scale` times the mode shape (small motions:
-- vertical displacement z − x_b·θ of each body point, θ nose-down positive).
local function displaced(geo, v, stations, shape, scale)
  local L, out = v.body.cg.x, {}
  local z, th = scale * shape["cg.z"], scale * shape["pitch.angle"]
  for i, set in ipairs(geo) do
    local ys = {}
    for k = 1, #set.x do ys[k] = set.y[k] + z - (set.x[k] + L) * th end
    out[i] = { x = set.x, y = ys }
  end
  for i = 1, #v.axles do
    local a = v.axles[i]
    local cy = a.tyre.radius + a.tyre.initial + scale * shape["wheel" .. i .. ".z"]
    local x, y = circle(-stations[i], cy, a.tyre.radius)
    out[#out + 1] = { x = x, y = y }
  end
  return out
end

-- Largest vertical displacement of the outline or a wheel for a unit shape.
local function largest(geo, v, stations, shape)
  local rest, moved, d = displaced(geo, v, stations, shape, 0), displaced(geo, v, stations, shape, 1), 0
  for i, set in ipairs(moved) do
    for k = 1, #set.y do d = math.max(d, math.abs(set.y[k] - rest[i].y[k])) end
  end
  return d > 0 and d or 1
end

local MODES_OPTIONS = { "scale", "geometry", "modes", "damping", "equilibrium", "wheel_equation" }

local function modes(x, file, opts)
  opts = plot.options("vs.plot.modes", opts, MODES_OPTIONS)
  local v, ms = x, opts.modes
  if type(x) == "table" and x.vehicle then v, ms = x.vehicle, x.modes or ms end
  local lo = { equilibrium = opts.equilibrium, damping = opts.damping, wheel_equation = opts.wheel_equation }
  ms = ms or linear.modes(v, lo)
  if #ms == 0 then error("the vehicle has no oscillatory mode (all overdamped)", 0) end
  local stations, s = { 0 }, 0
  for i = 2, #v.axles do s = s + v.axles[i].spacing; stations[i] = s end
  local geo = opts.geometry or animation.default_geometry(v, stations)
  if type(geo) == "string" then geo = animation.load_geometry(geo) end
  local length = s + 2 * v.axles[1].tyre.radius + 1
  local want = opts.scale or 0.12 * length
  local panels = {}
  for j, m in ipairs(ms) do
    local series = {}
    for i, set in ipairs(displaced(geo, v, stations, m.shape, 0)) do
      series[#series + 1] = { x = set.x, y = set.y, color = "#b0b0b0", width = 1 }
    end
    local scale = want / largest(geo, v, stations, m.shape)
    for i, set in ipairs(displaced(geo, v, stations, m.shape, scale)) do
      series[#series + 1] = {
        x = set.x, y = set.y, color = "#1f77b4",
        title = i == 1 and string.format("%s: %.3f Hz, damping %.3f", m.name, m.frequency, m.damping) or nil,
      }
    end
    panels[j] = { series = series, ylabel = "height (m)", key = "top right" }
  end
  local file_out = plot.xy(plot.apply({
    file = file, size = { 800, 260 * #panels },
    title = string.format("Modes of %s (shapes exaggerated)", v.name), xlabel = "x (m, forward)",
    panels = panels,
  }, opts, "vs.plot.modes"))
  return file_out, ms
end

M.modes = wrap("vs.plot.modes", modes)

-- ---- plot.ride_spectrum ----------------------------------------------------------------------------

local function ride_spectrum(results, file, opts)
  opts = plot.options("vs.plot.ride_spectrum", opts, { "titles" })
  local rs = list_of(results, "psd", "results")
  local series = {}
  local sv = several(rs)
  for i, r in ipairs(rs) do
    local t = title_of(r, i, opts, sv)
    series[i] = { x = r.frequency, y = r.psd, title = string.format("%s (%s r.m.s. %.3g)", t, r.weighting, r.rms) }
  end
  local spec = plot.apply({
    file = file, logscale = "xy",
    title = string.format("Response PSD at %g km/h over %s", rs[1].speed, rs[1].road),
    xlabel = "frequency (Hz)", ylabel = psd_label(rs[1].output), series = series,
  }, opts, "vs.plot.ride_spectrum")
  if spec.logscale and spec.logscale:find "y" then -- powers of ten on a log axis
    local commands = { "set format y '%.0e'" }
    for _, c in ipairs(spec.commands or {}) do commands[#commands + 1] = c end
    spec.commands = commands
  end
  return plot.xy(spec)
end

M.ride_spectrum = wrap("vs.plot.ride_spectrum", ride_spectrum)

return M
