-- vehsim.plot — every picture vehsim draws, drawn by gnuplot.
--
--   local plot = require "vehsim.plot"       (also vs.plot)
--
--   plot.xy(spec)                     the primitive: series of (x, y) points
--   plot.characteristic(ch, file, opts)   force (or rate) vs deflection
--   plot.route(rt, file, opts)            height vs distance along a road
--   plot.route_samples(rt, opts)      the (x, y) points plot.route would draw
--   plot.set_program(path)            use another gnuplot (tests, odd installs)
--   plot.program()                    the gnuplot that will run
--
-- The plot options (M.OPTIONS), the same family for every plot function
-- (plot.xy, map, characteristic, route, run, operating_range, spectrum, frf,
-- modes, ride_spectrum, tyre_sweep, tyre_spokes, tyre_spokes_run):
--   title, xlabel, ylabel, xrange, yrange, logscale ("x" | "y" | "xy"), size,
--   key, grid, commands, terminal, output (as plot.xy below). For pictures of
--   several panels, ylabel and yrange may be lists, one per panel. A function's
--   own labels and ranges are its defaults; the caller's options win, and the
--   caller's commands come after the function's own. Any other option name is
--   refused: plot.options(fn, opts, own) checks, plot.apply(spec, opts, fn) applies.
--
-- plot.xy{
--   series  = { { x = {...}, y = {...}, title = "...", style = "lines",
--                 color = "#1f77b4" | 3, width = 1.5, dash = 2, point = 7 }, ... },
--   -- or, for stacked panels sharing the x axis (time histories):
--   panels  = { { series = {...}, ylabel = "...", yrange = {a, b}, key = ... }, ... },
--   file     = "out/a.png",   -- .png .svg .pdf (graphics) or .txt (text); nil: text
--   terminal = "dumb",        -- force the text terminal (file or not)
--   output   = function(text) end,  -- where text goes when file is nil (default io.write)
--   title, xlabel, ylabel = "...",
--   xrange, yrange = {a, b},  -- nil end = autoscale that end
--   logscale = "x" | "y" | "xy",  -- logarithmic axes
--   size     = {w, h},        -- pixels (png, svg), inches (pdf), characters (text)
--   grid     = true,          -- default true
--   key      = nil | false | "top left",   -- nil: shown when some series has a title
--   vlines   = { x1, x2, ..., title = "..." },  -- dashed vertical markers
--   zeroaxis = false,         -- draw the x = 0 and y = 0 axes
--   commands = { "set ...", ... },  -- raw gnuplot lines, issued just before plotting:
--                             -- an explicit opt-in to run gnuplot code (which can run
--                             -- shell commands): never pass text from a data file here
-- }
--   returns the file name; with file = nil and an output function, the text;
--   with neither, the picture is written to standard output and nil returned.
--
-- Design notes:
-- * The data travel inline in the script as data blocks ($d1 << EOD), so
--   nothing but the picture touches the disk, and the script is self-contained.
-- * Text is data, never code: every string of the caller's (titles, labels,
--   series names, colours, file names) goes through G.quote (vehsim.gnuplot),
--   so a `backquoted command`, $(...), @macro, quote or newline in a vehicle's
--   name is drawn as written. Only `commands` is gnuplot code, on purpose.
-- * We pick the terminal from the file extension; gnuplot never guesses. So
--   gnuplot can write to a private temporary file; only after it exited with
--   success is the picture written to the real name by vehsim.files (atomic:
--   a reader never sees a half-written picture, a failed run leaves no file;
--   a symbolic link stays a link, a FIFO or device is written, not replaced).
-- * The output directory must already exist (we do not create it): a typo in
--   a path should be an error naming the directory, not a new directory.
-- * Terminals run "noenhanced" with "set encoding utf8": labels such as
--   "x_1" print as written instead of turning into sub/superscripts, and
--   units are UTF-8 text (m/s², °; vehsim.channels.unit_text), which the
--   pngcairo, svg, pdfcairo and dumb terminals all print.
-- * Errors in arguments and gnuplot failures are raised at the caller's line
--   (error level 2 from the public function), prefixed with the function name.
local G = require "vehsim.gnuplot"
local util = require "vehsim.util"

local M = {}

local DEFAULT_SIZE = {
  png = { 800, 500 }, svg = { 800, 500 }, pdf = { 6, 3.75 }, dumb = { 100, 30 },
}
local STYLES = { lines = true, points = true, linespoints = true }
local EXTENSIONS = { png = "png", svg = "svg", pdf = "pdf", txt = "dumb" }

---------------------------------------------------------------------------
-- Errors. Internal code calls fail(); the public wrappers turn that into an
-- error at the user's line. Anything else (a bug here) passes through as is.
---------------------------------------------------------------------------
local PlotError = {}

local function fail(fmt, ...)
  error(setmetatable({ msg = string.format(fmt, ...) }, PlotError), 0)
end

local function public(name, fn)
  return function(...)
    local result = table.pack(pcall(fn, ...))
    if result[1] then return table.unpack(result, 2, result.n) end
    local err = result[2]
    if getmetatable(err) == PlotError then util.fail("%s: %s", name, err.msg) end
    error(err, 0)
  end
end

