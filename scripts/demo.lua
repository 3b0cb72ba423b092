-- scripts/demo.lua — the main job: the thesis's demo vehicle over Belgian
-- paving at 30 km/h (thesis §3.16, §4.2, Table 4.3).
--
-- Prints the vehicle, its static equilibrium, the RMS/min/max table of
-- Table 4.3 beside the thesis's values, and the four 4-hour vibration dose
-- values with their mean — the thesis's objective (18.60 in the thesis; our
-- Belgian paving is rebuilt from another measured road, so expect the same
-- order, not the same number). Writes to out/ (or the directory given):
-- demo_run.csv (every channel), demo.rms/.csv/.vdv (the report), time
-- histories, the dampers' operating range (thesis Fig. 4.21), the road, and
-- a side-view animation.
-- Run: build/vehsim scripts/demo.lua [output-dir]
local lfs = require "lfs"

local out = arg and arg[1] or "out"
lfs.mkdir(out)
local vehicle = vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua")
local road = vs.route.named "belgian_paving"
local speed = 30 -- km/h

print(vehicle)
print()
print(vs.equilibrium(vehicle))
print()

local t0 = os.clock()
local run = vs.simulate(vehicle, road, { speed = speed, dt = 0.001, output_dt = 0.01,
                                         t_end = road:finish() / (speed / 3.6) })
local elapsed = os.clock() - t0
print(string.format("%s  (%.3f s of CPU for %d RK4 steps)", tostring(run), elapsed, run:summary().steps))
print()

-- Table 4.3 of the thesis (docs/theory/cases.md), beside ours
local thesis = {
  { "wheel1.z", 0.016, -0.072, 0.040 },
  { "cg.az", 1.132, -4.507, 2.874 },
  { "pitch.acc", 0.755, -2.252, 2.416 },
  { "mp1.az", 1.854, -7.574, 5.771 },
  { "mp2.az", 1.858, -6.939, 5.841 },
  { "axle1.spring_force", 66875, -86020, -50941 },
  { "axle1.damper_force", 10671, -22931, 37783 },
  { "axle1.deflection", 0.008, -0.029, 0.028 },
  { "axle1.rate", 0.146, -0.727, 0.790 },
  { "wheel1.tyre_deflection", 0.060, -0.087, -0.018 },
  { "wheel1.force", 70493, -104290, -24405 },
}
print(string.format("%-24s %-8s %12s %12s %12s   %12s %12s %12s", "channel", "unit", "RMS", "min", "max",
                    "thesis RMS", "min", "max"))
for _, row in ipairs(thesis) do
  local s = run:stats(row[1])
  print(string.format("%-24s %-8s %12.4g %12.4g %12.4g   %12.4g %12.4g %12.4g", row[1],
                      vs.plot.channel_unit(row[1]), s.rms, s.min, s.max, row[2], row[3], row[4]))
end
print()

-- the thesis's objective: the mean of the four VDV(4h), criteria 1-4
local names = { "CG vertical (Wb)", "CG pitch (We)", "MP1 driver (Wb)", "MP2 rear passenger (Wb)" }
local sum = 0
for n = 1, 4 do
  local value = run:criterion(n)
  sum = sum + value
  print(string.format("VDV(4h) %-26s %8.3f %s", names[n], value, n == 2 and "rad/s^1.75" or "m/s^1.75"))
end
print(string.format("objective: mean of the four VDV(4h) = %.3f  (thesis: 18.60)", sum / 4))
print()

-- files
run:csv(out .. "/demo_run.csv")
local report = run:report()
report:write(out .. "/demo")
vs.plot.run(run, { "cg.az", "pitch.acc", "mp1.az", "mp2.az" }, out .. "/demo_accelerations.png",
            { title = "Demo 4x4, Belgian paving, 30 km/h: accelerations" })
vs.plot.run(run, { "axle1.deflection", "axle1.damper_force", "wheel1.force" }, out .. "/demo_axle1.png",
            { title = "Demo 4x4, Belgian paving, 30 km/h: front axle" })
vs.plot.operating_range(run, 1, "damper", out .. "/demo_damper_range.png",
                        { title = "Front damper: the range used on Belgian paving (thesis Fig. 4.21)" })
vs.plot.route(road, out .. "/demo_road.png", { title = "Belgian paving (rebuilt from the Untertürkheim scan)" })
vs.animate(run, out .. "/demo_animation.gif", { from = 0.8, to = 6, size = { 900, 420 }, exaggerate = 4,
           title = "Demo 4x4 over Belgian paving, 30 km/h (vertical motion ×4)" })
print("written to " .. out .. "/: demo_run.csv, demo.rms/.csv/.vdv, demo_accelerations.png, demo_axle1.png, " ..
      "demo_damper_range.png, demo_road.png, demo_animation.gif")
