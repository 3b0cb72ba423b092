-- bench/lib/demo_studies.lua — the thesis's demo studies (§4.2: demo 4x4, Belgian
-- paving, 30 km/h, the mean of the four VDV(4h)), shared by the study benchmarks.
-- variables(2): the front and rear damper scales; variables(7): the spring
-- scale and six damper pieces. Not a benchmark itself (./run bench runs bench/*.lua).
local M = {}
M.scenarios = { { route = "belgian_paving", speed = 30 } }
M.criteria = { { numbers = { 1, 2, 3, 4 }, weight = 0.25, abs = true } }
function M.variables(n)
  if n == 2 then
    return { { links = { 24, 25, 26, 87, 88, 89 }, min = 0.12, max = 5 },
             { links = { 27, 28, 29, 90, 91, 92 }, min = 0.12, max = 5 } }
  end
  local vars = { { links = { 12, 13, 14, 15, 16, 17, 75, 76, 77, 78, 79, 80 }, min = 0.12, max = 5 } }
  for i = 1, 6 do vars[i + 1] = { links = { 23 + i, 86 + i }, min = 0.12, max = 5 } end
  return vars
end
return M
