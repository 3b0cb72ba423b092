-- LFOPC's escape from a saddle (optim_lfopc.c, deviation 16) from Lua:
-- options.saddle through vs.minimize (0 switches it off) and its refusal.
-- The model, as tests/c/test_optim_saddle.c: f = x1² + (x2² − 1)², x2 >= 0,
-- from (1, 0) with the exact gradient: the saddle (0, 0) f = 1, the minimum
-- (0, 1) f = 0 (analytic).
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"

local function model(opts)
  return vs.minimize { f = function(x) return x[1] ^ 2 + (x[2] ^ 2 - 1) ^ 2 end,
                       gradient = function(x) return { 2 * x[1], 4 * x[2] * (x[2] ^ 2 - 1) } end,
                       x0 = { 1, 0 }, lower = { -math.huge, 0 }, options = opts }
end
local on, off = model(nil), model { saddle = 0 }
T.near(on.f, 0, 1e-6, "default: the probes lead from the saddle to the minimum f = 0")
T.near(on.x[2], 1, 1e-3, "... at x2 = 1")
T.ok(on.phases[1].stop:find "1 saddle escape", "phase 0 says it escaped: " .. on.phases[1].stop)
T.near(off.f, 1, 1e-6, "saddle = 0: LFOPC ends at the saddle f = 1, as without the probes")
T.raises(function() model { saddle = -1 } end, "options.saddle = -1 must be an integer from 0",
         "saddle < 0 is refused by name and value")
T.raises(function() model { saddle = 1.5 } end, "options.saddle = 1.5 must be an integer", "saddle not an integer")
T.done()
