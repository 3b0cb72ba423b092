-- Route constructors through the Lua API: OpenCRG sections against the
-- official OpenCRG library's values (data/roads/reference), generators
-- against their geometry, and the messages for bad options.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"

local roads = T.shared_dir .. "/data/roads/"

local function read_reference(name)
  local rows = {}
  for line in io.lines(roads .. "reference/" .. name) do
    local u, z = line:match "^([^,]+),([^,]+)$"
    rows[#rows + 1] = { tonumber(u), tonumber(z) }
  end
  return rows
end

-- Every reference row lies on a grid point, where the spline passes through
-- the grid value: agreement to the CSV's 5 decimals (±5e-6) plus float32
-- storage of the official library (~1e-7 at these magnitudes).
local function check_against_reference(route, csv, what)
  local worst = 0
  for _, row in ipairs(read_reference(csv)) do
    worst = math.max(worst, math.abs(route:height(row[1]) - row[2]))
  end
  T.near(worst, 0, 6e-6, what .. " matches crgEvaluv2z (worst " .. worst .. " m)")
end

check_against_reference(vs.route.crg(roads .. "belgian_block.crg", { v = 0 }),
                        "belgian_block.v0.csv", "Belgian block v = 0")
check_against_reference(vs.route.crg(roads .. "belgian_block.crg", { v = 0.8 }),
                        "belgian_block.v0.8.csv", "Belgian block v = 0.8")
check_against_reference(vs.route.crg(roads .. "halfround_8in.crg"),
                        "halfround_8in.v0.csv", "half-round 8 in")
check_against_reference(vs.route.crg(roads .. "detrended_rms_course_2in.crg", { v = 0 }),
                        "detrended_rms_course_2in.v0.csv", "RMS course 2 in")

-- absolute = true keeps the file's own elevation: OpenCRG's default shifts the
-- start of the right edge (u = 730, v = -1.7) to z = 0, 2.12 m here
local shifted = vs.route.crg(roads .. "belgian_block.crg", { v = 0 })
local absolute = vs.route.crg(roads .. "belgian_block.crg", { v = 0, absolute = true })
T.near(absolute:height(5) - shifted:height(5), absolute:height(0) - shifted:height(0), 1e-12,
       "the offset is one constant")
local right_edge = vs.route.crg(roads .. "belgian_block.crg", { v = -1.7 })
T.near(right_edge:height(0), 0, 1e-12, "OpenCRG default: start of the right edge at z = 0")

-- the mean of two tracks is the mean of the two sections, point by point
local left = vs.route.crg(roads .. "belgian_block.crg", { v = 0.8 })
local right = vs.route.crg(roads .. "belgian_block.crg", { v = -0.8 })
local mean = vs.route.crg(roads .. "belgian_block.crg", { v = { -0.8, 0.8 } })
for _, x in ipairs { 0, 1.23, 5, 9.99 } do
  T.near(mean:height(x), 0.5 * (left:height(x) + right:height(x)), 1e-12, "track mean at x = " .. x)
end
T.eq(mean:start(), 0, "CRG roads begin at x = 0")
T.near(mean:length(), 10, 1e-9, "Belgian block is 10 m long")
T.raises(function() vs.route.crg(roads .. "belgian_block.crg", { v = 2 }) end, "v", "v beyond the road")
T.raises(function() vs.route.crg(roads .. "belgian_block.crg", { w = 2 }) end,
         "unknown option 'w'", "unknown CRG option")
T.raises(function() vs.route.crg(roads .. "nonexistent.crg") end, "nonexistent.crg", "missing file")

-- half-round: the exact circle, as the thesis's 200 mm qualification bump
local bump = vs.route.half_round{ lead_in = 5, radius = 0.2, run_out = 10 }
T.near(bump:height(5.2), 0.2, 1e-12, "crest height = radius")
T.near(bump:height(5.2 + 0.1), math.sqrt(0.2 ^ 2 - 0.1 ^ 2), 2e-4, "on the circle (spline, 1 mm samples)")
T.near(bump:height(2), 0, 1e-12, "level lead-in")
T.near(bump:length(), 15.4, 1e-9, "length = lead-in + diameter + run-out")

local trap = vs.route.trapezoid{ lead_in = 2, height = 0.1, ramp_up = 0.5, top = 1, ramp_down = 0.5, run_out = 3 }
T.near(trap:height(2.25), 0.05, 1e-4, "trapezoid ramp midpoint")
T.near(trap:height(3), 0.1, 1e-4, "trapezoid top")
local ditch = vs.route.ditch_bump{ lead_in = 5, run_out = 10 }
T.near(ditch:height(5.75), -0.3, 1e-6, "ditch bottom (default 0.3 m deep, 1.5 m wide)")
T.near(ditch:height(5 + 1.5 + 0.5 + 0.3), 0.3, 1e-6, "bump top (default 0.3 m high)")
local sine = vs.route.sine{ lead_in = 1, amplitude = 0.02, wavelength = 4, cycles = 2, run_out = 1 }
T.near(sine:height(2), 0.02, 1e-5, "sine crest")

-- ISO 8608: reproducible, class and G_d(n0) agree, variance near the formula
local a = vs.route.iso8608{ class = "C", length = 500, seed = 7 }
local b = vs.route.iso8608{ gd = 256e-6, length = 500, seed = 7 }
local c = vs.route.iso8608{ class = "C", length = 500, seed = 8 }
T.eq(a:height(123.4), b:height(123.4), "class C is G_d(n0) = 256e-6 m^3, same seed same road")
T.ok(a:height(123.4) ~= c:height(123.4), "another seed, another road")
local _, ys = a:points()
local sum2, n = 0, 0
for i = 1, #ys do sum2 = sum2 + ys[i] ^ 2; n = n + 1 end
-- 500 m with 10 m lead-in, 20 m run-out and 5 m fades: rms over the whole
-- road is below the field's by about sqrt(475/530); the field's σ is 16.2 mm
-- (docs/theory/ride-comfort.md: σ ≈ 16 mm for class C over 0.01-4 cycle/m)
T.near(math.sqrt(sum2 / n), 0.0162 * math.sqrt(475 / 530), 0.0162 * 0.15, "class C roughness")

-- concatenation: continuous, lengths add
local joined = vs.route.concat(vs.route.level{ length = 3 }, bump, vs.route.level{ length = 2 })
T.near(joined:length(), 3 + 15.4 + 2, 1e-9, "concatenated length")
T.near(joined:height(3 + 5.2), 0.2, 1e-12, "bump in the joined road")

T.raises(function() vs.route.half_round{ lead_in = 5, radius = -0.2, run_out = 10 } end,
         "half_round: radius = -0.2 must be > 0", "negative radius")
T.raises(function() vs.route.half_round{ lead_in = 5, run_out = 10 } end,
         "half_round: option 'radius' is required", "missing option")
T.raises(function() vs.route.half_round{ lead_in = 5, radius = 0.2, runout = 10 } end,
         "unknown option 'runout'", "a typo is refused, not defaulted")
T.raises(function() vs.route.iso8608{ length = 100 } end, "either class", "iso8608 without class")
T.raises(function() vs.route.iso8608{ class = "Z", length = 100 } end, "Z", "unknown ISO class")
T.raises(function() vs.route.concat(bump) end, "at least two", "concat of one")

T.done()
