-- test_study_record: optimised_vehicle.lua says which study made it (a name
-- suffix and a comment header with script, folder, method, X by variable
-- name, F and date) and still loads as the optimum X times the baseline.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"

local v = vs.vehicle.load(T.source_dir .. "/vehicles/demo4x4.lua")
local bump = vs.route.half_round{ lead_in = 2, radius = 0.1, run_out = 2 }
local dir = T.outdir("study_record")
arg = { [0] = "record_study.lua", "--fast" }
local best = vs.optimise{
  vehicle = v, output = dir, progress = false,
  scenarios = { { route = bump, speed = 20, name = "bump", options = { t_end = 1 } } },
  variables = { { links = { "axle*.damper.c4", "axle*.damper.c5" }, min = 0.5, max = 2, name = "rebound" } },
  objective = function(runs) return runs.bump:vdv4h "cg" end,
  options = { max_steps = 3 },
}
local text = T.read(dir .. "/optimised_vehicle.lua")
local lines = {}
for l in text:gmatch "[^\n]+" do lines[#lines + 1] = l end
local today = os.date("!%Y-%m-%d")
T.eq(lines[1], string.format("-- the optimum of a vehsim study (vs.optimise), not the baseline %q", v.name), "header: not the baseline")
T.eq(lines[2], "-- study: record_study.lua --fast, output " .. dir, "header: script, arguments, folder")
T.ok(lines[3]:find("-- method lfopc, vehsim " .. vs.version .. ", started " .. today, 1, true) == 1, "header: method, version, date: " .. lines[3])
T.eq(lines[4], string.format("-- X (factors on the baseline's values): rebound = %.10g", best.x[1]), "header: X by name")
T.eq(tonumber(lines[5]:match "F = ([^;]+)"), tonumber(string.format("%.10g", best.f)), "header F is the study's F")
local saved = vs.vehicle.load(dir .. "/optimised_vehicle.lua")
T.eq(saved.name, v.name .. " (optimised " .. today .. ")", "name suffix")
T.eq(best.vehicle.name, saved.name, "best.vehicle carries the same name")
T.rel(saved:get "axle1.damper.c5", v:get "axle1.damper.c5" * best.x[1], 1e-12, "the saved vehicle is X times the baseline")
T.ok(saved == best.vehicle, "the file reads back as best.vehicle")
T.done()
