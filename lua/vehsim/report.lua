-- vehsim.report — the postprocessor's numbers: RMS / min / max of channels and the
-- ride-comfort summary of a run (thesis §3.12-3.13: the .rms and .vdv files), and a
-- side-by-side comparison of two runs.
--
--   local rep = run:report{ channels = {...}, t0 = 0, t1 = nil }     (also vs.report.of(run, opts))
--   print(rep)                  channel, quantity, unit, RMS, min, max (+ the VDV summary)
--   rep:write "out/demo"        writes out/demo.rms, out/demo.csv and (when the ride-comfort
--                               methods exist) out/demo.vdv, each atomically; returns the paths
--   rep:row "cg.az"             { name, label, unit, rms, min, max, mean, n } of one channel
--   rep.rows, rep.vdv, rep.objective, rep.t0, rep.t1, rep.vehicle
--
--   local cmp = vs.report.compare(run_a, run_b, { channels =, t0 =, t1 =,
--                                                 titles = { "baseline", "optimum" } })
--   print(cmp)                  baseline | other | % change for RMS, min and max
--   cmp:write "out/cmp"         out/cmp.csv (and out/cmp.txt, the printed table)
--   cmp.rows[i] = { name, unit, a = {rms,min,max}, b = {...}, change = {rms=, min=, max=} }
--   (run_a / run_b may also be reports already made.)
--
-- Default channels: the eleven of the thesis's Table 4.3 for axle 1 (wheel1.z, cg.az,
-- pitch.acc, MP1/MP2 .az, axle1 spring force, damper force, deflection, rate,
-- wheel1 tyre deflection and force), then every other acceleration channel: further
-- measuring points' .az and each wheel's .az.
--
-- VDV summary (when run.vdv4h exists, i.e. the ride-comfort module is loaded): VDV and
-- VDV(4 h) for "cg" (Wb on cg.az), "pitch" (We on pitch.acc) and each measuring point
-- (Wb on its .az); objective = the thesis's mean of the four 4-h VDVs CG, pitch, MP1, MP2
-- (the vehicle's first two measuring points); nil when there are fewer than two points.
--
-- % change is 100·(other − baseline)/|baseline|; nil (printed "-") when the baseline is 0.
local core = require "vehsim.core"
local files = require "vehsim.files"
local interrupt = require "vehsim.interrupt"
local util = require "vehsim.util"
local fail = util.fail
local channel_unit = require("vehsim.plot_run").channel_unit

local M = {}

-- ---- channel names, quantities, units -------------------------------------------------

local QUANTITY = {
  z = "Displacement", vz = "Velocity", az = "Acceleration",
  angle = "Pitch angle", rate = "Suspension deflection rate", acc = "Angular acceleration",
  deflection = "Suspension deflection", tyre_deflection = "Tyre deflection",
  tyre_rate = "Tyre deflection rate", force = "Wheel force", spring_force = "Spring force",
  damper_force = "Damper force", bumpstop_force = "Bump stop force",
}

-- "Acceleration - CG", "Spring force - 1", ... in the words of Table 4.3.
local function quantity(name)
  if type(name) ~= "string" then fail("report: a channel name must be a string, got %s", type(name)) end
  local object, q = name:match "^(.-)%.([%w_]+)$"
  if not object then return name end
  if object == "pitch" then
    if q == "rate" then return "Pitch rate - CG" end
    return (QUANTITY[q] or q) .. " - CG"
  end
  local i = object:match "^wheel(%d+)$" or object:match "^axle(%d+)$"
  if i then
    local words = QUANTITY[q] or q
    if object:match "^wheel" and (q == "z" or q == "vz" or q == "az") then
      return string.format("%s - wheel %s", words, i)
    end
    return string.format("%s - %s", words, i)
  end
  local who = object == "cg" and "CG" or object:upper()
  return string.format("%s - %s", QUANTITY[q] or q, who)
end

local function default_channels(run)
  if not util.is(run, "run") then fail("report: give a simulation run") end
  local points = run:points()
  local list = { "wheel1.z", "cg.az", "pitch.acc" }
  for i = 1, math.min(2, #points) do list[#list + 1] = points[i] .. ".az" end
  for _, c in ipairs { "axle1.spring_force", "axle1.damper_force", "axle1.deflection",
                       "axle1.rate", "wheel1.tyre_deflection", "wheel1.force" } do
    list[#list + 1] = c
  end
  for i = 3, #points do list[#list + 1] = points[i] .. ".az" end
  for i = 1, run:axles() do list[#list + 1] = "wheel" .. i .. ".az" end
  return list
end

-- ---- numbers as text -------------------------------------------------------------------

local function fmt(v, width)
  width = width or 12
  if v == nil then return string.format("%" .. width .. "s", "-") end
  if v ~= v then return string.format("%" .. width .. "s", "nan") end
  local a = math.abs(v)
  local s
  if a == 0 then s = "0"
  elseif a >= 1e6 or a < 1e-4 then s = string.format("%.4e", v)
  elseif a >= 1000 then s = string.format("%.1f", v)
  elseif a >= 1 then s = string.format("%.4f", v)
  else s = string.format("%.5f", v) end
  if width == 0 then return s end
  return string.format("%" .. width .. "s", s)
end

local function pct(v, width)
  width = width or 9
  if v == nil then return string.format("%" .. width .. "s", "-") end
  return string.format("%" .. width .. ".1f", v)
end

local function change(a, b)
  if a == nil or b == nil or a == 0 or a ~= a or b ~= b then return nil end
  return 100 * (b - a) / math.abs(a)
end

local function csv_field(s)
  s = tostring(s)
  if s:find '[,"\n]' then s = '"' .. s:gsub('"', '""') .. '"' end
  return s
end

local function num(v)
  if v == nil then return "" end
  return string.format("%.10g", v)
end

local function window_text(r)
  return string.format("t = %s .. %s s", num(r.t0), num(r.t1))
end

-- ---- the report object ---------------------------------------------------------------------

local Report = {}
Report.__index = Report
Report.__name = "vehsim.report"

local function check_opts(opts, what)
  if opts ~= nil and type(opts) ~= "table" then fail("%s: opts must be a table", what) end
  opts = opts or {}
  for _, k in ipairs { "t0", "t1" } do
    if opts[k] ~= nil and type(opts[k]) ~= "number" then fail("%s: %s must be a number (s)", what, k) end
  end
  if opts.channels ~= nil then
    if type(opts.channels) == "string" then opts.channels = { opts.channels } end
    if type(opts.channels) ~= "table" or #opts.channels == 0 then
      fail("%s: channels must be a non-empty list of channel names", what)
    end
    for i, c in ipairs(opts.channels) do
      if type(c) ~= "string" then fail("%s: channels[%d] must be a channel name", what, i) end
    end
  end
  return opts
end

local function make(run, opts, level)
  local names = opts.channels or default_channels(run)
  local time = run:channel "time"
  local t0 = opts.t0 or time[1]
  local t1 = opts.t1 or time[#time]
  local rows, index = {}, {}
  for i, name in ipairs(names) do
    local ok, s = pcall(run.stats, run, name, opts.t0, opts.t1)
    if not ok then util.reraise(s, "report: %s", util.message(s)) end
    rows[i] = { name = name, label = quantity(name), unit = channel_unit(name),
                rms = s.rms, min = s.min, max = s.max, mean = s.mean, n = s.n }
    index[name] = rows[i]
  end
  local vehicle = run:vehicle()
  local summary = run:summary()
  local r = setmetatable({ rows = rows, index = index, t0 = t0, t1 = t1,
                           vehicle = vehicle.name, speed = summary.speed }, Report)

  if run.vdv4h and run.vdv then
    local targets = { { "cg", "m/s^1.75" }, { "pitch", "rad/s^1.75" } }
    for _, p in ipairs(run:points()) do targets[#targets + 1] = { p, "m/s^1.75" } end
    r.vdv = {}
    for i, t in ipairs(targets) do
      r.vdv[i] = { target = t[1], unit = t[2],
                   vdv = run:vdv(t[1], opts.t0, opts.t1), vdv4h = run:vdv4h(t[1], opts.t0, opts.t1) }
    end
    local points = run:points()
    if #points >= 2 then
      local sum = r.vdv[1].vdv4h + r.vdv[2].vdv4h + r.vdv[3].vdv4h + r.vdv[4].vdv4h
      r.objective = sum / 4
      r.objective_of = { "cg", "pitch", points[1], points[2] }
    end
  end
  return r
end

function Report:row(name)
  local row = self.index[name]
  if not row then fail("report: no channel '%s' in this report", tostring(name)) end
  return row
end

local function rms_table(r)
  local L = {}
  local wname, wlabel = 8, 8
  for _, row in ipairs(r.rows) do
    wname = math.max(wname, #row.name)
    wlabel = math.max(wlabel, utf8.len(row.label) or #row.label)
  end
  local head = string.format("%-" .. wname .. "s  %-" .. wlabel .. "s  %-8s%12s%12s%12s",
                             "channel", "quantity", "unit", "RMS", "min", "max")
  L[#L + 1] = head
  L[#L + 1] = string.rep("-", #head)
  for _, row in ipairs(r.rows) do
    L[#L + 1] = string.format("%-" .. wname .. "s  %-" .. wlabel .. "s  %-8s%s%s%s", row.name, row.label,
                              row.unit ~= "" and row.unit or "-", fmt(row.rms), fmt(row.min), fmt(row.max))
  end
  return L
end

local function vdv_table(r)
  local L = {}
  L[#L + 1] = string.format("%-10s  %-11s%12s%12s", "target", "unit", "VDV", "VDV(4 h)")
  L[#L + 1] = string.rep("-", #L[1])
  for _, v in ipairs(r.vdv) do
    L[#L + 1] = string.format("%-10s  %-11s%s%s", v.target, v.unit, fmt(v.vdv), fmt(v.vdv4h))
  end
  if r.objective then
    L[#L + 1] = string.format("objective: mean of the 4-h VDVs of %s = %s",
                              table.concat(r.objective_of, ", "), fmt(r.objective, 0))
  else
    L[#L + 1] = "objective: needs two measuring points (MP1, MP2)"
  end
  return L
end

local function title(r)
  return string.format("%s, %s km/h, %s", r.vehicle or "?", num(r.speed), window_text(r))
end

function Report.__tostring(r)
  local L = { "report: " .. title(r) }
  for _, l in ipairs(rms_table(r)) do L[#L + 1] = "  " .. l end
  if r.vdv then
    L[#L + 1] = "  ride comfort (BS 6841: Wb vertical, We pitch):"
    for _, l in ipairs(vdv_table(r)) do L[#L + 1] = "  " .. l end
  end
  return table.concat(L, "\n")
end

-- basename.rms (text table), basename.csv, basename.vdv: each written atomically.
function Report:write(basename)
  if type(basename) ~= "string" or basename == "" then fail("report:write: basename must be a path without extension") end
  local written = {}
  local ok, err = interrupt.pcall(function()
    written.rms = files.write(basename .. ".rms", function(f)
      f:write("# vehsim RMS, minimum and maximum: ", title(self), "\n")
      for _, l in ipairs(rms_table(self)) do f:write(l, "\n") end
    end)
    written.csv = files.write(basename .. ".csv", function(f)
      f:write("channel,quantity,unit,rms,min,max,mean,n,t0,t1\n")
      for _, row in ipairs(self.rows) do
        f:write(table.concat({ csv_field(row.name), csv_field(row.label), csv_field(row.unit), num(row.rms),
                               num(row.min), num(row.max), num(row.mean), num(row.n),
                               num(self.t0), num(self.t1) }, ","), "\n")
      end
    end)
    if self.vdv then
      written.vdv = files.write(basename .. ".vdv", function(f)
        f:write("# vehsim vibration dose values (BS 6841; Wb vertical, We pitch): ", title(self), "\n")
        for _, l in ipairs(vdv_table(self)) do f:write(l, "\n") end
      end)
    end
  end)
  if not ok then util.reraise(err, "report:write: %s", util.message(err)) end
  return written
end

-- `what` names the caller in messages ("report", "run:report")
function M.of(run, opts, what)
  return make(run, check_opts(opts, what or "report"), 3)
end


M.quantity = quantity
M.default_channels = default_channels

-- ---- comparison --------------------------------------------------------------------------------

local Compare = {}
Compare.__index = Compare
Compare.__name = "vehsim.report.compare"


local function as_report(x, opts, what)
  if getmetatable(x) == Report then return x end
  if not util.is(x, "run") then fail("vs.report.compare: %s must be a run or a report", what) end
  return make(x, opts, 5)
end

function M.compare(run_a, run_b, opts)
  opts = check_opts(opts, "vs.report.compare")
  if run_b == nil then fail("vs.report.compare: give two runs (baseline, other)") end
  local a = as_report(run_a, opts, "run_a (baseline)")
  local bopts = opts
  if not opts.channels then bopts = setmetatable({ channels = {} }, { __index = opts })
    for i, row in ipairs(a.rows) do bopts.channels[i] = row.name end
  end
  local b = as_report(run_b, bopts, "run_b")
  local titles = opts.titles or { "baseline", "other" }
  local c = setmetatable({ titles = titles, a = a, b = b, rows = {} }, Compare)
  for _, ra in ipairs(a.rows) do
    local rb = b.index[ra.name]
    if rb then
      c.rows[#c.rows + 1] = {
        name = ra.name, label = ra.label, unit = ra.unit,
        a = { rms = ra.rms, min = ra.min, max = ra.max }, b = { rms = rb.rms, min = rb.min, max = rb.max },
        change = { rms = change(ra.rms, rb.rms), min = change(ra.min, rb.min), max = change(ra.max, rb.max) },
      }
    end
  end
  if a.vdv and b.vdv then
    c.vdv = {}
    local bi = {}
    for _, v in ipairs(b.vdv) do bi[v.target] = v end
    for _, va in ipairs(a.vdv) do
      local vb = bi[va.target]
      if vb then
        c.vdv[#c.vdv + 1] = { target = va.target, unit = va.unit, a = va.vdv4h, b = vb.vdv4h,
                              a_vdv = va.vdv, b_vdv = vb.vdv, change = change(va.vdv4h, vb.vdv4h) }
      end
    end
    if a.objective and b.objective then
      c.objective = { a = a.objective, b = b.objective, change = change(a.objective, b.objective) }
    end
  end
  return c
end

local function compare_lines(c)
  local L = {}
  local wname = 8
  for _, row in ipairs(c.rows) do wname = math.max(wname, #row.name) end
  local ta, tb = tostring(c.titles[1]), tostring(c.titles[2])
  L[#L + 1] = string.format("baseline = %s (%s); other = %s (%s)", ta, title(c.a), tb, title(c.b))
  local head = string.format("%-" .. wname .. "s  %-8s", "channel", "unit")
  for _, s in ipairs { "RMS", "min", "max" } do
    head = head .. string.format("%12s%12s%9s", s .. " base", s .. " other", "%")
  end
  L[#L + 1] = head
  L[#L + 1] = string.rep("-", #head)
  for _, row in ipairs(c.rows) do
    local line = string.format("%-" .. wname .. "s  %-8s", row.name, row.unit ~= "" and row.unit or "-")
    for _, s in ipairs { "rms", "min", "max" } do
      line = line .. fmt(row.a[s]) .. fmt(row.b[s]) .. pct(row.change[s])
    end
    L[#L + 1] = line
  end
  if c.vdv then
    L[#L + 1] = ""
    local vh = string.format("%-" .. wname .. "s  %-11s%12s%12s%9s", "VDV(4 h)", "unit", "base", "other", "%")
    L[#L + 1] = vh
    L[#L + 1] = string.rep("-", #vh)
    for _, v in ipairs(c.vdv) do
      L[#L + 1] = string.format("%-" .. wname .. "s  %-11s%s%s%s", v.target, v.unit, fmt(v.a), fmt(v.b), pct(v.change))
    end
    if c.objective then
      L[#L + 1] = string.format("%-" .. wname .. "s  %-11s%s%s%s", "objective", "", fmt(c.objective.a),
                                fmt(c.objective.b), pct(c.objective.change))
    end
  end
  return L
end

function Compare.__tostring(c)
  local L = { "comparison:" }
  for _, l in ipairs(compare_lines(c)) do L[#L + 1] = "  " .. l end
  return table.concat(L, "\n")
end

-- basename.csv (one row per channel and statistic) and basename.txt (the printed table).
function Compare:write(basename)
  if type(basename) ~= "string" or basename == "" then fail("compare:write: basename must be a path without extension") end
  local written = {}
  local ok, err = interrupt.pcall(function()
    written.csv = files.write(basename .. ".csv", function(f)
      f:write("channel,unit,statistic,", csv_field(self.titles[1]), ",", csv_field(self.titles[2]), ",change_percent\n")
      for _, row in ipairs(self.rows) do
        for _, s in ipairs { "rms", "min", "max" } do
          f:write(table.concat({ csv_field(row.name), csv_field(row.unit), s, num(row.a[s]), num(row.b[s]),
                                 num(row.change[s]) }, ","), "\n")
        end
      end
      for _, v in ipairs(self.vdv or {}) do
        f:write(table.concat({ csv_field(v.target), csv_field(v.unit), "vdv4h", num(v.a), num(v.b), num(v.change) }, ","), "\n")
      end
      if self.objective then
        f:write(table.concat({ "objective", "", "vdv4h_mean", num(self.objective.a), num(self.objective.b),
                               num(self.objective.change) }, ","), "\n")
      end
    end)
    written.txt = files.write(basename .. ".txt", function(f)
      for _, l in ipairs(compare_lines(self)) do f:write(l, "\n") end
    end)
  end)
  if not ok then util.reraise(err, "compare:write: %s", util.message(err)) end
  return written
end

M.Report, M.Compare = Report, Compare
return M
