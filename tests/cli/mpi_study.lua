-- tests/cli/mpi_study.lua — the studies test_mpi.sh runs on 1 and on 3 ranks:
--   vehsim mpi_study.lua sweep|optimise|multistart|fail|root_only OUT [resume]
-- The demo 4x4 over a short half-round bump (0.25 s of simulation a point).
-- VEHSIM_TEST_SLOW=S makes each point S seconds slower (the kill test).
local what, out, resume = arg[1], arg[2], arg[3] == "resume"
local v = vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua")
local bump = vs.route.half_round { lead_in = 2, radius = 0.1, run_out = 3 }
local scenarios = { { route = bump, speed = 20, options = { t_end = 2 }, name = "bump 20" },
                    { route = bump, speed = 35, options = { t_end = 1.5 }, name = "bump 35" } }
local function objective(runs)
  local slow = tonumber(os.getenv "VEHSIM_TEST_SLOW" or "") -- read here: not part of the study's identity
  if slow then local t = vs.wall_clock() + slow; while vs.wall_clock() < t do end end
  return runs[1]:vdv4h "cg" + 0.5 * runs[2]:vdv4h "cg"
end
local damping = { { links = { "axle*.damper.c1", "axle*.damper.c2", "axle*.damper.c3" }, min = 0.2, max = 3,
                    name = "compression" },
                  { links = { "axle*.damper.c4", "axle*.damper.c5", "axle*.damper.c6" }, min = 0.2, max = 3,
                    name = "rebound" } }

local function sweep()
  return vs.sweep { vehicle = v, scenarios = scenarios, objective = objective, output = out, progress = false,
    resume = resume or nil,
    variables = { { links = damping[1].links, from = 0.5, to = 2, count = 4, name = "compression" },
                  { links = damping[2].links, from = 0.5, to = 2, count = 4, name = "rebound" } } }
end

if what == "sweep" then
  local r = sweep()
  print(string.format("best F = %a at %a %a, baseline %a", r.best.f, r.best.x[1], r.best.x[2], r.baseline))
elseif what == "optimise" or what == "fail" then
  local fail_at = what == "fail" and 4 or nil
  local calls = 0
  local best = vs.optimise { vehicle = v, scenarios = scenarios, variables = damping, output = out,
    resume = resume or nil, progress = false, options = { max_steps = 6 },
    objective = function(runs, x)
      calls = calls + 1
      if fail_at and vs.mpi.rank == 2 then error("objective failed on purpose") end
      return objective(runs)
    end,
    constraints = { { channel = "axle1.deflection", stat = "absmax", max = 0.2 } } }
  print(best)
  print(string.format("x = %a %a f = %a", best.x[1], best.x[2], best.f))
elseif what == "root_only" then -- wrong: the other ranks never reach the study
  if vs.mpi.rank == 0 then sweep() end
elseif what == "multistart" then
  local m = vs.multistart { vehicle = v, scenarios = scenarios, variables = damping, output = out, progress = false,
    objective = objective, options = { max_steps = 3 }, starts = { { 0.6, 0.6 }, { 2, 2 } } }
  for _, o in ipairs(m.optima) do print(string.format("optimum %a at %a %a", o.f, o.x[1], o.x[2])) end
end
print("rank " .. vs.mpi.rank .. " of " .. vs.mpi.size .. " done") -- rank 0's alone reaches stdout
io.stderr:write("stderr of rank " .. vs.mpi.rank .. "\n")           -- and stderr
