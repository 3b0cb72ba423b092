-- vehsim.linear — the vehicle linearised at its static equilibrium: ride frequencies and
-- damping, frequency responses to the road, and spectral ride values (docs/linear.md).
--
--   vs.linearise(v [, { equilibrium =, wheel_equation =, damping = "mean"|"compression"|"rebound" }])
--     -> lin { a, b_height, b_rate, c, d_height, d_rate (tables of rows), states, inputs,
--              outputs, y0, contact_x, kinks (springs, bump stops, tyres sitting on a break
--              point of their characteristic) }; lin:modes(), lin:frf(opts), lin:ride_spectrum(opts)
--   vs.modes(v | lin [, opts]) -> list of { frequency, damped_frequency, damping, name, shape,
--              phase, dominant, eigenvalue }, .overdamped = { { rate, time_constant, ... } }
--   vs.frf(v | lin, { speed = km/h, output = "cg.az", frequencies = {...} | { from, to, count } })
--     -> { frequency, amplitude, phase (deg), real, imag, output, speed }
--   vs.ride_spectrum(v | lin, { speed = km/h, road = "C" | { gd =, w = 2, n0 = 0.1 } | route,
--              output = "cg.az", weighting = "Wb", duration = 14400 s, count = 512 })
--     -> { frequency, psd, rms, vdv_estimate, duration, band, ... }
-- The linearisation options may also be given to vs.modes / vs.frf / vs.ride_spectrum
-- when they are handed a vehicle.
local core = require "vehsim.core"
local C = core.linear

local M = {}

local Linear = {}
Linear.__index = Linear

local LINEARISE_KEYS = { equilibrium = true, wheel_equation = true, damping = true }

local util = require "vehsim.util"
local fail = util.fail -- at the user's line

local type_name = util.type_name

local function check_keys(fn, opts, known)
  local all = {}
  for n in pairs(known) do all[n] = true end
  for n in pairs(LINEARISE_KEYS) do all[n] = true end
  util.check_options(fn, opts, all)
end

function M.linearise(v, opts)
  if not util.is(v, "vehicle") then
    fail("vs.linearise: expects a vehicle, got %s", type_name(v))
  end
  if opts ~= nil and type(opts) ~= "table" then fail("vs.linearise: options must be a table") end
  local lin = C.linearise(v, opts)
  local t = lin:matrices()
  t.core = lin
  t.dofs = lin:dofs()
  t.inputs = {}
  for i = 1, #t.contact_x do t.inputs[i] = "road" .. i .. ".height" end
  for i = 1, #t.contact_x do t.inputs[#t.contact_x + i] = "road" .. i .. ".rate" end
  t.vehicle = v.name
  t.options = {}
  for k in pairs(LINEARISE_KEYS) do t.options[k] = opts and opts[k] end
  return setmetatable(t, Linear)
end

-- A linearisation from the first argument: given, or made from a vehicle with the
-- linearisation options among opts.
local function linear_of(fn, x, opts)
  if getmetatable(x) == Linear then return x end
  if not util.is(x, "vehicle") then
    fail("%s: expects a vehicle or a linearisation (vs.linearise), got %s", fn, type_name(x))
  end
  local lo = {}
  for k in pairs(LINEARISE_KEYS) do lo[k] = opts[k] end
  return M.linearise(x, lo)
end

-- ---- modes ------------------------------------------------------------------------------

local function dof_name(dofs, k)
  if k == 1 then return "bounce" elseif k == 2 then return "pitch" end
  return "wheel hop " .. (k - 2)
end

local Modes = {}
Modes.__index = Modes

local function keyed(dofs, values)
  local t = {}
  for k, name in ipairs(dofs) do t[name] = values[k] end
  return t
end

local function make_mode(lin, m, used)
  local name = dof_name(lin.dofs, m.dominant)
  used[name] = (used[name] or 0) + 1
  if used[name] > 1 then name = name .. " (" .. used[name] .. ")" end
  -- signed real shape: the magnitude with the sign of its in-phase part
  local signed = {}
  for k = 1, #m.shape do
    signed[k] = math.cos(math.rad(m.phase[k])) < 0 and -m.shape[k] or m.shape[k]
  end
  return {
    name = name, frequency = m.frequency, damped_frequency = m.damped_frequency,
    damping = m.damping, eigenvalue = { re = m.re, im = m.im },
    dominant = lin.dofs[m.dominant], shape = keyed(lin.dofs, signed),
    magnitude = keyed(lin.dofs, m.shape), phase = keyed(lin.dofs, m.phase),
  }
end

