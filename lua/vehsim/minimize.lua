-- vehsim.minimize — vs.minimize{...}: the generic optimisers on Lua functions
-- (docs/reference.md "Optimisation"; docs/theory/optimisers.md for the methods).
--
-- local r = vs.minimize{ f = function(x) return (x[1] - 1)^2 + x[2]^2 end,
--                        x0 = {0, 1}, lower = {-5, -5}, upper = {5, 5},
--                        inequality = { function(x) return x[1] + x[2] - 1 end },  -- g(x) <= 0
--                        equality = { ... },                                      -- h(x) == 0
--                        gradient = nil | function(x) return {df/dx1, ...} end,
--                        method = "lfopc" | "dynamic-q" | "nlopt.slsqp" | "nlopt.ccsaq"
--                                 | "nlopt.mma" | "nlopt.cobyla" | "nlopt.bobyqa",
--                        options = { delta = 1, xmu = 100, xmumax = 1e4, eps_x = 1e-3,
--                                    eps_g = 1e-5, max_steps = 1000, max_evaluations = 0,
--                                    fd_step = relative, floor = none, feasibility = 1e-4 },
--                        progress = function(info) ... return true to stop end }
-- r.x, r.f: the best feasible point evaluated (every g <= feasibility, every
-- |h| <= feasibility); when none was, r.feasible = false and r.x is the least
-- infeasible point ("no feasible point found" in r.reason).
-- r.evaluations, r.constraints (g's then h's), r.converged, r.reason,
-- r.history = { { phase, step, x, f, F, grad_norm, dt, evaluations }, ... }, r.phases
-- print(r) shows a summary; M.lfopc_out(r) the thesis's lfopc.out text.
local core = require "vehsim.core"
local fail = require("vehsim.util").fail

local M = { methods = core.optim.methods }

local Result = {}
Result.__index = Result
M.Result = Result

function Result.__tostring(r)
  local xs = {}
  for i, v in ipairs(r.x) do xs[i] = string.format("%.7g", v) end
  return string.format("%s: %sf = %.10g at x = {%s}; %d evaluations; %s%s", r.method,
                       r.feasible == false and "NO FEASIBLE POINT FOUND, least infeasible: " or "", r.f,
                       table.concat(xs, ", "), r.evaluations,
                       r.converged and "converged" or "NOT converged", r.reason ~= "" and
                         (" (" .. r.reason .. ")") or "")
end

-- The thesis's lfopc.out (docs/legacy-numbers.md, thesis §4.1.6) from a result's
-- history: per phase "START OF PHASE", per step the gradient norm and X, the
-- objective at each phase's first and last step, the final X per phase and
-- the final inequality values C(j). The last block is the result (the best
-- feasible point, which need not be the last step), so that the last FINAL
-- X-VALUES are the X returned.
function M.lfopc_out(r)
  local out, h = {}, r.history
  local function xline(x)
    local t = {}
    for i, v in ipairs(x) do t[i] = string.format("%.7g", v) end
    out[#out + 1] = "X-values:"
    out[#out + 1] = table.concat(t, " ")
  end
  for i, s in ipairs(h) do
    local first = i == 1 or h[i - 1].phase ~= s.phase
    local last = i == #h or h[i + 1].phase ~= s.phase
    if first then out[#out + 1] = "START OF PHASE : " .. s.phase end
    out[#out + 1] = string.format("STEP = %d. GRADIENT NORM = %.3E", s.step, s.grad_norm)
    if first or last then
      out[#out + 1] = string.format("OBJECTIVE FUNCTION VALUE : F = %.7g", s.f)
    end
    if last then out[#out + 1] = "FINAL X-VALUES FOR CURRENT PHASE FOLLOW" end
    xline(s.x)
  end
  -- a run stopped before its end (interrupted, failed) has steps but no answer
  if not r.x then return table.concat(out, "\n") .. "\n" end
  local at
  for i = #h, 1, -1 do
    local same = #h[i].x == #r.x
    for k = 1, #r.x do same = same and h[i].x[k] == r.x[k] end
    if same then at = h[i].step break end
  end
  out[#out + 1] = string.format("RESULT: THE %s%s", r.feasible == false and
                                  "LEAST INFEASIBLE POINT (NO FEASIBLE POINT FOUND)" or "BEST FEASIBLE POINT",
                                at and string.format(" (STEP = %d)", at) or "")
  out[#out + 1] = string.format("OBJECTIVE FUNCTION VALUE : F = %.7g", r.f)
  out[#out + 1] = "FINAL X-VALUES FOR CURRENT PHASE FOLLOW"
  xline(r.x)
  out[#out + 1] = "FINAL INEQUALITY CONSTRAINTS FUNCTION VALUES:"
  for j, g in ipairs(r.inequality) do out[#out + 1] = string.format("C(%d) = %.7g", j, g) end
  return table.concat(out, "\n") .. "\n"
end

function M.minimize(spec)
  if type(spec) ~= "table" then
    fail("vs.minimize: expected a table { f =, x0 =, ... }, got %s", type(spec))
  end
  local r = core.optim.minimize(spec)
  if spec.check then return r end -- true: the checks alone passed
  return setmetatable(r, Result)
end

return setmetatable(M, { __call = function(_, spec) return M.minimize(spec) end })
