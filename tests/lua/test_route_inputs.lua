-- test_route_inputs: vs.route.load as a profilometer export or a spreadsheet
-- CSV comes: header rows, columns by name or number, two tracks, units, the
-- four separators; and every refusal names the file, line, column and value.
-- Each file is written here; the heights read back are the values written
-- (the spline passes through its knots, so rt:height(x_i) = z_i to rounding).
package.path = (debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or ".") .. "/?.lua;" .. package.path
local T = require "testlib"
local write = T.writer(T.outdir("route_inputs"))

-- five points 1 m apart; left and right tracks in mm, gently different
local X = { 0, 1, 2, 3, 4 }
local L = { 0, 4, 10, 6, 2 }   -- mm
local R = { 0, 6, 8, 4, 0 }    -- mm
local function rows(sep, fmt)
  local t = {}
  for i = 1, #X do t[#t + 1] = string.format(fmt or "%g%s%g%s%g", X[i], sep, L[i], sep, R[i]) end
  return table.concat(t, "\n") .. "\n"
end
local function check_heights(rt, want_mm, what)
  for i = 1, #X do T.near(rt:height(X[i]), want_mm[i] * 1e-3, 1e-15, what .. " at x = " .. X[i]) end
end
local MEAN = {}
for i = 1, #X do MEAN[i] = 0.5 * (L[i] + R[i]) end

-- ---- headers and columns -----------------------------------------------------

