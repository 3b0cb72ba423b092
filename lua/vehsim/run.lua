-- vehsim.run — every method of simulation runs, in one place. The C binding
-- (src/lua/l_run.c) gives run:channel, run:channels, run:count, run:stats,
-- run:summary and the raw run:equilibrium; this file adds the rest:
--
-- run:rms "cg.az", run:min(name, t0, t1), run:max, run:mean
-- run:points(), run:axles()   the measuring points' names, the number of axles
-- run:equilibrium()           the static equilibrium the run started from (a report)
-- run:criterion(n)            the thesis's criterion n (1-172, docs/legacy-numbers.md)
-- run:csv(path [, names])     channels as CSV (all by default, units in the header), written atomically
-- run:rcd(path)               the thesis's ride-comfort file: time, CG acc, pitch acc, MP1, MP2
-- run:report(opts)            the report of vehsim.report (vs.report.of)
-- Ride comfort:
--   run:vdv(target [, t0, t1 [, w]])   or  run:vdv(target, { t0 =, t1 =, weighting = })
--   run:vdv4h(target [, t0, t1 [, w]]) or  run:vdv4h(target, { t0 =, t1 =, weighting =, exposure = 14400 })
--   run:rms_weighted, run:mtvv, run:crest, run:evdv   (same arguments)
--   run:weighted(target [, w]) -> the weighted channel (whole run)
--   run:spectrum(channel [, opts]), run:psd(channel [, opts])   (opts also: weighting, t0, t1)
-- Targets: "cg" = Wb-weighted cg.az, "pitch" = We-weighted pitch.acc, a measuring
-- point's name = its Wb-weighted <point>.az (docs/reference.md); the channels
-- themselves ("cg.az", "pitch.acc", "<point>.az") take the same default; any
-- other channel needs an explicit weighting (w = "none" for none), e.g.
-- run:vdv("wheel1.az", nil, nil, "Wk").
-- The channel is weighted over the whole run (so the filter has its history),
-- then the window [t0, t1] (inclusive, like run:stats) is measured; a VDV(4h)
-- is extrapolated from the window's duration, its sample count × output_dt.
local core = require "vehsim.core"
local files = require "vehsim.files"
local legacy = require "vehsim.legacy"
local plot_run = require "vehsim.plot_run"
local simulation = require "vehsim.simulation"
local comfort = require("vehsim.comfort").comfort
local report = require "vehsim.report"
local util = require "vehsim.util"
local fail = util.fail

local C = core.comfort
local methods = core.run.methods

local raw_equilibrium = methods.equilibrium
function methods:equilibrium() return simulation.equilibrium_report(raw_equilibrium(self)) end

-- ---- statistics ---------------------------------------------------------------

for _, stat in ipairs { "rms", "min", "max", "mean" } do
  methods[stat] = function(self, name, t0, t1) return self:stats(name, t0, t1)[stat] end
end

