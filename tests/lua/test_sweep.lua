-- Design-space studies: vs.sweep's grid against simulations made here one
-- by one, its improvement map, resume, 1-D sweeps and bad definitions; and
-- vs.multistart's distinct optima; vs.plot.map renders.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"

local v = vs.vehicle.load(T.source_dir .. "/vehicles/demo4x4.lua")
local bump = vs.route.half_round{ lead_in = 2, radius = 0.1, run_out = 5 }
local dir = T.outdir("sweep")
os.execute("rm -rf '" .. dir .. "'/grid '" .. dir .. "'/line '" .. dir .. "'/multi '" .. dir .. "'/lhs") -- fresh outputs
local objective = function(runs) return runs[1]:vdv4h "cg" end
local scen = { { route = bump, speed = 20, options = { t_end = 3 } } }

local r = vs.sweep{ vehicle = v, scenarios = scen, objective = objective, output = dir .. "/grid", progress = false,
  variables = { { links = { "axle*.damper.c1", "axle*.damper.c2", "axle*.damper.c3" }, values = { 0.5, 1, 2 }, name = "compression" },
                { links = { "axle*.damper.c4", "axle*.damper.c5", "axle*.damper.c6" }, from = 0.5, to = 1.5, count = 3, name = "rebound" } } }
T.eq(#r.f, 3, "three rows (rebound)")
T.eq(#r.f[1], 3, "three columns (compression)")
-- an independent evaluation of one grid point: scale by hand, simulate, VDV
local w = v:copy()
for _, axle in ipairs { 1, 2 } do
  for c = 1, 3 do w:set(("axle%d.damper.c%d"):format(axle, c), v:get(("axle%d.damper.c%d"):format(axle, c)) * 2) end
  for c = 4, 6 do w:set(("axle%d.damper.c%d"):format(axle, c), v:get(("axle%d.damper.c%d"):format(axle, c)) * 1.5) end
end
local direct = vs.simulate(w, bump, { speed = 20, t_end = 3 }):vdv4h "cg"
T.eq(r.f[3][3], direct, "grid point (2, 1.5) equals a simulation made by hand")
local base = vs.simulate(v, bump, { speed = 20, t_end = 3 }):vdv4h "cg"
T.eq(r.baseline, base, "the baseline is X = (1, 1)")
T.near(r.improvement[3][3], 100 * (base - direct) / base, 1e-9, "improvement in percent")
T.eq(r.f[2][2], base, "(1, 1) on the grid is the baseline")
T.ok(r.best.f <= r.f[2][2], "the best point is no worse than the baseline")
local lines = 0
for _ in io.lines(r.files.csv) do lines = lines + 1 end
T.eq(lines, 1 + 9, "sweep.csv: a header and one line per point (the baseline is on the grid)")
local png = io.open(r.files.map, "rb"):read(8)
T.eq(png, "\137PNG\r\n\26\n", "the map is a PNG")
local again = vs.sweep{ vehicle = v, scenarios = scen, objective = objective, output = dir .. "/grid", resume = true,
  progress = false,
  variables = { { links = { "axle*.damper.c1", "axle*.damper.c2", "axle*.damper.c3" }, values = { 0.5, 1, 2 }, name = "compression" },
                { links = { "axle*.damper.c4", "axle*.damper.c5", "axle*.damper.c6" }, from = 0.5, to = 1.5, count = 3, name = "rebound" } } }
T.eq(again.simulations, 0, "resume: nothing simulated twice")
T.eq(again.f[3][3], r.f[3][3], "resume: the same numbers")

local line = vs.sweep{ vehicle = v, scenarios = scen, objective = objective, output = dir .. "/line", progress = false,
  variables = { { links = { 24, 87 }, values = { 0.5, 1, 1.5, 2 } } } }
T.eq(#line.f, 4, "a 1-D sweep")
T.ok(io.open(line.files.map, "rb"):read(4) == "\137PNG", "1-D sweep plot")

T.raises(function()
  vs.sweep{ vehicle = v, scenarios = scen, objective = objective, output = dir .. "/bad",
            variables = { { links = { 24 }, values = { 1, 2 } }, { links = { 25 }, values = { 1, 2 } }, { links = { 26 }, values = { 1, 2 } } } }
end, "one or two variables", "three variables")
T.raises(function()
  vs.sweep{ vehicle = v, scenarios = scen, objective = objective, output = dir .. "/bad",
            variables = { { links = { 24 }, values = { 1, 0.5 } } } }
end, "values must increase", "unordered values")
T.raises(function()
  vs.sweep{ vehicle = v, scenarios = scen, objective = objective, output = dir .. "/bad",
            variables = { { links = { 24 }, values = { -1, 2 } } } }
end, "values[1] = -1 must be a number > 0", "a sign-changing value")
T.raises(function()
  vs.sweep{ vehicle = v, scenarios = scen, objective = objective, output = dir .. "/bad",
            variables = { { links = { 24 }, from = 0.5, to = 2, count = 1 } } }
end, "count must be an integer >= 2", "count")

-- multi-start: two starts of a quick study, the optima listed
local ms = vs.multistart{ vehicle = v, scenarios = scen, objective = objective, output = dir .. "/multi",
  progress = false, options = { max_steps = 15 }, starts = { { 0.5, 0.5 }, { 3, 3 } },
  variables = { { links = { 24, 87 }, min = 0.2, max = 4 }, { links = { 27, 90 }, min = 0.2, max = 4 } } }
T.eq(#ms.runs, 2, "one optimisation per start")
T.ok(#ms.optima >= 1 and #ms.optima <= 2, "distinct optima: " .. #ms.optima)
T.ok(ms.optima[1].f <= ms.runs[1].f and ms.optima[1].f <= ms.runs[2].f, "optima sorted, best first")
local lhs = vs.multistart{ vehicle = v, scenarios = scen, objective = objective, output = dir .. "/lhs",
  progress = false, options = { max_steps = 5 }, count = 3, seed = 7,
  variables = { { links = { 24, 87 }, min = 0.2, max = 4 } } }
local seen = {}
for _, s in ipairs(lhs.starts) do
  T.ok(s[1] >= 0.2 and s[1] <= 4, "Latin-hypercube start inside the bounds")
  seen[math.floor((s[1] - 0.2) / (3.8 / 3))] = true
end
T.ok(seen[0] and seen[1] and seen[2], "one start in each third of the range")

T.raises(function() vs.plot.map{ x = { 1, 2 }, y = { 1, 2 }, z = { { 1, 2 } }, file = dir .. "/m.png" } end,
         "z must hold one row per y value", "map shape checked")
T.done()
