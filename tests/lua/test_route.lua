-- Routes through the Lua API: construction, spline queries, the level
-- continuation, text files and their error messages.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"

local rt = vs.route{ x = {0, 1, 2}, y = {0, 1, 0} }
-- natural spline through three points, solved by hand: S = 1.5x - 0.5x³ on [0, 1]
T.near(rt:height(0.5), 0.6875, 1e-15, "hand-solved spline height")
T.near(rt:slope(0.5), 1.125, 1e-15, "hand-solved spline slope")
local h, s, inside = rt:eval(-1)
T.ok(h == 0 and s == 0 and inside == false, "level before the start, flagged")
T.ok(select(3, rt:eval(1)) == true, "inside")
T.ok(rt:contains(2) and not rt:contains(2.01), "contains")
T.eq(#rt, 3, "#route")
T.eq(rt:length(), 2, "length")
local hs = rt:height{ 0, 0.5, 3 }
T.near(hs[2], 0.6875, 1e-15, "table query")
T.near(hs[3], 0, 0, "level after the end")

-- unsorted input is sorted; a repeat with the same height merged, with another
-- height refused by default, nudged on request
local un = vs.route{ x = {2, 0, 1, 1, 3}, y = {0, 0, 0.1, 0.1, 0} }
T.eq(un:nudged(), 0, "an equal repeat is not nudged")
T.eq(#un:points(), 4, "it is merged")
T.raises(function() vs.route{ x = {0, 1, 1, 2}, y = {0, 0, 0.1, 0} } end,
         "x = 1 appears more than once with different heights", "different heights refused by default")
local nudged = vs.route{ x = {2, 0, 1, 1}, y = {0, 0, 0.1, 0.1 + 1e-12}, duplicates = "nudge" }
T.eq(nudged:nudged(), 1, "one duplicate nudged on request")
local xs = nudged:points()
T.ok(xs[1] == 0 and xs[2] == 1 and xs[3] > 1 and xs[3] < 1.00001, "sorted and nudged")
T.raises(function() vs.route{ x = {0, 1, 1}, y = {0, 0, 0}, duplicates = "error" } end,
         "2 distinct points (after merging repeats)", "merging may leave too few points")
T.raises(function() vs.route{ x = {0, 1}, y = {0, 0} } end, "at least 3", "two points")
T.raises(function() vs.route{ x = {0, 1, 2}, y = {0, 0} } end, "x has 3 points but y has 2", "length mismatch")
T.raises(function() vs.route{ x = {0, 1, 2}, y = {0, "high", 0} } end, "route.y[2]", "non-number")
T.raises(function() vs.route{ x = {0, 1, 2}, y = {0, 0, 0}, duplicates = "merge" } end,
         "invalid option 'merge'", "unknown duplicates policy")

-- a text file with comments, commas and blank lines
local dir = T.outdir("route")
local path = dir .. "/bump.txt"
local f = assert(io.open(path, "w"))
f:write("# x (m), height (m)\n0 0\n\n1, 0\n1.5,0.05   # top\n2 0\n2.5 0\n")
f:close()
local bump = vs.route.load(path)
T.eq(#bump, 5, "points read")
T.near(bump:height(1.5), 0.05, 1e-15, "knot height")
-- the same bump with an 8 m run-out: the natural spline would dip 23 cm between
-- x = 2 and 10 where the data is level: refused with the numbers
f = assert(io.open(path, "w"))
f:write("0 0\n1 0\n1.5 0.05\n2 0\n10 0\n")
f:close()
T.raises(function() vs.route.load(path) end, "swings to y = -0.2286 m at x = 5.38", "a wild spline refused")

f = assert(io.open(path, "w"))
f:write("0 0\n1 0\n2 zero\n")
f:close()
T.raises(function() vs.route.load(path) end, path .. ":3: column 2: expected a number, got \"zero\"", "file:line in the message")
T.raises(function() vs.route.load(dir .. "/missing.txt") end, "cannot open road file", "missing file")

-- a measured-road sized route: 10^5 points, queries agree with the knots
local n, x, y = 100000, {}, {}
for i = 1, n do x[i] = (i - 1) * 0.05; y[i] = 0.01 * math.sin(i * 0.3) end
local long = vs.route{ x = x, y = y }
T.near(long:height(x[77777]), y[77777], 1e-15, "knot of a long road")

T.done()
