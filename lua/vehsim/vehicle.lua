-- vehsim.vehicle — vehicles: the vehicle file, property access, saving and loading.
--
--   v = vs.vehicle(t)              build from a vehicle-file table (docs/reference.md)
--   v = vs.vehicle.load(path)      read a vehicle file (a Lua chunk returning such a table)
--   v:get(path | n), v:set(path | n, value)   "axle2.damper.c3", "body.mass", legacy 1-255
--   v:legacy(path) -> n | nil,  v:path(n) -> path,  v:parameters() -> { {path, value, legacy}... }
--   v:copy(), v == w, v:table() (vs.vehicle(v:table()) == v), v:save(path), tostring(v)
--   v:weight() (N), v:n_axles(), v:wheel_positions() (x of each axle behind the front one)
--   Properties: v.name, v.body.mass, v.body.cg.x, #v.axles, v.axles[2].damper.c[3],
--   v.axles[1].damper.count = 4, v.axles[1].spring.x = {…6}, v.points[1].x, v.points.mp1.h
--
-- The vehicle file. Required: body.mass, body.pitch_inertia, body.cg.x, body.cg.h and per
-- axle unsprung_mass, arm.d, arm.e, spring, tyre.radius, tyre.initial, tyre.stiffness;
-- `spacing` (m from the previous axle) on every axle but the first, never on the first.
-- Defaults: name "unnamed"; points none; ratio 1, count 1, initial 0 for springs, dampers
-- and bump stops; tyre count 1; a missing damper, bumpstop or tyre.damping is absent (the
-- zero characteristic, count 1, ratio 1). A characteristic (spring, damper, bumpstop,
-- tyre.stiffness, tyre.damping) is given as x = {6}, c = {6} in its table, or as
-- `characteristic = vs.characteristic{…}` in its table, or (shorthand, defaults for
-- ratio/count/initial) as the characteristic object itself: `damper = ch`.
--
-- Checks: this file walks the table, refuses unknown fields (with a suggestion), wrong
-- types, missing required fields and non-integer counts, fills in the defaults and hands
-- a canonical table (every field present, characteristics as x/c) to the C constructor
-- (src/lua/l_vehicle.c), which fills the struct and runs the core's vs_vehicle_validate:
-- values (masses > 0, order of abscissas, ...). Messages name fields by the paths of the
-- parameter registry: "axle2.tyre.radius = -0.6 must be ...", "body.cg.x", "points[1].name".
--
-- Property proxies: reading a number goes through v:get, writing through v:set (validated;
-- on error nothing changes). Writing a whole array, characteristic, component or name
-- rebuilds the vehicle from its table with the change and replaces it only if that is
-- valid. Assigning a characteristic object to a spring/damper/bump stop replaces its
-- characteristic and keeps its ratio, count and initial deflection; assigning a table
-- replaces the whole component (vehicle-file rules); assigning nil removes a damper or
-- bump stop. v.axles[i].spring.x is a live 6-entry view (x[3] = … writes through), not a
-- copy; .characteristic gives a characteristic object (a copy). Reading an unknown field
-- is an error, never nil.
local core = require "vehsim.core"
local files = require "vehsim.files"
local interrupt = require "vehsim.interrupt"
local sandbox = require "vehsim.sandbox"
local C = core.vehicle

local M = {}

-- ---- messages ----------------------------------------------------------------------

-- an error at the user's line (past the frames of lua/vehsim)
local util = require "vehsim.util"
local function raise(message) util.fail("%s", message) end

-- Errors found while walking a table: collected as values, raised once with context.
local Fail = {}
local function fail(fmt, ...)
  error(setmetatable({ message = string.format(fmt, ...) }, Fail), 0)
end

local function join(path, key)
  if type(key) ~= "string" then return string.format("%s[%s]", path, tostring(key)) end
  key = core.key_shown(key) -- a 4-million-character key is shown by its start and length
  return path == "" and key or path .. "." .. key
