-- vehsim.simulation — vs.simulate, vs.equilibrium, and the Lua methods of runs.
--
-- local run = vs.simulate(vehicle, route, { speed = 30 (km/h), dt = 0.001,
--     output_dt = 0.01, t_end = until the last axle has crossed the route (25 s without one),
--     tyre = "point", equilibrium = "equal_springs_reset_bumpstops",
--     initial = { q = {...}, qd = {...} } })
-- run:channel "cg.az", run:rms "cg.az", run:min(name, t0, t1), run:max, run:mean
-- run:criterion(n)          the thesis's criterion n (1-172, docs/legacy-numbers.md)
-- run:csv(path [, names])   channels as CSV (all by default), written atomically
-- run:rcd(path)             the thesis's ride-comfort file: time, CG acc, pitch acc, MP1, MP2
-- run:summary(), run:equilibrium()
-- vs.equilibrium(vehicle [, option [, route]]) -> report (prints as a table)
-- vs.simulate_many{ {vehicle, route, opts}, ... } -> runs, errors (in parallel)
-- vs.workers([n])
local core = require "vehsim.core"
local files = require "vehsim.files"
local legacy = require "vehsim.legacy"
local util = require "vehsim.util"
local fail = util.fail

local M = {}
local methods = core.run.methods

-- ---- equilibrium reports ----------------------------------------------------

local Report = {}
Report.__index = Report

local function row(label, fmt, values)
  local cells = {}
  for i, v in ipairs(values) do cells[i] = string.format(fmt, v) end
  return string.format("  %-26s%s", label, table.concat(cells))
end

