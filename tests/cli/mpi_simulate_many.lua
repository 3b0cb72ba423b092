-- tests/cli/mpi_simulate_many.lua — the jobs test_mpi_simulate_many.sh runs
-- on 1 and on 3 ranks: vehsim mpi_simulate_many.lua jobs|study|bad|root_only OUT
-- Every rank writes OUT.rankR: each job's result, every channel's every
-- value in hex (%a), the summary and equilibrium; or the job's error.
local what, out = arg[1], arg[2]
local v4 = vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua")
local bump = vs.route.half_round { lead_in = 2, radius = 0.1, run_out = 3 }
local paving = vs.route.named "belgian_paving"
local unstable = vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua")
unstable.axles[1].tyre.stiffness = vs.characteristic.linear(3e8, 0.2)

local function hex(x) return type(x) == "number" and string.format("%a", x) or tostring(x) end

local function dump(t, prefix, lines)
  local keys = {}
  for k in pairs(t) do keys[#keys + 1] = k end
  table.sort(keys, function(a, b) return tostring(a) < tostring(b) end)
  for _, k in ipairs(keys) do
    local x = t[k]
    if type(x) == "table" then dump(x, prefix .. tostring(k) .. ".", lines)
    else lines[#lines + 1] = prefix .. tostring(k) .. " = " .. hex(x) end
  end
  return lines
end

local function write(runs, errors, n)
  local f = assert(io.open(out .. ".rank" .. vs.mpi.rank, "w"))
  for i = 1, n do
    if runs[i] then
      local r = runs[i]
      f:write(string.format("job %d: %s\n", i, tostring(r)))
      for _, name in ipairs(r:channels()) do
        local values = r:channel(name)
        for k = 1, #values do values[k] = string.format("%a", values[k]) end
        f:write(name, " ", table.concat(values, " "), "\n")
      end
      f:write(table.concat(dump(r:summary(), "summary.", {}), "\n"), "\n")
      f:write(table.concat(dump(r:equilibrium(), "equilibrium.", {}), "\n"), "\n")
      f:write(string.format("vehicle: %s\n", r:vehicle():get "axle1.spring.initial"))
    else
      local e = errors[i]
      f:write(string.format("job %d: error %s: %s\n", i, tostring(e.class), tostring(e)))
    end
  end
  f:close()
end

if what == "jobs" then
  -- 8 jobs: four alike (a lock-step batch), two speeds, the sector tyre, a
  -- diverging job, the Belgian paving
  local jobs = {}
  for i = 1, 4 do jobs[i] = { v4, bump, { speed = 20, t_end = 2, initial = { q = { 0.001 * i } } } } end
  jobs[5] = { v4, bump, { speed = 35, t_end = 1.5 } }
  jobs[6] = { v4, bump, { speed = 20, t_end = 2, tyre = "sector" } }
  jobs[7] = { unstable, bump, { t_end = 2, dt = 0.01, output_dt = 0.01, initial = { q = { 0.01 } } } }
  jobs[8] = { vehicle = v4, route = paving, options = { speed = 30 } }
  local t0 = vs.wall_clock()
  local runs, errors = vs.simulate_many(jobs)
  local dt = vs.wall_clock() - t0
  write(runs, errors, #jobs)
  if os.getenv "VEHSIM_TEST_TIMING" and vs.mpi.rank == 0 then
    local d = require "vehsim.distribute"
    local s = d.share_stats
    print(string.format("simulate_many: %.3f s; %d pieces out, %d bytes back, %d bytes to each other rank " ..
                        "(%.2f ms to send them all); run 8 %d bytes", dt, s.pieces, s.bytes_in, s.bytes_all,
                        s.seconds_all * 1e3, #vs.core.run.encode(runs[8])))
  end
elseif what == "study" then
  -- simulate_many in an objective stays on its rank (the ranks serve the sweep)
  local r = vs.sweep { vehicle = v4, output = out .. ".sweep", progress = false,
    scenarios = { { route = bump, speed = 20 } },
    objective = function(runs)
      local more = vs.simulate_many { { v4, bump, { speed = 25 } }, { v4, bump, { speed = 30 } } }
      return runs[1]:vdv4h "cg" + more[1]:vdv4h "cg" + more[2]:vdv4h "cg"
    end,
    variables = { { links = { "axle*.damper.c1" }, from = 0.5, to = 2, count = 3, name = "c" } } }
  local runs, errors = vs.simulate_many { { v4, bump, { speed = 20 } },
                                         { v4, bump, { speed = 40 } } }
  write(runs, errors, 2)
  local f = assert(io.open(out .. ".rank" .. vs.mpi.rank, "a"))
  f:write(string.format("best F = %a at %a\n", r.best.f, r.best.x[1]))
  f:close()
elseif what == "bad" then
  -- a malformed job: the same error on every rank, naming the job and this line
  local ok, err = pcall(vs.simulate_many, { { v4, bump, { speed = 20 } }, { v4, bump, { sped = 20 } } })
  local f = assert(io.open(out .. ".rank" .. vs.mpi.rank, "w"))
  f:write(tostring(ok), " ", tostring(err), "\n")
  f:close()
elseif what == "root_only" then
  -- simulate_many on rank 0 alone: refused (the other ranks ended their script), not a hang
  if vs.mpi.rank == 0 then vs.simulate_many { { v4, bump, { speed = 20 } }, { v4, bump, { speed = 30 } } } end
end
