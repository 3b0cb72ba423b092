-- The plot option family (vs.plot.OPTIONS) in every plot function, on real
-- files drawn by gnuplot: each function rendered to SVG with title, labels,
-- ranges and commands, and the SVG searched for them; unknown options refused
-- naming the function, the nearest name and the list; the axes of characteristics
-- (a damper's against its rate); UTF-8 units; the channel table; the sweep map's
-- diverging palette and axis names (the gnuplot script captured by a wrapper).
--
-- Ranges are checked through tick labels: commands = { "set xtics 1 format 'XT%g'" }
-- labels every tick "XT<value>", so xrange = {2, 4} shows XT2, XT3, XT4 and no XT0
-- or XT5, whatever the data's own extent (the data here reach 0 and beyond 4).
-- (Stacked panels set the x tick format themselves, blank above the bottom panel: there
-- the x ticks are checked by their plain numbers, the y ticks keeping their prefix.)
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"

local dir = T.outdir("plot_options")
local function svg_of(path) return T.read(path) or "" end
local function has(text, s) return text:find(s, 1, true) ~= nil end

-- A gnuplot tick label "XT3" is written into the SVG as the text of an element: >XT3<
-- (gnuplot's default format "% h" puts a space before a positive number)
local function tick(svg, s) return has(svg, ">" .. s .. "<") or has(svg, "> " .. s .. "<") end

local v = T.test_vehicle{ points = { { name = "mp1", x = -0.3, h = 1.9 } } }
local road = vs.route.half_round{ lead_in = 2, radius = 0.1, run_out = 20 }
local run = vs.simulate(v, road, { speed = 20, t_end = 5 })
local ch = vs.characteristic{ x = { -0.3, -0.2, -0.1, 0.1, 0.2, 0.3 }, c = { 1e5, 2e5, 3e5, 3e5, 2e5, 1e5 } }

-- ---- 1. every function with the family: title, labels, x/y ranges, commands -------------------
-- name, call(file, opts) for one SVG, the x range, the y range (each within the
-- function's data so that autoscaling would have shown other ticks), tick step
local cases = {
  { "xy", function(f, o)
      o.file, o.series = f, { { x = { 0, 1, 2, 3, 4, 5, 6 }, y = { 0, 1, 4, 9, 16, 25, 36 } } }
      return vs.plot.xy(o)
    end, { 2, 4 }, { 5, 15 }, 1, 5 },
  { "run", function(f, o) return vs.plot.run(run, "cg.az", f, o) end, { 2, 4 }, { -7, 7 }, 1, 7 },
  { "characteristic", function(f, o) return vs.plot.characteristic(ch, f, o) end, { -0.2, 0.2 }, { -20000, 20000 }, 0.1, 20000 },
  { "route", function(f, o) return vs.plot.route(road, f, o) end, { 2, 4 }, { -0.2, 0.2 }, 1, 0.2 },
  { "operating_range", function(f, o)
      o.histogram = false
      return (vs.plot.operating_range(run, 1, "damper", f, o))
    end, { -0.5, 0.5 }, { -9000, 9000 }, 0.5, 9000 },
  { "spectrum", function(f, o) return (vs.plot.spectrum(run, "cg.az", f, o)) end, { 2, 4 }, { -1, 1 }, 1, 1 },
  { "tyre_spokes", function(f, o)
      o.radius, o.x, o.y = 0.5, 2.2, 0.55
      return vs.plot.tyre_spokes(road, f, o)
    end, { 1, 3 }, { -1, 1 }, 1, 1 },
  { "tyre_spokes_run", function(f, o)
      o.route = road
      return vs.plot.tyre_spokes_run(run, 1, 0.4, f, o)
    end, { 1, 3 }, { -1, 1 }, 1, 1 },
  { "tyre_sweep", function(f, o)
      o.radius, o.deflection, o.from, o.to, o.step = 0.5, -0.02, 1, 5, 0.01
      return vs.plot.tyre_sweep(road, f, o)
    end, { 2, 4 }, { -7, 7 }, 1, 7, true },
  { "modes", function(f, o) return (vs.plot.modes(v, f, o)) end, { -3, 3 }, { -7, 7 }, 1, 7, true },
  { "frf", function(f, o) return vs.plot.frf(vs.frf(v, { speed = 20, output = "cg.az" }), f, o) end,
    nil, { -70, 70 }, nil, 70 },
  { "ride_spectrum", function(f, o)
      return vs.plot.ride_spectrum(vs.ride_spectrum(v, { speed = 20, road = "C", duration = 100 }), f, o)
    end, nil, nil, nil, nil },
}

for _, c in ipairs(cases) do
  local name, call, xr, yr, xstep, ystep, panels = table.unpack(c, 1, 7)
  local xt = panels and "" or "XT"
  local file = string.format("%s/%s.svg", dir, name)
  local commands = { string.format("set label 77 'CMD-%s' at graph 0.5, graph 0.5", name) }
  if xr then commands[#commands + 1] = string.format("set xtics %g format '%s%%g'", xstep, xt) end
  if yr then commands[#commands + 1] = string.format("set ytics %g format 'YT%%g'", ystep) end
  local opts = { title = "TITLE-" .. name, xlabel = "XLABEL-" .. name, ylabel = "YLABEL-" .. name,
                 xrange = xr, yrange = yr, size = { 640, 480 }, commands = commands }
  local ok, result = pcall(call, file, opts)
  if not T.ok(ok, name .. ": draws with the plot options") then print(result) goto next end
  T.eq(result, file, name .. ": returns the file")
  do
    local svg = svg_of(file)
    T.ok(has(svg, 'width="640"') and has(svg, 'height="480"'), name .. ": size")
    for _, s in ipairs { "TITLE-", "XLABEL-", "YLABEL-", "CMD-" } do
      T.ok(has(svg, s .. name), name .. ": " .. s:lower():sub(1, -2) .. " in the SVG")
    end
    if xr then
      T.ok(tick(svg, xt .. xr[1]) and tick(svg, xt .. xr[2]), name .. ": xrange ends are ticks")
      T.ok(not tick(svg, xt .. (xr[1] - xstep)) and not tick(svg, xt .. (xr[2] + xstep)),
           name .. ": nothing beyond the xrange")
    end
    if yr then
      T.ok(tick(svg, "YT" .. yr[1]) and tick(svg, "YT" .. yr[2]), name .. ": yrange ends are ticks")
      T.ok(not tick(svg, "YT" .. (yr[2] + ystep)), name .. ": nothing beyond the yrange")
    end
  end
  ::next::
end

-- map: the same family (its data are a grid)
do
  local x, y, z = { 0, 1, 2, 3, 4, 5 }, { 0, 1, 2, 3, 4, 5 }, {}
  for j = 1, 6 do z[j] = {} for i = 1, 6 do z[j][i] = x[i] + y[j] end end
  local f = vs.plot.map { file = dir .. "/map.svg", x = x, y = y, z = z, title = "TITLE-map", xlabel = "XLABEL-map",
                          ylabel = "YLABEL-map", xrange = { 2, 4 }, yrange = { 1, 3 }, size = { 640, 480 },
                          commands = { "set xtics 1 format 'XT%g'", "set ytics 1 format 'YT%g'" } }
  local svg = svg_of(f)
  T.ok(has(svg, "TITLE-map") and has(svg, "XLABEL-map") and has(svg, "YLABEL-map"), "map: title and labels")
  T.ok(tick(svg, "XT2") and tick(svg, "XT4") and not tick(svg, "XT5") and not tick(svg, "XT1"), "map: xrange")
  T.ok(tick(svg, "YT1") and tick(svg, "YT3") and not tick(svg, "YT4"), "map: yrange")
end

-- logscale: decades on a log axis, never the linear 200-steps
do
  local xs, ys = {}, {}
  for k = 0, 30 do xs[#xs + 1] = 10 ^ (k / 10); ys[#ys + 1] = 10 ^ (k / 10) end
  local f = vs.plot.xy { file = dir .. "/log.svg", series = { { x = xs, y = ys } }, logscale = "xy",
                         commands = { "set xtics format 'XT%g'", "set ytics format 'YT%g'" } }
  local svg = svg_of(f)
  T.ok(tick(svg, "XT10") and tick(svg, "XT100") and not tick(svg, "XT200"), "logscale x: decades")
  T.ok(tick(svg, "YT10") and tick(svg, "YT100") and not tick(svg, "YT200"), "logscale y: decades")
  T.raises(function() vs.plot.xy { series = { { x = xs, y = ys } }, logscale = "z", output = function() end } end,
           "vs.plot.xy: logscale must be \"x\", \"y\" or \"xy\", got z", "a bad logscale")
  local f2 = vs.plot.run(run, "cg.az", dir .. "/run_log.svg",
                         { logscale = "x", xrange = { 0.1, 4 }, commands = { "set xtics format 'XT%g'" } })
  svg = svg_of(f2)
  T.ok(tick(svg, "XT1") and not tick(svg, "XT2"), "vs.plot.run: logscale x (decade ticks only)")
end

-- key: false leaves the legend out, placement words place it
do
  local two = { { run, title = "KEY-ONE" }, { run, title = "KEY-TWO" } }
  T.ok(has(svg_of(vs.plot.run(two, "cg.az", dir .. "/key.svg")), "KEY-ONE"), "key: shown by default for two runs")
  T.ok(not has(svg_of(vs.plot.run(two, "cg.az", dir .. "/nokey.svg", { key = false })), "KEY-ONE"), "key = false: none")
  T.ok(has(svg_of(vs.plot.run(two, "cg.az", dir .. "/key2.svg", { key = "bottom right" })), "KEY-TWO"), "key placed")
  T.raises(function() vs.plot.run(two, "cg.az", dir .. "/x.svg", { key = "top; system('x')" }) end,
           "vs.plot.run: key must be true, false or placement words", "key: words only, never code")
end

-- panels: one ylabel for every panel, or a list with one per panel
do
  local f = vs.plot.run(run, { "cg.az", "pitch.acc" }, dir .. "/panels.svg",
                        { ylabel = { "FIRST-PANEL", "SECOND-PANEL" }, yrange = { { -7, 7 }, { -3, 3 } },
                          commands = { "set ytics 1 format 'YT%g'" } })
  local svg = svg_of(f)
  T.ok(has(svg, "FIRST-PANEL") and has(svg, "SECOND-PANEL"), "panels: a ylabel each")
  T.ok(tick(svg, "YT7") and tick(svg, "YT-7") and tick(svg, "YT3") and not tick(svg, "YT8"), "panels: a yrange each")
  f = vs.plot.run(run, { "cg.az", "pitch.acc" }, dir .. "/panels1.svg", { ylabel = "SAME-LABEL" })
  local _, count = svg_of(f):gsub("SAME%-LABEL", "")
  T.eq(count, 2, "panels: one ylabel for both")
  T.raises(function() vs.plot.run(run, { "cg.az", "pitch.acc" }, dir .. "/x.svg", { ylabel = { "a", "b", "c" } }) end,
           "vs.plot.run: ylabel: give one value or a list of 2 (one per panel), got 3", "a list of the wrong length")
end

-- ---- 2. unknown options: refused, naming the function, the nearest name and the list ----------
local refusals = {
  { "vs.plot.xy", function(o) o.series = { { x = { 0, 1 }, y = { 0, 1 } } }; o.output = function() end; vs.plot.xy(o) end },
  { "vs.plot.map", function(o)
      o.file, o.x, o.y, o.z = dir .. "/x.svg", { 0, 1 }, { 0, 1 }, { { 0, 1 }, { 1, 2 } }
      vs.plot.map(o)
    end },
  { "vs.plot.run", function(o) vs.plot.run(run, "cg.az", dir .. "/x.svg", o) end },
  { "vs.plot.characteristic", function(o) vs.plot.characteristic(ch, dir .. "/x.svg", o) end },
  { "vs.plot.route", function(o) vs.plot.route(road, dir .. "/x.svg", o) end },
  { "vs.plot.operating_range", function(o) vs.plot.operating_range(run, 1, "damper", dir .. "/x.svg", o) end },
  { "vs.plot.spectrum", function(o) vs.plot.spectrum(run, "cg.az", dir .. "/x.svg", o) end },
  { "vs.plot.frf", function(o) vs.plot.frf(vs.frf(v, { speed = 20 }), dir .. "/x.svg", o) end },
  { "vs.plot.modes", function(o) vs.plot.modes(v, dir .. "/x.svg", o) end },
  { "vs.plot.ride_spectrum", function(o) vs.plot.ride_spectrum(vs.ride_spectrum(v, { speed = 20, road = "C", duration = 100 }), dir .. "/x.svg", o) end },
  { "vs.plot.tyre_sweep", function(o) o.radius = 0.5; vs.plot.tyre_sweep(road, dir .. "/x.svg", o) end },
  { "vs.plot.tyre_spokes", function(o) o.radius, o.x, o.y = 0.5, 2, 0.5; vs.plot.tyre_spokes(road, dir .. "/x.svg", o) end },
  { "vs.plot.tyre_spokes_run", function(o) vs.plot.tyre_spokes_run(run, 1, 0.4, dir .. "/x.svg", o) end },
  { "vs.animate", function(o) vs.animate(run, dir .. "/x.png", o) end },
}
for _, r in ipairs(refusals) do
  local fn, call = r[1], r[2]
  local ok, err = pcall(call, { ylable = "a" })
  local msg = tostring(err)
  T.ok(not ok and has(msg, fn .. ": unknown option 'ylable' (did you mean 'ylabel'?; options: "),
       fn .. ": a misspelt option is refused with the nearest name")
  T.ok(not ok and has(msg, "title") and has(msg, "size"), fn .. ": the valid options are listed")
  T.eq(type(err) == "table" and err.field, "ylable", fn .. ": the error names the option as its field")
  T.ok(not ok and has(msg, "test_plot_options.lua:"), fn .. ": the error is at the caller's line")
  ok, err = pcall(call, { zzqqxx = 1 })
  T.ok(not ok and has(tostring(err), fn .. ": unknown option 'zzqqxx' (options: ") and not has(tostring(err), "did you mean"),
       fn .. ": a name near nothing: the list alone")
end
T.raises(function() vs.plot.route_samples(road, { form = 1 }) end,
         "vs.plot.route_samples: unknown option 'form' (did you mean 'from'?; options: from, max_points, to)",
         "route_samples")
-- vs.animate: of the plot options only those a side view has
T.raises(function() vs.animate(run, dir .. "/x.png", { logscale = "x" }) end, "vs.animate: unknown option 'logscale'",
         "vs.animate refuses logscale")

-- ---- 3. what the axes of characteristics are ----------------------------------------------------
do
  local damper = v.axles[1].damper.characteristic
  local svg = svg_of(vs.plot.characteristic(damper, dir .. "/damper.svg", { kind = "damper" }))
  T.ok(has(svg, "damper rate (m/s)"), "a damper against its rate (m/s)")
  T.ok(has(svg, "damper force (N)"), "a damper's force in N")
  T.ok(not has(svg, "deflection"), "no 'deflection' on a damper's axes")
  svg = svg_of(vs.plot.characteristic(damper, dir .. "/damper_rate.svg", { kind = "damper", rate = true }))
  T.ok(has(svg, "(N·s/m)"), "a damper's slope in N·s/m")
  svg = svg_of(vs.plot.characteristic(v.axles[1].spring.characteristic, dir .. "/spring.svg", { kind = "spring" }))
  T.ok(has(svg, "spring deflection (m)") and has(svg, "spring force (N)"), "a spring against its deflection (m)")
  svg = svg_of(vs.plot.characteristic(v.axles[1].bumpstop.characteristic, dir .. "/bumpstop.svg",
                                      { kind = "bumpstop", rate = true }))
  T.ok(has(svg, "bump stop deflection (m)") and has(svg, "(N/m)"), "a bump stop's deflection, slope in N/m")
  svg = svg_of(vs.plot.characteristic(v.axles[1].tyre.stiffness.characteristic, dir .. "/tyre.svg", { kind = "tyre" }))
  T.ok(has(svg, "tyre deflection (m)") and has(svg, "tyre force (N)"), "a tyre against its deflection")
  svg = svg_of(vs.plot.characteristic(v.axles[1].tyre.stiffness.characteristic, dir .. "/tyre_d.svg",
                                      { kind = "tyre_damping" }))
  T.ok(has(svg, "tyre damping deflection rate (m/s)"), "tyre damping against the deflection rate")
  svg = svg_of(vs.plot.characteristic(ch, dir .. "/any.svg"))
  T.ok(has(svg, "deflection (m) or rate (m/s)"), "no kind: both readings named")
  T.raises(function() vs.plot.characteristic(ch, dir .. "/x.svg", { kind = "shock" }) end,
           "vs.plot.characteristic: kind must be spring, damper, bumpstop, tyre, tyre_damping, got shock", "a bad kind")
  svg = svg_of((vs.plot.operating_range(run, 1, "damper", dir .. "/range.svg")))
  T.ok(has(svg, "damper rate (m/s)") and has(svg, "force of one damper (N)"), "operating_range: a damper's rate")
  svg = svg_of((vs.plot.operating_range(run, 1, "spring", dir .. "/range_spring.svg")))
  T.ok(has(svg, "spring deflection (m)"), "operating_range: a spring's deflection")
end

-- ---- 4. units as UTF-8, channel names -----------------------------------------------------------
do
  local svg = svg_of(vs.plot.run(run, "cg.az", dir .. "/az.svg"))
  T.ok(has(svg, "CG vertical acceleration (m/s²)"), "SVG: the channel's name and m/s²")
  T.ok(not has(svg, "m/s^2"), "SVG: no m/s^2")
  local text
  vs.plot.run(run, "pitch.acc", nil, { output = function(s) text = s end })
  T.ok(has(text, "Body pitch acceleration (rad/s²)"), "text terminal: UTF-8 unit")
  vs.plot.run(run, { "cg.az", "axle1.damper_force" }, nil, { output = function(s) text = s end, size = { 80, 30 } })
  T.ok(has(text, "CG vertical acceleration (m/s²)") and has(text, "Axle 1 total damper force (N)"),
       "text terminal, stacked panels: each label whole on one line")
  local svg2 = svg_of(vs.plot.run(run, { "cg.az", "axle1.damper_force" }, dir .. "/two_lines.svg"))
  T.ok(has(svg2, "CG vertical") and not has(svg2, "CG vertical acceleration (m/s²)"),
       "graphics, stacked panels: a label on two lines (short panels)")
  local png = vs.plot.run(run, "cg.az", dir .. "/az.png")
  T.eq(T.read(png):sub(1, 8), "\137PNG\r\n\26\n", "PNG with a UTF-8 label")
  svg = svg_of(vs.plot.tyre_sweep(road, dir .. "/sweep_deg.svg", { radius = 0.5, deflection = -0.02, from = 1, to = 4,
                                                                  step = 0.01 }))
  T.ok(has(svg, "force direction φ (°, + leaning back)"), "degrees as °")
  svg = svg_of((vs.plot.spectrum(run, "cg.az", dir .. "/psd.svg", { kind = "psd" })))
  T.ok(has(svg, "PSD ((m/s²)²/Hz)"), "PSD unit")
  T.ok(has(svg, "PSD of CG vertical acceleration"), "spectrum titled by the channel's name")
  svg = svg_of(vs.plot.frf(vs.frf(v, { speed = 20, output = "cg.az" }), dir .. "/frf_units.svg"))
  T.ok(has(svg, "gain (dB re 1 (m/s²)/m)") and has(svg, "phase (°)"), "FRF units")
  -- every channel of a run has a name in words, and a unit unless dimensionless
  T.eq(vs.plot.channel_label "time", "time (s)", "time")
  for _, name in ipairs(run:channels()) do
    if name == "time" then goto continue end
    local label = vs.plot.channel_label(name)
    T.ok(label ~= name and not label:find(name, 1, true), "channel named in words: " .. name .. " -> " .. label)
    local u = vs.plot.channel_unit(name)
    if name:match "area_factor$" then T.eq(u, "1", name .. ": dimensionless")
    else T.ok(u ~= "" and not u:find "²", name .. ": an ASCII unit (" .. u .. ")") end
    ::continue::
  end
  T.eq(vs.plot.channel_label "axle1.damper_force", "Axle 1 total damper force (N)", "an axle's force is a total")
  T.eq(vs.plot.channel_label "axle2.rate", "Axle 2 suspension deflection rate (m/s)", "an axle's rate")
  T.eq(vs.plot.channel_label "pitch.rate", "Body pitch rate (rad/s)", "the pitch rate in rad/s")
  T.eq(vs.plot.channel_label "mp1.az", "MP1 vertical acceleration (m/s²)", "a measuring point")
  T.eq(vs.plot.channel_label "nothing", "nothing", "an unknown channel: its id")
  T.eq(vs.plot.channel_unit "cg.az", "m/s^2", "channel_unit stays ASCII (CSV headers, reports)")
end

-- ---- 5. sweep maps: diverging palette centred on no improvement, named axes -----------------------
-- A wrapper gnuplot keeps a copy of each script it draws (then draws it).
local log = dir .. "/scripts.gp"
local wrapper = dir .. "/gnuplot.sh"
local real = vs.plot.program()
do
  local f = assert(io.open(wrapper, "w"))
  f:write("#!/bin/sh\ntee -a '", log, "' | '", (io.popen("command -v " .. real):read "l"), "' \"$@\"\n")
  f:close()
  os.execute("chmod +x '" .. wrapper .. "'")
end
local function scripts_of(fn)
  os.remove(log)
  local previous = vs.plot.set_program(wrapper)
  local ok, a, b = pcall(fn)
  vs.plot.set_program(previous)
  assert(ok, a)
  return T.read(log) or "", a, b
end

do
  local x, y, z = { 0, 1, 2 }, { 0, 1 }, { { -10, 0, 30 }, { -5, 10, 20 } }
  local text = scripts_of(function()
    return vs.plot.map { file = dir .. "/div.svg", x = x, y = y, z = z, center = 0,
                         paths = { { x = { 1, 50 }, y = { 0.5, 80 }, title = "far path" } } }
  end)
  T.ok(has(text, "set palette defined (-10 '#b2182b', 0 '#f7f7f7', 30 '#2166ac')"),
       "diverging: worse red at the low end, neutral exactly at center, better blue at the high end")
  T.ok(has(text, "set cbrange [-10:30]"), "the colour range is the grid's (the path's far points do not stretch it)")
  T.ok(has(text, "set xrange [0:2]") and has(text, "set yrange [0:1]"), "the axes span the grid, the path is clipped")
  local levels = text:match "set cntrparam levels discrete ([^\n]*)"
  T.ok(levels and (", " .. levels .. ","):find(", 0,", 1, true), "a contour at center: the no-change line")
  local n = 0
  for _ in (levels or ""):gmatch "[^,]+" do n = n + 1 end
  T.ok(n >= 11 and n <= 13, "about 12 contour levels (" .. n .. ")")
  text = scripts_of(function()
    return vs.plot.map { file = dir .. "/div2.svg", x = x, y = y, z = z, center = 0, better = "below" }
  end)
  T.ok(has(text, "set palette defined (-10 '#2166ac', 0 '#f7f7f7', 30 '#b2182b')"), "better = below: blue low")
  text = scripts_of(function()
    return vs.plot.map { file = dir .. "/div3.svg", x = x, y = y, z = { { 5, 6, 7 }, { 8, 9, 10 } }, center = 0 }
  end)
  T.ok(has(text, "set palette defined (0 '#f7f7f7', 10 '#2166ac')") and has(text, "set cbrange [0:10]"),
       "all better: the range reaches down to the neutral center")
  text = scripts_of(function()
    return vs.plot.map { file = dir .. "/seq.svg", x = x, y = y, z = z }
  end)
  T.ok(has(text, "#440154") and not has(text, "rgbformulae"), "no center: a sequential palette, not a rainbow")
  T.raises(function() vs.plot.map { file = dir .. "/x.svg", x = x, y = y, z = z, center = 0, better = "up" } end,
           "vs.plot.map: better must be \"above\" or \"below\"", "a bad better")

  -- vs.sweep: named variables name the axes; an unnamed one says what it scales
  local scen = { { route = vs.route.half_round{ lead_in = 2, radius = 0.1, run_out = 5 }, speed = 20,
                   options = { t_end = 1.5 } } }
  local function sweep(names, out)
    return scripts_of(function()
      return vs.sweep { vehicle = v, scenarios = scen, output = dir .. "/" .. out, progress = false,
                        objective = function(runs) return runs[1]:vdv4h "cg" end,
                        variables = { { links = { "axle*.damper.c1" }, values = { 0.5, 2 }, name = names[1] },
                                      { links = { "axle*.damper.c4" }, values = { 0.5, 2 }, name = names[2] } } }
    end)
  end
  local s1, r = sweep({ "compression scale", "rebound scale" }, "sweep_named")
  T.ok(has(s1, "set xlabel 'compression scale'") and has(s1, "set ylabel 'rebound scale'"), "sweep map: the variables' names")
  T.ok(has(s1, " 0 '#f7f7f7'"), "sweep map: neutral at 0 % improvement")
  T.ok(has(s1, "set cblabel 'improvement over the baseline (%)'"), "sweep map: the colour bar says what it is")
  -- an independent check of the palette's sides: the improvement at the grid's worst and best points
  local lo, hi = math.huge, -math.huge
  for _, row in ipairs(r.improvement) do for _, p in ipairs(row) do lo, hi = math.min(lo, p), math.max(hi, p) end end
  T.ok(lo < 0 or hi > 0, "the grid holds a change from the baseline")
  local s2 = sweep({ nil, "rebound scale" }, "sweep_unnamed")
  T.ok(has(s2, "set xlabel 'X1: scale of axle1.damper.c1, axle2.damper.c1'"), "an unnamed variable: X1 and what it scales")
end

-- ---- 6. help() finds every plot function's reference row (rows whose signature holds `\|`) ------
do
  local prompt = require "vehsim.prompt"
  local names = { "xy", "map", "characteristic", "route", "route_samples", "run", "operating_range", "spectrum",
                  "frf", "modes", "ride_spectrum", "tyre_sweep", "tyre_spokes", "tyre_spokes_run",
                  "channel_unit", "channel_label" }
  for _, name in ipairs(names) do
    local out = {}
    local write = io.write
    io.write = function(...) for _, s in ipairs { ... } do out[#out + 1] = tostring(s) end end
    local ok, err = pcall(prompt.help, vs.plot[name])
    io.write = write
    local text = table.concat(out)
    T.ok(ok and has(text, "vs.plot." .. name) and has(text, "(docs/reference.md, Plots)"),
         "help(vs.plot." .. name .. ") prints its entry" .. (ok and "" or ": " .. tostring(err)))
  end
end

T.done()
