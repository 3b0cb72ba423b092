-- Simulation runs through the Lua API: options and their errors, speed in
-- km/h, channels against rigid-body kinematics worked here, the legacy
-- criteria, windows, files, the road's end, and divergence.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"

local function vehicle(extra)
  local function axle(spacing)
    return { unsprung_mass = 360, spacing = spacing, arm = { d = 0.8, e = 0.05 },
             spring = { count = 2, initial = -0.12, characteristic = vs.characteristic.linear(280e3, 0.3) },
             damper = { count = 2, x = { -5, -2.5, -0.2, 0.55, 2.5, 5 },
                        c = { 2000, 3310, 16175, 11818, 37368, 20000 } },
             tyre = { radius = 0.6, initial = -0.058, count = 2,
                      stiffness = vs.characteristic.linear(600e3, 0.2) } }
  end
  local t = { name = "test 4x4", body = { mass = 13600, pitch_inertia = 45000, cg = { x = 1.5, h = 1.3 } },
              points = { { name = "driver", x = -0.3, h = 1.9 }, { name = "rear", x = 3.6, h = 1.7 } },
              axles = { axle(), axle(3.4) } }
  for k, v in pairs(extra or {}) do t[k] = v end
  return vs.vehicle(t)
end
local v = vehicle()

-- ---- speed is in km/h: the front wheel meets a bump at x = 5 m at t = 5 / v ----
local bump = vs.route.half_round{ lead_in = 5, radius = 0.1, run_out = 20 }
local run = vs.simulate(v, bump, { speed = 36, t_end = 2, output_dt = 0.001 })
local force, time = run:channel "wheel1.force", run:channel "time"
local static, first = force[1], nil
for k = 1, #force do
  if math.abs(force[k] - static) > 100 then first = time[k]; break end
end
-- the wheel centre is over x = 5 - √(r_w(2R) ...) when the tyre first touches
-- the bump; the point follower reacts when the centre reaches the bump: 0.5 s
T.near(first, 5 / 10, 0.002, "36 km/h: the front wheel reaches x = 5 m at 0.5 s")
-- the rear wheel meets it 3.4 m later: its force peak follows the front's by 0.34 s
local function peak_time(name)
  local f, best, at = run:channel(name), 0, nil
  for k = 1, #f do
    if math.abs(f[k] - f[1]) > best then best, at = math.abs(f[k] - f[1]), time[k] end
  end
  return at
end
T.near(peak_time "wheel2.force" - peak_time "wheel1.force", 0.34, 0.01,
       "the rear wheel's force peak comes 3.4 m later")

-- ---- channels against rigid-body kinematics ------------------------------------
run = vs.simulate(v, vs.route.named "belgian_paving", { speed = 30, t_end = 6 })
local z, th = run:channel "cg.z", run:channel "pitch.angle"
local dz = run:channel "driver.z"
local xb, yb = 1.5 - (-0.3), 1.9 - 1.3 -- body frame: ahead of and above the CG
local worst = 0
for k = 1, run:count() do
  local want = z[k] - xb * math.sin(th[k]) + yb * math.cos(th[k]) - yb
  worst = math.max(worst, math.abs(dz[k] - want))
end
T.near(worst, 0, 1e-12, "measuring-point displacement from CG bounce and pitch")
-- velocities are the time derivatives of displacements (central differences, 10 ms)
local vz, dt, worst_v, scale = run:channel "cg.vz", 0.01, 0, 0
for k = 2, run:count() - 1 do
  worst_v = math.max(worst_v, math.abs((z[k + 1] - z[k - 1]) / (2 * dt) - vz[k]))
  scale = math.max(scale, math.abs(vz[k]))
end
T.ok(worst_v < 0.05 * scale, string.format("cg.vz is d(cg.z)/dt (%.3g of %.3g)", worst_v, scale))

