-- vehsim.constraint — a study's constraints in engineering form, made into
-- the scaled g(runs, x) <= 0 the optimisers see.
--
--   constraints = {
--     { channel = "axle1.deflection", stat = "absmax", max = 0.030 },  -- |travel| <= 30 mm
--     { criterion = 33, max = 110e3, abs = true },                      -- a thesis criterion
--     { channel = "wheel1.force", stat = "min", min = -2e5, scenario = "bump" },
--     function(runs, x) return g end,                                   -- g <= 0 as given
--     { function(runs, x) return g end, name = "..." },
--   }
--
-- A limit constraint is scaled by its limit: max = L gives g = (value − L)/|L|
-- (value/L − 1 for L > 0), min = L gives g = (L − value)/|L|, or divided by
-- `scale` when given (needed for L = 0). So g is the relative excess, O(1)
-- whatever the units: a penalty method's μ·g² then weighs a 1 % excess of a
-- travel in metres and of a force in newtons alike (unscaled, 7 mm too much
-- travel was g = 0.007, μ·g² = 0.5 against F ≈ 17, and LFOPC ended there).
-- Functions are used as given: scale them yourself.
--
-- stat: "max", "min", "absmax" (max |value|), "rms", "mean" of the channel over
-- the run (run:max etc.); criterion = n is run:criterion(n) (abs = true: its
-- magnitude). scenario = name or index picks one scenario; by default every
-- scenario counts and the worst (largest g) is the constraint's value.
local util = require "vehsim.util"
local legacy = require "vehsim.legacy"

local M = {}

local STATS = { max = true, min = true, absmax = true, rms = true, mean = true }
local FIELDS = { channel = true, stat = true, criterion = true, abs = true, max = true, min = true,
                 scale = true, scenario = true, name = true, [1] = true }

local function finite(v) return type(v) == "number" and v == v and math.abs(v) ~= math.huge end

local function measure_fn(c, where, fail)
  if c.channel ~= nil then
    if type(c.channel) ~= "string" or c.channel == "" then
      fail("%s.channel must be a channel name (e.g. \"axle1.deflection\"), got %s", where, tostring(c.channel))
    end
    if c.criterion ~= nil then fail("%s: give channel or criterion, not both", where) end
    if c.abs ~= nil then fail("%s.abs applies to criteria (use stat = \"absmax\" for a channel)", where) end
    if not STATS[c.stat] then
      fail("%s.stat = %s: one of max, min, absmax, rms, mean", where, c.stat == nil and "nil" or ("'" .. tostring(c.stat) .. "'"))
    end
    local channel, stat = c.channel, c.stat
    return function(run)
      local s = run:stats(channel)
      if stat == "absmax" then return math.max(math.abs(s.max), math.abs(s.min)) end
      return s[stat]
    end, string.format("%s %s", stat, channel)
  end
  if c.criterion ~= nil then
    local n = c.criterion
    if math.type(n) ~= "integer" or n < 1 or n > legacy.count then
      fail("%s.criterion = %s: criteria run from 1 to %d", where, tostring(n), legacy.count)
    end
    if c.stat ~= nil then fail("%s.stat applies to channels, not criteria", where) end
    local abs = c.abs
    return function(run)
      local value = run:criterion(n)
      return abs and math.abs(value) or value
    end, string.format("%scriterion %d", abs and "|" or "", n) .. (abs and "|" or "")
  end
  fail("%s: give channel = \"...\" (with stat =) or criterion = n, and max = or min =, " ..
       "or a function of the runs", where)
end

-- The scenarios a constraint looks at: one (by name or index) or all.
local function scenario_indices(c, where, scenarios, fail)
  if c.scenario == nil then
    local all = {}
    for k = 1, #scenarios do all[k] = k end
    return all
  end
  for k, s in ipairs(scenarios) do
    if c.scenario == k or c.scenario == s.name then return { k } end
  end
  local names = {}
  for k, s in ipairs(scenarios) do names[k] = s.name end
  fail("%s.scenario = %s: no such scenario (give an index 1-%d or a name: %s)", where,
       type(c.scenario) == "string" and "'" .. c.scenario .. "'" or tostring(c.scenario), #scenarios,
       table.concat(names, ", "))
end

local function limit_constraint(c, where, scenarios, fail)
  for k in pairs(c) do
    if not FIELDS[k] or k == 1 then
      fail("%s: unknown field '%s' (fields: abs, channel, criterion, max, min, name, scale, scenario, stat)",
           where, tostring(k))
    end
  end
  local measure, what = measure_fn(c, where, fail)
  if (c.max == nil) == (c.min == nil) then
    fail("%s: give max = limit or min = limit (one of them; two limits are two constraints)", where)
  end
  local sense = c.max ~= nil and "max" or "min"
  local limit = c[sense]
  if not finite(limit) then fail("%s.%s must be a finite number, got %s", where, sense, tostring(limit)) end
  local scale = c.scale
  if scale ~= nil and not (finite(scale) and scale > 0) then
    fail("%s.scale must be a finite number > 0, got %s", where, tostring(scale))
  end
  if scale == nil then
    if limit == 0 then
      fail("%s.%s = 0 cannot scale the constraint: give scale = a typical magnitude", where, sense)
    end
    scale = math.abs(limit)
  end
  if c.name ~= nil and type(c.name) ~= "string" then fail("%s.name must be a string", where) end
  local indices = scenario_indices(c, where, scenarios, fail)
  local sign = sense == "max" and 1 or -1
  local item = {
    name = c.name or string.format("%s %s %.6g", what, sense == "max" and "<=" or ">=", limit),
    what = what, sense = sense, limit = limit, scale = scale,
    scenario = #indices == 1 and scenarios[indices[1]].name or nil,
  }
  -- g = ±(value − limit)/scale, the worst over its scenarios
  function item.fn(runs)
    local worst = -math.huge
    for _, k in ipairs(indices) do
      local ok, value = pcall(measure, runs[k])
      if not ok then
        util.reraise(value, "%s (%s): %s", where, what, util.message(value))
      end
      worst = math.max(worst, sign * (value - limit) / scale)
    end
    return worst
  end
  -- the engineering value behind a g (the worst scenario's)
  function item.value(g) return limit + sign * g * scale end
  return item
end

-- The study's constraints: { { fn = g(runs, x), name =, [limit form: value(g), limit, sense, what] } }.
function M.parse(spec, scenarios, fail)
  if spec == nil then return {} end
  if type(spec) ~= "table" then fail("constraints must be a list of constraints, got %s", type(spec)) end
  local list = {}
  for j, c in ipairs(spec) do
    local where = string.format("constraints[%d]", j)
    if type(c) == "function" then
      list[j] = { fn = c, name = "C" .. j }
    elseif type(c) == "table" and type(c[1]) == "function" then
      for k in pairs(c) do
        if k ~= 1 and k ~= "name" then fail("%s: unknown field '%s' (a function form takes name =)", where, tostring(k)) end
      end
      list[j] = { fn = c[1], name = c.name or ("C" .. j) }
    elseif type(c) == "table" then
      list[j] = limit_constraint(c, where, scenarios, fail)
    else
      fail("%s must be a table { channel =, stat =, max = } or a function of the runs, got %s", where, type(c))
    end
  end
  return list
end

-- "absmax axle1.deflection = 0.02998 (max 0.03; g = -0.0007)" for a result's g.
function M.describe(c, g)
  if not c.value then return string.format("%s: g = %.4g", c.name, g) end
  return string.format("%s = %.6g (%s %.6g; g = %.3g)", c.what, c.value(g), c.sense, c.limit, g)
end

return M
