-- bench/bench_study_costs.lua — what a study pays per simulation beside the
-- integration (issue 18): the objective (the thesis's four VDV(4h) criteria,
-- run:criterion 1-4), the comfort weighting inside it (four weightings of a
-- whole-run channel), and the recording (estimated as the time saved by
-- recording every 0.1 s instead of every 0.01 s, scaled by 10/9), each as a
-- share of one simulation. CPU times of this thread (os.clock), best of 5.
-- Prints figures; never fails on time. Target: the weighting <= 10 %.
-- Run: build/vehsim bench/bench_study_costs.lua
local C = vs.core.comfort
local function best(f, n)
  local b = math.huge
  for _ = 1, n or 5 do
    local t0 = os.clock()
    local inner = f() -- a function may time its own part
    b = math.min(b, inner or os.clock() - t0)
  end
  return b
end

local demo = vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua")
local okapi = vs.vehicle.load(vs.data_dir .. "/vehicles/okapi6x6.lua")
local cases = {
  { "demo 4x4, Belgian paving 30 km/h", demo, "belgian_paving", 30, "point" },
  { "Okapi 6x6, dirt road 40 km/h", okapi, "dirt_road", 40, "point" },
  { "Okapi 6x6, ditch bump 20 km/h, sector", okapi, "ditch_bump", 20, "sector" },
}
print(string.format("%-40s %9s %8s %10s %9s %10s", "per simulation", "simulate", "outputs", "objective", "weighting",
                    "recording"))
for _, c in ipairs(cases) do
  local name, v, route, speed, tyre = c[1], c[2], vs.route.named(c[3]), c[4], c[5]
  local opts = { speed = speed, tyre = tyre }
  local run = vs.simulate(v, route, opts)
  local sim = best(function() vs.simulate(v, route, opts) end)
  local objective = best(function()
    local r = vs.simulate(v, route, opts) -- a fresh run: its channels are laid out on first use
    local t0 = os.clock()
    for k = 1, 4 do r:criterion(k) end
    return os.clock() - t0
  end)
  local dt = run:channel("time")[2] - run:channel("time")[1]
  local channels = { "cg.az", "pitch.acc" }
  for _, p in ipairs(run:points()) do channels[#channels + 1] = p .. ".az" end
  local xs = {}
  for i = 1, 4 do xs[i] = run:channel(channels[i]) end
  local weighting = best(function()
    for i = 1, 4 do C.weight(xs[i], dt, i == 2 and "We" or "Wb") end
  end)
  local sparse = {}
  for k, val in pairs(opts) do sparse[k] = val end
  sparse.output_dt = 0.1
  local coarse = best(function() vs.simulate(v, route, sparse) end)
  local recording = math.max(0, sim - coarse) * 10 / 9
  print(string.format("%-40s %7.1f ms %8d %4.1f ms %3.0f%% %8.1f %% %8.1f %%", name, 1e3 * sim, run:count(),
                      1e3 * objective, 100 * objective / sim, 100 * weighting / sim, 100 * recording / sim))
end
print("(objective: run:criterion 1-4 on a fresh run, channel layout included; weighting: 4 x vs.core.comfort.weight;")
print(" recording: simulate at output_dt 0.01 s minus 0.1 s, x 10/9 — an estimate, noisy on a shared machine)")
