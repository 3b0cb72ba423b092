-- vs.vehicle.named and vs.route.named: the shipped files by name, and an unknown
-- name answered with the names there are (read from the folders themselves).
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"

local v = vs.vehicle.named "demo4x4"
T.ok(v == vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua"), "demo4x4 by name is the file")
T.eq(vs.vehicle.named("okapi6x6"):n_axles(), 3, "the Okapi by name")
local w = vs.vehicle.named "demo4x4"
w:set("body.mass", v:get "body.mass" + 100)
T.ok(vs.vehicle.named "demo4x4" == v, "a named vehicle is loaded afresh: a changed copy does not leak")

-- what the folders hold, listed independently of the code under test
local function listing(folder)
  local names = {}
  for file in require("lfs").dir(vs.data_dir .. "/" .. folder) do
    local name = file:match "^([%w_]+)%.lua$"
    if name then names[#names + 1] = name end
  end
  table.sort(names)
  return table.concat(names, ", ")
end
T.ok(listing "vehicles" == "demo4x4, okapi6x6", "the shipped vehicles (" .. listing "vehicles" .. ")")
T.raises(function() vs.vehicle.named "demo" end, "no vehicle 'demo' (cannot open " .. vs.data_dir
         .. "/vehicles/demo.lua: No such file or directory)", "unknown vehicle: the file looked for")
T.raises(function() vs.vehicle.named "demo" end, "available: " .. listing "vehicles", "unknown vehicle lists the names")
T.raises(function() vs.vehicle.named "demo4x4.geo" end, "available:", "an outline is no vehicle")
T.raises(function() vs.vehicle.named "../vehicles/demo4x4" end, "available:", "names, not paths")
T.raises(function() vs.vehicle.named(4) end, "no vehicle 4 (a name is a string", "not a string")
T.raises(function() vs.route.named "belgian" end, "no route 'belgian' (cannot open " .. vs.data_dir
         .. "/routes/belgian.lua", "unknown route: the file looked for")
T.raises(function() vs.route.named "belgian" end, "available: " .. listing "routes", "unknown route lists the names")
T.ok(listing("routes"):find("belgian_paving", 1, true) ~= nil, "belgian_paving is shipped")
T.ok(vs.route.named "ditch_bump" == vs.route.named "ditch_bump", "named routes are cached")

-- the error is raised at the caller's line
local ok, err = pcall(vs.vehicle.named, "nope")
T.ok(not ok and err:find("no vehicle 'nope'", 1, true) ~= nil, "pcall sees the message")
T.done()
