-- vehsim.plot_run — time histories of simulation runs, through plot.xy.
--
-- plot.run(run | {run, ...} | {{run, title = "baseline"}, ...}, channels, file, opts)
--   channels: a name or a list of names; each gets its own panel (stacked,
--   sharing the time axis) unless opts.overlay = true puts them on one axis.
--   Several runs draw over each other in every panel (baseline vs other).
--   opts: overlay, from, to (s), titles, and the plot options (vs.plot.OPTIONS;
--   for panels ylabel and yrange may be lists, one per panel).
-- Axis labels name the channel and its unit: "CG vertical acceleration (m/s²)"
-- (vehsim.channels, the one table of channel names and units).
local plot = require "vehsim.plot"
local channels_table = require "vehsim.channels"
local util = require "vehsim.util"
local fail = util.fail

local M = {} -- composed into vs.plot by init.lua

local function unit(name)
  if type(name) ~= "string" then fail("vs.plot.channel_unit: a channel name must be a string, got %s", type(name)) end
  return channels_table.unit(name)
end

local function label(name)
  if type(name) ~= "string" then fail("vs.plot.channel_label: a channel name must be a string, got %s", type(name)) end
  return channels_table.label(name)
end

-- A stacked panel is short: its label on two lines, broken at the space nearest the middle.
local function two_lines(text)
  local best, mid = nil, #text / 2
  for at in text:gmatch "() " do
    if not best or math.abs(at - mid) < math.abs(best - mid) then best = at end
  end
  if not best then return text end
  return text:sub(1, best - 1) .. "\n" .. text:sub(best + 1)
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

local RUN_OPTIONS = { "overlay", "from", "to", "titles" }

local function run_plot(runs, channels, file, opts)
  opts = plot.options("vs.plot.run", opts, RUN_OPTIONS)
  local list = runs_of(runs, opts.titles)
  if type(channels) == "string" then channels = { channels } end
  if type(channels) ~= "table" or #channels == 0 then
    fail("vs.plot.run: channels must be a name or a list of names")
  end
  local function series_for(name)
    local series = {}
    for i, item in ipairs(list) do
      local t, y = window(item.run, name, opts.from, opts.to)
      local title
      if opts.overlay then
        title = #list > 1 and (channels_table.name(name) .. " " .. item.title) or channels_table.name(name)
      elseif #list > 1 then
        title = item.title
      end
      series[i] = { x = t, y = y, title = title }
    end
    return series
  end
  local spec = { file = file, xlabel = "time (s)" }
  if opts.overlay or #channels == 1 then
    spec.series = {}
    local units = {}
    for _, name in ipairs(channels) do
      for _, s in ipairs(series_for(name)) do spec.series[#spec.series + 1] = s end
      units[channels_table.unit(name)] = true
    end
    if #channels == 1 then
      spec.ylabel = label(channels[1])
    elseif next(units, next(units)) == nil then -- one unit for all: name it
      local u = next(units)
      spec.ylabel = u ~= "" and u ~= "1" and string.format("(%s)", channels_table.unit_text(u)) or nil
    end
  else
    spec.panels = {}
    for i, name in ipairs(channels) do spec.panels[i] = { series = series_for(name), ylabel = two_lines(label(name)) } end
    spec.size = { 900, math.max(400, 220 * #channels) }
  end
  return plot.xy(plot.apply(spec, opts, "vs.plot.run"))
end

M.run = plot.wrap("vs.plot.run", run_plot)

M.channel_unit = unit
M.channel_label = label
return M
