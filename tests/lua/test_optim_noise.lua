-- Issue 19's options from Lua: LFOPC's noise test (options.noise), Dynamic-Q's
-- model of f (options.curvature) and its f tolerance (options.eps_f), through
-- vs.minimize and through a study's options (their refusal included).
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"

-- Rosenbrock, HS1 (x2 >= -1.5; f* = 0 at (1, 1), tests/c/hs_problems.h)
local function hs1(opts)
  return vs.minimize { f = function(x) return 100 * (x[2] - x[1] ^ 2) ^ 2 + (1 - x[1]) ^ 2 end,
                       x0 = { -2, 1 }, lower = { -math.huge, -1.5 }, method = "dynamic-q", options = opts }
end
local diag, sph = hs1(nil), hs1 { curvature = "spherical" }
T.near(diag.f, 0, 1e-3, "HS1: the diagonal model (default) reaches f* = 0")
T.ok(not (math.abs(sph.f) <= 1e-3), "HS1: the spherical model does not (issue 19)")
T.ok(hs1({ curvature = "diagonal" }).f == diag.f, "curvature = \"diagonal\" is the default")
T.raises(function() hs1 { curvature = "round" } end, 'options.curvature = round: "diagonal" or "spherical"',
         "an unknown curvature model is refused")
local loose = hs1 { eps_f = 0.5 }
T.ok(loose.evaluations < diag.evaluations, "a loose eps_f ends Dynamic-Q sooner")
T.raises(function() hs1 { eps_f = -1 } end, "eps_f = -1", "eps_f < 0 is refused by name and value")

-- a noisy quadratic differenced at an absolute step: the noise test ends LFOPC
local function noisy(opts)
  opts.fd_step = 0.05
  return vs.minimize { f = function(x)
                         local j = math.sin(1e7 * (x[1] + 2 * x[2])) -- jagged on every fine scale
                         return (x[1] - 0.5) ^ 2 + 1e-3 * (x[2] - 3) ^ 2 + 1e-3 * j
                       end,
                       x0 = { 1, 1 }, lower = { 0.12, 0.12 }, upper = { 5, 5 }, options = opts }
end
local on, off, given = noisy {}, noisy { noise = -1 }, noisy { noise = 0.01 }
T.ok(on.reason:find("predicted gain below the noise of F", 1, true), "noise test: " .. on.reason)
T.ok(not off.reason:find("noise", 1, true), "noise = -1: no noise test (" .. off.reason .. ")")
T.ok(on.evaluations < off.evaluations, "the noise test saves evaluations")
T.ok(given.reason:find("(0.01)", 1, true), "noise = 0.01 is the level used: " .. given.reason)
-- the minimum in x1 (0.5) as far as ΔX allows: its forward difference is biased by ΔX/2
T.near(on.x[1], 0.5, 0.05, "x1 near its minimum")

-- a study takes the new options (checked before any simulation)
T.raises(function()
  vs.optimise { vehicle = T.test_vehicle(), scenarios = { { route = "belgian_paving", speed = 30 } },
                variables = { { links = { 24 }, min = 0.12, max = 5 } },
                criteria = { { numbers = { 1 }, weight = 1 } }, output = T.outdir "optim_noise_bad",
                method = "dynamic-q", options = { curvature = 3 } }
end, "curvature", "a study refuses a bad curvature option")
T.done()
