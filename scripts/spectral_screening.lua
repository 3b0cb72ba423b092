-- scripts/spectral_screening.lua — screen the demo 4x4's dampers spectrally, then confirm
-- in the time domain (docs/tutorials/spectral-screening.md).
--   1. the ride modes of the baseline (vs.modes);
--   2. a 7 x 7 sweep of the compression (X1) and rebound (X2) scales of both dampers,
--      objective the thesis's (mean of the four VDV(4 h): CG, pitch, MP1, MP2) as eVDV
--      from the response spectrum over Belgian paving's own PSD at 30 km/h: no simulation;
--   3. the same objective simulated over Belgian paving at 30 km/h for the baseline, the
--      spectral optimum and the grid's diagonal, to see how far the linear ranking holds.
-- Run: build/vehsim scripts/spectral_screening.lua [output-dir]   (default out/spectral)
local out = arg and arg[1] or "out/spectral"
os.execute("mkdir -p " .. out)
local v = vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua")
local paving = vs.route.named "belgian_paving"

print(vs.modes(v))
vs.plot.modes(v, out .. "/modes.png")

local compression = { "axle*.damper.c1", "axle*.damper.c2", "axle*.damper.c3" }
local rebound = { "axle*.damper.c4", "axle*.damper.c5", "axle*.damper.c6" }
local values = { 0.12, 0.25, 0.5, 0.75, 1, 1.5, 2 }
local function objective(runs)
  local r = runs[1]
  return (r:vdv4h "cg" + r:vdv4h "pitch" + r:vdv4h "mp1" + r:vdv4h "mp2") / 4
end

local t0 = vs.wall_clock()
local screen = vs.sweep{
  vehicle = v, objective = objective, output = out .. "/screen", progress = false, resume = true,
  scenarios = { { spectral = true, road = "belgian_paving", speed = 30, name = "paving 30 (spectral)" } },
  variables = { { links = compression, values = values, name = "X1 compression" },
                { links = rebound, values = values, name = "X2 rebound" } },
}
local t_screen = vs.wall_clock() - t0
print(string.format("spectral screening: %d points in %.2f s; baseline F = %.3f, best F = %.3f at X = (%.2f, %.2f)",
                    #values * #values, t_screen, screen.baseline, screen.best.f, screen.best.x[1], screen.best.x[2]))

-- confirm in the time domain: the same objective, simulated
local function scaled(x1, x2)
  local w = v:copy()
  for a = 1, 2 do
    for c = 1, 6 do
      local path = ("axle%d.damper.c%d"):format(a, c)
      w:set(path, v:get(path) * (c <= 3 and x1 or x2))
    end
  end
  return w
end
local points = { { 1, 1 }, { screen.best.x[1], screen.best.x[2] } }
for _, x in ipairs(values) do points[#points + 1] = { x, x } end
local jobs = {}
for i, p in ipairs(points) do jobs[i] = { scaled(p[1], p[2]), paving, { speed = 30 } } end
t0 = vs.wall_clock()
local runs = vs.simulate_many(jobs)
local t_sim = vs.wall_clock() - t0
print(string.format("time domain: %d simulations in %.2f s", #jobs, t_sim))
print("    X1     X2   F spectral   F simulated")
local rows = { "x1,x2,f_spectral,f_simulated" }
for i, p in ipairs(points) do
  local lin, fs = vs.linearise(scaled(p[1], p[2])), 0
  for _, out in ipairs { "cg.az", "pitch.acc", "mp1.az", "mp2.az" } do
    local r = lin:ride_spectrum { speed = 30, road = paving, output = out }
    fs = fs + 1.4 * r.rms * 14400 ^ 0.25 / 4    -- eVDV over 4 h
  end
  local ft = objective { runs[i] }
  print(string.format("  %5.2f  %5.2f   %10.3f   %11.3f", p[1], p[2], fs, ft))
  rows[#rows + 1] = string.format("%g,%g,%.6g,%.6g", p[1], p[2], fs, ft)
end
local f = assert(io.open(out .. "/confirm.csv", "w"))
f:write(table.concat(rows, "\n"), "\n")
f:close()