-- wrap(name, fn): fn with every error raised at the caller's line as "name: message"
-- (for the plot modules built on plot.xy: an error of plot.xy's, or one already
-- named after `name`, is named once).
function M.wrap(name, fn)
  local own = "^" .. name:gsub("%p", "%%%0") .. ": "
  return function(...)
    local result = table.pack(pcall(fn, ...))
    if result[1] then return table.unpack(result, 2, result.n) end
    local err = util.message(result[2]):gsub("^vs%.plot%.xy: ", ""):gsub(own, "")
    util.reraise(result[2], "%s: %s", name, err)
  end
end

---------------------------------------------------------------------------
-- The plot options: one family for every plot function.
---------------------------------------------------------------------------
M.OPTIONS = { "title", "xlabel", "ylabel", "xrange", "yrange", "logscale", "size", "key", "grid",
              "commands", "terminal", "output" }

-- opts (nil or a table) of plot function `fn`, whose own options are the list
-- `own`: every name must be in the family or in `own`. Returns opts or {}.
function M.options(fn, opts, own)
  if opts == nil then return {} end
  if type(opts) ~= "table" then util.fail("%s: options must be a table, got %s", fn, type(opts)) end
  local known = {}
  for _, k in ipairs(M.OPTIONS) do known[k] = true end
  for _, k in ipairs(own or {}) do known[k] = true end
  util.check_options(fn, opts, known)
  return opts
end

-- A list of panels' values (ylabel, yrange) or one value for all panels.
local function per_panel(v, i, is_list)
  if is_list(v) then return v[i] end
  return v
end

local function is_label_list(v) return type(v) == "table" end
local function is_range_list(v) return type(v) == "table" and type(v[1]) == "table" end

