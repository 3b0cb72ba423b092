-- A study sets up what its simulations share once (issue 18): each route's
-- spline when the route is first named (two scenarios on one named route
-- share it), none per simulation; the FFTW plans of the comfort weighting
-- once per record length, none after the first evaluation. Counted by
-- core.counters() (route.c's and fft_plans.c's counters), not by timing.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"
local counters = vs.core.counters

local v = vs.vehicle.load(T.source_dir .. "/vehicles/demo4x4.lua")
local dir = T.outdir("study_setup_once")

-- what building the route once costs: its file run by hand (not through the cache)
local before = counters().splines
dofile(vs.data_dir .. "/routes/ditch_bump.lua")
local one_build = counters().splines - before
T.ok(one_build >= 1, "building ditch_bump sets up at least one spline (" .. one_build .. ")")

local bump = vs.route.half_round { lead_in = 2, radius = 0.1, run_out = 5 }
local evaluations, plans_after_first = 0, nil
local start = counters()
local best = vs.optimise {
  vehicle = v, output = dir, progress = false, method = "dynamic-q",
  scenarios = { { route = "ditch_bump", speed = 20, name = "slow" },
                { route = "ditch_bump", speed = 30, name = "fast" },
                { route = bump, speed = 25, name = "bump" } },
  variables = { { links = { 24, 87 }, min = 0.2, max = 4 } },
  options = { max_steps = 3 },
  objective = function(runs)
    evaluations = evaluations + 1
    if evaluations == 2 then plans_after_first = counters().fft_plans end
    return runs.slow:vdv4h "cg" + runs.fast:vdv4h "pitch" + runs.bump:vdv4h "cg"
  end,
}
local finish = counters()
T.ok(best.simulations >= 3 * 3, "the study simulated (" .. best.simulations .. " simulations)")
T.eq(finish.splines - start.splines, one_build,
     "the named route was built once for two scenarios and " .. best.simulations .. " simulations")
T.ok(plans_after_first ~= nil, "more than one evaluation")
T.eq(finish.fft_plans, plans_after_first, "no FFTW plan made after the first evaluation")
T.ok(finish.fft_plans - start.fft_plans <= 2 * 3, "at most an r2c and a c2r plan per record length (3 lengths)")

-- and a route built once serves simulations on two threads (vs.simulate_many)
local road = vs.route.named "ditch_bump"
local s0 = counters().splines
local jobs = {}
for i = 1, 6 do jobs[i] = { v, road, { speed = 15 + 5 * i } } end
local runs = vs.simulate_many(jobs)
T.eq(#runs, 6, "six runs")
T.eq(counters().splines, s0, "no spline set up by six simulations on a shared route")

T.done()
