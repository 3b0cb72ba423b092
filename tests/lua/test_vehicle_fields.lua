-- vs.vehicle.fields, the core's one table of vehicle fields, against the docs (the
-- generated field reference of docs/vehicles.md and the hand-written Table 4.1 of
-- docs/legacy-numbers.md) and against what vehicles do with their fields.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"
local source = os.getenv "VEHSIM_SOURCE_DIR" or "."

local fields = vs.vehicle.fields
T.ok(type(fields) == "table" and #fields > 0, "vs.vehicle.fields is an array")
local by_path = {}
for _, f in ipairs(fields) do
  T.ok(type(f.path) == "string" and type(f.unit) == "string" and type(f.description) == "string"
       and #f.description > 0, "path, unit, description: " .. tostring(f.path))
  T.ok(({ real = true, count = true, six = true, text = true })[f.kind], "kind of " .. f.path)
  T.ok(f.required or f.default ~= nil, "a default or required: " .. f.path)
  T.eq(by_path[f.path], nil, "one row per path: " .. f.path)
  by_path[f.path] = f
end

-- ---- the generated field reference is current ------------------------------------------

local gen = dofile(source .. "/docs/vehicle_fields.lua")
local text = T.read(source .. "/docs/vehicles.md")
local section = text and gen.section(text)
T.ok(section ~= nil, "docs/vehicles.md has the field-reference section")
T.eq(section, gen.markdown(fields),
     "docs/vehicles.md's field reference is vs.vehicle.fields (rerun build/vehsim docs/vehicle_fields.lua)")

-- ---- Table 4.1 as docs/legacy-numbers.md prints it ---------------------------------------

local labels = { -- the rows of the docs' table -> the field (entry 1 of a six)
  ["unsprung mass"] = "axle*.unsprung_mass", ["spacing from the previous axle"] = "axle*.spacing",
  ["spring x1..x6"] = "axle*.spring.x", ["spring c1..c6"] = "axle*.spring.c",
  ["damper x1..x6"] = "axle*.damper.x", ["damper c1..c6"] = "axle*.damper.c",
  ["bump-stop initial deflection"] = "axle*.bumpstop.initial",
  ["bump-stop x1..x6"] = "axle*.bumpstop.x", ["bump-stop c1..c6"] = "axle*.bumpstop.c",
  ["tyre-stiffness x1..x6"] = "axle*.tyre.stiffness.x", ["tyre-stiffness c1..c6"] = "axle*.tyre.stiffness.c",
  ["tyre-damping x1..x6"] = "axle*.tyre.damping.x", ["tyre-damping c1..c6"] = "axle*.tyre.damping.c",
}
local legacy_doc = T.read(source .. "/docs/legacy-numbers.md") or ""
local rows = 0
for label, cells in legacy_doc:gmatch "\n| ([%a%- %.%d]-) |([^\n]*)" do
  local path = labels[label]
  if path then
    rows = rows + 1
    local f = by_path[path]
    local axle = 0
    for cell in cells:gmatch "%s*([^|]-)%s*|" do
      axle = axle + 1
      local first, last = cell:match "^(%d+)–(%d+)$"
      first = tonumber(first or cell:match "^(%d+)$")
      local want = f.legacy and f.legacy[axle]
      T.eq(first, want, string.format("legacy-numbers.md: %s, axle %d", label, axle))
      if last then T.eq(tonumber(last), want and want + 5, label .. " ends 5 after it starts") end
    end
  end
end
T.eq(rows, 13, "legacy-numbers.md has the 13 per-axle rows")
for n, path in pairs { [1] = "body.mass", [2] = "body.pitch_inertia", [3] = "body.cg.x", [4] = "body.cg.h" } do
  T.eq(by_path[path].legacy, n, path .. " is number " .. n)
end

-- ---- what vehicles do with the fields -------------------------------------------------

local v = vs.vehicle.load(vs.data_dir .. "/vehicles/okapi6x6.lua")
local expected = 0
for _, f in ipairs(fields) do
  local copies = f.scope == "vehicle" and 1 or f.scope == "axle" and (v:n_axles() - (f.first_axle - 1))
                 or #v:table().points
  if f.kind ~= "text" then expected = expected + copies * (f.kind == "six" and 6 or 1) end
end
T.eq(#v:parameters(), expected, "v:parameters() lists every field of every axle and point")
for _, p in ipairs(v:parameters()) do
  local key = p.path:gsub("^axle%d", "axle*"):gsub("^points%.[%w_]+", "points.*")
  local f = by_path[key] or by_path[key:gsub("%d$", "")]
  if not f then T.ok(false, "parameter without a field: " .. p.path) end
  local axle = tonumber(p.path:match "^axle(%d)")
  local entry = tonumber(f and f.kind == "six" and p.path:match "(%d)$") or 1
  local want = f and (type(f.legacy) == "table" and f.legacy[axle] and f.legacy[axle] + entry - 1
                      or type(f.legacy) == "number" and f.legacy) or nil
  if p.legacy ~= want then T.eq(p.legacy, want, "legacy number of " .. p.path) end
end

-- the defaults of the table are what a vehicle file without the field gets
local t = v:table()
t.axles[2].damper, t.axles[2].bumpstop, t.axles[1].spring.ratio, t.axles[1].tyre.count = nil, nil, nil, nil
t.name = nil
local w = vs.vehicle(t)
T.eq(w.name, by_path.name.default, "name default")
T.eq(w:get "axle1.spring.ratio", by_path["axle*.spring.ratio"].default, "spring.ratio default")
T.eq(w:get "axle1.tyre.count", by_path["axle*.tyre.count"].default, "tyre.count default")
T.eq(w:get "axle2.damper.count", by_path["axle*.damper.count"].default, "absent damper: count default")
for i = 1, 6 do
  T.eq(w:get("axle2.damper.x" .. i), by_path["axle*.damper.x"].default[i], "absent damper x" .. i)
  T.eq(w:get("axle2.bumpstop.c" .. i), by_path["axle*.bumpstop.c"].default[i], "absent bump stop c" .. i)
end
T.eq(w:table().axles[2].damper, nil, "an absent component is left out of v:table()")

-- a required field is refused when missing
for _, case in ipairs { { "axle*.tyre.radius", function(u) u.axles[1].tyre.radius = nil end },
                        { "body.cg.h", function(u) u.body.cg.h = nil end },
                        { "points.*.x", function(u) u.points[1].x = nil end } } do
  T.ok(by_path[case[1]].required, case[1] .. " is required")
  local u = v:table()
  case[2](u)
  T.raises(function() vs.vehicle(u) end, "missing (required)", case[1] .. " missing")
end

-- equality sees every parameter: change each one alone
local base = vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua")
local unseen = 0
for _, p in ipairs(base:parameters()) do
  local c = base:copy()
  local x = p.value
  local ok = pcall(c.set, c, p.path, math.type(x) == "integer" and x + 1 or x + 1e-3 * (1 + math.abs(x)))
  if ok and c == base then unseen = unseen + 1; T.ok(false, "a change of " .. p.path .. " is not seen by ==") end
end
T.eq(unseen, 0, "== sees a change of any parameter")

T.done()
