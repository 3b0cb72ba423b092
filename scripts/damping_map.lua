-- scripts/damping_map.lua — the design space of the demo 4x4's dampers over
-- Belgian paving at 30 km/h (thesis Fig. 1.23 did this for the Mingwe
-- vehicle): the improvement of the thesis's objective (the mean of the four
-- VDV(4h)) over the baseline, against the scale factors of the compression
-- (c1..c3) and rebound (c4..c6) damping of both axles, with the paths of
-- LFOPC and Dynamic-Q from the baseline drawn on it.
-- Writes out/damping_map/sweep_map.png (and sweep.csv, the two
-- optimisations' folders). Run: build/vehsim scripts/damping_map.lua [n]
-- (n × n grid, default 12).
local n = tonumber(arg and arg[1]) or 12
local out = "out/damping_map"
local vehicle = vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua")
local common = {
  vehicle = vehicle, scenarios = { { route = "belgian_paving", speed = 30 } },
  criteria = { { numbers = { 1, 2, 3, 4 }, weight = 0.25, abs = true } },
}
local compression = { 24, 25, 26, 87, 88, 89 }
local rebound = { 27, 28, 29, 90, 91, 92 }

local paths = {}
for _, method in ipairs { "lfopc", "dynamic-q" } do
  local study = { method = method, output = out .. "/" .. method, resume = true,
                  variables = { { links = compression, min = 0.12, max = 5, name = "compression" },
                                { links = rebound, min = 0.12, max = 5, name = "rebound" } } }
  for k, v in pairs(common) do study[k] = v end
  local best = vs.optimise(study)
  print(string.format("%-10s %s", method, tostring(best)))
  best.title = method == "lfopc" and "LFOPC" or "Dynamic-Q"
  paths[#paths + 1] = best
end

local sweep = { output = out, paths = paths, resume = true,
                title = "Demo 4x4, Belgian paving 30 km/h: improvement of the mean VDV(4h) over the baseline (%)",
                variables = { { links = compression, from = 0.12, to = 2, count = n, name = "compression damping scale" },
                              { links = rebound, from = 0.12, to = 2, count = n, name = "rebound damping scale" } } }
for k, v in pairs(common) do sweep[k] = v end
local map = vs.sweep(sweep)
print(string.format("%d x %d grid: baseline %.3f, best %.3f at compression %.2f, rebound %.2f (%.1f %% better); map %s",
                    n, n, map.baseline, map.best.f, map.best.x[1], map.best.x[2],
                    100 * (1 - map.best.f / map.baseline), map.files.map))
