-- bench/bench_tyre_okapi.lua — the sector tyre's cost for the Okapi 6x6 on the shipped
-- routes: CPU time of a run with the point follower and with the sector model from the
-- road's contact map (best of 3, the two measured in turns so that both see the same load
-- on a shared machine), the first sector run (which builds the map) and an exact-sector run
-- (5 s, scaled). Prints figures; never fails on time.
-- Run: build/vehsim bench/bench_tyre_okapi.lua
local vehicle = vs.vehicle.load(vs.data_dir .. "/vehicles/okapi6x6.lua")
local function now() return os.clock() end
for _, rt in ipairs { { "belgian_paving", 30 }, { "halfround_200mm", 20 }, { "dirt_road", 40 } } do
  local road = vs.route.named(rt[1])
  local t_end = math.min(road:finish() / (rt[2] / 3.6), 20)
  local c0 = now(); vs.simulate(vehicle, road, { speed = rt[2], t_end = t_end, tyre = "sector" }); local first = now() - c0
  local best = { point = 1e9, sector = 1e9 }
  for rep = 1, 3 do
    for _, m in ipairs { "point", "sector" } do
      local c = now(); vs.simulate(vehicle, road, { speed = rt[2], t_end = t_end, tyre = m }); best[m] = math.min(best[m], now() - c)
    end
  end
  local c = now(); vs.simulate(vehicle, road, { speed = rt[2], t_end = math.min(t_end, 5), tyre = "sector_exact" }); local ex = (now() - c) * t_end / math.min(t_end, 5)
  print(string.format("%-16s %5.1f s simulated: point %.3f s, sector %.3f s (ratio %.2f), first sector run incl. map build %.2f s, exact ~%.1f s (ratio %.0f)",
    rt[1], t_end, best.point, best.sector, best.sector / best.point, first, ex, ex / best.point))
end
