-- test_static_range: a static equilibrium that puts a spring, bump stop or
-- tyre beyond the six points its characteristic was given for is said once
-- on stderr (axle, component, deflection, the data's range); a tyre squashed
-- by its whole radius is refused. Deflections are checked against hand
-- values: with equal spring forces each axle's two springs carry half the
-- body's weight, m g / 4 each, and the tyres that plus the unsprung mass.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"

local stderr_of = T.stderr_of

local g, body, unsprung = 9.81, 13600, 360
local spring_x = body * g / 4 / 280e3 -- 0.11912 m compression per spring
local tyre_x = (body * g / 2 + unsprung * g) / 2 / 600e3 -- 0.05853 m per tyre

-- the test vehicle's characteristics span ±0.3 m (springs) and ±0.2 m (tyres): quiet
local fine = T.test_vehicle()
T.eq(stderr_of(function() return vs.equilibrium(fine, "equal_springs") end), "", "inside the data: no warning")
T.eq(stderr_of(function() return vs.equilibrium(vs.vehicle.load(T.source_dir .. "/vehicles/demo4x4.lua")) end), "",
     "the demo's bump stops sit in their clearance (no force): no warning")

-- springs given for ±50 mm only
local function with(spring_span, tyre_k, tyre_span, name)
  local t = fine:table()
  t.name = name
  for _, a in ipairs(t.axles) do
    a.spring.characteristic = vs.characteristic.linear(280e3, spring_span)
    a.tyre.stiffness = vs.characteristic.linear(tyre_k, tyre_span)
  end
  t.axles[1].spring.x, t.axles[1].spring.c, t.axles[2].spring.x, t.axles[2].spring.c = nil, nil, nil, nil
  return vs.vehicle(t)
end
local short = with(0.05, 600e3, 0.2, "short springs")
-- (not a tail call: the warning names the line of the closure that calls vs.equilibrium)
local said, eq = stderr_of(function() local e = vs.equilibrium(short, "equal_springs"); return e end)
T.near(eq.axles[1].spring_deflection, -spring_x, 1e-4, "the spring's static deflection (hand value)")
T.ok(said:find('"short springs" axle1 spring: the static deflection -0.1191 m is beyond its characteristic\'s data [-0.05, 0.05] m', 1, true),
     "warning names vehicle, axle, component, deflection, range: " .. said)
T.ok(said:find("axle2 spring", 1, true), "and the other axle")
T.ok(not said:find("tyre", 1, true), "the tyres are inside their data")
T.ok(said:find("test_static_range.lua:", 1, true), "at the caller's line")
T.eq(stderr_of(function() return vs.equilibrium(short, "equal_springs") end), "", "said once")
T.eq(stderr_of(function() return vs.equilibrium(short, "equilibrium") end), "", "once per vehicle and component, from anywhere")

-- tyres given for 20 mm: the static 58.5 mm is extrapolated (also through vs.simulate)
local stiff = with(0.3, 600e3, 0.02, "short tyres")
said = stderr_of(function() return vs.simulate(stiff, vs.route.level { length = 20 }, { speed = 20, t_end = 0.2 }) end)
local x = tonumber(said:match "axle1 tyre: the static deflection (%S+) m")
T.near(x or 0, -tyre_x, 2e-4, "tyre deflection in the warning (hand value " .. string.format("%.4f", tyre_x) .. ")")
T.ok(said:find("vs.simulate:", 1, true) and said:find("[-0.02, 0.02] m", 1, true), "tyre warning with its range: " .. said)

-- and in parallel runs, once each
local short2 = with(0.05, 600e3, 0.2, "short springs, in parallel")
said = stderr_of(function() return vs.simulate_many { { short2, vs.route.level { length = 20 }, { speed = 20, t_end = 0.2 } } } end)
T.ok(said:find("vs.simulate_many:", 1, true) and said:find("axle1 spring", 1, true), "simulate_many warns too")

-- a tyre that would have to squash by its radius (0.6 m) to carry the load: refused
local soft = with(0.3, 5e4, 0.2, "soft tyres")
T.raises(function() vs.equilibrium(soft, "equal_springs") end, '"soft tyres" axle1: the static tyre deflection', "no static state: refused")
T.raises(function() vs.equilibrium(soft, "equal_springs") end, "reaches the tyre's radius 0.6 m", "with the radius")
T.done()
