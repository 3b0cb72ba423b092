-- test_plot — vehsim.plot renders real files through gnuplot, atomically,
-- and fails with messages that say what went wrong.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"
local lfs = require "lfs"
local plot = vs.plot

local dir = T.outdir("plot")

local read = T.read

-- Start from an empty scratch directory so leftovers of earlier runs do not count.
for name in lfs.dir(dir) do
  if name ~= "." and name ~= ".." then os.remove(dir .. "/" .. name) end
end

local function leftovers()
  local found = {}
  for name in lfs.dir(dir) do
    if name:find("%.tmp") then found[#found + 1] = name end
  end
  return found
end

local function png_size(path)
  local data = read(path)
  if not data or #data < 24 then return nil end
  if data:sub(1, 8) ~= "\137PNG\r\n\26\n" or data:sub(13, 16) ~= "IHDR" then return nil end
  return string.unpack(">I4I4", data, 17)
end

local function check_svg(path, w, h, what)
  local data = read(path) or ""
  T.ok(data:find("<?xml", 1, true) == 1 or data:find("<svg", 1, true) ~= nil, what .. ": XML")
  local attrs = data:match("<svg(.-)>")
  T.ok(attrs ~= nil, what .. ": <svg> root")
  attrs = attrs or ""
  T.eq(tonumber(attrs:match('%swidth="([%d.]+)')), w, what .. ": svg width")
  T.eq(tonumber(attrs:match('%sheight="([%d.]+)')), h, what .. ": svg height")
  T.ok(data:match("</svg>%s*$") ~= nil, what .. ": closing </svg>")
  T.ok(data:find("<path", 1, true) or data:find("<polyline", 1, true), what .. ": has a path")
end

local function check_pdf(path, what)
  local data = read(path) or ""
  T.eq(data:sub(1, 5), "%PDF-", what .. ": %PDF- header")
  T.ok(data:match("%%%%EOF%s*$") ~= nil, what .. ": %%EOF trailer")
end

-- Objects to draw.
local ch = vs.characteristic{ x = { -0.1, -0.05, -0.02, 0.02, 0.05, 0.1 },
                              c = { 3e4, 2e4, 1e4, 1e4, 2e4, 3e4 } }
local soft = vs.characteristic.linear(2e4, 0.12)
local rt = vs.route{ x = { 0, 1, 2, 3, 5 }, y = { 0, 0.1, 0, 0.05, 0 } }

-- 1. PNG, SVG and PDF of a characteristic and of a route.
do
  local f = dir .. "/char.png"
  T.eq(plot.characteristic(ch, f, { title = "baseline", size = { 640, 400 } }), f, "png returns its name")
  local w, h = png_size(f)
  T.eq(w, 640, "characteristic png width")
  T.eq(h, 400, "characteristic png height")

  f = dir .. "/compare.png"
  plot.characteristic({ { ch, title = "baseline" }, { soft, title = "soft" } }, f, { title = "comparison" })
  w, h = png_size(f)
  T.eq(w, 800, "default png width")
  T.eq(h, 500, "default png height")

  f = dir .. "/rate.svg"
  plot.characteristic(ch, f, { rate = true, size = { 700, 450 } })
  check_svg(f, 700, 450, "rate svg")

  f = dir .. "/char.pdf"
  plot.characteristic(ch, f)
  check_pdf(f, "characteristic pdf")

  f = dir .. "/route.png"
  plot.route(rt, f, { title = "test road", size = { 900, 300 } })
  w, h = png_size(f)
  T.eq(w, 900, "route png width")
  T.eq(h, 300, "route png height")

  f = dir .. "/route.svg"
  plot.route({ rt, vs.route{ x = { 0, 2, 4 }, y = { 0.02, 0, -0.02 } } }, f, { titles = { "a", "b" } })
  check_svg(f, 800, 500, "route svg")

  f = dir .. "/route.pdf"
  plot.route(rt, f, { from = 1, to = 4 })
  check_pdf(f, "route pdf")

  T.eq(#leftovers(), 0, "no temporary files after successful runs")
end

-- 2. The text terminal: captured through `output`, also returned.
do
  local captured
  local text = plot.characteristic(ch, nil, { output = function(s) captured = s end })
  T.eq(captured, text, "dumb: output callback gets the returned text")
  text = text or ""
  T.ok(text:find("deflection (m)", 1, true), "dumb: x label")
  T.ok(text:find("force (N)", 1, true), "dumb: y label")
  T.ok(text:find("-0.05", 1, true) and text:find("0.05", 1, true), "dumb: x tick labels")
  T.ok(text:find("3000", 1, true), "dumb: y tick labels")
  T.ok(text:find("****", 1, true), "dumb: curve characters")
  T.ok(text:find("prescribed range", 1, true), "dumb: prescribed range in the key")
  local lines = 0
  for _ in text:gmatch("\n") do lines = lines + 1 end
  T.ok(lines >= 28 and lines <= 31, "dumb: 100x30 by default (" .. lines .. " lines)")

  -- labels are escaped and printed literally (no enhanced-text markup)
  text = plot.xy{ series = { { x = { 0, 1, 2 }, y = { 0, 1, 4 }, style = "linespoints" } },
                  title = 'say "hi" \\ x_1^2', size = { 60, 20 }, output = function() end }
  T.ok(text:find('say "hi" \\ x_1^2', 1, true), "dumb: quotes, backslash, _ and ^ printed literally")

  -- file with .txt, or terminal = "dumb", writes the text to a file
  local f = dir .. "/route.txt"
  plot.route(rt, f)
  T.ok((read(f) or ""):find("height (m)", 1, true), ".txt file holds text")
  f = dir .. "/forced.dat"
  plot.route(rt, f, { terminal = "dumb" })
  T.ok((read(f) or ""):find("distance (m)", 1, true), "terminal = dumb writes text to any name")

  -- NaN and inf are gaps, not errors
  text = plot.xy{ series = { { x = { 0, 1, 2, 3 }, y = { 0, 0 / 0, math.huge, 3 } } }, output = function() end }
  T.ok(text:find("+--", 1, true), "NaN/inf points are drawn as missing")

  -- stacked panels sharing x
  local t, a, b = {}, {}, {}
  for i = 0, 100 do t[#t + 1] = i / 50; a[#a + 1] = math.sin(i / 10); b[#b + 1] = 100 * math.cos(i / 10) end
  f = dir .. "/panels.png"
  plot.xy{ file = f, size = { 800, 600 }, xlabel = "time (s)", title = "panels",
           panels = { { series = { { x = t, y = a, title = "z" } }, ylabel = "z (m)" },
                      { series = { { x = t, y = b } }, ylabel = "F (N)" } } }
  local w, h = png_size(f)
  T.eq(w, 800, "panels png width")
  T.eq(h, 600, "panels png height")
  text = plot.xy{ output = function() end, xlabel = "time (s)",
                  panels = { { series = { { x = t, y = a } }, ylabel = "z (m)" },
                             { series = { { x = t, y = b } }, ylabel = "F (N)" } } }
  T.ok(text:find("z (m)", 1, true) and text:find("F (N)", 1, true) and text:find("time (s)", 1, true),
       "dumb panels: both y labels and the x label")
end

-- 3. Route sampling is bounded and faithful.
do
  local xs, ys = plot.route_samples(rt)
  T.ok(#xs <= 4000, "sparse route: bounded")
  T.near(xs[1], 0, 0, "sparse route: starts at start")
  T.near(xs[#xs], 5, 0, "sparse route: ends at finish")
  local knots_hit = 0
  for i = 1, #xs do
    if xs[i] == 1 or xs[i] == 2 or xs[i] == 3 then knots_hit = knots_hit + 1 end
  end
  T.eq(knots_hit, 3, "sparse route: knots are among the samples")
  T.ok(#xs >= 100, "sparse route: cubic sampled densely (" .. #xs .. " points)")

  -- 10^5 knots over 10 km, one tall bump: decimation keeps it
  local n, kx, ky = 100000, {}, {}
  for i = 1, n do
    kx[i] = (i - 1) * 0.1
    ky[i] = 0.01 * math.sin(i * 0.37)
  end
  ky[54321] = 0.25
  local big = vs.route{ x = kx, y = ky }
  xs, ys = plot.route_samples(big)
  T.ok(#xs <= 4000, "dense route: at most 4000 points (" .. #xs .. ")")
  local top = -math.huge
  for i = 1, #ys do top = math.max(top, ys[i]) end
  T.near(top, 0.25, 1e-12, "dense route: the bump survives decimation")
  for i = 2, #xs do
    if xs[i] < xs[i - 1] then T.ok(false, "dense route: x increasing"); break end
  end
  xs = plot.route_samples(big, { from = 5000, to = 5100, max_points = 2000 })
  T.ok(#xs <= 2000 and xs[1] == 5000 and xs[#xs] == 5100, "window: bounded, ends at from/to")
  local f = dir .. "/dense.png"
  plot.route(big, f, { from = 5000, to = 5500 })
  T.eq(png_size(f), 800, "dense route window renders")
  f = dir .. "/dense_all.svg"
  plot.route(big, f)
  check_svg(f, 800, 500, "dense route svg")
end

-- 4. gnuplot failures: the error quotes gnuplot, no file, no temporaries.
do
  local f = dir .. "/fail.png"
  local ok, err = pcall(plot.characteristic, ch, f, { yrange = { 1, 1 } })
  T.ok(not ok, "empty yrange fails")
  err = tostring(err)
  T.ok(err:find("gnuplot failed", 1, true), "error says gnuplot failed")
  T.ok(err:find("empty y range", 1, true), "error quotes gnuplot's message: " .. err)
  T.ok(lfs.attributes(f) == nil, "failed run leaves no target file")
  T.eq(#leftovers(), 0, "failed run leaves no temporary files")

  ok, err = pcall(plot.xy, { series = { { x = { 0, 1 }, y = { 0, 1 } } }, file = dir .. "/bad.svg",
                             commands = { "set nonsense" } })
  T.ok(not ok and tostring(err):find("unrecognized option", 1, true), "bad command: gnuplot's words quoted")
  T.ok(tostring(err):find("set nonsense", 1, true), "bad command: the offending line is quoted")
  T.ok(lfs.attributes(dir .. "/bad.svg") == nil, "bad command: no target file")
  T.eq(#leftovers(), 0, "bad command: no temporary files")

  -- a failure must not destroy an existing good picture
  f = dir .. "/char.png"
  local before = read(f)
  pcall(plot.characteristic, ch, f, { yrange = { 1, 1 } })
  T.ok(read(f) == before, "failed run keeps the previous file intact")
end

-- 5. gnuplot missing.
do
  local previous = plot.set_program("/nonexistent/gnuplot")
  T.raises(function() plot.characteristic(ch, dir .. "/none.png") end,
           "gnuplot not found: install it with 'apt-get install gnuplot-nox'", "missing gnuplot message")
  T.raises(function() plot.route(rt) end, "gnuplot not found", "missing gnuplot, text terminal too")
  plot.set_program(previous)
  T.ok(lfs.attributes(dir .. "/none.png") == nil, "missing gnuplot: no file")
  T.ok(plot.route(rt, dir .. "/again.png"), "program restored")
end

-- 6. Bad arguments name the argument, at the caller's line.
do
  local function raises_here(fn, fragment, what)
    local ok, err = pcall(fn)
    T.ok(not ok and tostring(err):find(fragment, 1, true), what .. ": " .. tostring(err))
    T.ok(not ok and tostring(err):find("test_plot.lua:%d+:") ~= nil, what .. ": points at the caller")
  end
  raises_here(function() plot.xy{ series = { { x = { 1, 2, 3 }, y = { 1, 2 } } } } end,
              "series[1]: x and y differ in length (3 and 2)", "length mismatch")
  raises_here(function() plot.xy{ series = { { x = { 1, 2 }, y = { 1, "2" } } } } end,
              "series[1].y[2] is not a number", "non-number")
  raises_here(function() plot.xy{ series = { { x = { 1 }, y = { 1 } } }, file = dir .. "/a.gif" } end,
              "unknown extension", "unknown extension")
  raises_here(function() plot.xy{ series = { { x = { 1 }, y = { 1 } } }, file = dir .. "/no/such/a.png" } end,
              "output directory '" .. dir .. "/no/such' does not exist", "missing directory")
  raises_here(function() plot.xy{ series = { { x = { 1 }, y = { 1 }, style = "bars" } } } end,
              "series[1].style", "bad style")
  raises_here(function() plot.xy{ series = {} } end, "series must be a non-empty list", "no series")
  raises_here(function() plot.xy{ series = { { x = { 1 }, y = { 1 } } }, yrange = { 0, "a" } } end,
              "yrange[2]", "bad range")
  raises_here(function() plot.xy{ panels = { { series = { { x = { 1 }, y = {} } } } } } end,
              "panels[1].series[1]: x and y differ", "panel series named")
  raises_here(function() plot.characteristic(rt, dir .. "/x.png") end,
              "vs.plot.characteristic: characteristic must be a vehsim.characteristic", "route as characteristic")
  raises_here(function() plot.route(rt, nil, { from = 4, to = 2 }) end, "window", "empty window")
  raises_here(function() plot.route({ rt, 3 }) end, "route[2]", "bad list item")
  T.eq(#leftovers(), 0, "bad arguments leave no temporary files")
end

T.done()