-- ---- statistics, windows and the legacy criteria ---------------------------------
local az = run:channel "cg.az"
local sum2, lo, hi = 0, math.huge, -math.huge
for k = 1, #az do sum2 = sum2 + az[k] ^ 2; lo = math.min(lo, az[k]); hi = math.max(hi, az[k]) end
T.near(run:rms "cg.az", math.sqrt(sum2 / #az), 1e-12, "rms")
T.eq(run:min "cg.az", lo, "min")
T.eq(run:max "cg.az", hi, "max")
T.eq(run:criterion(41), run:rms "cg.az", "criterion 41: CG acceleration RMS")
T.eq(run:criterion(42), lo, "criterion 42: its minimum")
T.eq(run:criterion(43), hi, "criterion 43: its maximum")
T.eq(run:criterion(5), run:rms "cg.z", "criterion 5: CG displacement RMS")
T.eq(run:criterion(10), run:max "pitch.angle", "criterion 10: pitch angle max")
T.eq(run:criterion(14), run:rms "wheel2.z", "criterion 14: wheel 2 displacement RMS")
T.eq(run:criterion(59), run:rms "driver.z", "criterion 59: MP1 displacement RMS")
T.eq(run:criterion(76), run:max "rear.az", "criterion 76: MP2 acceleration max")
T.eq(run:criterion(77), run:rms "axle1.spring_force", "criterion 77: axle 1 spring force RMS")
T.eq(run:criterion(92), run:rms "axle2.damper_force", "criterion 92: axle 2 damper force RMS")
T.raises(function() run:criterion(172) end, "axle 4", "criterion 172 needs wheel 4")
T.eq(run:criterion(164), run:rms "wheel2.force", "criterion 164: wheel 2 force RMS")
T.raises(function() run:criterion(20) end, "axle 4, but the vehicle has 2 axles", "wheel 4 on 2 axles")
T.raises(function() run:criterion(173) end, "1 to 172", "criterion out of range")
local window = run:stats("cg.az", 2, 4)
T.eq(window.n, 201, "a 2 s window at 10 ms holds 201 instants")
local wsum2 = 0
for k = 201, 401 do wsum2 = wsum2 + az[k] ^ 2 end
T.near(window.rms, math.sqrt(wsum2 / 201), 1e-12, "windowed rms")
T.raises(function() run:rms "cg.jerk" end, "no channel 'cg.jerk'", "unknown channel")

-- ---- files ------------------------------------------------------------------------
local dir = T.outdir("simulate")
run:csv(dir .. "/run.csv", { "cg.az", "driver.az" })
local lines = {}
for line in io.lines(dir .. "/run.csv") do lines[#lines + 1] = line end
T.eq(lines[1], "time [s],cg.az [m/s^2],driver.az [m/s^2]", "CSV header with units")
T.eq(#lines, run:count() + 1, "CSV rows")
local t5, a5 = lines[6]:match "^([^,]+),([^,]+)"
T.near(tonumber(t5), 0.04, 1e-12, "CSV time column")
T.rel(tonumber(a5), az[5], 1e-9, "CSV values at 10 significant digits")
run:rcd(dir .. "/run.rcd")
local first_rcd = io.lines(dir .. "/run.rcd")()
local cols = {}
for w in first_rcd:gmatch "%S+" do cols[#cols + 1] = w end
T.eq(#cols, 5, ".rcd: time, CG acc, pitch acc, MP1 acc, MP2 acc")
local tmp_left = 0
for name in require("lfs").dir(dir) do if name:find "%.tmp" then tmp_left = tmp_left + 1 end end
T.eq(tmp_left, 0, "no temporary files left")

-- ---- equilibrium and initial perturbations ------------------------------------------
local eq = vs.equilibrium(v)
T.rel(eq.total_wheel_load, eq.total_weight, 1e-9, "wheel loads carry the weight")
T.near(eq.axles[1].deflection, 0, 1e-9, "default option: design ride height")
T.ok(tostring(eq):find("wheel load", 1, true), "the report prints as a table")
local none = vs.simulate(v, nil, { equilibrium = "none", t_end = 0 })
T.eq(none:channel("cg.z")[1], 0, "option none starts from the prescribed position")
local drop = vs.simulate(v, nil, { speed = 0, t_end = 3, initial = { q = { 0.05 } } })
local dz0 = drop:channel "cg.z"
T.near(dz0[1] - eq.q[1], 0.05, 1e-12, "initial.q perturbs the equilibrium")
T.ok(math.abs(dz0[#dz0] - eq.q[1]) < 0.005, "a 50 mm drop dies out in 3 s (damped)")

-- ---- the road's end is reported ------------------------------------------------------
local short = vs.route.level{ length = 10 }
local long_run = vs.simulate(v, short, { speed = 36, t_end = 1.2 })
local summary = long_run:summary()
T.ok(summary.left_profile, "a wheel left the profile")
T.near(summary.past_road_end[1], 1.0, 0.011, "front wheel past x = 10 m at 1 s")
T.eq(summary.past_road_end[2], false, "the rear wheel, 3.4 m behind, not yet")

-- ---- bad options -----------------------------------------------------------------------
T.raises(function() vs.simulate(v, short, { dt = 0 }) end, "dt = 0 must be", "dt = 0")
T.raises(function() vs.simulate(v, short, { dt = -1e-3 }) end, "dt = -0.001", "negative dt")
T.raises(function() vs.simulate(v, short, { output_dt = 0.0015 }) end, "not a whole multiple of dt",
         "output_dt not a multiple of dt")
T.raises(function() vs.simulate(v, short, { t_end = -1 }) end, "t_end = -1", "negative t_end")
T.raises(function() vs.simulate(v, short, { tyre = "balloon" }) end, "expected \"point\", \"sector\" or \"sector_exact\"",
         "unknown tyre")
T.raises(function() vs.simulate(v, short, { equilibrium = "equal" }) end, "equilibrium = \"equal\"",
         "unknown equilibrium option")
T.raises(function() vs.simulate(v, short, { sped = 30 }) end, "unknown option 'sped'", "a typo")
T.raises(function() vs.simulate(v, short, { initial = { q = { 0, 0, 0, 0, 0 } } }) end,
         "initial.q has 5 values, the vehicle has 4 DOF", "too many initial values")
T.raises(function() vs.simulate(short, v) end, "vehsim.vehicle expected", "arguments swapped")

-- ---- divergence: RK4 past its stability limit ends with time and state -------------------
-- (a 3e8 N/m tyre at dt = 0.01 s, kicked by 1 cm, over RK4's 2.8; a negative
-- spring, the old example, is refused as input)
local unstable = vehicle()
unstable.axles[1].tyre.stiffness = vs.characteristic.linear(3e8, 0.2)
local UNSTABLE = { t_end = 5, dt = 0.01, output_dt = 0.01, initial = { q = { 0.01 } } }
local ok, err = pcall(vs.simulate, unstable, short, UNSTABLE)
T.ok(not ok, "an unstable vehicle does not return NaN results")
T.ok(tostring(err):find("t = ", 1, true) and tostring(err):find("cg.z = ", 1, true),
     "the error names the time and the last state: " .. tostring(err))
local partial, msg = vs.simulate(unstable, short, { t_end = 5, dt = 0.01, output_dt = 0.01,
                                                   initial = { q = { 0.01 } }, partial = true })
T.ok(msg and partial:summary().diverged, "partial = true returns the run so far and the message")
T.ok(partial:count() > 1 and partial:summary().t_end < 5, "the run so far holds the good instants")

-- ---- many runs in parallel: the same numbers as one at a time -----------------------
local road = vs.route.named "belgian_paving"
local jobs, singles = {}, {}
for i = 1, 5 do
  local opts = { speed = 20 + 5 * i, t_end = 4 }
  jobs[i] = { v, road, opts }
  singles[i] = vs.simulate(v, road, opts)
end
jobs[6] = { unstable, short, UNSTABLE }
for _, workers in ipairs { 1, 2, 3 } do
  T.eq(vs.workers(workers), workers, "workers set to " .. workers)
  local runs, errors = vs.simulate_many(jobs)
  local same = true
  for i = 1, 5 do
    local a, b = runs[i]:channel "rear.az", singles[i]:channel "rear.az"
    for k = 1, #b do same = same and a[k] == b[k] end
  end
  T.ok(same, workers .. " workers: bit-identical to sequential runs")
  T.ok(runs[6] == false and errors[6]:find("t = ", 1, true), "a failing job reports, the others run")
end
vs.workers(0)

T.done()
