-- How long a run lasts: by default until the LAST axle has crossed the road
-- (vs.simulate, vs.simulate_many and vs.optimise's scenarios alike), an
-- explicit t_end that stops short is said once on stderr, and run:summary()
-- states the distance covered. Expected values are computed here from the
-- route's finish() and the sum of the vehicle's axle spacings (front axle at
-- x = 0 at t = 0, docs/roads.md), not from the helper under test.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"

local okapi = vs.vehicle.load(T.source_dir .. "/vehicles/okapi6x6.lua")
local paving = vs.route.named "belgian_paving"

local function wheelbase(v)
  local sum = 0
  for i = 2, #v.axles do sum = sum + v.axles[i].spacing end
  return sum
end

local stderr_of = T.stderr_of

-- ---- the brief's case: Belgian paving at 10 km/h ----------------------------------------
local L = paving:finish()
T.near(L, 225.25, 0.01, "belgian_paving ends at 225.25 m")
T.near(wheelbase(okapi), 3.8 + 1.45, 1e-12, "Okapi: spacings 3.80 + 1.45 m")
local speed = 10 / 3.6
local t_cross = (L + wheelbase(okapi)) / speed            -- 82.98 s
local want = math.ceil(t_cross / 0.01 - 1e-9) * 0.01     -- to a whole output interval
local noise, run = stderr_of(function() return vs.simulate(okapi, paving, { speed = 10 }) end)
local s = run:summary()
T.near(s.t_end, want, 1e-9, "default t_end = (road end + wheelbase) / speed, rounded up to 0.01 s")
T.ok(s.t_end >= t_cross - 1e-9 and s.t_end < t_cross + 0.01, "not shorter than the crossing, < one output later")
T.eq(noise, "", "no note when t_end is the default")
T.near(s.distance, speed * s.t_end, 1e-9 * s.distance, "summary.distance = speed × t_end")
T.near(s.distance, L + wheelbase(okapi), 0.03, "the vehicle went the road plus its wheelbase (within 0.01 s × v)")
T.near(s.road_end, L, 1e-12, "summary.road_end = rt:finish()")
-- the core's own record of each wheel leaving the profile (an independent measure)
local past = s.past_road_end
T.near(past[1], L / speed, 0.011, "front wheel past the end at finish / speed")
T.near(past[2], (L + 3.8) / speed, 0.011, "middle wheel 3.80 m later")
T.near(past[3], (L + 5.25) / speed, 0.011, "last wheel 5.25 m later: inside the run")
T.ok(s.left_profile, "the run says its wheels left the profile")

-- an explicit t_end is kept, and said once when it stops short
-- (not a tail call: the note names the line of the closure that calls vs.simulate)
local note, short = stderr_of(function() local r = vs.simulate(okapi, paving, { speed = 10, t_end = 25 }); return r end)
T.near(short:summary().t_end, 25, 1e-9, "explicit t_end kept")
T.near(short:summary().distance, speed * 25, 1e-9, "distance 69.4 m")
T.ok(note:find("t_end = 25 s at 10 km/h covers 69.4 m of the road, which ends at x = 225.2 m", 1, true) ~= nil,
     "the note gives distance and road end: " .. note)
T.ok(note:find(string.format("crosses it at t = %.2f s", t_cross), 1, true) ~= nil, "the note gives the crossing time")
T.ok(note:find("test_t_end.lua:", 1, true) == 1 or note:find("/test_t_end.lua:", 1, true) ~= nil,
     "the note names the user's line")
T.eq(select(2, note:gsub("\n", "")), 1, "one line")
-- once per call site and situation: a loop makes one note
local function loop() for _ = 1, 3 do vs.simulate(okapi, paving, { speed = 10, t_end = 25 }) end end
local again = stderr_of(loop)
T.eq(select(2, again:gsub("\n", "")), 1, "a loop of the same run: one note")
T.eq(stderr_of(loop), "", "and none the next time round")
T.eq(stderr_of(function() vs.simulate(okapi, paving, { speed = 10, t_end = 90 }) end), "",
     "no note when t_end covers the road")

-- ---- the demo 4x4 on a short bump: simulate, simulate_many, no route ------------------------
local v = T.test_vehicle()
local bump = vs.route.half_round{ lead_in = 2, radius = 0.1, run_out = 5 }
T.near(wheelbase(v), 3.4, 1e-12, "test 4x4 wheelbase")
local cross20 = (bump:finish() + 3.4) / (20 / 3.6)
local opts = { speed = 20, output_dt = 0.05 }
local r = vs.simulate(v, bump, opts)
T.near(r:summary().t_end, math.ceil(cross20 / 0.05 - 1e-9) * 0.05, 1e-9, "rounded up to the run's output_dt")
T.eq(opts.t_end, nil, "the caller's options table is left alone")
local many = vs.simulate_many { { v, bump, { speed = 20 } }, { vehicle = v, route = bump, options = { speed = 40 } } }
T.near(many[1]:summary().t_end, math.ceil(cross20 / 0.01 - 1e-9) * 0.01, 1e-9, "simulate_many: same default")
T.near(many[2]:summary().t_end, math.ceil((bump:finish() + 3.4) / (40 / 3.6) / 0.01 - 1e-9) * 0.01, 1e-9,
       "simulate_many: per job, from its speed")
local default_speed = vs.simulate(v, bump):summary()
T.near(default_speed.t_end, math.ceil((bump:finish() + 3.4) / (30 / 3.6) / 0.01 - 1e-9) * 0.01, 1e-9,
       "no options: the default 30 km/h")
local flat = vs.simulate(v, nil, { t_end = nil, speed = 20 }):summary()
T.near(flat.t_end, 25, 1e-9, "no route: the core's 25 s")
T.eq(flat.road_end, nil, "no route: no road_end")
T.near(flat.distance, 20 / 3.6 * 25, 1e-9, "no route: distance still speed × t_end")

-- ---- vs.optimise's scenarios: the same default (was the front axle's crossing) -------------------
local dir = T.outdir("t_end")
for _, name in ipairs { "history.csv", "lfopc.grf", "lfopc.out", "manifest.lua" } do os.remove(dir .. "/" .. name) end
local ok = pcall(vs.optimise, { vehicle = v, output = dir, progress = false,
  scenarios = { { route = bump, speed = 20 } },
  variables = { { links = { "axle1.damper.c1" }, min = 0.2, max = 4 } },
  objective = function() return nil end }) -- stops at the first evaluation; the manifest is written
T.ok(not ok, "the study stopped as meant")
local manifest = dofile(dir .. "/manifest.lua")
T.near(manifest.scenarios[1].options.t_end, math.ceil(cross20 / 0.01 - 1e-9) * 0.01, 1e-9,
       "optimise: t_end = the last axle's crossing, as vs.simulate")
T.ok(manifest.scenarios[1].options.t_end > bump:finish() / (20 / 3.6) + 0.5,
     "longer than the front axle's crossing by the wheelbase / speed (0.61 s)")

T.done()