-- What this file works out once per run (a run never changes): its channel
-- names as a set, measuring points, axle count, output interval and time
-- channel. A study asks a run for four criteria, each of which would
-- otherwise rebuild these (and copy the whole time channel) every time.
-- Private: what is handed out is a copy.
local memo = setmetatable({}, { __mode = "k" })
local function known(run)
  local m = memo[run]
  if m then return m end
  local names, points, seen, axles = {}, {}, {}, 0
  for _, ch in ipairs(run:channels()) do
    names[ch] = true
    local p = ch:match "^(.-)%.az$"
    if p and p ~= "cg" and not p:match "^wheel%d$" and not seen[p] then
      seen[p] = true
      points[#points + 1] = p
    end
    if ch:match "^axle%d+%.deflection$" then axles = axles + 1 end
  end
  m = { names = names, points = points, axles = axles }
  memo[run] = m
  return m
end

-- Names of the run's measuring points, in the vehicle's order.
function methods:points() return { table.unpack(known(self).points) } end

function methods:axles() return known(self).axles end

function methods:criterion(n, t0, t1)
  local c = legacy.criterion(n, known(self).axles, known(self).points)
  if c.stat == "vdv4h" then return self:vdv4h(c.target, t0, t1) end
  return self:stats(c.channel, t0, t1)[c.stat]
end

-- ---- files ---------------------------------------------------------------------

local function write_columns(path, run, names, sep, header)
  local columns = {}
  for i, name in ipairs(names) do columns[i] = run:channel(name) end
  files.write(path, function(f)
    if header then f:write(header(names), "\n") end
    local n, fmt = run:count(), {}
    for i = 1, #names do fmt[i] = "%.10g" end
    local line_fmt = table.concat(fmt, sep) .. "\n"
    local values = {}
    for k = 1, n do
      for i = 1, #columns do values[i] = columns[i][k] end
      f:write(line_fmt:format(table.unpack(values)))
    end
  end)
  return path
end

local function check_path(fn, path)
  if type(path) ~= "string" or path == "" then fail("%s: expected a file name, got %s", fn, type(path)) end
end

-- One header row "time [s],cg.az [m/s^2],...": the unit in brackets after the
-- name keeps the file one header and numbers (pandas, gnuplot's columnhead,
-- spreadsheets and vs.route.load read it as it is; a second header row would
-- turn every column into text).
local function csv_header(names)
  local head = {}
  for i, name in ipairs(names) do
    local unit = plot_run.channel_unit(name)
    head[i] = unit ~= "" and string.format("%s [%s]", name, unit) or name
  end
  return table.concat(head, ",")
end

function methods:csv(path, names)
  check_path("run:csv", path)
  if names ~= nil and type(names) ~= "table" then fail("run:csv: names must be a list of channel names") end
  local list = { table.unpack(names or self:channels()) } -- the caller's table stays as it was
  if list[1] ~= "time" then table.insert(list, 1, "time") end
  names = list
  return write_columns(path, self, names, ",", csv_header)
end

-- Vehsim2d's .rcd file: time, CG vertical acc, CG pitch acc, MP1 acc, MP2 acc,
-- whitespace-separated (thesis §3.13).
function methods:rcd(path)
  check_path("run:rcd", path)
  local points = self:points()
  if #points < 2 then fail("rcd: the vehicle needs two measuring points (MP1, MP2)") end
  local names = { "time", "cg.az", "pitch.acc", points[1] .. ".az", points[2] .. ".az" }
  return write_columns(path, self, names, " ", nil)
end

-- ---- ride comfort (docs/theory/ride-comfort.md) ------------------------------------------

local function has_channel(run, name) return known(run).names[name] == true end

-- target -> channel, default weighting (nil: none known, must be explicit)
local function resolve(run, target, fname)
  if type(target) ~= "string" then
    fail("run:%s: target must be a string (\"cg\", \"pitch\", a measuring point or a channel), got %s",
         fname, type(target))
  end
  if target == "cg" or target == "cg.az" then return "cg.az", "Wb" end
  if target == "pitch" or target == "pitch.acc" then return "pitch.acc", "We" end
  for _, p in ipairs(known(run).points) do
    if target == p or target == p .. ".az" then return p .. ".az", "Wb" end
  end
  if has_channel(run, target) then return target, nil end
  local points = table.concat(run:points(), ", ")
  fail("run:%s: unknown target '%s' (use \"cg\", \"pitch\", a measuring point (%s) or a channel of run:channels())",
       fname, target, points)
end

-- (target, t0, t1, w) or (target, { t0 =, t1 =, weighting =, exposure = })
local function arguments(fname, target, a, b, c)
  if type(a) == "table" then
    util.check_options("run:" .. fname, a, { t0 = true, t1 = true, weighting = true, exposure = true })
    return target, a.t0, a.t1, a.weighting, a.exposure
  end
  return target, a, b, c, nil
end

local function check_time(fname, name, v)
  if v ~= nil and type(v) ~= "number" then fail("run:%s: %s must be a number (s), got %s", fname, name, type(v)) end
end

-- the output interval and the time channel (read only: never handed out)
local function run_dt(run)
  local m = known(run)
  if not m.time then m.time = run:channel "time" end
  local t = m.time
  if #t < 2 then fail("run has %d output instant(s): too few for ride comfort", #t) end
  return (t[#t] - t[1]) / (#t - 1), t
end

-- The weighted channel of a target over the whole run, its dt and time.
local function weighted(run, fname, target, w)
  local channel, default = resolve(run, target, fname)
  if w == nil then w = default end
  if w == nil then
    fail("run:%s: give a weighting for channel '%s' (Wb, Wk, Wd, Wc, We, Wj, Wf or \"none\")", fname, channel)
  end
  local dt, time = run_dt(run)
  return C.weight(run:channel(channel), dt, w), dt, time
end

-- The part of a in [t0, t1] (run:stats's rule: inclusive, 1e-9 relative slack).
local function window(fname, a, time, t0, t1)
  check_time(fname, "t0", t0)
  check_time(fname, "t1", t1)
  if t0 == nil and t1 == nil then return a end
  t0, t1 = t0 or -math.huge, t1 or math.huge
  if not (t0 <= t1) then fail("run:%s: window [%g, %g] is empty", fname, t0, t1) end
  local lo, hi = t0 - 1e-9 * math.max(1, math.abs(t0)), t1 + 1e-9 * math.max(1, math.abs(t1))
  local out = {}
  for i = 1, #a do
    if time[i] >= lo and time[i] <= hi then out[#out + 1] = a[i] end
  end
  if #out == 0 then fail("run:%s: no output instant in [%g, %g]", fname, t0, t1) end
  return out
end

local function measured(fname)
  return function(self, target, a, b, c)
    local tg, t0, t1, w = arguments(fname, target, a, b, c)
    local aw, dt, time = weighted(self, fname, tg, w)
    return window(fname, aw, time, t0, t1), dt
  end
end

local function add_measure(name, measure)
  local get = measured(name)
  methods[name] = function(self, target, a, b, c)
    local aw, dt = get(self, target, a, b, c)
    return measure(aw, dt, a)
  end
end

add_measure("vdv", function(aw, dt) return C.vdv(aw, dt) end)
add_measure("rms_weighted", function(aw, dt) return C.rms(aw, dt) end)
add_measure("mtvv", function(aw, dt) return C.mtvv(aw, dt) end)
add_measure("crest", function(aw, dt) return C.crest(aw, dt) end)
add_measure("evdv", function(aw, dt) return C.evdv(aw, dt) end)
add_measure("vdv4h", function(aw, dt, opts)
  return comfort.vdv4h(aw, dt, nil, type(opts) == "table" and opts.exposure or nil) -- aw is weighted
end)

function methods:weighted(target, w)
  return (weighted(self, "weighted", target, w))
end

local function run_spectrum(fname, fn)
  return function(self, channel, opts)
    if opts ~= nil and type(opts) ~= "table" then
      fail("run:%s: options must be a table, got %s", fname, type(opts))
    end
    opts = opts or {}
    local rest = {}
    for k, v in pairs(opts) do
      if k ~= "weighting" and k ~= "t0" and k ~= "t1" then rest[k] = v end
    end
    if type(channel) ~= "string" or not has_channel(self, channel) then
      fail("run:%s: no channel '%s' in this run (see run:channels())", fname, tostring(channel))
    end
    local dt, time = run_dt(self)
    local x = self:channel(channel)
    if opts.weighting then x = C.weight(x, dt, opts.weighting) end
    return fn(window(fname, x, time, opts.t0, opts.t1), dt, rest)
  end
end

methods.spectrum = run_spectrum("spectrum", core.spectrum.amplitude)
methods.psd = run_spectrum("psd", core.spectrum.psd)

function methods:report(opts) return report.of(self, opts, "run:report") end

return methods