-- a header "x,z": skipped, the two columns used (heights in m here)
local path = write("xz.csv", "x,z\n0,0\n1,0.004\n2,0.010\n3,0.006\n4,0.002\n")
local rt = vs.route.load(path)
T.eq(#rt, 5, "header line skipped: 5 points")
check_heights(rt, L, "x,z header")

-- semicolons, units in the header, a comment: the tracks by name, mm from the header
local semi = "# profilometer export, run 3\ndistance [m];left [mm];right [mm]\n" .. rows(";")
path = write("tracks.csv", semi)
check_heights(vs.route.load(path, { track = "left" }), L, "track = left (header mm)")
check_heights(vs.route.load(path, { track = "right" }), R, "track = right")
check_heights(vs.route.load(path, { track = "mean" }), MEAN, "track = mean")
check_heights(vs.route.load(path, { z = "right" }), R, "z by name")
check_heights(vs.route.load(path, { z = "RIGHT [mm]" }), R, "z by the header text, any case")
check_heights(vs.route.load(path, { x = "distance", z = 2 }), L, "x by name, z by number")
check_heights(vs.route.load(path, { z = { "left", 3 } }), MEAN, "z = {a, b} averages two columns")
check_heights(vs.route.load(path, { track = "left", z_unit = "mm" }), L, "z_unit agreeing with the header")

-- tabs, no header: numbers; track left/right are columns 2 and 3 of three
path = write("tracks.tsv", rows("\t"))
check_heights(vs.route.load(path, { z = 3, z_unit = "mm" }), R, "tab, z = 3, z_unit = mm")
check_heights(vs.route.load(path, { track = "left", z_unit = "mm" }), L, "no header: left = column 2")
check_heights(vs.route.load(path, { track = "mean", z_unit = "mm" }), MEAN, "no header: mean of 2 and 3")

-- blanks, a header with units in brackets split by the blanks
path = write("blank.txt", "x [m]   z [mm]\n" .. rows("  ", "%g%s%g"))
rt = vs.route.load(path)
check_heights(rt, L, "blank-separated header 'x [m] z [mm]'")

-- commas with quoted header names (a spreadsheet's CSV), x in the first column chosen by name
path = write("quoted.csv", '"dist (m)","z (cm)"\n0,0\n1,0.4\n2,1.0\n3,0.6\n4,0.2\n')
check_heights(vs.route.load(path, { x = "dist" }), L, "quoted names, (cm) units")

-- unit = "mm" for both columns: x in mm too
path = write("all_mm.txt", "0 0\n1000 4\n2000 10\n3000 6\n4000 2\n")
rt = vs.route.load(path, { unit = "mm" })
T.near(rt:length(), 4.0, 1e-15, "unit = mm scales x: 4000 mm = 4 m")
check_heights(rt, L, "unit = mm scales the heights")
rt = vs.route.load(path, { x_unit = "mm", z_unit = "mm" })
T.near(rt:finish(), 4.0, 1e-15, "x_unit and z_unit")
T.near(vs.route.load(path, { z_unit = "um" }):height(2000), 10e-6, 1e-20, "um")

-- x in the second column
path = write("zx.csv", "z,x\n0,0\n0.004,1\n0.010,2\n0.006,3\n0.002,4\n")
check_heights(vs.route.load(path, { x = "x" }), L, "x = 'x' (second column), z the other")

-- the repeated-x refusal still applies to CSVs, and nudge is still explicit
path = write("dup.csv", "x;z\n0;0\n1;0\n1;0.01\n2;0\n3;0\n")
T.raises(function() vs.route.load(path) end, "x = 1 appears more than once", "repeated x refused")
T.eq(vs.route.load(path, { duplicates = "nudge" }):nudged(), 1, "nudge on request")

-- ---- refusals -------------------------------------------------------------------

local three = write("three.csv", "x,left,right\n0,0,0\n1,1,2\n2,0,0\n")
local cases = {
  { function() vs.route.load(three, { scale = 0.001 }) end,
    "route.load: unknown option 'scale' (options: x, z, track, unit, x_unit, z_unit, duplicates)",
    "{ scale = } refused with the list" },
  { function() vs.route.load(three) end,
    three .. ":1: 3 columns (x, left, right): choose the height with z = <name or number>",
    "three columns and no choice" },
  { function() vs.route.load(three, { z = "middle" }) end,
    three .. ': z = "middle": no such column (columns: x, left, right)', "unknown column name" },
  { function() vs.route.load(three, { z = 4 }) end, "z = 4: no such column (the file has 3", "column number too big" },
  { function() vs.route.load(three, { x = 0 }) end, "x = 0: give a column name", "column 0" },
  { function() vs.route.load(three, { z = { 2 } }) end, "averages exactly two columns, got 1", "z = {a}" },
  { function() vs.route.load(three, { z = 1 }) end, "the height column 1 is the x column", "z = x" },
  { function() vs.route.load(three, { track = "middle" }) end,
    'track = "middle" (use "left", "right" or "mean")', "unknown track" },
  { function() vs.route.load(three, { track = "left", z = 2 }) end, "give z or track, not both", "z and track" },
  { function() vs.route.load(three, { z = 2, unit = "inch" }) end, 'route.load: unit = "inch" is not a length unit', "unknown unit" },
  { function() vs.route.load(three, { z = 2, z_unit = "ft" }) end, 'z_unit = "ft" is not a length unit (use m, cm, mm, um or km)', "unknown z_unit" },
  { function() vs.route.load(three, { unit = "mm", z_unit = "m" }) end, "not both", "unit and z_unit" },
  { function() vs.route.load(three, { unit = 0.001 }) end, "unit must be a string, got number", "unit as a number" },
  { function() vs.route.load(write("conflict.csv", semi), { track = "left", z_unit = "m" }) end,
    'z_unit = "m" but the header says "left [mm]" (line 2)', "option contradicting the header" },
  { function() vs.route.load(write("time.csv", "t [s],z [m]\n0,0\n1,0\n2,0\n")) end,
    'column 1 "t [s]": "s" is not a length unit', "a header unit that is not a length" },
  { function() vs.route.load(write("two_left.csv", "x,left a,left b\n0,0,0\n1,0,0\n2,0,0\n"), { track = "left" }) end,
    'track = "left": two columns name it (left a, left b)', "two left columns" },
  { function() vs.route.load(write("four.txt", "0 0 0 0\n1 0 0 0\n2 0 0 0\n"), { track = "right" }) end,
    'track = "right" needs a header naming the tracks, or three columns', "track without a header" },
  { function() vs.route.load(write("badval.csv", "x;left [mm];right [mm]\n0;0;0\n1;1,5;2\n2;0;0\n"), { track = "left" }) end,
    "badval.csv:3: column 2 (left [mm]): expected a number, got \"1,5\" in \"1;1,5;2\"", "bad value: file, line, column, value" },
  { function() vs.route.load(write("short.csv", "x,z\n0,0\n1\n2,0\n")) end,
    "short.csv:3: 1 field where line 1 has 2", "a short row" },
  { function() vs.route.load(write("header_only.csv", "x,z\n")) end, "no road points found", "header only" },
  { function() vs.route{ x = { 0, 1, 2 }, y = { 0, 0, 0 }, z = 1 } end,
    "route: unknown field 'z' (fields: x, y, duplicates)", "vs.route{} unknown field" },
  { function() vs.route.level{ length = 10, lenght = 5 } end,
    "level: unknown option 'lenght' (options: length, dx)", "generator unknown option" },
  { function() vs.route.crg(three, { scale = 1 }) end, "crg: unknown option 'scale' (options: v, absolute)", "crg" },
  -- a finite number times its unit can overflow (found by fuzz_road_text: "4 1e308" in km)
  { function() vs.route.load(write("huge.txt", "0 0\n4 1e308\n8 0\n"), { unit = "km" }) end,
    'huge.txt:2: "4 1e308" in metres is beyond the largest number (the height overflows)', "height overflowing its unit" },
  { function() vs.route.load(write("far.txt", "0 0\n1e306 0\n"), { x_unit = "km" }) end,
    "(the distance overflows)", "distance overflowing its unit" },
}
for _, c in ipairs(cases) do T.raises(c[1], c[2], c[3]) end

T.done()
