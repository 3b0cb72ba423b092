-- bench/lib/mpi_bench.lua — the parts bench/bench_mpi.sh runs (on 1..N ranks):
--   vehsim mpi_bench.lua sweep OUT      the demo 4x4 over the Belgian paving at 10 km/h (a run three
--                                       times as long as at 30), an 8 x 8 damping grid (+ the baseline: 65 points);
--                                       prints "sweep SECONDS POINTS BYTES_OUT BYTES_IN"
--   vehsim mpi_bench.lua startup        the same without the sweep (what a rank costs to start)
--   vehsim mpi_bench.lua pingpong N     ranks 0 and 1: N round trips of a study's point
--                                       and answer messages (2 and 6 variables) through
--                                       vehsim's transport; prints bytes and µs
--   vehsim mpi_bench.lua okapi          one simulation of each Okapi case-study scenario
--                                       (scripts/okapi_case_study.lua), one thread: seconds
local distribute = require "vehsim.distribute"
local what = arg[1]

if what == "sweep" or what == "startup" then
  local v = vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua")
  vs.route.named "belgian_paving"
  if what == "startup" then return end -- what every rank costs before the study
  -- a 2-point sweep first: every rank reaches it (the ranks start at different
  -- moments), so that the one timed below starts together on every rank
  vs.sweep { vehicle = v, output = arg[2] .. "/warm-up", progress = false,
    scenarios = { { route = vs.route.half_round { lead_in = 1, radius = 0.05, run_out = 1 }, speed = 30 } },
    objective = function(runs) return runs[1]:vdv4h "cg" end,
    variables = { { links = { "axle*.damper.c1" }, values = { 1, 2 } } } }
  local s = distribute.stats
  s.points, s.bytes_out, s.bytes_in, s.by_rank = 0, 0, 0, {} -- the timed sweep's alone
  local t0 = vs.wall_clock()
  local r = vs.sweep { vehicle = v, output = arg[2], progress = false,
    scenarios = { { route = "belgian_paving", speed = 10 } },
    objective = function(runs) return runs[1]:vdv4h "cg" end,
    variables = { { links = { "axle*.damper.c1", "axle*.damper.c2", "axle*.damper.c3" }, from = 0.4, to = 2.5,
                    count = 8, name = "compression" },
                  { links = { "axle*.damper.c4", "axle*.damper.c5", "axle*.damper.c6" }, from = 0.4, to = 2.5,
                    count = 8, name = "rebound" } } }
  local by = {}
  for k = 1, vs.mpi.size do by[k] = tostring(s.by_rank[k] or (vs.mpi.size == 1 and r.simulations or 0)) end
  print(string.format("sweep %.3f %d %d %d %d %s best %a", vs.wall_clock() - t0, r.simulations, s.bytes_out,
                      s.bytes_in, s.points, table.concat(by, "/"), r.best.f))
elseif what == "pingpong" then
  local link = require "vehsim.mpi_link"
  local n = tonumber(arg[2]) or 2000
  local function point(k) local x = {} for i = 1, k do x[i] = 1 / (i + 2) end return { id = 17, x = x } end
  -- an answer: F, the constraint values and (criteria objectives) the terms
  local function answer(k, m)
    local g, terms = {}, {}
    for j = 1, k do g[j] = -1 / (j + 6) end
    for j = 1, m do terms[j] = { weight = 0.25, value = 1 / (j + 1) } end
    return { id = 17, f = 10 / 3, g = g, terms = terms }
  end
  for _, case in ipairs { { "2 variables, 1 constraint", point(2), answer(1, 0) },
                          { "6 variables, no constraint (Okapi)", point(6), answer(0, 0) },
                          { "6 variables, 28 criteria terms", point(6), answer(0, 28) } } do
    local p, a = distribute.encode(case[2]), distribute.encode(case[3])
    local t0 = vs.wall_clock() -- the Lua part alone: both messages written and read
    for _ = 1, n do
      distribute.decode(distribute.encode(case[2]), 0)
      distribute.decode(distribute.encode(case[3]), 1)
    end
    local lua_us = (vs.wall_clock() - t0) / n * 1e6
    if vs.mpi.rank == 0 then
      local t0 = vs.wall_clock()
      for _ = 1, n do
        link.send(1, 2, distribute.encode(case[2]))
        local _, _, bytes = link.recv(1)
        distribute.decode(bytes, 1)
      end
      local us = (vs.wall_clock() - t0) / n * 1e6
      print(string.format("pingpong %q point %d B answer %d B round trip %.1f us (of which encoding %.1f us)",
                          case[1], #p, #a, us, lua_us))
    elseif vs.mpi.rank == 1 then
      for _ = 1, n do
        local _, _, bytes = link.recv(0)
        distribute.decode(bytes, 0)
        link.send(0, 3, distribute.encode(case[3]))
      end
    end
  end
elseif what == "okapi" then
  vs.workers(1)
  local v = vs.vehicle.load(vs.data_dir .. "/vehicles/okapi6x6.lua")
  local cases = { { "dirt40", "dirt_road", 40 }, { "dirt60", "dirt_road", 60 }, { "dirt70", "dirt_road", 70 },
                  { "ditch20", "ditch_bump", 20, "sector" }, { "ditch30", "ditch_bump", 30, "sector" },
                  { "belgian30", "belgian_paving", 30 }, { "belgian40", "belgian_paving", 40 } }
  for _, c in ipairs(cases) do
    local road = vs.route.named(c[2]) -- loaded once, as in a study: not timed
    local best = math.huge
    for _ = 1, 2 do -- the faster of two (the first also builds the sector tyre's contact map)
      local t0 = vs.wall_clock()
      vs.simulate(v, road, { speed = c[3], tyre = c[4] or "point" })
      best = math.min(best, vs.wall_clock() - t0)
    end
    print(string.format("okapi %s %.3f", c[1], best))
  end
end
