-- vehsim.linear_study — spectral scenarios for vs.optimise and vs.sweep: a scenario
-- { spectral = true, road = "C" | { gd =, w =, n0 = } | route | route name, speed = km/h,
--   weight =, name =, duration = 14400 s } is evaluated on the linearised vehicle
-- (vehsim.linear) instead of a simulation, and its "run" answers what objectives ask of
-- runs, from the response spectrum:
--   run:rms(channel)                 √(static² + σ²): the channel's r.m.s. about zero, as a
--                                    simulated run's (σ the spectral r.m.s. of its motion)
--   run:rms_weighted(target [, w])   weighted r.m.s. (targets as run:vdv: "cg" = Wb cg.az,
--                                    "pitch" = We pitch.acc, a point = Wb <point>.az)
--   run:vdv(target [, w])            eVDV = 1.4·a_w·T^¼ over the scenario's duration
--   run:vdv4h(target [, w])          eVDV over 4 h;  run:evdv = run:vdv
--   run:spectrum(target [, w])       the vs.ride_spectrum result
-- Anything else (run:criterion, run:channel, ...) is refused: it needs a simulation.
-- study.lua's hooks: M.scenario (parse_scenarios), M.simulate_many (M.evaluate),
-- M.run (one scenario's run, either kind) and M.skip (Best:compare, which simulates).
local linear = require "vehsim.linear"
local core = require "vehsim.core"
local util = require "vehsim.util"
local simulation = require "vehsim.simulation"

local M = {}

local SpectralRun = {}
SpectralRun.__index = function(_, key)
  local m = rawget(SpectralRun, key)
  if m then return m end
  return function()
    error(string.format("a spectral scenario has no run:%s (it needs a simulation: use a scenario "
                        .. "with a route instead)", tostring(key)), 2)
  end
end
SpectralRun.__name = "vehsim.spectral_run"
function SpectralRun.__tostring(r)
  return string.format("spectral run: %s, %g km/h over %s", r.vehicle or "vehicle", r.speed, r.road_text)
end

local TARGETS = { cg = { "cg.az", "Wb" }, pitch = { "pitch.acc", "We" } }

local function target_of(run, target, w)
  local t = TARGETS[target]
  if t then return t[1], w or t[2] end
  for _, name in ipairs(run.linear.outputs) do
    if name == target .. ".az" then return name, w or "Wb" end
  end
  return target, w
end

function SpectralRun:spectrum(target, w)
  local output, weighting = target_of(self, target, w)
  local key = output .. "|" .. tostring(weighting)
  if not self.cache[key] then
    self.cache[key] = linear.ride_spectrum(self.linear, { speed = self.speed, road = self.road, output = output,
                                                          weighting = weighting, duration = self.duration })
  end
  return self.cache[key]
end

function SpectralRun:rms_weighted(target, w) return self:spectrum(target, w).rms end
function SpectralRun:vdv(target, w) return self:spectrum(target, w).vdv_estimate end
SpectralRun.evdv = SpectralRun.vdv
function SpectralRun:vdv4h(target, w) return 1.4 * self:spectrum(target, w).rms * 14400 ^ 0.25 end

function SpectralRun:rms(channel)
  local sigma = self:spectrum(channel, "none").rms
  for k, name in ipairs(self.linear.outputs) do
    if name == channel then return math.sqrt(self.linear.y0[k] ^ 2 + sigma ^ 2) end
  end
  return sigma
end

-- The study's scenario record from a spectral scenario table (the same fields as a
-- simulated one: name, route, speed, weight, options). options holds only plain values
-- (it goes into the manifest and the checkpoint's identity); route is the road for the
-- identity hash: the route itself, or a stand-in whose points are the PSD's parameters.
local FIELDS = { spectral = true, road = true, speed = true, weight = true, name = true, duration = true,
                 damping = true }

function M.scenario(s, where, study, fail, names)
  for k in pairs(s) do
    if not FIELDS[k] then
      fail("%s: unknown field '%s' (a spectral scenario has spectral, road, speed, weight, name, "
           .. "duration, damping)", where, tostring(k))
    end
  end
  if type(s.speed) ~= "number" or s.speed <= 0 then fail("%s.speed must be a speed in km/h > 0", where) end
  local weight = s.weight or 1
  if type(weight) ~= "number" or weight ~= weight then fail("%s.weight must be a number", where) end
  local road, road_id, label = s.road, nil, nil
  if type(road) == "string" and #road > 1 then road = package.loaded.vehsim.route.named(road) end -- init.lua's
  local is_route = util.is(road, "route")
  if is_route then
    road_id, label = "route", type(s.road) == "string" and s.road or "route"
  elseif type(road) == "string" then
    local ok, gd = pcall(core.linear.class_gd, road)
    if not ok then fail("%s.road = \"%s\": an ISO 8608 class is A..H", where, road) end
    road_id, label = { gd = gd, w = 2, n0 = 0.1 }, "class " .. road:upper()
  elseif type(road) == "table" and type(road.gd) == "number" then
    road_id, label = { gd = road.gd, w = road.w or 2, n0 = road.n0 or 0.1 }, "G_d " .. road.gd
  else
    fail("%s.road must be an ISO 8608 class \"A\"..\"H\", { gd =, w =, n0 = }, a route or a route name", where)
  end
  local stand_in = is_route and road or {
    points = function() return { road_id.gd, road_id.w, road_id.n0 }, { 0, 0, 0 } end,
  }
  local options = { spectral = true, speed = s.speed, road = road_id, duration = s.duration or 14400,
                    equilibrium = study.equilibrium, damping = s.damping }
  local name = s.name or string.format("spectral %s %g km/h", label, s.speed)
  if names[name] then fail("%s: name '%s' is used twice", where, name) end
  names[name] = true
  return { name = name, route = stand_in,
           road = road, spectral = true, speed = s.speed, weight = weight, options = options }
end

-- A spectral run of vehicle v for a job { v, route, options } made by M.scenario.
local function spectral_run(v, route, o)
  local lin = linear.linearise(v, { equilibrium = o.equilibrium, damping = o.damping })
  local road = o.road == "route" and route or o.road
  return setmetatable({ linear = lin, speed = o.speed, road = road, duration = o.duration, cache = {},
                        vehicle = v.name, road_text = o.road == "route" and "a route" or "ISO 8608 PSD",
                        spectral = true }, SpectralRun)
end

-- vs.simulate_many for a study's jobs: the spectral ones evaluated here (in order),
-- the rest simulated in one parallel batch. Same returns: runs, errors.
function M.simulate_many(jobs)
  local sim, where = {}, {}
  local runs, errors = {}, {}
  for i, job in ipairs(jobs) do
    if type(job[3]) == "table" and job[3].spectral then
      local ok, r = pcall(spectral_run, job[1], job[2], job[3])
      if ok then runs[i] = r else runs[i], errors[i] = false, r end
    else
      sim[#sim + 1] = job
      where[#sim] = i
    end
  end
  if #sim > 0 then
    local r, e = simulation.simulate_many(sim)
    for k, i in ipairs(where) do runs[i], errors[i] = r[k], e[k] end
  end
  return runs, errors
end

-- The run of vehicle v in a study's scenario s: simulated, or spectral.
function M.run(v, s)
  if s.spectral then return spectral_run(v, s.route, s.options) end
  return simulation.simulate(v, s.route, s.options)
end

-- Scenarios that Best:compare cannot simulate (no Table 4.3 report for them).
function M.skip(s) return s.spectral == true end

return M
