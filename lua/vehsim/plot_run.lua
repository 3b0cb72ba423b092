-- vehsim.plot_run — time histories of simulation runs, through plot.xy.
--
-- plot.run(run | {run, ...} | {{run, title = "baseline"}, ...}, channels, file, opts)
--   channels: a name or a list of names; each gets its own panel (stacked,
--   sharing the time axis) unless opts.overlay = true puts them on one axis.
--   Several runs draw over each other in every panel (baseline vs other).
--   opts: title, from, to (s), size, titles, and plot.xy's options.
-- Axis labels carry the channel's units (m, m/s, m/s², rad..., N).
local plot = require "vehsim.plot"
local util = require "vehsim.util"
local fail = util.fail

local M = {} -- composed into vs.plot by init.lua

-- Units from the channel name's last part.
local UNITS = {
  z = "m", vz = "m/s", az = "m/s^2", angle = "rad", acc = "rad/s^2",
  deflection = "m", tyre_deflection = "m", tyre_rate = "m/s", force = "N",
  spring_force = "N", damper_force = "N", bumpstop_force = "N", time = "s",
  force_angle = "rad", area_factor = "1",
}

local function unit(name)
  if type(name) ~= "string" then fail("vs.plot.channel_unit: a channel name must be a string, got %s", type(name)) end
  local object, quantity = name:match "^(.-)%.([%w_]+)$"
  if quantity == "rate" then return object == "pitch" and "rad/s" or "m/s" end
  return UNITS[quantity or name] or ""
end

local function label(name)
  local u = unit(name)
  return u ~= "" and string.format("%s (%s)", name, u) or name
end

local function runs_of(arg, titles)
  local function is_run(x) return util.is(x, "run") end
  if is_run(arg) then return { { run = arg, title = titles and titles[1] } } end
  local list = {}
  for i, item in ipairs(type(arg) == "table" and arg or {}) do
    if is_run(item) then list[i] = { run = item, title = titles and titles[i] or tostring(i) }
    elseif type(item) == "table" and is_run(item[1]) then list[i] = { run = item[1], title = item.title or tostring(i) }
    else fail("vs.plot.run: runs[%d] must be a run or {run, title = ...}", i) end
  end
  if #list == 0 then fail("vs.plot.run: give a run or a list of runs") end
  return list
end

-- The samples of channel `name` of `run` within [from, to].
local function window(run, name, from, to)
  local ys, ts = util.window(run:channel "time", run:channel(name), from, to)
  return ts, ys
end

function M.run(runs, channels, file, opts)
  opts = opts or {}
  local list = runs_of(runs, opts.titles)
  if type(channels) == "string" then channels = { channels } end
  if type(channels) ~= "table" or #channels == 0 then
    fail("vs.plot.run: channels must be a name or a list of names")
  end
  local function series_for(name)
    local series = {}
    for i, item in ipairs(list) do
      local t, y = window(item.run, name, opts.from, opts.to)
      series[i] = { x = t, y = y, title = (#list > 1 or opts.overlay) and
                    (opts.overlay and (#list > 1 and name .. " " .. item.title or name) or item.title) or nil }
    end
    return series
  end
  local spec = { file = file, title = opts.title, xlabel = "time (s)", size = opts.size,
                 terminal = opts.terminal, output = opts.output }
  if opts.overlay or #channels == 1 then
    spec.series = {}
    for _, name in ipairs(channels) do
      for _, s in ipairs(series_for(name)) do spec.series[#spec.series + 1] = s end
    end
    spec.ylabel = #channels == 1 and label(channels[1]) or opts.ylabel
  else
    spec.panels = {}
    for i, name in ipairs(channels) do spec.panels[i] = { series = series_for(name), ylabel = label(name) } end
    spec.size = spec.size or { 900, math.max(400, 220 * #channels) }
  end
  return plot.xy(spec)
end

M.channel_unit = unit
return M
