-- vehsim.legacy — the thesis's numbered objective criteria (Table 4.2,
-- docs/legacy-numbers.md) as channel statistics of a run.
--
-- legacy.criterion(n) -> { channel =, stat = "rms"|"min"|"max"|"vdv4h", ... }
-- Criteria 1-4 are 4-hour VDVs (CG, CG pitch, MP1, MP2); from 5 on each
-- quantity comes as three numbers: RMS, minimum, maximum. MP1 and MP2 are
-- the vehicle's first and second measuring points.
local M = {}

-- The 56 quantities of criteria 5-172, in Table 4.2's order. A quantity is
-- {channel pattern, kind, index}: "wheel%d.z" with index 1..4, "mp" for
-- measuring points 1..2.
local quantities = {}
local function add(pattern, kind, count)
  for i = 1, count or 1 do quantities[#quantities + 1] = { pattern = pattern, kind = kind, index = i } end
end
add "cg.z"; add "pitch.angle"; add("wheel%d.z", "axle", 4)
add "cg.vz"; add "pitch.rate"; add("wheel%d.vz", "axle", 4)
add "cg.az"; add "pitch.acc"; add("wheel%d.az", "axle", 4)
add("%s.z", "point", 2); add("%s.vz", "point", 2); add("%s.az", "point", 2)
for _, q in ipairs { "spring_force", "damper_force", "bumpstop_force", "deflection", "rate" } do
  add("axle%d." .. q, "axle", 4)
end
for _, q in ipairs { "tyre_deflection", "tyre_rate", "force" } do add("wheel%d." .. q, "axle", 4) end
assert(#quantities == 56)

local VDV = { [1] = "cg", [2] = "pitch", [3] = 1, [4] = 2 } -- 3, 4: measuring points by order

M.count = 4 + 3 * #quantities -- 172

-- Resolve criterion n for a run with n_axles axles and the given point
-- names (in order). Returns the channel (or VDV target) and the statistic.
function M.criterion(n, n_axles, points)
  if math.type(n) ~= "integer" or n < 1 or n > M.count then
    error(string.format("criterion %s: numbers run from 1 to %d", tostring(n), M.count), 3)
  end
  local function point(i)
    local name = points[i]
    if not name then
      error(string.format("criterion %d refers to measuring point MP%d, but the vehicle has %d point%s",
                          n, i, #points, #points == 1 and "" or "s"), 4)
    end
    return name
  end
  if n <= 4 then
    local target = VDV[n]
    return { stat = "vdv4h", target = type(target) == "number" and point(target) or target }
  end
  local q = quantities[(n - 5) // 3 + 1]
  local stat = ({ "rms", "min", "max" })[(n - 5) % 3 + 1]
  local channel
  if q.kind == "axle" then
    if q.index > n_axles then
      error(string.format("criterion %d refers to axle %d, but the vehicle has %d axles", n, q.index, n_axles), 3)
    end
    channel = q.pattern:format(q.index)
  elseif q.kind == "point" then
    channel = q.pattern:format(point(q.index))
  else
    channel = q.pattern
  end
  return { stat = stat, channel = channel }
end

return M