-- The function's plot.xy spec with the caller's family options on it (the
-- caller's win; commands are appended to the function's own). Returns spec;
-- errors are fn's.
function M.apply(spec, opts, fn)
  for _, k in ipairs(M.OPTIONS) do
    local v = opts[k]
    if v ~= nil then
      if k == "commands" then
        if type(v) ~= "table" then util.fail("%s: commands must be a table of strings", fn) end
        local all = { table.unpack(spec.commands or {}) }
        for _, c in ipairs(v) do all[#all + 1] = c end
        spec.commands = all
      elseif spec.panels and (k == "ylabel" or k == "yrange") then
        local is_list = k == "ylabel" and is_label_list or is_range_list
        if is_list(v) and #v ~= #spec.panels then
          util.fail("%s: %s: give one value or a list of %d (one per panel), got %d", fn, k, #spec.panels, #v)
        end
        for i, panel in ipairs(spec.panels) do panel[k] = per_panel(v, i, is_list) end
      else
        spec[k] = v
      end
    end
  end
  return spec
end

---------------------------------------------------------------------------
-- Finding and running gnuplot: vehsim.gnuplot.
---------------------------------------------------------------------------
function M.program() return G.program() end

-- Point the module at another gnuplot (nil: back to $VEHSIM_GNUPLOT or
-- "gnuplot"). Returns the previous override, so a caller can restore it.
function M.set_program(path)
  if path ~= nil and type(path) ~= "string" then
    util.fail("vs.plot.set_program: path must be a string or nil")
  end
  return G.set_program(path)
end

-- Draw: G.render with the script built for the temporary output name; a
-- gnuplot or write failure is this function's error.
local function render(build, file)
  local result, why = G.render(build, file)
  if result == nil then fail("%s", util.message(why)) end
  return result
end

---------------------------------------------------------------------------
-- Writing the script.
---------------------------------------------------------------------------

-- Every string of the caller's (titles, labels, colours) reaches the script
-- through G.quote: gnuplot reads it back as the same text (a newline breaks
-- a title onto two lines) and never runs a `command` or @macro in it.
local quote = G.quote

-- Numbers as %.9g (enough for plotting, compact); NaN and ±inf as "NaN",
-- which gnuplot reads as undefined and draws as a gap in a line.
local function num(v)
  if v ~= v or v == math.huge or v == -math.huge then return "NaN" end
  return string.format("%.9g", v)
end

local function check_range(r, what)
  if r == nil then return nil end
  if type(r) ~= "table" then fail("%s must be a table {min, max}", what) end
  for i = 1, 2 do
    if r[i] ~= nil and (type(r[i]) ~= "number" or r[i] ~= r[i]) then
      fail("%s[%d] must be a number or nil, got %s", what, i, tostring(r[i]))
    end
  end
  return r
end

local function range_text(r)
  return "[" .. (r[1] and num(r[1]) or "*") .. ":" .. (r[2] and num(r[2]) or "*") .. "]"
end

local function check_string(v, what)
  if v ~= nil and type(v) ~= "string" and type(v) ~= "number" then
    fail("%s must be a string", what)
  end
  return v
end

local function check_series(s, what)
  if type(s) ~= "table" then fail("%s must be a table {x=, y=}", what) end
  if type(s.x) ~= "table" then fail("%s.x must be a table of numbers", what) end
  if type(s.y) ~= "table" then fail("%s.y must be a table of numbers", what) end
  if #s.x ~= #s.y then
    fail("%s: x and y differ in length (%d and %d)", what, #s.x, #s.y)
  end
  if #s.x == 0 then fail("%s has no points", what) end
  for i = 1, #s.x do
    if type(s.x[i]) ~= "number" then fail("%s.x[%d] is not a number (%s)", what, i, type(s.x[i])) end
    if type(s.y[i]) ~= "number" then fail("%s.y[%d] is not a number (%s)", what, i, type(s.y[i])) end
  end
  local style = s.style or "lines"
  if not STYLES[style] then
    fail("%s.style must be lines, points or linespoints, got %s", what, tostring(style))
  end
  check_string(s.title, what .. ".title")
  if s.color ~= nil and type(s.color) ~= "string" and math.type(s.color) ~= "integer" then
    fail("%s.color must be a colour string or a line type number", what)
  end
  for _, field in ipairs { "width", "dash", "point" } do
    if s[field] ~= nil and type(s[field]) ~= "number" then
      fail("%s.%s must be a number", what, field)
    end
  end
end

-- The "with ..." part of a plot element.
local function style_text(s, graphics)
  local parts = { "with " .. (s.style or "lines") }
  if s.color then
    parts[#parts + 1] = type(s.color) == "string" and ("lc rgb " .. quote(s.color)) or ("lc " .. s.color)
  end
  if graphics and (s.style or "lines") ~= "points" then
    parts[#parts + 1] = "lw " .. num(s.width or 1.5)
  end
  if s.dash then parts[#parts + 1] = "dt " .. num(s.dash) end
  if s.point then parts[#parts + 1] = "pt " .. num(s.point) end
  parts[#parts + 1] = s.title and ("title " .. quote(s.title)) or "notitle"
  return table.concat(parts, " ")
end

local function key_text(key, has_titles, what)
  if key == false or (key == nil and not has_titles) then return "unset key" end
  if key == nil or key == true then return "set key top left opaque" end
  -- only placement words: the value is copied into the script
  if type(key) ~= "string" or not key:match("^[%a%s]+$") then
    fail("%s must be true, false or placement words such as \"top left\"", what)
  end
  return "set key " .. key
end

-- Choose the terminal: returns its kind ("png", "svg", "pdf", "dumb") and
-- the `set terminal` line.
local function terminal_for(spec)
  local kind
  if spec.terminal ~= nil then
    if spec.terminal ~= "dumb" then fail("terminal must be \"dumb\" (other terminals follow the file extension)") end
    kind = "dumb"
  elseif spec.file == nil then
    kind = "dumb"
  else
    local ext = spec.file:match("%.(%w+)$")
    kind = ext and EXTENSIONS[ext:lower()]
    if not kind then
      fail("file %q: unknown extension (use .png, .svg, .pdf or .txt)", spec.file)
    end
  end
  local size = spec.size or DEFAULT_SIZE[kind]
  if type(size) ~= "table" or type(size[1]) ~= "number" or type(size[2]) ~= "number"
      or size[1] <= 0 or size[2] <= 0 then
    fail("size must be {width, height} with positive numbers")
  end
  local w, h = size[1], size[2]
  if kind ~= "pdf" then w, h = math.floor(w + 0.5), math.floor(h + 0.5) end
  local line
  if kind == "png" then
    local name = G.has_terminal("pngcairo") and "pngcairo" or "png"
    line = string.format("set terminal %s size %d,%d noenhanced background rgb 'white' font 'sans,10'", name, w, h)
  elseif kind == "svg" then
    line = string.format("set terminal svg size %d,%d noenhanced background rgb 'white' font 'sans,10'", w, h)
  elseif kind == "pdf" then
    line = string.format("set terminal pdfcairo size %sin,%sin noenhanced font 'sans,9'", num(w), num(h))
  else
    line = string.format("set terminal dumb size %d,%d nofeed noenhanced", w, h)
  end
  return kind, line
end

-- The whole gnuplot script for a validated spec, written to `output`.
-- (`output` is already quoted for gnuplot: G.render's temporary file)
local function script(spec, panels, term_line, graphics, output)
  local L = {}
  local function add(fmt, ...) L[#L + 1] = select("#", ...) > 0 and string.format(fmt, ...) or fmt end

  add(term_line)
  add("set output %s", output)
  add("set encoding utf8")

  -- Data blocks first: one per series, numbered through all panels.
  local n, xmin, xmax = 0, math.huge, -math.huge
  for _, panel in ipairs(panels) do
    for _, s in ipairs(panel.series) do
      n = n + 1
      s._block = "$d" .. n
      add("%s << EOD", s._block)
      local rows = {}
      for i = 1, #s.x do
        local x = s.x[i]
        rows[i] = num(x) .. " " .. num(s.y[i])
        if x == x and x > -math.huge and x < math.huge then
          if x < xmin then xmin = x end
          if x > xmax then xmax = x end
        end
      end
      add(table.concat(rows, "\n"))
      add("EOD")
    end
  end

  if spec.grid ~= false then add(graphics and "set grid lc rgb '#d0d0d0' lw 1" or "set grid") end
  if spec.zeroaxis then add("set xzeroaxis lc rgb '#808080'"); add("set yzeroaxis lc rgb '#808080'") end
  -- x spans the data exactly; y gets 5 % of air so curves do not run along the border
  add("set autoscale xfix")
  add("set offsets 0, 0, graph 0.05, graph 0.05")
  -- Panels share x: one explicit range over all data, unless the user gave one.
  if spec.xrange then
    add("set xrange %s", range_text(spec.xrange))
  elseif #panels > 1 and xmin < xmax then
    add("set xrange [%s:%s]", num(xmin), num(xmax))
  end
  if spec.vlines then
    for _, x in ipairs(spec.vlines) do
      add("set arrow from %s, graph 0 to %s, graph 1 nohead dt 2 lc rgb '#606060' lw %s",
          num(x), num(x), graphics and "1.5" or "1")
    end
  end
  if spec.logscale then add("set logscale %s", spec.logscale) end
  for _, cmd in ipairs(spec.commands or {}) do add(cmd) end

  local multi = #panels > 1
  if multi then
    -- Fixed screen margins so the panels' axes line up exactly.
    -- (the text terminal needs room above each panel for its y label)
    local top = spec.title and 0.92 or 0.97
    add("set multiplot layout %d,1 %s margins 0.12,0.97,0.1,%s spacing 0,%s",
        #panels, spec.title and ("title " .. quote(spec.title)) or "", num(top),
        graphics and "0.03" or "0.08")
  elseif spec.title then
    add("set title %s", quote(spec.title))
  end

  for p, panel in ipairs(panels) do
    local last = p == #panels
    if multi and not last then
      add("set format x ''"); add("unset xlabel")
    else
      -- the panels above blanked the tick labels; a single panel keeps a format set by commands
      if multi then add("set format x") end
      if spec.xlabel then add("set xlabel %s", quote(spec.xlabel)) else add("unset xlabel") end
    end
    local ylabel = panel.ylabel or spec.ylabel
    if not ylabel then
      add("unset ylabel"); add("unset label 101")
    elseif graphics then
      add("set ylabel %s", quote(ylabel))
    else
      -- the text terminal cannot rotate text: write the label above the y axis, on one line
      add("unset ylabel")
      add("set label 101 %s at screen 0, graph 1 left offset 1,1", quote((tostring(ylabel):gsub("\n", " "))))
    end
    local yrange = panel.yrange or spec.yrange
    add("set yrange %s", yrange and range_text(yrange) or "[*:*]")
    add(panel.key_line)

    local elements = {}
    for _, s in ipairs(panel.series) do
      elements[#elements + 1] = s._block .. " using 1:2 " .. style_text(s, graphics)
    end
    if p == 1 and spec.vlines and spec.vlines.title then
      elements[#elements + 1] = string.format("keyentry with lines dt 2 lc rgb '#606060' lw %s title %s",
                                              graphics and "1.5" or "1", quote(spec.vlines.title))
    end
    add("plot " .. table.concat(elements, ", \\\n     "))
  end
  if multi then add("unset multiplot") end
  add("set output")   -- closes (flushes) the file before gnuplot exits
  return table.concat(L, "\n") .. "\n"
end

---------------------------------------------------------------------------
-- plot.xy
---------------------------------------------------------------------------
local XY_FIELDS = { "series", "panels", "file", "vlines", "zeroaxis" }
local LOGSCALE = { x = true, y = true, xy = true, yx = true }

local function check_logscale(v)
  if v ~= nil and not LOGSCALE[v] then
    fail("logscale must be \"x\", \"y\" or \"xy\", got %s", tostring(v))
  end
end

local function xy(spec)
  if type(spec) ~= "table" then fail("expects a table of options") end
  M.options("vs.plot.xy", spec, XY_FIELDS)
  check_logscale(spec.logscale)
  if spec.file ~= nil and type(spec.file) ~= "string" then fail("file must be a string (or nil for text)") end
  if spec.output ~= nil and type(spec.output) ~= "function" then fail("output must be a function(text)") end
  for _, f in ipairs { "title", "xlabel", "ylabel" } do check_string(spec[f], f) end
  check_range(spec.xrange, "xrange")
  check_range(spec.yrange, "yrange")
  if spec.vlines ~= nil then
    if type(spec.vlines) ~= "table" then fail("vlines must be a table of numbers") end
    for i, x in ipairs(spec.vlines) do
      if type(x) ~= "number" then fail("vlines[%d] is not a number", i) end
    end
  end
  if spec.commands ~= nil then
    if type(spec.commands) ~= "table" then fail("commands must be a table of strings") end
    for i, c in ipairs(spec.commands) do
      if type(c) ~= "string" then fail("commands[%d] is not a string", i) end
    end
  end

  -- A plain plot is a single panel.
  local panels
  if spec.panels ~= nil then
    if spec.series ~= nil then fail("give series or panels, not both") end
    if type(spec.panels) ~= "table" or #spec.panels == 0 then fail("panels must be a non-empty list") end
    panels = spec.panels
  else
    if type(spec.series) ~= "table" or #spec.series == 0 then fail("series must be a non-empty list of {x=, y=}") end
    panels = { { series = spec.series, key = spec.key } }
  end
  local copies = {}
  for p, panel in ipairs(panels) do
    local where = spec.panels and string.format("panels[%d]", p) or ""
    if type(panel) ~= "table" then fail("%s must be a table", where) end
    local series = panel.series
    local prefix = where ~= "" and (where .. ".series") or "series"
    if type(series) ~= "table" or #series == 0 then fail("%s must be a non-empty list", prefix) end
    check_string(panel.ylabel, where .. ".ylabel")
    check_range(panel.yrange, where .. ".yrange")
    local own, has_titles = {}, false
    for i, s in ipairs(series) do
      check_series(s, string.format("%s[%d]", prefix, i))
      -- a shallow copy, so the script writer can tag blocks without touching the caller's tables
      own[i] = setmetatable({}, { __index = s })
      has_titles = has_titles or s.title ~= nil
    end
    has_titles = has_titles or (p == 1 and spec.vlines and spec.vlines.title ~= nil)
    local key = panel.key
    if key == nil then key = spec.key end
    copies[p] = {
      series = own, ylabel = panel.ylabel, yrange = panel.yrange,
      key_line = key_text(key, has_titles, (where ~= "" and where .. "." or "") .. "key"),
    }
  end

  local kind, term_line = terminal_for(spec)
  local graphics = kind ~= "dumb"

  if spec.file then
    local dir = spec.file:match("^(.*)/[^/]*$")
    if dir and dir ~= "" then
      local ok, lfs = pcall(require, "lfs")
      if ok and lfs.attributes(dir, "mode") ~= "directory" then
        fail("output directory '%s' does not exist (create it first)", dir)
      end
    end
    if spec.file:match("/$") then fail("file %q names a directory", spec.file) end
  end

  local function build(output) return script(spec, copies, term_line, graphics, output) end
  if spec.file then return render(build, spec.file) end
  local text = render(build, nil):gsub("^\f", "")
  if spec.output then
    spec.output(text)
    return text
  end
  io.write(text)   -- at the prompt: the picture is shown, nothing returned to echo
  return nil
end

M.xy = public("vs.plot.xy", xy)

---------------------------------------------------------------------------
-- plot.map{ x = {...}, y = {...}, z = { {z at (x[i], y[j])}: z[j][i] }, file =,
--           zlabel =, contours = true, paths = { { x = {...}, y = {...}, title = "LFOPC" }, ... },
--           center = nil, better = "above", and the plot options (title, xlabel, ...) }
-- A heat map of z over a grid (gnuplot pm3d seen from above) with contour
-- lines and optional paths drawn on it (an optimiser's trajectory).
-- Colours: with `center` (the value meaning "no change", e.g. 0 % improvement)
-- a diverging palette, neutral grey-white exactly at center, blue on the
-- `better` side ("above": z > center is better; "below": z < center), red on
-- the other, each side saturating at its own extreme, a contour at center; without it a
-- sequential palette (viridis). The colour range and the axes are the grid's
-- own (the center included): a path that leaves the grid is clipped at its
-- edge and never stretches the colours or the axes; xrange, yrange override.
---------------------------------------------------------------------------
local MAP_FIELDS = { "x", "y", "z", "file", "zlabel", "contours", "paths", "center", "better" }
local BETTER, WORSE, NEUTRAL = "#2166ac", "#b2182b", "#f7f7f7"   -- ColorBrewer RdBu ends and middle
local PATH_STYLES = { "lc rgb 'black' lw 2 pt 7 ps 0.7", "lc rgb '#00a000' lw 2 pt 5 ps 0.7",
                      "lc rgb '#9900cc' lw 2 pt 9 ps 0.7" }

-- The finite extremes of z (a failed point, NaN or ±inf, is left out).
local function z_extent(z)
  local lo, hi = math.huge, -math.huge
  for _, row in ipairs(z) do
    for _, v in ipairs(row) do
      if type(v) ~= "number" then fail("z holds a %s (numbers only)", type(v)) end
      if v == v and v > -math.huge and v < math.huge then lo, hi = math.min(lo, v), math.max(hi, v) end
    end
  end
  if lo > hi then fail("z holds no finite value") end
  return lo, hi
end

-- The palette line and the colour range [lo, hi].
local function palette(spec, lo, hi)
  local c = spec.center
  if c == nil then
    if lo == hi then lo, hi = lo - 0.5, hi + 0.5 end
    return "set palette defined (0 '#440154', 0.25 '#3b528b', 0.5 '#21918c', 0.75 '#5ec962', 1 '#fde725')", lo, hi
  end
  if type(c) ~= "number" or c ~= c or c == math.huge or c == -math.huge then
    fail("center must be a finite number, got %s", tostring(c))
  end
  local better = spec.better or "above"
  if better ~= "above" and better ~= "below" then
    fail("better must be \"above\" or \"below\" (the side of center that is better), got %s", tostring(better))
  end
  lo, hi = math.min(lo, c), math.max(hi, c)
  local low, high = WORSE, BETTER
  if better == "below" then low, high = BETTER, WORSE end
  local stops = {}
  if lo < c then stops[#stops + 1] = string.format("%s '%s'", num(lo), low) end
  stops[#stops + 1] = string.format("%s '%s'", num(c), NEUTRAL)
  if hi > c then stops[#stops + 1] = string.format("%s '%s'", num(hi), high) end
  if #stops == 1 then -- z is center everywhere: all neutral
    lo, hi = c - 1, c + 1
    stops = { string.format("%s '%s'", num(lo), NEUTRAL), string.format("%s '%s'", num(hi), NEUTRAL) }
  end
  return "set palette defined (" .. table.concat(stops, ", ") .. ")", lo, hi
end

-- About 12 contour levels; with a center, center itself is one of them (the
-- "no change" line) and the others are steps of the same size either side.
local function contour_levels(c, lo, hi)
  if c == nil or not (hi > lo) then return "set cntrparam levels 12" end
  local step = (hi - lo) / 12
  local levels = {}
  for k = math.ceil((lo - c) / step), math.floor((hi - c) / step) do levels[#levels + 1] = num(c + k * step) end
  return "set cntrparam levels discrete " .. table.concat(levels, ", ")
end

local function check_map(spec)
  if type(spec) ~= "table" then fail("expects a table of options") end
  M.options("vs.plot.map", spec, MAP_FIELDS)
  if type(spec.file) ~= "string" then fail("file must be a path (.png, .svg, .pdf)") end
  local x, y, z = spec.x, spec.y, spec.z
  if type(x) ~= "table" or #x < 2 or type(y) ~= "table" or #y < 2 then fail("x and y need at least 2 values each") end
  if type(z) ~= "table" or #z ~= #y then fail("z must hold one row per y value (%d)", #y) end
  for j = 1, #y do
    if type(z[j]) ~= "table" or #z[j] ~= #x then fail("z[%d] must hold one value per x value (%d)", j, #x) end
  end
  for _, f in ipairs { "title", "xlabel", "ylabel", "zlabel" } do check_string(spec[f], f) end
  check_range(spec.xrange, "xrange")
  check_range(spec.yrange, "yrange")
  check_logscale(spec.logscale)
  if spec.commands ~= nil and type(spec.commands) ~= "table" then fail("commands must be a table of strings") end
  for i, c in ipairs(spec.commands or {}) do
    if type(c) ~= "string" then fail("commands[%d] is not a string", i) end
  end
  if spec.paths ~= nil and type(spec.paths) ~= "table" then fail("paths must be a list of {x =, y =}") end
  for p, path in ipairs(spec.paths or {}) do
    if type(path) ~= "table" or type(path.x) ~= "table" or type(path.y) ~= "table" or #path.x ~= #path.y then
      fail("paths[%d] must be {x = {...}, y = {...}} of equal lengths", p)
    end
    check_string(path.title, string.format("paths[%d].title", p))
  end
end

local function map(spec)
  check_map(spec)
  local x, y, z = spec.x, spec.y, spec.z
  local kind, term_line = terminal_for(spec)
  if kind == "dumb" then fail("a map needs a graphics file (.png, .svg or .pdf)") end
  local zlo, zhi = z_extent(z)
  local palette_line, cblo, cbhi = palette(spec, zlo, zhi)
  local L = {}
  local function add(fmt, ...) L[#L + 1] = select("#", ...) > 0 and string.format(fmt, ...) or fmt end
  add(term_line)
  add("set output")   -- line 2: G.render's temporary file, filled in below
  add("set encoding utf8")
  add("$grid << EOD")
  for j = 1, #y do
    for i = 1, #x do add("%s %s %s", num(x[i]), num(y[j]), num(z[j][i])) end
    add("")
  end
  add("EOD")
  for p, path in ipairs(spec.paths or {}) do
    add("$path%d << EOD", p)
    for k = 1, #path.x do add("%s %s %s", num(path.x[k]), num(path.y[k]), num(cblo)) end
    add("EOD")
  end
  if spec.title then add("set title %s", quote(spec.title)) end
  add("set xlabel %s", quote(spec.xlabel or "x"))
  add("set ylabel %s", quote(spec.ylabel or "y"))
  if spec.zlabel then add("set cblabel %s offset 1.5,0", quote(spec.zlabel)) end
  add("set view map")
  add("set pm3d at b interpolate 4,4")
  add(palette_line)
  add("set cbrange [%s:%s]", num(cblo), num(cbhi))
  add("set zrange [%s:%s]", num(cblo), num(cbhi))
  -- the grid's extent (paths beyond it are clipped, not drawn outside)
  local function extent(v) return { math.min(v[1], v[#v]), math.max(v[1], v[#v]) } end
  add("set xrange %s", range_text(spec.xrange or extent(x)))
  add("set yrange %s", range_text(spec.yrange or extent(y)))
  if spec.logscale then add("set logscale %s", spec.logscale) end
  if spec.grid then add("set grid front lc rgb '#808080'") end
  add("set bmargin 5")
  local key = spec.key
  if key == nil or key == true then
    add("set key at screen 0.45, 0.07 center horizontal maxrows 1 noautotitle")
  else
    add(key_text(key, true, "key"))
  end
  if spec.contours ~= false then
    add("set contour base")
    add(contour_levels(spec.center, zlo, zhi))
    add("set cntrlabel onecolor")
  end
  add("unset surface")
  for _, cmd in ipairs(spec.commands or {}) do add(cmd) end
  local plots = { "$grid using 1:2:3 with pm3d notitle" }
  if spec.contours ~= false then
    plots[#plots + 1] = "$grid using 1:2:3 with lines nosurface lc rgb '#303030' notitle"
  end
  for p, path in ipairs(spec.paths or {}) do
    plots[#plots + 1] = string.format("$path%d using 1:2:3 with linespoints nocontour %s title %s", p,
                                      PATH_STYLES[(p - 1) % #PATH_STYLES + 1], quote(path.title or ("path " .. p)))
  end
  add("set surface")
  add("splot " .. table.concat(plots, ", \\\n  "))
  add("set output")
  return render(function(output)
    L[2] = "set output " .. output
    return table.concat(L, "\n") .. "\n"
  end, spec.file)
end

M.map = public("vs.plot.map", map)

---------------------------------------------------------------------------
-- Shared helpers for the object plots.
---------------------------------------------------------------------------

-- Accept one object, a list of objects, or a list of {object, title = "..."};
-- returns a list of {obj =, title =}. `kind` is the metatable __name.
local function objects(arg, kind, what, titles)
  local function is(v) return type(v) == "userdata" and util.type_name(v) == kind end
  if is(arg) then return { { obj = arg, title = titles and titles[1] } } end
  if type(arg) ~= "table" or #arg == 0 then fail("%s must be a %s or a list of them", what, kind) end
  local list = {}
  for i, item in ipairs(arg) do
    if is(item) then
      list[i] = { obj = item, title = titles and titles[i] }
    elseif type(item) == "table" and is(item[1]) then
      list[i] = { obj = item[1], title = item.title or (titles and titles[i]) }
    else
      fail("%s[%d] must be a %s (or {%s, title = ...})", what, i, kind, kind)
    end
    if #arg > 1 and list[i].title == nil then list[i].title = tostring(i) end
  end
  return list
end

-- The function's plot.xy spec: its default labels, the caller's plot options on them.
local function base_spec(fn, file, opts, xlabel, ylabel)
  return M.apply({ file = file, xlabel = xlabel, ylabel = ylabel }, opts, fn)
end

---------------------------------------------------------------------------
-- plot.characteristic(ch | {ch, ...} | {{ch, title=}, ...}, file, opts)
--   opts: kind = "spring" | "damper" | "bumpstop" | "tyre" | "tyre_damping"
--         (what the characteristic is: names the axes, a damper's against
--         its rate in m/s; nil: "deflection (m) or rate (m/s)"),
--         rate = true (plot the slope dF/dx, N/m or N·s/m, instead of the force),
--         titles = {...} for a list, margin = 0.1 (extra span beyond
--         [x1, x6] as a fraction of it), and the plot options.
-- The curve is piecewise linear with breaks at x2, x3, 0, x4, x5, so those
-- points plus the two ends are exact; the breaks are drawn as dots and the
-- prescribed range [x1, x6] as dashed vertical lines.
---------------------------------------------------------------------------

-- What a characteristic's axes are, per component: vehsim.channels.components.
local channels = require "vehsim.channels"

local function component(kind)
  local c = channels.components[kind]
  if not c then
    fail("kind must be %s, got %s", table.concat(channels.component_names, ", "), tostring(kind))
  end
  return c
end

local CHARACTERISTIC_OPTIONS = { "kind", "rate", "titles", "margin" }

local function characteristic(chs, file, opts)
  opts = M.options("vs.plot.characteristic", opts, CHARACTERISTIC_OPTIONS)
  local list = objects(chs, "vehsim.characteristic", "characteristic", opts.titles)
  local margin = opts.margin or 0.1
  if type(margin) ~= "number" or margin < 0 then fail("opts.margin must be a number >= 0") end

  local series, marks, seen = {}, { title = "prescribed range" }, {}
  for i, item in ipairs(list) do
    local x = item.obj.x
    local x1, x6 = x[1], x[6]
    local pad = margin * (x6 - x1)
    local breaks = { x[2], x[3], 0, x[4], x[5] }
    local color = i    -- the curve and its break dots share gnuplot's line type colour
    if opts.rate then
      -- slope of each segment from the forces at its ends: a step function
      local edges = { x1 - pad, x[2], x[3], 0, x[4], x[5], x6 + pad }
      local f = item.obj:eval(edges)
      local sx, sy = {}, {}
      for k = 1, #edges - 1 do
        local slope = (f[k + 1] - f[k]) / (edges[k + 1] - edges[k])
        sx[#sx + 1], sy[#sy + 1] = edges[k], slope
        sx[#sx + 1], sy[#sy + 1] = edges[k + 1], slope
      end
      series[#series + 1] = { x = sx, y = sy, title = item.title, color = color }
    else
      local xs = { x1 - pad, x1, x[2], x[3], 0, x[4], x[5], x6, x6 + pad }
      series[#series + 1] = { x = xs, y = item.obj:eval(xs), title = item.title, color = color }
      series[#series + 1] = { x = breaks, y = item.obj:eval(breaks), style = "points",
                              color = color, point = 7 }
    end
    for _, v in ipairs { x1, x6 } do
      if not seen[v] then seen[v] = true; marks[#marks + 1] = v end
    end
  end

  local xlabel = "deflection (m) or rate (m/s)"
  local ylabel = opts.rate and "slope dF/dx (N/m or N·s/m)" or "force (N)"
  if opts.kind ~= nil then
    local c = component(opts.kind)
    xlabel = string.format("%s %s (%s)", c.what, c.x, c.unit)
    ylabel = opts.rate and string.format("%s slope dF/d%s (%s)", c.what, c.x == "deflection" and "x" or "v", c.slope)
             or string.format("%s (N)", c.force)
  end
  local spec = base_spec("vs.plot.characteristic", file, opts, xlabel, ylabel)
  spec.series, spec.vlines, spec.zeroaxis = series, marks, true
  return xy(spec)
end

M.characteristic = public("vs.plot.characteristic", characteristic)

---------------------------------------------------------------------------
-- plot.route(rt | {rt, ...} | {{rt, title=}, ...}, file, opts)
--   opts: from, to (window in m, default the route's start/finish; for a
--         list, the union of them), max_points = 4000 (per route), titles,
--         title, xlabel, ylabel and the plot.xy options.
-- Sampling: when the window holds fewer knot intervals than max_points,
-- every interval is cut into equal pieces (knots included, at most 32
-- pieces each), which follows the cubic faithfully. Denser roads are
-- decimated by keeping each bucket's lowest and highest knot, in order, so
-- the envelope (bumps, potholes) survives where plain striding would alias.
---------------------------------------------------------------------------
local PIECES = 32

-- First index i with xs[i] >= v (or #xs + 1).
local function lower_bound(xs, v)
  local lo, hi = 1, #xs + 1
  while lo < hi do
    local mid = (lo + hi) // 2
    if xs[mid] < v then lo = mid + 1 else hi = mid end
  end
  return lo
end

local function sample_route(rt, a, b, max_points)
  local kx, ky = rt:points()
  local i = lower_bound(kx, a)        -- first knot at or after a
  local j = lower_bound(kx, b)        -- first knot at or after b
  if j > #kx or kx[j] > b then j = j - 1 end   -- last knot at or before b
  local inner = math.max(0, j - i + 1)          -- knots inside [a, b]

  local xs = {}
  if inner + 2 <= max_points then
    -- the window's break points: its ends and the knots between them
    local edges = { a }
    for k = i, j do if kx[k] > a and kx[k] < b then edges[#edges + 1] = kx[k] end end
    edges[#edges + 1] = b
    local pieces = math.max(1, math.min(PIECES, (max_points - 1) // (#edges - 1)))
    for e = 1, #edges - 1 do
      local x0, h = edges[e], edges[e + 1] - edges[e]
      for p = 0, pieces - 1 do xs[#xs + 1] = x0 + h * p / pieces end
    end
    xs[#xs + 1] = b
    return xs, rt:height(xs)
  end

  -- decimate: buckets of knots, each giving its min and max knot in x order
  local buckets = math.max(1, (max_points - 2) // 2)
  local per = inner / buckets
  local ys = {}
  xs[1], ys[1] = a, rt:height(a)
  for bkt = 0, buckets - 1 do
    local first = i + math.floor(bkt * per)
    local last = math.min(j, i + math.floor((bkt + 1) * per) - 1)
    if first <= last then
      local lo, hi = first, first
      for k = first + 1, last do
        if ky[k] < ky[lo] then lo = k end
        if ky[k] > ky[hi] then hi = k end
      end
      if lo > hi then lo, hi = hi, lo end
      xs[#xs + 1], ys[#ys + 1] = kx[lo], ky[lo]
      if hi ~= lo then xs[#xs + 1], ys[#ys + 1] = kx[hi], ky[hi] end
    end
  end
  xs[#xs + 1], ys[#ys + 1] = b, rt:height(b)
  return xs, ys
end

-- The points plot.route draws for one route: xs, ys over [from, to]
-- (default the whole route), at most max_points of them.
local function route_samples(rt, opts)
  if opts ~= nil and type(opts) ~= "table" then fail("opts must be a table") end
  opts = opts or {}
  util.check_options("vs.plot.route_samples", opts, { from = true, to = true, max_points = true })
  if not util.is(rt, "route") then fail("rt must be a vehsim.route") end
  local max_points = opts.max_points or 4000
  if math.type(max_points) ~= "integer" or max_points < 10 then
    fail("opts.max_points must be an integer >= 10")
  end
  for _, k in ipairs { "from", "to" } do
    if opts[k] ~= nil and type(opts[k]) ~= "number" then fail("opts.%s must be a number (m)", k) end
  end
  local a = math.max(opts.from or rt:start(), rt:start())
  local b = math.min(opts.to or rt:finish(), rt:finish())
  if not (a < b) then
    fail("window [%s, %s] m is empty for a route over [%s, %s] m",
         num(opts.from or rt:start()), num(opts.to or rt:finish()), num(rt:start()), num(rt:finish()))
  end
  return sample_route(rt, a, b, max_points)
end

M.route_samples = public("vs.plot.route_samples", route_samples)

local ROUTE_OPTIONS = { "from", "to", "max_points", "titles" }

local function route(rts, file, opts)
  opts = M.options("vs.plot.route", opts, ROUTE_OPTIONS)
  local list = objects(rts, "vehsim.route", "route", opts.titles)
  local series = {}
  for _, item in ipairs(list) do
    local xs, ys = route_samples(item.obj, { from = opts.from, to = opts.to, max_points = opts.max_points })
    series[#series + 1] = { x = xs, y = ys, title = item.title }
  end

  local spec = base_spec("vs.plot.route", file, opts, "distance (m)", "height (m)")
  spec.series = series
  if not spec.xrange and (opts.from or opts.to) then spec.xrange = { opts.from, opts.to } end
  return xy(spec)
end

M.route = public("vs.plot.route", route)

return M
