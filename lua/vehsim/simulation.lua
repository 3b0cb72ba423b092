-- vehsim.simulation — vs.simulate, vs.equilibrium (the methods of runs are in run.lua).
--
-- local run = vs.simulate(vehicle, route, { speed = 30 (km/h), dt = 0.001,
--     output_dt = 0.01, t_end = until the last axle has crossed the route (25 s without one),
--     tyre = "point", equilibrium = "equal_springs_reset_bumpstops",
--     initial = { q = {...}, qd = {...} } })
-- vs.equilibrium(vehicle [, option [, route]]) -> report (prints as a table)
-- vs.simulate_many{ {vehicle, route, opts}, ... } -> runs, errors (in parallel)
-- vs.workers([n])
local core = require "vehsim.core"
local progress = require "vehsim.progress"
local util = require "vehsim.util"
local fail = util.fail

local M = {}
local simulate_shared -- below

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
M.equilibrium_report = as_report -- for run:equilibrium (run.lua)

-- ---- the static point against the characteristics' data -----------------------
-- A characteristic is six points; beyond x1..x6 it goes on with its end slope,
-- which no data supports. A static equilibrium there is said on stderr, once
-- per vehicle name, axle and component, naming them, the deflection and the
-- data's range (a component carrying no force, a bump stop in its clearance
-- or an absent one, is not read at all). A tyre squashed by its radius or more puts the wheel
-- centre at the road: no static state, refused.
local STATIC = {
  { name = "spring", deflection = "spring_deflection", force = "spring_force", path = "spring" },
  { name = "bump stop", deflection = "bumpstop_deflection", force = "bumpstop_force", path = "bumpstop" },
  { name = "tyre", deflection = "tyre_deflection", force = "wheel_force", path = "tyre.stiffness" },
}
local warned_static = {}
local function check_static(fn, vehicle, eq)
  if eq.option == "none" then return end -- a prescribed start, not an equilibrium
  for i, a in ipairs(eq.axles) do
    local axle = "axle" .. i
    local radius = vehicle:get(axle .. ".tyre.radius")
    if -a.tyre_deflection >= radius then
      fail("%s: %q %s: the static tyre deflection %.4g m reaches the tyre's radius %.4g m (the wheel " ..
           "centre at the road): no static state; check the tyre's stiffness and count", fn, vehicle.name,
           axle, a.tyre_deflection, radius)
    end
    for _, c in ipairs(STATIC) do
      local x = a[c.deflection]
      if a[c.force] ~= 0 then
        local lo, hi = vehicle:get(axle .. "." .. c.path .. ".x1"), vehicle:get(axle .. "." .. c.path .. ".x6")
        if x < lo or x > hi then
          local message = string.format("%swarning: %s: %q %s %s: the static deflection %.4g m is beyond " ..
                                        "its characteristic's data [%.4g, %.4g] m (extrapolated with the end " ..
                                        "slope)\n", util.where(), fn, vehicle.name, axle, c.name, x, lo, hi)
          -- once per vehicle and component: a study's thousand variants of it say it once
          local key = string.format("%q %s %s", vehicle.name, axle, c.name)
          if not warned_static[key] then
            warned_static[key] = true
            progress.write(message) -- clears a live progress line first
          end
        end
      end
    end
  end
end

function M.equilibrium(vehicle, option, route)
  local report = as_report(core.run.equilibrium(vehicle, option, route))
  check_static("vs.equilibrium", vehicle, report)
  return report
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
  progress.write(message) -- clears a live progress line first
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
  local run, partial = core.run.simulate(vehicle, route, with_t_end("vs.simulate", vehicle, route, opts))
  if run then check_static("vs.simulate", vehicle, run:equilibrium()) end
  return run, partial -- partial: the message of a run cut short (opts.partial)
end

-- ---- simulate_many on the ranks of an MPI job (issue 16) ------------------------

-- Under mpirun every rank calls vs.simulate_many with the same jobs (SPMD).
-- At a script's top level the jobs are shared out (vehsim.distribute's
-- queue) in groups of consecutive jobs, so that jobs alike still form the
-- core's lock-step batches; a group is simulated on one rank's threads and
-- comes back as bytes (core.run.encode: the run bit for bit, or the job's
-- error class and message), and every rank reads every run back: the runs
-- and errors are those of one process. Inside a study (an objective on a
-- worker rank) the ranks serve the study, and simulate_many stays local.
local GROUPS_PER_RANK = 2 -- groups in the queue per rank: balance against batch width

local function encode_results(runs, errors, n)
  local out = {}
  for i = 1, n do
    if runs[i] then
      out[i] = string.pack("<s4", "R" .. core.run.encode(runs[i]))
    else
      local e = errors[i]
      out[i] = string.pack("<s4", "E" .. string.pack("<s4s4", util.class(e) or "", util.message(e)))
    end
  end
  return table.concat(out)
end

local function decode_results(piece, jobs, first, runs, errors)
  local pos, i = 1, first
  while pos <= #piece do
    local item
    item, pos = string.unpack("<s4", piece, pos)
    local job = jobs[i]
    if item:sub(1, 1) == "R" then
      runs[i] = core.run.decode(item:sub(2), job[1], job[2])
    else
      local class, message = string.unpack("<s4s4", item, 2)
      runs[i] = false
      errors[i] = setmetatable({ class = class ~= "" and class or nil, message = message },
                               core.error_metatable)
    end
    i = i + 1
  end
end

-- runs, errors of the shared jobs, or nil when they are not shared (one
-- process, or inside a study)
simulate_shared = function(plain)
  local distribute = require "vehsim.distribute" -- loaded by now (it requires this module)
  local n = #plain
  if distribute.size == 1 or n == 0 then return nil end
  core.run.check_jobs(plain) -- every rank refuses a malformed job as one process does
  local size = math.max(1, math.ceil(n / (GROUPS_PER_RANK * distribute.size)))
  local groups = math.ceil(n / size)
  local pieces = distribute.share("simulate_many", groups, function(g)
    local first, last = (g - 1) * size + 1, math.min(g * size, n)
    local sub = table.move(plain, first, last, 1, {})
    local runs, errors = core.run.simulate_many(sub)
    return encode_results(runs, errors, #sub)
  end)
  if not pieces then return nil end
  local runs, errors = {}, {}
  for g, piece in ipairs(pieces) do decode_results(piece, plain, (g - 1) * size + 1, runs, errors) end
  return runs, errors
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
  local runs, errors = simulate_shared(plain)
  if not runs then runs, errors = core.run.simulate_many(plain) end
  for i, run in ipairs(runs) do
    if run then -- a refused static state fails its job, as a failed simulation does
      local ok, err = pcall(check_static, "vs.simulate_many", plain[i][1], run:equilibrium())
      if not ok then runs[i], errors[i] = false, util.message(err) end
    end
  end
  return runs, errors
end

-- vs.workers() -> the number of worker threads; vs.workers(n) sets it (0: one
-- per processor). The environment variable VEHSIM_WORKERS sets the default.
function M.workers(n)
  if n == nil then return core.run.workers() end
  return core.run.set_workers(n)
end

return M
