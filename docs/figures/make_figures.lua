-- docs/figures/make_figures.lua — draws every figure of the user guide with the
-- project's own plotting functions (vs.plot.*, i.e. gnuplot).
--
-- Run: build/vehsim docs/figures/make_figures.lua [output-dir] [--quick]
--      or `make docs` / `cmake --build build --target docs` (cmake/docs.cmake)
-- Writes into docs/figures/ (or output-dir): characteristic.png, roads.png,
-- tyre_halfround.png, time_history.png, weighting.png, operating_range.png,
-- sweep_map.png (skipped with --quick: it needs ~40 simulations and two
-- optimisations, about 15 s on two cores). Every picture is at most 800×500.
local lfs = require "lfs"

local here = debug.getinfo(1, "S").source:match "^@(.*)/[^/]*$" or "."
local out, quick = here, false
for _, a in ipairs(arg or {}) do
  if a == "--quick" then quick = true else out = a end
end
lfs.mkdir(out)
local size = { 800, 500 }
local written = {}
local function done(file) written[#written + 1] = file; io.stderr:write("  ", file, "\n") end

local demo = vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua")
local okapi = vs.vehicle.load(vs.data_dir .. "/vehicles/okapi6x6.lua")

-- 1. characteristics: the demo 4x4's damper beside the Okapi's baseline damper (one unit each)
done(vs.plot.characteristic({ { demo.axles[1].damper.characteristic, title = "demo 4x4 damper" },
                              { okapi.axles[1].damper.characteristic, title = "Okapi Damper_new (Table 5.3)" } },
                            out .. "/characteristic.png",
                            { title = "Damper characteristics (one damper; rebound > 0)", kind = "damper",
                              size = size }))

-- 2. roads: the first 40 m of three shipped routes
local roads = { { vs.route.named "belgian_paving", title = "belgian_paving" },
                { vs.route.named "ditch_bump", title = "ditch_bump" },
                { vs.route.named "dirt_road", title = "dirt_road" } }
done(vs.plot.route(roads, out .. "/roads.png", { from = 0, to = 40, size = size,
                                                 title = "Shipped routes, first 40 m (routes/*.lua)" }))

-- 3. tyre models over the 200 mm half-round bump (kinematic rig, docs/theory/sector-tyre.md)
done(vs.plot.tyre_sweep(vs.route.named "halfround_200mm", out .. "/tyre_halfround.png",
                        { radius = 0.62, deflection = -0.04, from = 8.8, to = 11.2, step = 0.002,
                          size = size, title = "Point follower vs sector tyre, 200 mm half-round bump" }))

-- 4. a time history: the demo 4x4 over Belgian paving at 30 km/h (tutorial chapter 3)
local road = vs.route.named "belgian_paving"
local run = vs.simulate(demo, road, { speed = 30, t_end = road:finish() / (30 / 3.6) })
done(vs.plot.run(run, { "cg.az", "pitch.acc", "mp1.az" }, out .. "/time_history.png",
                 { from = 0, to = 15, size = size, title = "Demo 4x4, Belgian paving, 30 km/h" }))

-- 5. frequency weightings |W(f)| (docs/theory/ride-comfort.md)
local f = {}
for i = 0, 200 do f[#f + 1] = 10 ^ (-1.3 + 3.3 * i / 200) end -- 0.05 .. 100 Hz
local series = {}
for _, w in ipairs { "Wb", "Wk", "Wd", "We", "Wf" } do
  local mag = vs.comfort.response(w, f)
  series[#series + 1] = { x = f, y = mag, title = w }
end
done(vs.plot.xy { file = out .. "/weighting.png", series = series, size = size,
                  title = "Frequency weightings |W(f)| (BS 6841, ISO 2631-1)", xlabel = "frequency (Hz)",
                  ylabel = "|W(f)|", xrange = { 0.05, 100 }, yrange = { 1e-3, 2 },
                  commands = { "set logscale xy" }, key = "bottom right" })

-- 6. the front dampers' operating range on that run (thesis Fig. 4.21)
done((vs.plot.operating_range(run, 1, "damper", out .. "/operating_range.png",
                              { size = size, histogram = true,
                                title = "Axle 1 damper: range used over Belgian paving, 30 km/h" })))

-- 7. the design space of the thesis's §4.2 example, with LFOPC's and Dynamic-Q's paths
if not quick then
  local tmp = os.tmpname()
  os.remove(tmp)
  lfs.mkdir(tmp)
  local study = {
    vehicle = demo, scenarios = { { route = "belgian_paving", speed = 30 } },
    variables = { { links = { 24, 25, 26, 87, 88, 89 }, min = 0.12, max = 5, name = "X1 compression" },
                  { links = { 27, 28, 29, 90, 91, 92 }, min = 0.12, max = 5, name = "X2 rebound" } },
    criteria = { { numbers = { 1, 2, 3, 4 }, weight = 0.25, abs = true } }, progress = false,
  }
  local function with(t) local s = {} for k, v in pairs(study) do s[k] = v end for k, v in pairs(t) do s[k] = v end return s end
  local lfopc = vs.optimise(with { method = "lfopc", output = tmp .. "/lfopc" })
  -- (an evaluation cap keeps `make docs` bounded whatever the method does)
  local dynq = vs.optimise(with { method = "dynamic-q", output = tmp .. "/dynq",
                                  options = { max_evaluations = 400 } })
  lfopc.title, dynq.title = "LFOPC", "Dynamic-Q"
  local sweep = vs.sweep { vehicle = demo, scenarios = study.scenarios, criteria = study.criteria,
                           variables = { { links = study.variables[1].links, from = 0.2, to = 1.6, count = 8,
                                           name = "X1 compression" },
                                         { links = study.variables[2].links, from = 0.2, to = 1.6, count = 8,
                                           name = "X2 rebound" } },
                           paths = { lfopc, dynq }, output = tmp .. "/sweep", progress = false,
                           title = "Demo 4x4, Belgian paving 30 km/h: improvement over X = (1, 1) (%)" }
  local target = out .. "/sweep_map.png"
  assert(os.rename(sweep.files.map, target))
  done(target)
  for _, d in ipairs { "lfopc", "dynq", "sweep" } do
    for name in lfs.dir(tmp .. "/" .. d) do
      if name ~= "." and name ~= ".." then os.remove(tmp .. "/" .. d .. "/" .. name) end
    end
    lfs.rmdir(tmp .. "/" .. d)
  end
  lfs.rmdir(tmp)
  print(string.format("sweep: best F %.3f at X = (%.2f, %.2f); LFOPC %.3f in %d simulations, Dynamic-Q %.3f in %d",
                      sweep.best.f, sweep.best.x[1], sweep.best.x[2], lfopc.f, lfopc.simulations, dynq.f,
                      dynq.simulations))
end
print(string.format("%d figures written to %s", #written, out))
