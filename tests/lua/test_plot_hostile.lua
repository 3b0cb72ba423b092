-- test_plot_hostile — text is never code on its way to gnuplot.
--
-- Every plot function gets titles, labels, series names, colours and file
-- names built to break out of gnuplot's quoting (backquotes, $(...), quotes of
-- both kinds, backslashes, line breaks, CR, @macros, NUL). Each one, if it
-- ran, would create a marker file; the test asserts that no marker exists,
-- that the picture was drawn, and (text terminal) that the text came out as
-- written. The quoting itself is checked against the real gnuplot: every byte
-- 1..255 and the hostile strings read back exactly (gnuplot's own `print`).
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"
local lfs = require "lfs"
local core = require "vehsim.core"
local plot = vs.plot

local dir = T.outdir("plot_hostile")
for name in lfs.dir(dir) do
  if name ~= "." and name ~= ".." then os.remove(dir .. "/" .. name) end
end
local abs = dir:sub(1, 1) == "/" and dir or (lfs.currentdir() .. "/" .. dir)
dir = abs
local mark = abs .. "/MARK"   -- every attack touches a file whose name starts here

-- Each string tries another way to run `touch <mark>N` in gnuplot.
local n = 0
local function m() n = n + 1; return mark .. n end
local HOSTILE = {
  "`touch " .. m() .. "`",                                     -- backquote substitution
  "$(touch " .. m() .. ")",                                    -- shell-style substitution
  "\"; system(\"touch " .. m() .. "\"); \"",                   -- leave a double-quoted string
  "'; system('touch " .. m() .. "'); '",                       -- leave a single-quoted string
  "a\nsystem('touch " .. m() .. "')\n",                        -- a new command line
  "a\rsystem('touch " .. m() .. "')\r\n# ",                    -- carriage returns
  "x\\",                                                       -- escape the closing quote...
  "; system('touch " .. m() .. "') #",                         -- ...and go on in the next string
  "\\`touch " .. m() .. "\\`",                                 -- escaped backquotes
  "a\0`touch " .. m() .. "`",                                  -- NUL, then a backquote
  "@GPVAL_TERM `touch " .. m() .. "` @x",                      -- macros
  "'.system('touch " .. m() .. "').'",                         -- string concatenation
  "\"`touch " .. m() .. "`\"",                                 -- backquotes in double quotes
}
local function hostile(i) return HOSTILE[(i - 1) % #HOSTILE + 1] end

local function markers()
  local found = {}
  for name in lfs.dir(dir) do
    if name:find("^MARK") then found[#found + 1] = name end
  end
  return found
end

local read = T.read

local function is_png(path)
  local s = read(path)
  return s ~= nil and s:sub(1, 8) == "\137PNG\r\n\26\n"
end

local function check(what, fn)
  local ok, err = pcall(fn)
  T.ok(ok, what .. " draws" .. (ok and "" or (": " .. tostring(err))))
  local found = markers()
  T.ok(#found == 0, what .. ": no command ran" .. (#found > 0 and (" (" .. table.concat(found, ", ") .. ")") or ""))
end

-- ---- the quoting against the real gnuplot ------------------------------------------------

-- gnuplot prints each quoted string to a file: the bytes must be the input's
-- (NUL -> U+FFFD, as documented).
do
  local inputs = {}
  for b = 1, 255 do inputs[#inputs + 1] = "<" .. string.char(b) .. ">" end
  local all = {}
  for b = 0, 255 do all[#all + 1] = string.char(b) end
  inputs[#inputs + 1] = table.concat(all)
  for _, h in ipairs(HOSTILE) do inputs[#inputs + 1] = h end
  inputs[#inputs + 1] = ""
  inputs[#inputs + 1] = string.rep("'", 300) .. string.rep("\n", 300)
  local out = abs .. "/printed.bin"
  local script = { "set print " .. core.gnuplot.path(out) }
  for _, s in ipairs(inputs) do
    script[#script + 1] = "print strlen(" .. core.gnuplot.quote(s) .. ")"
    script[#script + 1] = "print " .. core.gnuplot.quote(s)
  end
  script[#script + 1] = "unset print"
  local p = assert(io.popen("gnuplot", "w"))
  p:write(table.concat(script, "\n"), "\n")
  T.ok(p:close(), "gnuplot reads every quoted string")
  local printed = read(out) or ""
  local pos, all_ok = 1, true
  for i, s in ipairs(inputs) do
    local want = s:gsub("%z", "\xef\xbf\xbd")
    local len_line = printed:match("^(%d+)\n", pos)
    if not len_line then all_ok = false; T.ok(false, "printed length of input " .. i); break end
    pos = pos + #len_line + 1
    local got = printed:sub(pos, pos + tonumber(len_line) - 1)
    pos = pos + tonumber(len_line) + 1
    if got ~= want or tonumber(len_line) ~= #want then
      all_ok = false
      T.ok(false, string.format("input %d reads back: got %q, want %q", i, got, want))
    end
  end
  T.ok(all_ok, string.format("gnuplot reads back all %d quoted strings exactly", #inputs))
  T.eq(#markers(), 0, "printing them ran nothing")
  os.remove(out)
  T.eq(core.gnuplot.quote("it's\n"), [['it'."\047".'s'."\012"]], "the documented example")
  T.eq(core.gnuplot.path("|x"), "'./|x'", "a relative name gets ./ (no pipe)")
  T.eq(core.gnuplot.path("~/x"), "'./~/x'", "no home directory")
  T.eq(core.gnuplot.path("/a'b"), [['/a'."\047".'b']], "absolute names stay")
  T.raises(function() core.gnuplot.path("a\0b") end, "NUL", "a NUL in a file name is refused")
end

-- ---- every plot function -------------------------------------------------------------------

local function series(k) return { x = { 0, 1, 2 }, y = { 0, k, 0 }, title = hostile(k) } end

-- text terminal: the hostile title comes out as written
for i, h in ipairs(HOSTILE) do
  local printable = not h:find("[%z\1-\31\127]")
  check("plot.xy text, string " .. i, function()
    local text = plot.xy { series = { { x = { 0, 1 }, y = { 0, 1 } } }, title = h, size = { 160, 20 },
                           output = function() end }
    if printable then T.ok(text:find(h, 1, true) ~= nil, "text shows string " .. i .. " as written") end
  end)
end

check("plot.xy png: every string field", function()
  local spec = {
    file = dir .. "/xy.png", title = hostile(1), xlabel = hostile(2), ylabel = hostile(3),
    series = {}, vlines = { 0.5, title = hostile(4) },
  }
  for k = 1, #HOSTILE do spec.series[k] = series(k) end
  plot.xy(spec)
  T.ok(is_png(dir .. "/xy.png"), "xy.png drawn")
end)

check("plot.xy panels (text: labels above the axis)", function()
  local panels = {}
  for k = 1, #HOSTILE do panels[k] = { series = { series(k) }, ylabel = hostile(k + 1) } end
  plot.xy { file = dir .. "/panels.txt", title = hostile(5), xlabel = hostile(6), panels = panels }
  T.ok((read(dir .. "/panels.txt") or ""):find("%S") ~= nil, "panels.txt drawn")
end)

check("plot.xy svg panels", function()
  local panels = {}
  for k = 1, 3 do panels[k] = { series = { series(k + 3) }, ylabel = hostile(k + 7) } end
  plot.xy { file = dir .. "/panels.svg", title = hostile(9), panels = panels }
  T.ok((read(dir .. "/panels.svg") or ""):find("<svg", 1, true) ~= nil, "panels.svg drawn")
end)

check("plot.xy colour strings", function()
  -- a colour is text too: a hostile one must be a gnuplot error, never a command
  local ok, err = pcall(plot.xy, { file = dir .. "/colour.png", series = { { x = { 0, 1 }, y = { 0, 1 }, color = hostile(3) } } })
  T.ok(not ok and tostring(err):find("gnuplot failed", 1, true), "a bad colour is gnuplot's error: " .. tostring(err))
  T.ok(read(dir .. "/colour.png") == nil, "and no file")
end)

check("plot.map", function()
  local z = { { 1, 2 }, { 3, 4 } }
  plot.map { file = dir .. "/map.png", x = { 0, 1 }, y = { 0, 1 }, z = z, title = hostile(1), xlabel = hostile(2),
             ylabel = hostile(5), zlabel = hostile(6),
             paths = { { x = { 0, 1 }, y = { 0, 1 }, title = hostile(7) }, { x = { 1, 0 }, y = { 0, 1 }, title = hostile(10) } } }
  T.ok(is_png(dir .. "/map.png"), "map.png drawn")
end)

local ch = vs.characteristic.linear(1000, 0.1)
check("plot.characteristic", function()
  plot.characteristic({ { ch, title = hostile(1) }, { ch, title = hostile(5) } }, dir .. "/ch.png",
                      { title = hostile(2), xlabel = hostile(3), ylabel = hostile(4) })
  T.ok(is_png(dir .. "/ch.png"), "ch.png drawn")
end)

local road = vs.route.half_round { lead_in = 2, radius = 0.1, run_out = 4 }
check("plot.route", function()
  plot.route({ { road, title = hostile(8) }, { road, title = hostile(9) } }, dir .. "/route.png", { title = hostile(11) })
  T.ok(is_png(dir .. "/route.png"), "route.png drawn")
end)

-- vehicles from FILES (sandboxed data) whose names try the attacks (a name has at
-- most 63 characters: the markers are relative, gnuplot runs in the test's folder);
-- the animation's title carries the name
local here = lfs.currentdir()
assert(lfs.chdir(abs))
local NAMES = { "`touch MARKV1`", "$(touch MARKV2)", "x'; system('touch MARKV3'); '",
                "x\"; system(\"touch MARKV4\"); \"", "a\nsystem('touch MARKV5')", "a\\",
                "@x `touch MARKV6`" }
local VEHICLE = [[
return {
  name = %q,
  body = { mass = 13600, pitch_inertia = 45000, cg = { x = 1.7, h = 1.3 } },
  points = { { name = "mp1", x = -0.3, h = 1.9 }, { name = "mp2", x = 3.6, h = 1.7 } },
  axles = { %s, %s },
}
]]
local function axle(spacing)
  local six = function(c) return string.format("{ %g, %g, %g, %g, %g, %g }", c, c, c, c, c, c) end
  return string.format([[{ unsprung_mass = 360, %s arm = { d = 0.8, e = 0.05 },
    spring = { count = 2, initial = -0.12, x = { -0.3, -0.2, -0.1, 0.1, 0.2, 0.3 }, c = %s },
    damper = { count = 2, x = { -3, -2, -1, 1, 2, 3 }, c = %s },
    tyre = { radius = 0.6, initial = -0.058, count = 2,
             stiffness = { x = { -0.2, -0.1, -0.05, 0.05, 0.1, 0.2 }, c = %s } } }]],
    spacing and ("spacing = " .. spacing .. ",") or "", six(280e3), six(8000), six(600e3))
end
local run
for i, name in ipairs(NAMES) do
  local file = string.format("vehicle%d.lua", i)
  local f = assert(io.open(file, "w"))
  f:write(string.format(VEHICLE, name, axle(), axle(3.4)))
  f:close()
  local ok, v = pcall(vs.vehicle.load, file)
  T.ok(ok, string.format("vehicle named %q loads%s", name, ok and "" or (": " .. tostring(v))))
  if ok then
    T.eq(v.name, name, "the name is kept as written")
    local r = vs.simulate(v, road, { speed = 20, t_end = 0.3 })
    run = run or r
    check(string.format("vs.animate of the vehicle named %q", name), function()
      vs.animate(r, "still.png", { size = { 200, 120 } })
      T.ok(is_png("still.png"), "still.png drawn")
    end)
    T.ok(lfs.attributes("MARKV" .. i) == nil, "the name ran nothing")
  end
  os.remove(file)
end
for k = 1, 6 do T.ok(lfs.attributes("MARKV" .. k) == nil, "marker V" .. k .. " absent") end
os.remove("still.png")
lfs.chdir(here)

if run then
  check("vs.animate gif", function()
    vs.animate(run, dir .. "/anim.gif", { size = { 200, 120 }, every = 10, title = hostile(2) })
    T.ok((read(dir .. "/anim.gif") or ""):sub(1, 3) == "GIF", "anim.gif drawn")
  end)
  check("vs.animate still with a hostile title", function()
    vs.animate(run, dir .. "/still.png", { size = { 200, 120 }, title = hostile(4) })
    T.ok(is_png(dir .. "/still.png"), "still.png drawn")
  end)
  check("plot.run", function()
    plot.run({ { run, title = hostile(1) }, { run, title = hostile(3) } }, { "cg.az", "pitch.acc" }, dir .. "/run.png",
             { title = hostile(5) })
    T.ok(is_png(dir .. "/run.png"), "run.png drawn")
  end)
  check("plot.run text", function()
    plot.run(run, "cg.az", dir .. "/run.txt", { title = hostile(7) })
    T.ok(read(dir .. "/run.txt") ~= nil, "run.txt drawn")
  end)
  check("plot.operating_range", function()
    plot.operating_range(run, 1, "spring", dir .. "/range.png", { title = hostile(2) })
    T.ok(is_png(dir .. "/range.png"), "range.png drawn")
  end)
  check("plot.spectrum", function()
    plot.spectrum(run, { "cg.az", "pitch.acc" }, dir .. "/spectrum.png", { title = hostile(6) })
    T.ok(is_png(dir .. "/spectrum.png"), "spectrum.png drawn")
  end)
  check("plot.tyre_spokes_run", function()
    plot.tyre_spokes_run(run, 1, { 0.2 }, dir .. "/spokes_run.png", { route = road, title = hostile(12) })
    T.ok(is_png(dir .. "/spokes_run.png"), "spokes_run.png drawn")
  end)
end

check("plot.tyre_sweep", function()
  plot.tyre_sweep(road, dir .. "/sweep.png", { radius = 0.5, height = 0.45, from = 1, to = 3, step = 0.05,
                                                title = hostile(9) })
  T.ok(is_png(dir .. "/sweep.png"), "sweep.png drawn")
end)
check("plot.tyre_spokes", function()
  plot.tyre_spokes(road, dir .. "/spokes.png", { radius = 0.5, x = 2.3, y = 0.5, title = hostile(10) })
  T.ok(is_png(dir .. "/spokes.png"), "spokes.png drawn")
end)

-- file names: gnuplot never sees them (it draws into a private temporary
-- file), so a name with quotes, backquotes, a leading '|' or '~' is just a name
do
  local here = lfs.currentdir()
  assert(lfs.chdir(abs))
  local names = { "|touch MARKP1 #.png", "~/x.png", "`touch MARKP2`.png",
                  "a'b\"c$(touch MARKP3).svg", "new\nline.txt" }
  lfs.mkdir("~")
  for _, name in ipairs(names) do
    check("file name " .. string.format("%q", name), function()
      plot.xy { file = name, series = { { x = { 0, 1 }, y = { 0, 1 } } } }
      T.ok(lfs.attributes(name, "mode") == "file", "written under its own name")
      os.remove(name)
    end)
  end
  lfs.rmdir("~")
  lfs.chdir(here)
end

-- commands stay the explicit opt-in to gnuplot code: they do run
check("commands are gnuplot code, on purpose", function()
  plot.xy { file = dir .. "/cmd.png", series = { { x = { 0, 1 }, y = { 0, 1 } } },
            commands = { "system('touch " .. abs .. "/OPTIN')" } }
end)
T.ok(lfs.attributes(abs .. "/OPTIN") ~= nil, "a user's own commands run (documented opt-in)")
os.remove(abs .. "/OPTIN")

T.done()
