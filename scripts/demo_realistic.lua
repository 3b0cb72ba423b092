-- scripts/demo_realistic.lua — the demo's seven-variable study (thesis §4.2,
-- second run) with the constraints a designer would add. Without them every
-- variable runs to its 0.12 bound (F −70 %): springs at 12 % of their rate
-- put the body's ride frequency near 0.6 Hz (a static deflection of ~0.7 m,
-- far beyond the spring's travel), and dampers at 12 % leave the body
-- bounce and pitch modes with 5 % of critical damping.
--
-- Constraints (from the linear analysis, vs.modes: no simulation, ~0.1 ms):
--   ride frequency   the bounce and pitch frequencies of the body on its
--                    springs alone (the dampers taken out) >= 1.0 Hz, i.e.
--                    a static deflection g/(2πf)² <= 0.25 m; the baseline
--                    has 1.24 and 1.27 Hz;
--   body damping     the damping ratio of the bounce and pitch modes of the
--                    vehicle as it is >= 0.25 (baseline 0.33 and 0.35).
-- Each is scaled by its limit (g = 1 − value/limit), as the limit form of a
-- study's constraints is (docs/optimisation.md).
-- Used by scripts/optimise_demo.lua ("7r") and bench/bench_vehicle_studies.lua.
local M = {}

M.ride_frequency_min = 1.0 -- Hz
M.damping_min = 0.25       -- fraction of critical

local springs = { 12, 13, 14, 15, 16, 17, 75, 76, 77, 78, 79, 80 }

function M.variables()
  local vars = { { links = springs, min = 0.12, max = 5, name = "X1 springs" } }
  for i = 1, 6 do
    vars[i + 1] = { links = { 23 + i, 86 + i }, min = 0.12, max = 5, name = "X" .. (i + 1) .. " damper c" .. i }
  end
  return vars
end

-- The design at x: every linked parameter = baseline × X (thesis 2.54).
local function design(vehicle, vars, x, damper_factor)
  local v = vehicle:copy()
  for k, var in ipairs(vars) do
    local factor = x[k]
    if k > 1 and damper_factor then factor = damper_factor end
    for _, n in ipairs(var.links) do v:set(n, vehicle:get(n) * factor) end
  end
  return v
end

local function body_modes(v)
  local out = {}
  for _, m in ipairs(vs.modes(v)) do
    if m.name == "bounce" or m.name == "pitch" then out[m.name] = m end
  end
  return out
end

-- Ride frequency (Hz, the lower of bounce and pitch on the springs alone)
-- and body damping (the lower damping ratio of bounce and pitch) at x.
function M.measures(vehicle, vars, x)
  local undamped = body_modes(design(vehicle, vars, x, 1e-6))
  local damped = body_modes(design(vehicle, vars, x))
  local f = math.min(undamped.bounce.frequency, undamped.pitch.frequency)
  local z = math.min(damped.bounce and damped.bounce.damping or 1, damped.pitch and damped.pitch.damping or 1)
  return f, z
end

function M.study(vehicle)
  local vars = M.variables()
  return {
    vehicle = vehicle, variables = vars,
    scenarios = { { route = "belgian_paving", speed = 30, name = "belgian30" } },
    criteria = { { numbers = { 1, 2, 3, 4 }, weight = 0.25, abs = true } },
    constraints = {
      { function(_, x) local f = M.measures(vehicle, vars, x) return 1 - f / M.ride_frequency_min end,
        name = "ride frequency >= 1 Hz" },
      { function(_, x) local _, z = M.measures(vehicle, vars, x) return 1 - z / M.damping_min end,
        name = "body damping >= 0.25" },
    },
  }
end

return M
