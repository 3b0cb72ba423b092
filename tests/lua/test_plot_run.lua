-- Time-history plots of runs: real PNG and SVG files, stacked panels with
-- units, comparisons of two runs, and bad arguments.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"

local v = T.test_vehicle{ points = { { name = "mp1", x = -0.3, h = 1.9 } } }
local road = vs.route.half_round{ lead_in = 2, radius = 0.1, run_out = 20 }
local a = vs.simulate(v, road, { speed = 20, t_end = 3 })
local stiff = v:copy()
stiff.axles[1].damper = vs.characteristic.linear(20000, 3)
stiff.axles[2].damper = vs.characteristic.linear(20000, 3)
local b = vs.simulate(stiff, road, { speed = 20, t_end = 3 })

local dir = T.outdir("plot_run")
local function png_size(path)
  local f = assert(io.open(path, "rb"))
  local head = f:read(24)
  f:close()
  local function u32(i) local b1, b2, b3, b4 = head:byte(i, i + 3); return ((b1 * 256 + b2) * 256 + b3) * 256 + b4 end
  return head:sub(1, 8) == "\137PNG\r\n\26\n" and u32(17), u32(21)
end

local file = vs.plot.run(a, { "cg.az", "mp1.az", "axle1.damper_force" }, dir .. "/stack.png")
local w, h = png_size(file)
T.eq(w, 900, "stacked panels: default width")
T.eq(h, 660, "stacked panels: 220 px per panel")
file = vs.plot.run({ { a, title = "baseline" }, { b, title = "stiffer dampers" } }, "cg.az", dir .. "/compare.svg")
local svg = io.open(file):read "a"
T.ok(svg:find("<svg", 1, true) and svg:find("</svg>", 1, true), "SVG comparison")
T.ok(svg:find("baseline", 1, true) and svg:find("stiffer dampers", 1, true), "both runs in the key")
T.ok(svg:find("CG vertical acceleration (m/s²)", 1, true), "channel name and UTF-8 unit on the axis")
local text
vs.plot.run(a, "pitch.rate", nil, { output = function(s) text = s end, from = 0.5, to = 2 })
T.ok(text and text:find("Body pitch rate (rad/s)", 1, true), "text plot with the pitch rate's unit")
T.eq(vs.plot.channel_unit "axle2.rate", "m/s", "suspension rate unit")
T.eq(vs.plot.channel_unit "wheel1.force", "N", "force unit")
T.raises(function() vs.plot.run(a, {}, dir .. "/x.png") end, "channels must be", "no channels")
T.raises(function() vs.plot.run({ 1 }, "cg.az", dir .. "/x.png") end, "runs[1] must be a run", "not a run")
T.raises(function() vs.plot.run(a, "cg.jerk", dir .. "/x.png") end, "no channel 'cg.jerk'", "unknown channel")
T.done()