end

local function distance(a, b) -- Levenshtein, for "did you mean"
  local prev = {}
  for j = 0, #b do prev[j] = j end
  for i = 1, #a do
    local cur = { [0] = i }
    for j = 1, #b do
      local cost = a:sub(i, i) == b:sub(j, j) and 0 or 1
      cur[j] = math.min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost)
    end
    prev = cur
  end
  return prev[#b]
end

local function sorted_keys(t)
  local keys = {}
  for k in pairs(t) do keys[#keys + 1] = k end
  table.sort(keys)
  return keys
end

-- " (did you mean damper?)" or " (fields: ...)"
local function suggestion(key, allowed)
  local names = sorted_keys(allowed)
  if type(key) == "string" and #key <= core.key_compared_max then -- longer: no name is near
    local best, best_d
    for _, name in ipairs(names) do
      local d = distance(key:lower(), name)
      if not best_d or d < best_d then best, best_d = name, d end
    end
    if best_d and best_d <= math.max(2, #key // 3) then
      return string.format(" (did you mean %s?)", best)
    end
  end
  return " (fields: " .. table.concat(names, ", ") .. ")"
end

local function unknown(path, key, allowed)
  return join(path, key) .. ": unknown field" .. suggestion(key, allowed)
end

local function is_characteristic(x) return util.is(x, "characteristic") end

local function type_name(x)
  if is_characteristic(x) then return "characteristic" end
  return type(x) == "userdata" and util.type_name(x) or type(x)
end

-- ---- the vehicle file -> canonical table -----------------------------------------------

local ZERO = core.characteristic.zero() -- what an absent component is

local function check_fields(t, path, allowed)
  for k in pairs(t) do
    if not allowed[k] then fail("%s", unknown(path, k, allowed)) end
  end
end

local function want_table(value, path)
  if type(value) ~= "table" then fail("%s: expected a table, got %s", path, type_name(value)) end
  return value
end

local function number(t, key, path, default)
  local p, x = join(path, key), t[key]
  if x == nil then
    if default == nil then fail("%s: missing (required)", p) end
    return default
  end
  if type(x) ~= "number" then fail("%s: expected a number, got %s", p, type_name(x)) end
  return x
end

local function count(t, key, path)
  local x = number(t, key, path, 1)
  if not (x >= 1 and x <= 1e6 and x == math.floor(x)) then
    fail("%s = %s must be a positive integer", join(path, key), tostring(x))
  end
  return math.tointeger(x)
end

local function six(t, key, path)
  local p, a = join(path, key), t[key]
  if a == nil then fail("%s: missing (required)", p) end
  if type(a) ~= "table" then fail("%s: expected a table of 6 numbers, got %s", p, type_name(a)) end
  if #a ~= 6 then fail("%s: expected 6 numbers, got %d", p, #a) end
  local out = {}
  for k in pairs(a) do
    if math.type(k) ~= "integer" or k < 1 or k > 6 then fail("%s: unexpected key %s", p, tostring(k)) end
  end
  for i = 1, 6 do
    if type(a[i]) ~= "number" then fail("%s[%d]: expected a number, got %s", p, i, type_name(a[i])) end
    out[i] = a[i]
  end
  return out
end

-- x, c of a component table t: given as t.x/t.c or as t.characteristic
local function xc_of(t, path)
  if t.characteristic ~= nil then
    if t.x ~= nil or t.c ~= nil then
      fail("%s: give either x and c or a characteristic, not both", path)
    end
    if not is_characteristic(t.characteristic) then
      fail("%s.characteristic: expected a characteristic (vs.characteristic{...}), got %s",
           path, type_name(t.characteristic))
    end
    return t.characteristic.x, t.characteristic.c
  end
  return six(t, "x", path), six(t, "c", path)
end

local CHARAC_FIELDS = { x = true, c = true, characteristic = true }

-- tyre.stiffness / tyre.damping: a characteristic object or { x, c }
local function charac(value, path, required)
  if value == nil then
    if required then fail("%s: missing (required)", path) end
    return { x = ZERO.x, c = ZERO.c }
  end
  if is_characteristic(value) then return { x = value.x, c = value.c } end
  check_fields(want_table(value, path), path, CHARAC_FIELDS)
  local x, c = xc_of(value, path)
  return { x = x, c = c }
end

local ELEMENT_FIELDS = { ratio = true, count = true, initial = true, x = true, c = true,
                         characteristic = true }
local DAMPER_FIELDS = { ratio = true, count = true, x = true, c = true, characteristic = true }

-- a spring, damper or bump stop
local function element(value, path, has_initial, required)
  local e = { ratio = 1, count = 1, initial = has_initial and 0 or nil }
  if value == nil then
    if required then fail("%s: missing (required)", path) end
    e.x, e.c = ZERO.x, ZERO.c
  elseif is_characteristic(value) then
    e.x, e.c = value.x, value.c
  else
    check_fields(want_table(value, path), path, has_initial and ELEMENT_FIELDS or DAMPER_FIELDS)
    e.ratio = number(value, "ratio", path, 1)
    e.count = count(value, "count", path)
    if has_initial then e.initial = number(value, "initial", path, 0) end
    e.x, e.c = xc_of(value, path)
  end
  return e
end

local TYRE_FIELDS = { radius = true, initial = true, count = true, stiffness = true, damping = true }

local function tyre(value, path)
  if value == nil then fail("%s: missing (required)", path) end
  check_fields(want_table(value, path), path, TYRE_FIELDS)
  return { radius = number(value, "radius", path), initial = number(value, "initial", path),
           count = count(value, "count", path),
           stiffness = charac(value.stiffness, path .. ".stiffness", true),
           damping = charac(value.damping, path .. ".damping", false) }
end

local AXLE_FIELDS = { unsprung_mass = true, spacing = true, arm = true, spring = true,
                      damper = true, bumpstop = true, tyre = true }
local ARM_FIELDS = { d = true, e = true }

local function axle(t, i)
  local path = "axle" .. i
  check_fields(want_table(t, path), path, AXLE_FIELDS)
  local a = { unsprung_mass = number(t, "unsprung_mass", path) }
  if i == 1 and t.spacing ~= nil then
    fail("axle1.spacing = %s: the front axle has no spacing (spacing is the distance from the "
         .. "previous axle)", tostring(t.spacing))
  elseif i > 1 then
    if t.spacing == nil then
      fail("%s.spacing: missing (required on every axle after the first: the distance from "
           .. "axle %d, m)", path, i - 1)
    end
    a.spacing = number(t, "spacing", path)
  end
  if t.arm == nil then fail("%s.arm: missing (required: arm = { d = …, e = … })", path) end
  local arm = want_table(t.arm, path .. ".arm")
  check_fields(arm, path .. ".arm", ARM_FIELDS)
  a.arm = { d = number(arm, "d", path .. ".arm"), e = number(arm, "e", path .. ".arm") }
  a.spring = element(t.spring, path .. ".spring", true, true)
  a.damper = element(t.damper, path .. ".damper", false, false)
  a.bumpstop = element(t.bumpstop, path .. ".bumpstop", true, false)
  a.tyre = tyre(t.tyre, path .. ".tyre")
  return a
end

local POINT_FIELDS = { name = true, x = true, h = true }

local function point(t, i)
  local path = string.format("points[%d]", i)
  check_fields(want_table(t, path), path, POINT_FIELDS)
  local name = t.name
  if type(name) ~= "string" then fail("%s.name: expected a string, got %s", path, type_name(name)) end
  if not name:match "^[%a_][%w_]*$" then
    fail("%s.name = %q: a point name is a word (letters, digits, _), used in paths like "
         .. "points.NAME.x and channels like NAME.az", path, name)
  end
  return { name = name, x = number(t, "x", path), h = number(t, "h", path) }
end

-- a sequence: keys 1..#t only
local function list(t, path)
  want_table(t, path)
  for k in pairs(t) do
    if math.type(k) ~= "integer" or k < 1 or k > #t then
      fail("%s", join(path, k) .. ": unknown field (expected a list { {...}, {...} })")
    end
  end
  return t
end

local VEHICLE_FIELDS = { name = true, body = true, points = true, axles = true }
local BODY_FIELDS = { mass = true, pitch_inertia = true, cg = true }
local CG_FIELDS = { x = true, h = true }

-- Check names and types, fill in the defaults: the canonical table l_vehicle.c reads.
local function normalize(t)
  if type(t) ~= "table" then fail("vehicle: expected a table, got %s", type_name(t)) end
  check_fields(t, "", VEHICLE_FIELDS)
  local name = t.name == nil and "unnamed" or t.name
  if type(name) ~= "string" then fail("name: expected a string, got %s", type_name(name)) end
  if t.body == nil then fail("body: missing (required: body = { mass, pitch_inertia, cg })") end
  local body = want_table(t.body, "body")
  check_fields(body, "body", BODY_FIELDS)
  if body.cg == nil then fail("body.cg: missing (required: cg = { x = …, h = … })") end
  local cg = want_table(body.cg, "body.cg")
  check_fields(cg, "body.cg", CG_FIELDS)
  local out = {
    name = name,
    body = { mass = number(body, "mass", "body"),
             pitch_inertia = number(body, "pitch_inertia", "body"),
             cg = { x = number(cg, "x", "body.cg"), h = number(cg, "h", "body.cg") } },
    points = {}, axles = {},
  }
  if t.axles == nil then fail("axles: missing (required: 2 to 4 axles, front first)") end
  local axles = list(t.axles, "axles")
  if #axles < 2 or #axles > 4 then fail("axles: %d axles, a vehicle has 2 to 4", #axles) end
  for i = 1, #axles do out.axles[i] = axle(axles[i], i) end
  local points = t.points == nil and {} or list(t.points, "points")
  if #points > 16 then fail("points: %d measuring points, at most 16", #points) end
  for i = 1, #points do out.points[i] = point(points[i], i) end
  return out
end

-- normalize + the C constructor; `context` ("file.lua: ") goes in front of messages
local function build(t, context)
  local ok, canon = pcall(normalize, t)
  if not ok then
    if getmetatable(canon) == Fail then raise(context .. canon.message) end
    error(canon, 0)
  end
  local v, message = C.new(canon)
  if not v then raise(context .. message) end
  return v
end

function M.new(t) return build(t, "") end

-- the canonical table of v (as normalize returns it), for edits
local function canonical(v)
  local ok, canon = pcall(normalize, v:table())
  assert(ok, "vehicle:table() does not read back") -- a bug, not a user error
  return canon
end

-- Rebuild v with one change to its canonical table; v is unchanged on error.
local function edit(v, change)
  local t = canonical(v)
  change(t)
  C.assign(v, build(t, ""))
end

-- ---- property proxies -------------------------------------------------------------

-- Field kinds: "param" (a number of the registry), "array" (x or c: six of them),
-- "charac" (a characteristic object), "string", or a nested spec (a table).
local CHARAC = { x = "array", c = "array", characteristic = "charac" }
local ELEMENT = { ratio = "param", count = "param", initial = "param", x = "array",
                  c = "array", characteristic = "charac" }
local DAMPER = { ratio = "param", count = "param", x = "array", c = "array",
                 characteristic = "charac" }
local SPEC = {
  body = { mass = "param", pitch_inertia = "param", cg = { x = "param", h = "param" } },
  axle = { unsprung_mass = "param", spacing = "param", arm = { d = "param", e = "param" },
           spring = ELEMENT, damper = DAMPER, bumpstop = ELEMENT,
           tyre = { radius = "param", initial = "param", count = "param",
                    stiffness = CHARAC, damping = CHARAC } },
  point = { name = "string", x = "param", h = "param" },
}

local function at(t, keys) -- t[keys[1]][keys[2]]...
  for _, k in ipairs(keys) do t = t[k] end
  return t
end

local function append(keys, k)
  local out = { table.unpack(keys) }
  out[#out + 1] = k
  return out
end

local function read_six(v, path)
  local a = {}
  for i = 1, 6 do a[i] = v:get(path .. i) end
  return a
end

local serialize -- defined with save below

-- x or c of a component: a live view of six registry parameters ("axle1.spring.x3")
local function array_proxy(v, path)
  local function index_of(i)
    local k = math.tointeger(i)
    if not k or k < 1 or k > 6 then
      raise(string.format("%s[%s]: a characteristic has entries 1 to 6", path, tostring(i)))
    end
    return k
  end
  return setmetatable({}, {
    __index = function(_, i) return v:get(path .. index_of(i)) end,
    __newindex = function(_, i, value) v:set(path .. index_of(i), value) end,
    __len = function() return 6 end,
    __tostring = function() return serialize(read_six(v, path)) end,
  })
end

-- A node of the vehicle: `spec` its fields, `prefix` its registry path ("axle2.damper."),
-- `keys` where it sits in the vehicle-file table ({"axles", 2, "damper"}).
local function node_proxy(v, spec, prefix, keys)
  local where = prefix:sub(1, -2)
  local function kind_of(k)
    local kind = spec[k]
    if kind == nil then raise(unknown(where, k, spec)) end
    return kind
  end
  return setmetatable({}, {
    __index = function(_, k)
      local kind = kind_of(k)
      if kind == "param" then return v:get(prefix .. k) end
      if kind == "array" then return array_proxy(v, prefix .. k) end
      if kind == "charac" then
        return core.characteristic.new{ x = read_six(v, prefix .. "x"), c = read_six(v, prefix .. "c") }
      end
      if kind == "string" then return at(v:table(), keys)[k] end
      return node_proxy(v, kind, prefix .. k .. ".", append(keys, k))
    end,
    __newindex = function(_, k, value)
      local kind = kind_of(k)
      if kind == "param" then
        if type(value) ~= "number" then
          raise(string.format("%s%s: expected a number, got %s", prefix, k, type_name(value)))
        end
        return v:set(prefix .. k, value)
      end
      edit(v, function(t)
        local node = at(t, keys)
        if kind == "charac" or (type(kind) == "table" and kind.characteristic and is_characteristic(value)) then
          -- a new characteristic; the component keeps ratio, count and initial
          local target = kind == "charac" and node or node[k]
          if not is_characteristic(value) then
            raise(string.format("%s%s: expected a characteristic (vs.characteristic{...}), got %s",
                                prefix, k, type_name(value)))
          end
          target.x, target.c = value.x, value.c
        else
          node[k] = value
        end
      end)
    end,
    __tostring = function() return serialize(at(canonical(v), keys)) end,
  })
end

-- v.axles and v.points: numbered (points also by name), with #
local function list_proxy(v, key, what)
  local function item(t, i)
    local items = t[key] or {}
    if type(i) == "string" and key == "axles" then
      raise(string.format("axles.%s: axles are numbered 1 to %d", i, #items))
    end
    if type(i) == "string" and key == "points" then
      for j, p in ipairs(items) do if p.name == i then return j, p end end
      raise(string.format("points.%s: the vehicle has no measuring point '%s'", i, i))
    end
    if math.type(i) ~= "integer" or i < 1 or i > #items then
      raise(string.format("%s[%s]: the vehicle has %d %s", key, tostring(i), #items, what))
    end
    return i, items[i]
  end
  return setmetatable({}, {
    __index = function(_, i)
      if key == "axles" and math.type(i) == "integer" and i >= 1 and i <= v:n_axles() then
        return node_proxy(v, SPEC.axle, "axle" .. i .. ".", { "axles", i }) -- the common case, fast
      end
      local j, p = item(v:table(), i)
      if key == "axles" then return node_proxy(v, SPEC.axle, "axle" .. j .. ".", { "axles", j }) end
      return node_proxy(v, SPEC.point, "points." .. p.name .. ".", { "points", j })
    end,
    -- replace an entry, append one (n + 1), or remove one (nil)
    __newindex = function(_, i, value)
      edit(v, function(t)
        local items = t[key]
        if i == #items + 1 and value ~= nil then items[i] = value; return end
        local j = item(t, i)
        if value == nil then table.remove(items, j) else items[j] = value end
      end)
    end,
    __len = function() return #(v:table()[key] or {}) end,
    __tostring = function() return serialize(v:table()[key] or {}) end,
  })
end

local ROOT = { name = "string", body = SPEC.body, axles = "axles", points = "points" }

local mt = C.metatable
local methods = mt.methods

mt.__index = function(v, k)
  local m = methods[k]
  if m ~= nil then return m end
  local kind = ROOT[k]
  if kind == nil then raise(unknown("", k, ROOT)) end
  if kind == "string" then return v:table()[k] end
  if kind == "axles" then return list_proxy(v, "axles", "axles") end
  if kind == "points" then return list_proxy(v, "points", "measuring points") end
  return node_proxy(v, kind, k .. ".", { k })
end

mt.__newindex = function(v, k, value)
  if ROOT[k] == nil then raise(unknown("", k, ROOT)) end
  edit(v, function(t) t[k] = value end)
end

-- ---- parameters ----------------------------------------------------------------------

-- every registry path of v, in the order of the vehicle file
local function parameter_paths(v)
  local paths = { "body.mass", "body.pitch_inertia", "body.cg.x", "body.cg.h" }
  local function add(p) paths[#paths + 1] = p end
  for i = 1, v:n_axles() do
    local a = "axle" .. i .. "."
    add(a .. "unsprung_mass")
    if i > 1 then add(a .. "spacing") end
    add(a .. "arm.d"); add(a .. "arm.e")
    for _, e in ipairs { "spring", "damper", "bumpstop" } do
      add(a .. e .. ".ratio"); add(a .. e .. ".count")
      if e ~= "damper" then add(a .. e .. ".initial") end
      for _, xc in ipairs { "x", "c" } do for j = 1, 6 do add(a .. e .. "." .. xc .. j) end end
    end
    add(a .. "tyre.radius"); add(a .. "tyre.initial"); add(a .. "tyre.count")
    for _, ch in ipairs { "stiffness", "damping" } do
      for _, xc in ipairs { "x", "c" } do for j = 1, 6 do add(a .. "tyre." .. ch .. "." .. xc .. j) end end
    end
  end
  for _, p in ipairs(v:table().points or {}) do
    add("points." .. p.name .. ".x"); add("points." .. p.name .. ".h")
  end
  return paths
end

-- { { path = "body.mass", value = 13600, legacy = 1 }, ... }
function methods.parameters(v)
  local out = {}
  for i, path in ipairs(parameter_paths(v)) do
    out[i] = { path = path, value = v:get(path), legacy = v:legacy(path) }
  end
  return out
end

-- ---- saving and loading ----------------------------------------------------------------

-- the shortest decimal that reads back to exactly x (%.15g, %.16g or %.17g)
local function format_number(x)
  if math.type(x) == "integer" then return tostring(x) end
  if x == 0 then return 1 / x < 0 and "-0.0" or "0" end
  for digits = 15, 17 do
    local s = string.format("%." .. digits .. "g", x)
    if tonumber(s) == x then return s end
  end
  return string.format("%.17g", x)
end

-- one line of Lua for a small value (numbers, strings, arrays, flat tables)
function serialize(value) -- the local declared above
  if type(value) == "number" then return format_number(value) end
  if type(value) == "string" then return string.format("%q", value) end
  if type(value) ~= "table" then return tostring(value) end
  local parts = {}
  for i = 1, #value do parts[#parts + 1] = serialize(value[i]) end
  for _, k in ipairs(sorted_keys(value)) do
    if math.type(k) ~= "integer" then parts[#parts + 1] = k .. " = " .. serialize(value[k]) end
  end
  return "{ " .. table.concat(parts, ", ") .. " }"
end

local UNITS = { spring = { "m", "N/m" }, damper = { "m/s", "N·s/m" }, bumpstop = { "m", "N/m" },
                stiffness = { "m", "N/m" }, damping = { "m/s", "N·s/m" } }

local function vehicle_file(v)
  local t = v:table()
  local out = {}
  local function line(indent, fmt, ...) out[#out + 1] = string.rep("  ", indent) .. string.format(fmt, ...) end
  local n = format_number
  local function xc(indent, c, kind)
    line(indent, "x = %s,  -- %s", serialize(c.x), UNITS[kind][1])
    line(indent, "c = %s,  -- %s", serialize(c.c), UNITS[kind][2])
  end
  local function element(key, e)
    if not e then return end
    line(3, "%s = {", key)
    if e.initial then
      line(4, "ratio = %s, count = %d, initial = %s,  -- initial deflection (m)", n(e.ratio), e.count, n(e.initial))
    else
      line(4, "ratio = %s, count = %d,", n(e.ratio), e.count)
    end
    xc(4, e, key)
    line(3, "},")
  end
  line(0, "-- vehicle file written by vehsim %s; read it with vs.vehicle.load(path)", core.version)
  line(0, "-- SI units; x behind the front axle, h above the ground (docs/vehicles.md, docs/theory/model.md)")
  line(0, "return {")
  line(1, "name = %q,", t.name)
  line(1, "body = {")
  line(2, "mass = %s,  -- kg (sprung)", n(t.body.mass))
  line(2, "pitch_inertia = %s,  -- kg·m² about the CG", n(t.body.pitch_inertia))
  line(2, "cg = { x = %s, h = %s },  -- m", n(t.body.cg.x), n(t.body.cg.h))
  line(1, "},")
  if t.points then
    line(1, "points = {  -- measuring points (m)")
    for _, p in ipairs(t.points) do line(2, "{ name = %q, x = %s, h = %s },", p.name, n(p.x), n(p.h)) end
    line(1, "},")
  end
  line(1, "axles = {")
  for i, a in ipairs(t.axles) do
    line(2, "{  -- axle %d%s", i, i == 1 and " (front)" or "")
    line(3, "unsprung_mass = %s,  -- kg", n(a.unsprung_mass))
    if a.spacing then line(3, "spacing = %s,  -- m from axle %d", n(a.spacing), i - 1) end
    line(3, "arm = { d = %s, e = %s },  -- m: equivalent arm length (> 0 trailing), pivot above the wheel centre",
         n(a.arm.d), n(a.arm.e))
    element("spring", a.spring)
    element("damper", a.damper)
    element("bumpstop", a.bumpstop)
    line(3, "tyre = {")
    line(4, "radius = %s, initial = %s, count = %d,  -- m; initial: static deflection (m, <= 0)",
         n(a.tyre.radius), n(a.tyre.initial), a.tyre.count)
    for _, key in ipairs { "stiffness", "damping" } do
      if a.tyre[key] then
        line(4, "%s = {", key)
        xc(5, a.tyre[key], key)
        line(4, "},")
      end
    end
    line(3, "},")
    line(2, "},")
  end
  line(1, "},")
  line(0, "}")
  return table.concat(out, "\n") .. "\n"
end

-- Write the vehicle file through vehsim.files (atomic; links and devices respected).
function methods.save(v, path)
  if type(path) ~= "string" then raise("save: expected a file name, got " .. type_name(path)) end
  local text = vehicle_file(v)
  local ok, err = interrupt.pcall(files.write_string, path, text)
  if not ok then util.reraise(err, "save: cannot write %s (%s)", path, (util.message(err):gsub("^cannot write '.-': ", ""))) end
end

-- A vehicle file is data: it runs in vehsim.sandbox (its own bounded Lua state:
-- math, string, table and vs.characteristic only; limits in vs.sandbox.limits).
function M.load(path)
  if type(path) ~= "string" then raise("vehicle.load: expected a file name, got " .. type_name(path)) end
  local ok, t, class = sandbox.load(path, "vehicle file")
  if not ok then util.fail_as(class, nil, "%s", t) end -- the file's own "path:line: ...", or the limit it hit
  if type(t) ~= "table" then
    raise(string.format("%s: a vehicle file returns a table, got %s", path, type_name(t)))
  end
  return build(t, path .. ": ")
end

-- ---- tostring --------------------------------------------------------------------------

local function g(x) return string.format("%.6g", x) end

local function slopes(c, unit)
  local lo, hi = math.huge, -math.huge
  for i = 1, 6 do lo, hi = math.min(lo, c[i]), math.max(hi, c[i]) end
  if lo == hi then return string.format("slope %s %s", g(lo), unit) end
  return string.format("slopes %s..%s %s", g(lo), g(hi), unit)
end

local function is_zero(c)
  for i = 1, 6 do if c[i] ~= 0 then return false end end
  return true
end

local function describe_element(key, e)
  local label = string.format("    %-9s ", key == "bumpstop" and "bump stop" or key)
  if not e or is_zero(e.c) then return label .. "absent" end
  local s = string.format("%s%d × ratio %s", label, e.count, g(e.ratio))
  if e.initial then s = s .. string.format(", initial %s m", g(e.initial)) end
  return s .. string.format(", x %s..%s %s, %s", g(e.x[1]), g(e.x[6]), UNITS[key][1], slopes(e.c, UNITS[key][2]))
end

mt.__tostring = function(v)
  local t = v:table()
  local x = v:wheel_positions()
  local out = {}
  local function line(fmt, ...) out[#out + 1] = string.format(fmt, ...) end
  local unsprung, total = {}, t.body.mass
  for i, a in ipairs(t.axles) do
    unsprung[i] = g(a.unsprung_mass)
    total = total + a.unsprung_mass
  end
  line("vehicle %q: %d axles, wheelbase %s m", t.name, #t.axles, g(x[#x]))
  line("  mass %s kg sprung + %s kg unsprung = %s kg total (weight %s N)", g(t.body.mass),
       table.concat(unsprung, " + "), g(total), g(v:weight()))
  line("  pitch inertia %s kg·m²; CG %s m behind the front axle, %s m high",
       g(t.body.pitch_inertia), g(t.body.cg.x), g(t.body.cg.h))
  for i, a in ipairs(t.axles) do
    line("  axle %d at x = %s m: unsprung %s kg, arm d = %s m, e = %s m", i, g(x[i]),
         g(a.unsprung_mass), g(a.arm.d), g(a.arm.e))
    line("%s", describe_element("spring", a.spring))
    line("%s", describe_element("damper", a.damper))
    line("%s", describe_element("bumpstop", a.bumpstop))
    local ty = a.tyre
    line("    tyre      %d × radius %s m, initial %s m, stiffness %s, damping %s", ty.count,
         g(ty.radius), g(ty.initial), slopes(ty.stiffness.c, "N/m"),
         ty.damping and slopes(ty.damping.c, "N·s/m") or "absent")
  end
  local points = {}
  for _, p in ipairs(t.points or {}) do
    points[#points + 1] = string.format("%s (x %s, h %s)", p.name, g(p.x), g(p.h))
  end
  line("  measuring points: %s", #points > 0 and table.concat(points, ", ") or "none")
  return table.concat(out, "\n")
end

return setmetatable(M, { __call = function(_, t) return M.new(t) end })
