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
-- Every field, its default, unit and legacy number is a row of the core's field table
-- (src/core/vehicle_schema.c), here M.fields = vs.vehicle.fields: the allowed keys, the
-- defaults, the property proxies, v:parameters(), v:save and the units below are read
-- from it, not listed.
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

-- The field table of the core (vehicle_schema.c): every list of fields below is
-- read from it — allowed keys, defaults, units, proxies, parameter paths.
M.fields = C.fields

-- keys[scope][group] = { key = true }: the keys allowed in the table at `group`
-- ("" the axle table itself, "spring", "tyre.stiffness") of a scope; a group
-- holding a characteristic (x, c) also takes `characteristic`.
local KEYS = { vehicle = {}, axle = {}, point = {} }
local FIELD = {} -- "axle*.spring.ratio" and "spring.ratio" (below its scope) -> the row
for _, f in ipairs(M.fields) do
  FIELD[f.path] = f
  if f.scope == "axle" then FIELD[f.field] = f end
  local group = ""
  for key in f.field:gmatch "[^.]+" do
    local keys = KEYS[f.scope][group] or {}
    KEYS[f.scope][group] = keys
    keys[key] = true
    group = group == "" and key or group .. "." .. key
  end
  if f.kind == "six" then KEYS[f.scope][f.field:match "^(.*)%."].characteristic = true end
end
KEYS.vehicle[""].points, KEYS.vehicle[""].axles = true, true

local function default_of(field) return FIELD[field].default end

