-- vehsim.identity — what decides a study's numbers, as named fingerprints.
--
-- identity.fingerprint(value) -> 16 hex digits, equal for Lua values that
--   compute the same numbers: numbers bit for bit (%a), strings, tables by
--   content with sorted keys (cycles guarded), functions by their stripped
--   bytecode (string.dump) and the values their upvalues hold, followed
--   through tables and nested functions; vehicles by every parameter, routes
--   by their points, characteristics by their table.
-- identity.study{ objective =, constraints =, vehicle =, scenarios =, variables =,
--                 bounds =, start =, method =, options = }
--   -> { { key = "objective", hash =, what = "the objective" }, ... }: one
--   component per input, so that a refused resume can name what changed
--   (vehsim.checkpoint compares them with the manifest's).
local core = require "vehsim.core"

local M = {}

local hash = core.checkpoint.hash

-- ---- fingerprints of Lua values ----------------------------------------------------------

-- Values that are part of a loaded module are named, not walked: a module's
-- state (counters, caches) is not the study's input, and its code is vehsim's
-- (or Lua's) own. The global table is named too: functions reach globals
-- through _ENV, which would otherwise pull in the whole program; the globals a
-- script defines are covered by the script's text.
local function module_names()
  local names = {}
  local function name(value, n)
    if (type(value) == "table" or type(value) == "function") and (names[value] == nil or n < names[value]) then
      names[value] = n
    end
  end
  for mod_name, mod in pairs(package.loaded) do
    name(mod, mod_name)
    if type(mod) == "table" and mod ~= _G then
      for k, v in pairs(mod) do
        if type(k) == "string" then name(v, mod_name .. "." .. k) end
      end
    end
  end
  name(_G, "_G")
  return names
end

local KIND_ORDER = { boolean = 1, number = 2, string = 3 }

-- The canonical text of a value; fingerprint() hashes it.
local function canonical(value, names)
  local out, n, seen, next_id = {}, 0, {}, 0
  local function put(s) n = n + 1; out[n] = s end
  local walk
  local function sorted_keys(t)
    local keys, other = {}, {}
    for k in pairs(t) do
      if KIND_ORDER[type(k)] then keys[#keys + 1] = k else other[#other + 1] = k end
    end
    table.sort(keys, function(a, b)
      local ta, tb = KIND_ORDER[type(a)], KIND_ORDER[type(b)]
      if ta ~= tb then return ta < tb end
      if type(a) == "boolean" then return not a and b end
      return a < b
    end)
    -- keys that are tables or functions: in the order of their own fingerprints
    local fp = {}
    for _, k in ipairs(other) do fp[k] = hash(canonical(k, names)) end
    table.sort(other, function(a, b) return fp[a] < fp[b] end)
    for _, k in ipairs(other) do keys[#keys + 1] = k end
    return keys
  end
  walk = function(v)
    local t = type(v)
    if t == "nil" then put "n;"
    elseif t == "boolean" then put(v and "T;" or "F;")
    elseif t == "number" then put(math.type(v) == "integer" and ("i" .. v .. ";") or ("f" .. string.format("%a", v) .. ";"))
    elseif t == "string" then put("s" .. #v .. ":"); put(v)
    elseif names[v] then put("m" .. names[v] .. ";")
    elseif seen[v] then put("@" .. seen[v] .. ";")
    elseif t == "table" then
      next_id = next_id + 1
      seen[v] = next_id
      put "{"
      for _, k in ipairs(sorted_keys(v)) do walk(k); put "="; walk(rawget(v, k)) end
      local mt = debug.getmetatable(v)
      if mt then put "meta"; walk(mt) end
      put "}"
    elseif t == "function" then
      next_id = next_id + 1
      seen[v] = next_id
      local ok, code = pcall(string.dump, v, true)
      if ok then put("L" .. #code .. ":"); put(code) else put "C" end
      put "("
      for i = 1, math.huge do
        local up_name, up = debug.getupvalue(v, i)
        if up_name == nil then break end
        if up_name == "_ENV" and up == _G then put "_ENV;" else walk(up) end
      end
      put ")"
    elseif t == "userdata" then
      local mt = debug.getmetatable(v)
      local kind = type(mt) == "table" and rawget(mt, "__name") or "userdata"
      if kind == "vehsim.vehicle" then put("V" .. M.vehicle_hash(v) .. ";")
      elseif kind == "vehsim.route" then put("R" .. M.route_hash(v) .. ";")
      elseif kind == "vehsim.characteristic" then put "X"; walk(v:table())
      else put("u" .. tostring(kind) .. ";") end
    else
      put(t .. ";") -- a thread: nothing to compare
    end
  end
  walk(value)
  return table.concat(out)
end

-- fingerprint(value) -> 16 hex digits: equal for values that compute the same
-- numbers (numbers bit for bit, tables by content with sorted keys, functions
-- by their stripped bytecode and their upvalues' values, vehicles by every
-- parameter, routes by their points).
function M.fingerprint(value) return hash(canonical(value, module_names())) end

function M.vehicle_hash(v) return hash(canonical(v:table(), {})) end

function M.route_hash(r)
  local x, y = r:points()
  local parts = {}
  for i = 1, #x do parts[i] = string.format("%a,%a", x[i], y[i]) end
  return hash(table.concat(parts, ";"))
end

-- The text of the script that runs the study (arg[0]), when it is a file.
function M.script_text()
  local path = rawget(_G, "arg") and arg[0]
  local f = type(path) == "string" and io.open(path, "rb")
  if not f then return "(no script file)" end
  local text = f:read "a" or ""
  f:close()
  return text
end

-- components{ { key, value [, description] }, ... } -> the list of named
-- components, each with the fingerprint of its value.
function M.components(parts)
  local names, out = module_names(), {}
  for i, p in ipairs(parts) do
    out[i] = { key = p[1], hash = hash(canonical(p[2], names)), what = p[3] or p[1] }
  end
  return out
end

-- The identity of a study: every input that decides a number, one named
-- component each. d = { objective = function or criteria, constraints = list
-- (any Lua values), vehicle =, scenarios = { { name, route, speed, weight,
-- options } }, variables = { { name, paths, min, max, start } }, method =,
-- options = (the optimiser's), bounds = true, start = true (optimisations) }.
function M.study(d)
  local parts = { { "objective", d.objective, "the objective" } }
  if d.constraints then
    parts[#parts + 1] = { "constraints", #d.constraints, "the number of constraints" }
    for j, c in ipairs(d.constraints) do parts[#parts + 1] = { "constraints[" .. j .. "]", c } end
  end
  parts[#parts + 1] = { "script", M.script_text(), "the script's text (" .. tostring(rawget(_G, "arg") and arg[0]) .. ")" }
  parts[#parts + 1] = { "vehicle", d.vehicle, "the vehicle's parameters" }
  parts[#parts + 1] = { "scenarios", #d.scenarios, "the number of scenarios" }
  for k, sc in ipairs(d.scenarios) do
    local at = "scenarios[" .. k .. "]"
    parts[#parts + 1] = { at .. ".route", sc.route, at .. "'s route" }
    parts[#parts + 1] = { at .. ".options", sc.options, at .. "'s speed or simulation options" }
    parts[#parts + 1] = { at, { name = sc.name, weight = sc.weight }, at .. "'s name or weight" }
  end
  local names, bounds, start = {}, {}, {}
  for k, var in ipairs(d.variables) do
    names[k] = { name = var.name, paths = var.paths }
    bounds[k] = { var.min, var.max }
    start[k] = var.start
  end
  parts[#parts + 1] = { "variables", names, "the variables (their names or parameters)" }
  if d.bounds then parts[#parts + 1] = { "bounds", bounds, "the bounds" } end
  if d.start then parts[#parts + 1] = { "start", start, "the start" } end
  if d.method then parts[#parts + 1] = { "method", d.method, "the method" } end
  if d.options then parts[#parts + 1] = { "options", d.options, "the optimiser's options" } end
  return M.components(parts)
end

return M
