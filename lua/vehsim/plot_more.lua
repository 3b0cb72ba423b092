-- vehsim.plot_more — more run plots, through plot.xy (composed into vs.plot by init.lua).
--
-- plot.operating_range(run, axle, component, file, opts) -> file, used
--   The characteristic of axle `axle`'s component (from run:vehicle(), the vehicle as
--   simulated: spring initial deflections after the equilibrium) with the range the run
--   actually used drawn thick over the thin full curve, its ends marked (thesis Fig. 4.21).
--   component: "spring" | "damper" | "bumpstop" | "tyre" (tyre stiffness) | "tyre_damping".
--   The component's own deflection (docs/theory/model.md 2.31-2.37, tyre 2.22-2.23):
--     spring    Δs = κs·δ + δs0   (δ = axle<i>.deflection, δs0 the spring's initial deflection)
--     bumpstop  Δb = κb·δ + δb0
--     damper    Δ̇d = κd·δ̇        (δ̇ = axle<i>.rate)
--     tyre      wheel<i>.tyre_deflection;  tyre_damping  wheel<i>.tyre_rate
--   The force axis is the force of ONE component (the characteristic itself).
--   used = { min, max, min = , max = , static = , prescribed = {x1, x6}, outside = fraction
--            of the output instants beyond [x1, x6], channel = name }
--   opts: histogram = true (a second panel: the share of time spent at each deflection),
--         bins = 40, t0, t1 (s, window of the run), margin = 0.1 (extra span beyond the
--         prescribed range or the used range), and the plot options (vs.plot.OPTIONS).
--   The axes are named as vs.plot.characteristic's with kind = component: a damper's
--   force against its rate (m/s), a spring's against its deflection (m).
--
-- plot.spectrum(run, channel, file, opts) -> file, spectrum
--   The frequency content of a channel, via vs.spectrum (the ride-comfort module):
--   opts.kind = "amplitude" (default; unit of the channel) | "psd" (unit²/Hz, Welch);
--   opts.log = true (both axes logarithmic, as logscale = "xy") or logx / logy; t0, t1 (s);
--   fmax (Hz, default min(50 Hz, Nyquist)); spectrum = { ... } passed on to
--   vs.spectrum.amplitude/psd; several channels (a list) draw over each other; and the
--   plot options (vs.plot.OPTIONS). Points at f = 0 or value <= 0 are left out of a log axis.
--   Errors when vs.spectrum is not available.
local plot = require "vehsim.plot"
local util = require "vehsim.util"
local spectra = require("vehsim.comfort").spectrum -- vs.spectrum
local channels = require "vehsim.channels"

local M = {} -- composed into vs.plot by init.lua

-- The run's channel whose value is the component's deflection (or rate).
local CHANNELS = {
  spring = "axle%d.deflection", bumpstop = "axle%d.deflection", damper = "axle%d.rate",
  tyre = "wheel%d.tyre_deflection", tyre_damping = "wheel%d.tyre_rate",
}

-- The samples of `name` within [t0, t1].
local function window(run, name, t0, t1)
  return util.window(run:channel "time", run:channel(name), t0, t1)
end

local function component_of(run, axle, component)
  local c = channels.components[component]
  if not c then
    util.fail("component must be spring, damper, bumpstop, tyre or tyre_damping, got %s", tostring(component))
  end
  c = setmetatable({ channel = CHANNELS[component] }, { __index = c })
  local v = run:vehicle()
  if math.type(axle) ~= "integer" or axle < 1 or axle > #v.axles then
    util.fail("axle must be 1..%d, got %s", #v.axles, tostring(axle))
  end
  local a = v.axles[axle]
  local ch, ratio, initial = nil, 1, 0
  if component == "tyre" then ch = a.tyre.stiffness.characteristic
  elseif component == "tyre_damping" then ch = a.tyre.damping.characteristic
  else
    ch, ratio = a[component].characteristic, a[component].ratio
    if component ~= "damper" then initial = a[component].initial end
  end
  return c, ch, ratio, initial
end

local function fmt(v) return string.format("%.4g", v) end

local RANGE_OPTIONS = { "histogram", "bins", "t0", "t1", "margin" }

local function operating_range(run, axle, component, file, opts)
  if not util.is(run, "run") then util.fail("run must be a simulation run") end
  opts = plot.options("vs.plot.operating_range", opts, RANGE_OPTIONS)
  local c, ch, ratio, initial = component_of(run, axle, component)
  local name = c.channel:format(axle)
  local raw = window(run, name, opts.t0, opts.t1)
  if #raw == 0 then util.fail("no output instants in the window") end
  local xs = {}
  local lo, hi = math.huge, -math.huge
  for k = 1, #raw do
    local x = ratio * raw[k] + initial
    xs[k] = x
    if x < lo then lo = x end
    if x > hi then hi = x end
  end
  local px = ch.x
  local x1, x6 = px[1], px[6]
  local outside = 0
  for k = 1, #xs do if xs[k] < x1 or xs[k] > x6 then outside = outside + 1 end end
  local used = { lo, hi, min = lo, max = hi, static = initial, prescribed = { x1, x6 },
                 outside = outside / #xs, channel = name, ratio = ratio, initial = initial }

  -- the full curve: breaks plus ends, over the prescribed range and the used one
  local margin = opts.margin or 0.1
  local a = math.min(x1, lo)
  local b = math.max(x6, hi)
  local pad = margin * (b - a)
  a, b = a - pad, b + pad
  local full = { a }
  for _, x in ipairs { x1, px[2], px[3], 0, px[4], px[5], x6 } do
    if x > a and x < b then full[#full + 1] = x end
  end
  full[#full + 1] = b
  local part = { lo }
  for _, x in ipairs { px[2], px[3], 0, px[4], px[5] } do
    if x > lo and x < hi then part[#part + 1] = x end
  end
  part[#part + 1] = hi
  local ends = { lo, hi }
  local xlabel = string.format("%s %s (%s)", c.what, c.x, c.unit)
  local ylabel = string.format("force of one %s (N)", c.what)
  local used_title = string.format("range used: %s .. %s %s", fmt(lo), fmt(hi), c.unit)
  local series = {
    { x = full, y = ch:eval(full), title = "characteristic", color = "#4a78b0", width = 1.2 },
    { x = part, y = ch:eval(part), title = used_title, color = "#d62728", width = 5 },
    { x = ends, y = ch:eval(ends), style = "points", color = "#000000", point = 7 },
  }
  if component == "spring" or component == "bumpstop" then
    series[#series + 1] = { x = { initial }, y = { ch:eval(initial) }, style = "points", color = "#2ca02c",
                            point = 9, title = string.format("static (δ = 0): %s m", fmt(initial)) }
  end
  local title = string.format("Axle %d %s: operating range (%s, ratio %s%s)", axle, c.what,
    name, fmt(ratio), (component == "spring" or component == "bumpstop") and (", initial " .. fmt(initial) .. " m") or "")
  local spec = { file = file, title = title, xlabel = xlabel, xrange = { a, b },
                 commands = { "set pointsize 1.6" },
                 vlines = { x1, x6, title = string.format("prescribed range %s .. %s %s", fmt(x1), fmt(x6), c.unit) },
                 zeroaxis = true }
  if opts.histogram == false then
    spec.series, spec.ylabel = series, ylabel
  else
    local bins = opts.bins or 40
    if math.type(bins) ~= "integer" or bins < 2 then util.fail("opts.bins must be an integer >= 2") end
    local counts, w = {}, (hi - lo) / bins
    for i = 1, bins do counts[i] = 0 end
    for k = 1, #xs do
      local i = w > 0 and math.min(bins, math.floor((xs[k] - lo) / w) + 1) or 1
      counts[i] = counts[i] + 1
    end
    local hx, hy = { a, lo }, { 0, 0 }
    for i = 1, bins do
      local share = 100 * counts[i] / #xs
      hx[#hx + 1], hy[#hy + 1] = lo + (i - 1) * w, share
      hx[#hx + 1], hy[#hy + 1] = lo + i * w, share
    end
    hx[#hx + 1], hy[#hy + 1] = hi, 0
    hx[#hx + 1], hy[#hy + 1] = b, 0
    spec.panels = {
      { series = series, ylabel = ylabel },
      { series = { { x = hx, y = hy, color = "#d62728", width = 1.5,
                     title = string.format("share of time per bin of %s %s", fmt(w), c.unit) } },
        ylabel = "time (%)", yrange = { 0, nil } },
    }
    spec.size = { 800, 700 }
  end
  plot.apply(spec, opts, "vs.plot.operating_range")
  return plot.xy(spec), used
end

local wrap = plot.wrap -- errors at the caller's line, named after the function
M.operating_range = wrap("vs.plot.operating_range", operating_range)
M.wrap = wrap

-- ---- spectra ------------------------------------------------------------------------------

local SPECTRUM_OPTIONS = { "kind", "log", "logx", "logy", "t0", "t1", "fmax", "spectrum" }

local function spectrum(run, names, file, opts)
  if not util.is(run, "run") then util.fail("run must be a simulation run") end
  opts = plot.options("vs.plot.spectrum", opts, SPECTRUM_OPTIONS)
  local kind = opts.kind or "amplitude"
  if kind ~= "amplitude" and kind ~= "psd" then util.fail("opts.kind must be \"amplitude\" or \"psd\"") end
  if type(names) == "string" then names = { names } end
  if type(names) ~= "table" or #names == 0 then util.fail("channel must be a name or a list of names") end
  local logscale = opts.logscale or ""
  if not ({ [""] = true, x = true, y = true, xy = true, yx = true })[logscale] then
    util.fail("logscale must be \"x\", \"y\" or \"xy\", got %s", tostring(logscale))
  end
  local logx = opts.logx or opts.log or logscale:find "x"
  local logy = opts.logy or opts.log or logscale:find "y"
  local series, results, unit = {}, {}, nil
  local dt
  for i, name in ipairs(names) do
    local y, t = window(run, name, opts.t0, opts.t1)
    if #y < 4 then util.fail("%s: too few samples in the window", name) end
    dt = t[2] - t[1]
    local res = spectra[kind](y, dt, opts.spectrum)
    results[i] = res
    local fmax = opts.fmax or math.min(50, 0.5 / dt)
    local fx, fy = {}, {}
    for k = 1, #res.f do
      local f, v = res.f[k], res.value[k]
      if f <= fmax and (not logx or f > 0) and (not logy or v > 0) then fx[#fx + 1], fy[#fy + 1] = f, v end
    end
    if #fx == 0 then util.fail("%s: nothing to plot (all values <= 0 on a log axis?)", name) end
    series[i] = { x = fx, y = fy, title = #names > 1 and channels.name(name) or nil }
    local u = channels.unit(name)
    if unit == nil then unit = u elseif unit ~= u then unit = "mixed units" end
  end
  local ylabel
  local shown = channels.unit_text(unit)
  if kind == "psd" then
    ylabel = (unit == "" or unit == "1") and "PSD (1/Hz)" or string.format("PSD ((%s)²/Hz)", shown)
  else
    ylabel = (unit == "" or unit == "1") and "amplitude" or string.format("amplitude (%s)", shown)
  end
  local commands = {}
  if logx and logy then commands[1] = "set logscale xy"
  elseif logx then commands[1] = "set logscale x"
  elseif logy then commands[1] = "set logscale y" end
  if logy then commands[#commands + 1] = "set format y '%.0e'" end
  local what = kind == "psd" and "PSD" or "Amplitude spectrum"
  local words = {}
  for i, name in ipairs(names) do words[i] = channels.name(name) end
  local spec = { file = file, series = series, title = string.format("%s of %s", what, table.concat(words, ", ")),
                 xlabel = "frequency (Hz)", ylabel = ylabel, commands = commands }
  plot.apply(spec, opts, "vs.plot.spectrum")
  spec.logscale = nil -- done above, with the y format
  return plot.xy(spec), #results == 1 and results[1] or results
end

M.spectrum = wrap("vs.plot.spectrum", spectrum)

return M