function Report.__tostring(r)
  local lines = {
    string.format("equilibrium (%s): %s, %d iterations, residual %.2g m/s²%s", r.option, r.method,
                  r.iterations, r.residual,
                  r.settling_time > 0 and string.format(", settled %.1f s first", r.settling_time) or ""),
  }
  local heads = {}
  for i = 1, #r.axles do heads[i] = string.format("%14s", "axle " .. i) end
  lines[#lines + 1] = string.format("  %-26s%s", "", table.concat(heads))
  local function add(label, key, fmt, scale)
    local values = {}
    for i, a in ipairs(r.axles) do values[i] = a[key] * (scale or 1) end
    lines[#lines + 1] = row(label, fmt, values)
  end
  add("suspension deflection mm", "deflection", "%14.3f", 1e3)
  add("spring initial defl. mm", "spring_initial", "%14.3f", 1e3)
  add("spring deflection mm", "spring_deflection", "%14.3f", 1e3)
  add("spring force N", "spring_force", "%14.1f")
  add("bump-stop deflection mm", "bumpstop_deflection", "%14.3f", 1e3)
  add("bump-stop force N", "bumpstop_force", "%14.1f")
  add("tyre deflection mm", "tyre_deflection", "%14.3f", 1e3)
  add("wheel load N", "wheel_load", "%14.1f")
  lines[#lines + 1] = string.format("  wheel loads %.1f N, total weight %.1f N (difference %.2g N)",
                                    r.total_wheel_load, r.total_weight, r.total_wheel_load - r.total_weight)
  return table.concat(lines, "\n")
end

local function as_report(t) return setmetatable(t, Report) end

function M.equilibrium(vehicle, option, route)
  return as_report(core.run.equilibrium(vehicle, option, route))
end

-- ---- how long a run lasts ------------------------------------------------------

local defaults = core.run.defaults


-- The time for the LAST axle to cross the route at opts.speed (km/h), or nil
-- (no route, or arguments the binding will refuse). At t = 0 the front wheel
-- is at x = 0 and axle i is v:wheel_positions()[i] behind it, so the last
-- axle reaches route:finish() after (finish + wheelbase) / speed.
local function crossing_time(vehicle, route, opts)
  if not (util.is(vehicle, "vehicle") and util.is(route, "route")) then return nil end
  if opts ~= nil and type(opts) ~= "table" then return nil end
  local speed = opts and opts.speed or defaults.speed
  if type(speed) ~= "number" or not (speed > 0) then return nil end
  local behind = vehicle:wheel_positions()
  local t = (route:finish() + behind[#behind]) / (speed / 3.6)
  return t > 0 and t or nil
end

-- The default t_end (vs.simulate, vs.simulate_many and vs.optimise's
-- scenarios): the crossing time rounded up to a whole output interval, so that
-- the last output instant has the last axle past the road's end; nil without a
-- route (the binding's 25 s).
function M.default_t_end(vehicle, route, opts)
  local t = crossing_time(vehicle, route, opts)
  local out = type(opts) == "table" and opts.output_dt or defaults.output_dt
  if not t or type(out) ~= "number" or not (out > 0) then return t end
  return math.ceil(t / out - 1e-9) * out
end

-- An explicit t_end that stops before the last axle has crossed the road is
-- allowed (a look at the start of a road) but said once on stderr, with the
-- distance covered: a VDV over part of a road is easy to mistake for the whole.
local noted = {}
local function note_short_run(fn, vehicle, route, opts)
  local t_end = type(opts) == "table" and opts.t_end
  local t = type(t_end) == "number" and crossing_time(vehicle, route, opts)
  if not t or t_end < 0 or t_end >= t - 1e-9 then return end -- a negative one is refused by the core
  local speed = opts.speed or defaults.speed
  local message = string.format("%snote: %s: t_end = %g s at %g km/h covers %.1f m of the road, which ends " ..
                                "at x = %.1f m; the last axle crosses it at t = %.2f s (leave t_end out for that)\n",
                                util.where(), fn, t_end, speed, speed / 3.6 * t_end, route:finish(), t)
  if noted[message] then return end
  noted[message] = true
  io.stderr:write(message)
end

-- opts with the default t_end filled in (a copy: the caller's table stays as it was)
local function with_t_end(fn, vehicle, route, opts)
  if type(opts) == "table" and opts.t_end ~= nil then
    note_short_run(fn, vehicle, route, opts)
    return opts
  end
  local t_end = M.default_t_end(vehicle, route, opts)
  if not t_end then return opts end
  local out = { t_end = t_end }
  for k, v in pairs(opts or {}) do out[k] = v end
  return out
end

function M.simulate(vehicle, route, opts)
  return core.run.simulate(vehicle, route, with_t_end("vs.simulate", vehicle, route, opts))
end

-- vs.simulate_many{ {vehicle, route, opts}, ... } (or { vehicle =, route =,
-- options = } entries): the runs in parallel on all workers, in order. A job
-- that fails gives false in runs and its message in errors.
function M.simulate_many(jobs)
  if type(jobs) ~= "table" then fail("simulate_many: expected a list of jobs { {vehicle, route, opts}, ... }, got %s", type(jobs)) end
  local plain = {}
  for i, job in ipairs(jobs) do
    if type(job) ~= "table" then fail("simulate_many: job %d must be a table", i) end
    local vehicle, route = job.vehicle or job[1], job.route or job[2] or false
    plain[i] = { vehicle, route, with_t_end("vs.simulate_many", vehicle, route, job.options or job[3]) }
  end
  return core.run.simulate_many(plain)
end

-- vs.workers() -> the number of worker threads; vs.workers(n) sets it (0: one
-- per processor). The environment variable VEHSIM_WORKERS sets the default.
function M.workers(n)
  if n == nil then return core.run.workers() end
  return core.run.set_workers(n)
end

local raw_equilibrium = methods.equilibrium
function methods:equilibrium() return as_report(raw_equilibrium(self)) end

-- ---- statistics ---------------------------------------------------------------

for _, stat in ipairs { "rms", "min", "max", "mean" } do
  methods[stat] = function(self, name, t0, t1) return self:stats(name, t0, t1)[stat] end
end

-- Names of the run's measuring points, in the vehicle's order.
function methods:points()
  local names, seen = {}, {}
  for _, ch in ipairs(self:channels()) do
    local p = ch:match "^(.-)%.az$"
    if p and p ~= "cg" and not p:match "^wheel%d$" and not seen[p] then
      seen[p] = true
      names[#names + 1] = p
    end
  end
  return names
end

function methods:axles()
  local n = 0
  for _, ch in ipairs(self:channels()) do
    if ch:match "^axle%d+%.deflection$" then n = n + 1 end
  end
  return n
end

function methods:criterion(n, t0, t1)
  local c = legacy.criterion(n, self:axles(), self:points())
  if c.stat == "vdv4h" then
    if not self.vdv4h then
      fail("criterion %d (VDV 4 h) needs the ride-comfort module, not available yet", n)
    end
    return self:vdv4h(c.target, t0, t1)
  end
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

function methods:csv(path, names)
  check_path("run:csv", path)
  if names ~= nil and type(names) ~= "table" then fail("run:csv: names must be a list of channel names") end
  local list = { table.unpack(names or self:channels()) } -- the caller's table stays as it was
  if list[1] ~= "time" then table.insert(list, 1, "time") end
  names = list
  return write_columns(path, self, names, ",", function(ns) return table.concat(ns, ",") end)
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

return M
