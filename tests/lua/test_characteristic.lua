-- Characteristics through the Lua API: construction, evaluation against the
-- break-point formulas of docs/theory/model.md (2.1-2.6) worked by hand, scaling, and the
-- messages bad input gets.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"

-- Okapi "Damper_new" (docs/theory/cases.md; c1, c6 reconstructed)
local damper = vs.characteristic{ x = {-5, -2.5, -0.2, 0.55, 2.5, 5},
                                  c = {2000, 3310, 16175, 11818, 37368, 20000} }

-- by hand: F(-0.1) = c3·x = -1617.5; F(-1) = c3·x3 + c2·(x − x3) = -3235 - 2648 = -5883
T.near(damper:eval(-0.1), -1617.5, 1e-9, "compression, first piece")
T.near(damper:eval(-1), -5883, 1e-9, "compression, second piece")
-- F(-6) = F(x2) + c1·(x − x2) = (-3235 + 3310·(-2.3)) + 2000·(-3.5) = -10848 - 7000
T.near(damper:eval(-6), -17848, 1e-9, "beyond x1 the end slope continues")
-- F(1) = c4·x4 + c5·(x − x4) = 6499.9 + 16815.6 = 23315.5
T.near(damper:eval(1), 23315.5, 1e-9, "rebound, second piece")
T.near(damper(0.3), 11818 * 0.3, 1e-9, "a characteristic is callable")

local forces = damper:eval{ -1, 0, 1 }
T.eq(#forces, 3, "eval over a table returns a table")
T.near(forces[3], 23315.5, 1e-9, "table eval")
T.near(damper:slope(-1), 3310, 0, "slope")

T.eq(damper.x[3], -0.2, "x is readable")
T.eq(damper.c[5], 37368, "c is readable")
T.ok(tostring(damper):find("characteristic{", 1, true), "tostring")

local lin = vs.characteristic.linear(288e3, 0.3)
T.near(lin:eval(-0.05), -14400, 1e-8, "linear spring")
T.near(lin:eval(0.9), 288e3 * 0.9, 1e-7, "linear beyond span")
T.ok(vs.characteristic.zero():is_zero(), "zero characteristic")
T.near(vs.characteristic.zero():eval(3), 0, 0, "zero force")

local softer = damper:scaled{ c = {1, 1, 1, 0.5, 0.5, 0.5} }
T.near(softer:eval(1), 0.5 * 23315.5, 1e-9, "scaled rebound slopes")
T.near(softer:eval(-1), -5883, 1e-9, "compression untouched")
local wider = damper:scaled{ x = 2 }
T.near(wider.x[4], 1.1, 1e-15, "scalar x factor")
T.ok(wider ~= damper and damper:scaled{} == damper, "__eq compares values")

T.raises(function() damper:scaled{ x = {1, 1, 20, 1, 1, 1} } end, "out of order",
         "scaling that breaks the order is refused")
T.raises(function() vs.characteristic{ x = {-3, -2, -1, 1, 2}, c = {1, 1, 1, 1, 1, 1} } end,
         "characteristic.x: expected 6 numbers, got 5", "five abscissas")
T.raises(function() vs.characteristic{ x = {-3, -2, -1, 1, 2, 3}, c = {1, 1, "a", 1, 1, 1} } end,
         "characteristic.c[3]: expected a number, got a", "non-number slope")
T.raises(function() vs.characteristic{ x = {-3, -2, -1, 1, 2, 3}, c = {1, 1, 0 / 0, 1, 1, 1} } end,
         "c[3]", "NaN slope")
T.raises(function() vs.characteristic{ x = {-3, -2, 1, 2, 3, 4}, c = {1, 1, 1, 1, 1, 1} } end,
         "x3 = 1 must be < 0", "x3 >= 0")
T.raises(function() vs.characteristic{ x = {-3, -2, -1, -0.5, 2, 3}, c = {1, 1, 1, 1, 1, 1}, name = "rear spring" } end,
         "rear spring", "the message names the component")
T.raises(function() vs.characteristic{ x = {-3, -2, -1, 1, 2, 3} } end,
         "characteristic.c: expected a table of 6 numbers, got nil", "missing c")
-- errors point at the caller's line, not inside vehsim
T.raises(function() vs.characteristic{ x = {-3, -2, -1, 1, 1, 3}, c = {1, 1, 1, 1, 1, 1} } end,
         "test_characteristic.lua:", "position of the user's line")

T.done()