-- LEAVES[scope][group]: the numbers (real, count) directly in a table of the file,
-- { key =, field = the row }, in the table's order
local LEAVES = { vehicle = {}, axle = {}, point = {} }
for _, f in ipairs(M.fields) do
  if f.kind == "real" or f.kind == "count" then
    local group, key = f.field:match "^(.*)%.([^.]*)$"
    if not group then group, key = "", f.field end
    local list = LEAVES[f.scope][group] or {}
    LEAVES[f.scope][group] = list
    list[#list + 1] = { key = key, field = f }
  end
end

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

local function sorted_keys(t)
  local keys = {}
  for k in pairs(t) do keys[#keys + 1] = k end
  table.sort(keys)
  return keys
end

-- " (did you mean damper?)" or " (fields: ...)"
local function suggestion(key, allowed)
  local names = sorted_keys(allowed)
  local best = util.closest(key, names)
  if best then return string.format(" (did you mean %s?)", best) end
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

local function count(t, key, path, default)
  local x = number(t, key, path, default)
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

-- TREE[scope]: the tables of a vehicle file as the field table orders them, a node
-- { key =, field = row } (a value) or { key =, children = { nodes... } } (a table)
local TREE = { vehicle = { children = {} }, axle = { children = {} }, point = { children = {} } }
for _, f in ipairs(M.fields) do
  local node, keys = TREE[f.scope], {}
  for key in f.field:gmatch "[^.]+" do keys[#keys + 1] = key end
  for i = 1, #keys - 1 do
    local child
    for _, c in ipairs(node.children) do if c.key == keys[i] and c.children then child = c end end
    if not child then
      child = { key = keys[i], children = {} }
      node.children[#node.children + 1] = child
    end
    node = child
  end
  node.children[#node.children + 1] = { key = keys[#keys], field = f }
end

-- a table of plain values only (cg, arm, a point) goes on one line
local function flat(node)
  for _, c in ipairs(node.children) do
    if c.children or c.field.kind == "six" then return false end
  end
  return true
end

-- every number of `group` (of `scope`) from table t into out, with its default
-- (axle: the 1-based axle; a field from a later axle on is left out)
local function leaves(t, scope, group, path, out, axle)
  for _, leaf in ipairs(LEAVES[scope][group] or {}) do
    local f = leaf.field
    if (f.first_axle or 1) <= (axle or 1) and out[leaf.key] == nil then
      if f.kind == "count" then out[leaf.key] = count(t, leaf.key, path, f.default)
      else out[leaf.key] = number(t, leaf.key, path, f.default) end
    end
  end
  return out
end


-- tyre.stiffness / tyre.damping (`group`): a characteristic object or { x, c }
local function charac(value, path, required, group)
  if value == nil then
    if required then fail("%s: missing (required)", path) end
    return { x = ZERO.x, c = ZERO.c }
  end
  if is_characteristic(value) then return { x = value.x, c = value.c } end
  check_fields(want_table(value, path), path, KEYS.axle[group])
  local x, c = xc_of(value, path)
  return { x = x, c = c }
end


-- a spring, damper or bump stop: `key` its table in the axle ("damper")
local function element(value, path, key, required)
  local e
  if value == nil then
    if required then fail("%s: missing (required)", path) end
    e = leaves({}, "axle", key, path, {})
    e.x, e.c = ZERO.x, ZERO.c
  elseif is_characteristic(value) then
    e = leaves({}, "axle", key, path, {})
    e.x, e.c = value.x, value.c
  else
    check_fields(want_table(value, path), path, KEYS.axle[key])
    e = leaves(value, "axle", key, path, {})
    e.x, e.c = xc_of(value, path)
  end
  return e
end


-- a table of the axle that holds characteristics but is not one (tyre)
local function holder(value, path, group, required)
  if value == nil then
    if required then fail("%s: missing (required)", path) end
    return leaves({}, "axle", group, path, {})
  end
  check_fields(want_table(value, path), path, KEYS.axle[group])
  return leaves(value, "axle", group, path, {})
end

local function required_of(node) -- a component is required when a field of it is
  for _, c in ipairs(node.children) do
    if (c.field and c.field.required) or (c.children and required_of(c)) then return true end
  end
  return false
end

local function has_six(node)
  for _, c in ipairs(node.children) do if c.field and c.field.kind == "six" then return true end end
  return false
end

-- the tables of an axle (arm, spring, damper, bumpstop, tyre) in the field table's order:
-- plain values (arm), a component with a characteristic, or a holder of characteristics
local function components(t, node, path, group, out)
  for _, c in ipairs(node.children) do
    if c.children then
      local p, g = path .. "." .. c.key, group == "" and c.key or group .. "." .. c.key
      if flat(c) then
        if t[c.key] == nil then
          local keys = {}
          for _, leaf in ipairs(c.children) do keys[#keys + 1] = leaf.key .. " = …" end
          fail("%s: missing (required: %s = { %s })", p, c.key, table.concat(keys, ", "))
        end
        local value = want_table(t[c.key], p)
        check_fields(value, p, KEYS.axle[g])
        out[c.key] = leaves(value, "axle", g, p, {})
      elseif has_six(c) and group == "" then
        out[c.key] = element(t[c.key], p, g, required_of(c))
      elseif has_six(c) then
        out[c.key] = charac(t[c.key], p, required_of(c), g)
      else
        local value = holder(t[c.key], p, g, required_of(c))
        out[c.key] = components(t[c.key] or {}, c, p, g, value)
      end
    end
  end
  return out
end

local AXLE_FIELDS = KEYS.axle[""]

local function axle(t, i)
  local path = "axle" .. i
  check_fields(want_table(t, path), path, AXLE_FIELDS)
  local a = { unsprung_mass = number(t, "unsprung_mass", path) }
  if i < FIELD.spacing.first_axle and t.spacing ~= nil then
    fail("axle1.spacing = %s: the front axle has no spacing (spacing is the distance from the "
         .. "previous axle)", tostring(t.spacing))
  elseif i > 1 then
    if t.spacing == nil then
      fail("%s.spacing: missing (required on every axle after the first: the distance from "
           .. "axle %d, m)", path, i - 1)
    end
    a.spacing = number(t, "spacing", path)
  end
  leaves(t, "axle", "", path, a, i)
  return components(t, TREE.axle, path, "", a)
end

local POINT_FIELDS = KEYS.point[""]

local function point(t, i)
  local path = string.format("points[%d]", i)
  check_fields(want_table(t, path), path, POINT_FIELDS)
  local name = t.name
  if type(name) ~= "string" then fail("%s.name: expected a string, got %s", path, type_name(name)) end
  if not name:match "^[%a_][%w_]*$" then
    fail("%s.name = %q: a point name is a word (letters, digits, _), used in paths like "
         .. "points.NAME.x and channels like NAME.az", path, name)
  end
  return leaves(t, "point", "", path, { name = name })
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

local VEHICLE_FIELDS = KEYS.vehicle[""]
local BODY_FIELDS = KEYS.vehicle.body
local CG_FIELDS = KEYS.vehicle["body.cg"]

-- Check names and types, fill in the defaults: the canonical table l_vehicle.c reads.
local function normalize(t)
  if type(t) ~= "table" then fail("vehicle: expected a table, got %s", type_name(t)) end
  check_fields(t, "", VEHICLE_FIELDS)
  local name = t.name == nil and default_of "name" or t.name
  if type(name) ~= "string" then fail("name: expected a string, got %s", type_name(name)) end
  if t.body == nil then fail("body: missing (required: body = { mass, pitch_inertia, cg })") end
  local body = want_table(t.body, "body")
  check_fields(body, "body", BODY_FIELDS)
  if body.cg == nil then fail("body.cg: missing (required: cg = { x = …, h = … })") end
  local cg = want_table(body.cg, "body.cg")
  check_fields(cg, "body.cg", CG_FIELDS)
  local out = {
    name = name,
    body = leaves(body, "vehicle", "body", "body", {}),
    points = {}, axles = {},
  }
  out.body.cg = leaves(cg, "vehicle", "body.cg", "body.cg", {})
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
  local v, message, field = C.new(canon) -- field: the one the core's validation refused
  if not v then util.fail_as("input", field, "%s", context .. message) end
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
-- "charac" (a characteristic object), "string", or a nested spec (a table), built
-- from the field table: SPEC.vehicle.body, SPEC.axle, SPEC.point.
local KIND = { real = "param", count = "param", six = "array", text = "string" }
local SPEC = { vehicle = {}, axle = {}, point = {} }
for _, f in ipairs(M.fields) do
  local node, keys = SPEC[f.scope], {}
  for key in f.field:gmatch "[^.]+" do keys[#keys + 1] = key end
  for i = 1, #keys - 1 do
    node[keys[i]] = node[keys[i]] or {}
    node = node[keys[i]]
  end
  node[keys[#keys]] = KIND[f.kind]
  if f.kind == "six" then node.characteristic = "charac" end
end
SPEC.body = SPEC.vehicle.body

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

local ROOT = { name = SPEC.vehicle.name, body = SPEC.body, axles = "axles", points = "points" }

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

-- every registry path of v, in the order of the field table (that of the vehicle file)
local function parameter_paths(v)
  local paths = {}
  local function add(prefix, f)
    if f.kind == "six" then
      for j = 1, 6 do paths[#paths + 1] = prefix .. f.field .. j end
    elseif f.kind ~= "text" then
      paths[#paths + 1] = prefix .. f.field
    end
  end
  local function each(scope, prefixes)
    for _, prefix in ipairs(prefixes) do
      for _, f in ipairs(M.fields) do
        if f.scope == scope and (f.first_axle or 1) <= prefix.axle then add(prefix.text, f) end
      end
    end
  end
  each("vehicle", { { text = "", axle = 1 } })
  local axles, points = {}, {}
  for i = 1, v:n_axles() do axles[i] = { text = "axle" .. i .. ".", axle = i } end
  for i, p in ipairs(v:table().points or {}) do points[i] = { text = "points." .. p.name .. ".", axle = 1 } end
  each("axle", axles)
  each("point", points)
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

-- the units of x and c of a characteristic ("spring", "tyre.stiffness")
local function units(group) return FIELD[group .. ".x"].unit, FIELD[group .. ".c"].unit end

local function value_text(f, x)
  if f.kind == "text" then return string.format("%q", x) end
  return f.kind == "six" and serialize(x) or format_number(x)
end

local function comment(text) return text ~= "" and "  -- " .. text or "" end

local function units_of(node) -- "m", or "kg, m"
  local seen, list = {}, {}
  for _, c in ipairs(node.children) do
    local u = c.field and c.field.unit or ""
    if u ~= "" and not seen[u] then seen[u], list[#list + 1] = true, u end
  end
  return table.concat(list, ", ")
end

local function inline(node, t) -- "{ x = 1.2, h = 1.1 }"
  local parts = {}
  for _, c in ipairs(node.children) do
    if t[c.key] ~= nil then parts[#parts + 1] = c.key .. " = " .. value_text(c.field, t[c.key]) end
  end
  return "{ " .. table.concat(parts, ", ") .. " }"
end

-- the fields of `node` from table t, one a line with its unit; absent components are left out
local function write_node(line, node, t, indent)
  for _, c in ipairs(node.children) do
    local x = t[c.key]
    if x ~= nil and c.field then
      local f = c.field
      line(indent, "%s = %s,%s", c.key, value_text(f, x),
           comment(f.kind == "six" and f.unit or f.unit == "" and f.description or f.unit .. ": " .. f.description))
    elseif x ~= nil and flat(c) then
      line(indent, "%s = %s,%s", c.key, inline(c, x), comment(units_of(c)))
    elseif x ~= nil then
      line(indent, "%s = {", c.key)
      write_node(line, c, x, indent + 1)
      line(indent, "},")
    end
  end
end

local function vehicle_file(v)
  local t = v:table()
  local out = {}
  local function line(indent, fmt, ...) out[#out + 1] = string.rep("  ", indent) .. string.format(fmt, ...) end
  line(0, "-- vehicle file written by vehsim %s; read it with vs.vehicle.load(path)", core.version)
  line(0, "-- SI units; x behind the front axle, h above the ground (docs/vehicles.md, docs/theory/model.md)")
  line(0, "return {")
  write_node(line, TREE.vehicle, t, 1)
  if t.points then
    line(1, "points = {  -- measuring points")
    for _, p in ipairs(t.points) do line(2, "%s,%s", inline(TREE.point, p), comment(units_of(TREE.point))) end
    line(1, "},")
  end
  line(1, "axles = {")
  for i, a in ipairs(t.axles) do
    line(2, "{  -- axle %d%s", i, i == 1 and " (front)" or "")
    write_node(line, TREE.axle, a, 3)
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
  local ux, uc = units(key)
  return s .. string.format(", x %s..%s %s, %s", g(e.x[1]), g(e.x[6]), ux, slopes(e.c, uc))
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
         g(ty.radius), g(ty.initial), slopes(ty.stiffness.c, FIELD["tyre.stiffness.c"].unit),
         ty.damping and slopes(ty.damping.c, FIELD["tyre.damping.c"].unit) or "absent")
  end
  local points = {}
  for _, p in ipairs(t.points or {}) do
    points[#points + 1] = string.format("%s (x %s, h %s)", p.name, g(p.x), g(p.h))
  end
  line("  measuring points: %s", #points > 0 and table.concat(points, ", ") or "none")
  return table.concat(out, "\n")
end

return setmetatable(M, { __call = function(_, t) return M.new(t) end })
