-- vehsim.comfort — ride comfort (docs/theory/ride-comfort.md) on plain data and on runs.
--
-- On plain data (w: "Wb", "Wk", "Wd", "Wc", "We", "Wj", "Wf", or nil / "none"):
--   vs.comfort.weight(samples, dt, w)           -> weighted samples (exact W(f), FFT)
--   vs.comfort.rms(samples, dt, w), .vdv, .crest, .peak
--   vs.comfort.mtvv(samples, dt, w [, { tau = 1, integration = "exponential"|"linear" }])
--   vs.comfort.running_rms(samples, dt, w [, opts]) -> array
--   vs.comfort.evdv(samples, dt, w)  or  vs.comfort.evdv(rms, duration)   1.4·a_w·T^¼
--   vs.comfort.vdv4h(samples, dt, w [, t0 = 14400])  VDV extrapolated from T = #samples·dt
--   vs.comfort.vdv_exposure(vdv, t1 [, t0 = 14400])  VDV·(t0/t1)^¼
--   vs.comfort.combine{ v1, v2, ... }          (Σ vᵢ⁴)^¼
--   vs.comfort.response(w, f) -> |W(f)|, arg W(f) (rad);  vs.comfort.weightings()
--   vs.spectrum.amplitude(samples, dt [, { window = "none"|"hann", detrend = "none"|"mean" }])
--   vs.spectrum.psd(samples, dt [, { segment = n, overlap = 0.5, window = "hann", detrend = "mean" }])
--     -> { f = {...}, value = {...}, df =, enbw =, segment =, overlap =, averages =, window = }
--
-- On runs (methods added to every run):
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

local C = core.comfort
local comfort = {}
for k, f in pairs(C) do comfort[k] = f end

local FOUR_HOURS = 14400

function comfort.vdv4h(samples, dt, w, t0)
  local v = C.vdv(samples, dt, w)
  return C.vdv_exposure(v, #samples * dt, t0 or FOUR_HOURS)
end

local spectrum = {}
for k, f in pairs(core.spectrum) do spectrum[k] = f end

-- ---- run methods ------------------------------------------------------------------

local methods = core.run.methods

-- error at the user's level (outside this module)
local function fail(fmt, ...)
  local level = 1
  while true do
    local info = debug.getinfo(level + 1, "S")
    if not info or not info.source:match "vehsim/comfort%.lua$" then break end
    level = level + 1
  end
  error(string.format(fmt, ...), level)
end

local function has_channel(run, name)
  for _, ch in ipairs(run:channels()) do
    if ch == name then return true end
  end
  return false
end

-- target -> channel, default weighting (nil: none known, must be explicit)
local function resolve(run, target, fname)
  if type(target) ~= "string" then
    fail("run:%s: target must be a string (\"cg\", \"pitch\", a measuring point or a channel), got %s",
         fname, type(target))
  end
  if target == "cg" or target == "cg.az" then return "cg.az", "Wb" end
  if target == "pitch" or target == "pitch.acc" then return "pitch.acc", "We" end
  for _, p in ipairs(run:points()) do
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
    local known = { t0 = true, t1 = true, weighting = true, exposure = true }
    for k in pairs(a) do
      if not known[k] then fail("run:%s: unknown option '%s' (options: t0, t1, weighting, exposure)", fname, tostring(k)) end
    end
    return target, a.t0, a.t1, a.weighting, a.exposure
  end
  return target, a, b, c, nil
end

local function check_time(fname, name, v)
  if v ~= nil and type(v) ~= "number" then fail("run:%s: %s must be a number (s), got %s", fname, name, type(v)) end
end

local function run_dt(run)
  local t = run:channel "time"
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
  local exposure = type(opts) == "table" and opts.exposure or FOUR_HOURS
  return C.vdv_exposure(C.vdv(aw, dt), #aw * dt, exposure)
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

return { comfort = comfort, spectrum = spectrum }