function Modes.__tostring(ms)
  local dofs = ms.dofs
  local head = { string.format("  %-14s %9s %9s %8s", "mode", "f (Hz)", "fd (Hz)", "damping") }
  for _, d in ipairs(dofs) do head[#head + 1] = string.format(" %11s", d) end
  local lines = { string.format("modes of %s (linearised at equilibrium, damping %s)", ms.vehicle or "vehicle",
                                ms.damping or "mean"), table.concat(head) }
  for _, m in ipairs(ms) do
    local row = { string.format("  %-14s %9.4f %9.4f %8.4f", m.name, m.frequency, m.damped_frequency, m.damping) }
    for _, d in ipairs(dofs) do row[#row + 1] = string.format(" %11.4g", m.shape[d]) end
    lines[#lines + 1] = table.concat(row)
  end
  for _, m in ipairs(ms.overdamped) do
    lines[#lines + 1] = string.format("  overdamped (%s): rate %.4g 1/s, time constant %.4g s",
                                      m.name, m.rate, m.time_constant)
  end
  for _, k in ipairs(ms.kinks or {}) do
    lines[#lines + 1] = "  note: " .. k .. " (linearised with their mean on the point, one side's slope off it)"
  end
  return table.concat(lines, "\n")
end

local MODE_KEYS = {}

local function modes(x, opts)
  opts = opts or {}
  if type(opts) ~= "table" then fail("vs.modes: options must be a table") end
  check_keys("vs.modes", opts, MODE_KEYS)
  local lin = linear_of("vs.modes", x, opts)
  local osc, real = lin.core:modes()
  local used = {}
  local out = { dofs = lin.dofs, vehicle = lin.vehicle, damping = lin.options.damping, overdamped = {},
                kinks = lin.kinks }
  for i, m in ipairs(osc) do out[i] = make_mode(lin, m, used) end
  for i, m in ipairs(real) do
    local md = make_mode(lin, m, {})
    md.rate, md.time_constant = m.re, m.re ~= 0 and -1 / m.re or math.huge
    md.frequency, md.damped_frequency, md.damping = nil, nil, nil
    out.overdamped[i] = md
  end
  return setmetatable(out, Modes)
end

function M.modes(x, opts) return modes(x, opts) end
function Linear:modes(opts) return modes(self, opts) end

-- ---- frequency response ----------------------------------------------------------------------

local function frequency_list(fn, spec)
  spec = spec or { from = 0.1, to = 30, count = 200 }
  if type(spec) ~= "table" then fail("%s: frequencies must be a list or { from =, to =, count = }", fn) end
  if spec.from or spec.to or spec.count then
    local a, b, n = spec.from or 0.1, spec.to or 30, spec.count or 200
    if type(a) ~= "number" or type(b) ~= "number" or not (a > 0 and b > a) then
      fail("%s: frequencies from = %s, to = %s must be numbers with 0 < from < to", fn,
           tostring(a), tostring(b))
    end
    if math.type(n) ~= "integer" or n < 2 then fail("%s: frequencies count = %s must be an integer >= 2", fn, tostring(n)) end
    local f = {}
    for k = 1, n do f[k] = a * (b / a) ^ ((k - 1) / (n - 1)) end -- log-spaced
    return f
  end
  if #spec == 0 then fail("%s: frequencies is empty", fn) end
  return spec
end

local function speed_ms(fn, opts)
  local s = opts.speed
  if type(s) ~= "number" or not (s > 0) then
    fail("%s: speed = %s km/h must be a number > 0", fn, tostring(s))
  end
  return s / 3.6
end

local FRF_KEYS = { speed = true, output = true, frequencies = true }

local function frf(x, opts)
  if type(opts) ~= "table" then fail("vs.frf: expects options { speed =, output =, frequencies = }") end
  check_keys("vs.frf", opts, FRF_KEYS)
  local lin = linear_of("vs.frf", x, opts)
  local v = speed_ms("vs.frf", opts)
  local output = opts.output or "cg.az"
  local f = frequency_list("vs.frf", opts.frequencies)
  local ok, re, im = pcall(lin.core.frf, lin.core, output, v, f)
  if not ok then error(re, 0) end
  local amp, ph = {}, {}
  for k = 1, #f do
    amp[k] = math.sqrt(re[k] ^ 2 + im[k] ^ 2)
    ph[k] = math.deg(math.atan(im[k], re[k]))
  end
  return { frequency = f, amplitude = amp, phase = ph, real = re, imag = im, output = output,
           speed = opts.speed, vehicle = lin.vehicle }
end

function M.frf(x, opts) return frf(x, opts) end
function Linear:frf(opts) return frf(self, opts) end

-- ---- spectral ride values -----------------------------------------------------------------------

-- Routes are immutable: their PSDs are kept while the route lives (weak keys).
local route_psds = setmetatable({}, { __mode = "k" })

-- A road's displacement PSD for core.linear: ISO 8608 by class or parameters, or a
-- route's own PSD by Welch over heights sampled every dx (opts.dx, 0.05 m).
local function road_psd(road, opts)
  if type(road) == "string" then
    local ok, gd = pcall(C.class_gd, road)
    if not ok then fail("vs.ride_spectrum: road = \"%s\": an ISO 8608 class is A..H", road) end
    return { gd = gd, n0 = 0.1, w = 2 }, "ISO 8608 class " .. road:upper()
  end
  if util.is(road, "route") then
    local dx = opts.dx or 0.05
    local key = tostring(dx) .. "|" .. tostring(opts.welch and table.concat({ opts.welch.segment or "",
      opts.welch.overlap or "", opts.welch.window or "", opts.welch.detrend or "" }, ","))
    local cached = route_psds[road] and route_psds[road][key]
    if cached then return cached[1], cached[2] end
    local x0, x1 = road:start(), road:finish()
    local h = {}
    for k = 0, math.floor((x1 - x0) / dx) do h[#h + 1] = road:height(x0 + k * dx) end
    if #h < 64 then fail("vs.ride_spectrum: the route is too short for a PSD (%d samples at dx = %g m)", #h, dx) end
    local psd = core.spectrum.psd(h, dx, opts.welch)
    local result = { { n = psd.f, g = psd.value }, string.format("route PSD (Welch, %d averages)", psd.averages) }
    route_psds[road] = route_psds[road] or {}
    route_psds[road][key] = result
    return result[1], result[2]
  end
  if type(road) == "table" then
    if road.class then return road_psd(road.class, opts) end
    if type(road.gd) ~= "number" then
      fail("vs.ride_spectrum: road must be an ISO 8608 class \"A\"..\"H\", { gd =, w = 2, n0 = 0.1 } or a route")
    end
    return { gd = road.gd, w = road.w or 2, n0 = road.n0 or 0.1 },
           string.format("G_d(n0) = %g m^3, w = %g", road.gd, road.w or 2)
  end
  fail("vs.ride_spectrum: road must be an ISO 8608 class \"A\"..\"H\", { gd =, w = 2, n0 = 0.1 } or a route, got %s", type_name(road))
end

local RideSpectrum = {}
RideSpectrum.__index = RideSpectrum
function RideSpectrum.__tostring(r)
  return string.format("ride spectrum of %s at %g km/h over %s: %s-weighted r.m.s. %.4g, eVDV %.4g over %g s",
                       r.output, r.speed, r.road, r.weighting, r.rms, r.vdv_estimate, r.duration)
end

local RIDE_KEYS = { speed = true, road = true, output = true, weighting = true, duration = true,
                    count = true, band = true, dx = true, welch = true }

-- The default weighting: Wb for a vertical acceleration, We for pitch, none otherwise.
local function default_weighting(output)
  if output:match "%.az$" then return "Wb" end
  if output == "pitch.acc" then return "We" end
  return "none"
end

local function ride_spectrum(x, opts)
  if type(opts) ~= "table" then fail("vs.ride_spectrum: expects options { speed =, road =, output = }") end
  check_keys("vs.ride_spectrum", opts, RIDE_KEYS)
  local lin = linear_of("vs.ride_spectrum", x, opts)
  local v = speed_ms("vs.ride_spectrum", opts)
  if opts.road == nil then fail("vs.ride_spectrum: road is missing (\"A\"..\"H\", { gd = }, or a route)") end
  local psd, road_text = road_psd(opts.road, opts)
  local output = opts.output or "cg.az"
  local weighting = opts.weighting or default_weighting(output)
  local band = opts.band or { 0.011, 2.83 }
  local duration = opts.duration or 14400
  if type(duration) ~= "number" or not (duration > 0) then
    fail("vs.ride_spectrum: duration = %s s must be a number > 0", tostring(duration))
  end
  local ok, f, s, rms = pcall(lin.core.ride, lin.core, output, v, psd, weighting, band[1], band[2], opts.count)
  if not ok then error(f, 0) end
  return setmetatable({
    frequency = f, psd = s, rms = rms, vdv_estimate = C.evdv(rms, duration), duration = duration,
    output = output, weighting = weighting, speed = opts.speed, road = road_text,
    band = { band[1] * v, band[2] * v }, vehicle = lin.vehicle,
  }, RideSpectrum)
end

function M.ride_spectrum(x, opts) return ride_spectrum(x, opts) end
function Linear:ride_spectrum(opts) return ride_spectrum(self, opts) end

M.Linear = Linear
return M
