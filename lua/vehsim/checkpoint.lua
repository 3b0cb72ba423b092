-- vehsim.checkpoint — the output directory of a study, and the checkpoint in it
-- that a resumed study may trust (used by vs.optimise, vs.sweep, vs.multistart).
--
-- local ck <close> = checkpoint.open{
--   label = "optimise", dir = "out/opt", resume = nil | true | "restart",
--   identity = identity.study{ ... } (vehsim.identity: named components and their hashes),
--   table = "history.csv", layout = { header =, counter =, x_cell =, n_x =, f_cell =, g_cell =, n_g = },
--   streams = { { name = "lfopc.grf", keep = function(text, rows) return bytes end } } }
-- ck.resumed, ck.rows = { { x =, f =, g = }, ... } (verified), ck.lines (their text)
-- ck:probe(function(x) return { f =, g = } end)   re-evaluate the first row, bit for bit
-- ck:append(body)   one sealed row; ck:write(stream, text); ck:write_manifest(t); ck:close()
--
-- What it promises:
--  * One study per directory at a time: DIR/.lock (flock) is held from open to close; a
--    busy directory is refused, naming it and the holder's pid.
--  * A study never writes over another study's files: without `resume` a directory
--    that holds them is refused; resume = "restart" moves them into DIR/previous-<time>/;
--    resume = true on a directory without a checkpoint says so on stderr and starts.
--  * A checkpoint is resumed only when every input that decides its numbers is
--    unchanged: the identity (vehsim.identity) is a list of named components
--    (objective, each constraint, the script's text, the vehicle, each route, the
--    options, ...); the manifest keeps them one by one, so a refusal names what
--    changed. Then a probe: the first recorded point is evaluated again and must
--    give the same bits.
--  * Every row is sealed (src/core/checkpoint.c): an edited digit is refused. A row
--    cut by a kill or a full disk is dropped and the file truncated to its last
--    complete row, which is exactly what the study would have written.
--  * Every write, flush and close is checked; the first failure stops the study
--    with the file and the reason, leaving a checkpoint that resumes.
--  * manifest.lua is read as data (a parser of the serialised table), never run.
local core = require "vehsim.core"
local files = require "vehsim.files"
local lfs = require "lfs"
local util = require "vehsim.util"

local M = {}

-- ---- data files (manifest.lua): written as Lua, read back as data ------------------------------

local function number_text(v)
  if math.type(v) == "integer" then return tostring(v) end
  if v ~= v then return '"nan"' end
  if v == math.huge then return "1e999" end
  if v == -math.huge then return "-1e999" end
  return string.format("%.17g", v)
end

function M.serialize(value, indent)
  indent = indent or ""
  local t = type(value)
  if t == "string" then return string.format("%q", value) end
  if t == "number" then return number_text(value) end
  if t == "boolean" or t == "nil" then return tostring(value) end
  if t ~= "table" then return string.format("%q", tostring(value)) end -- data only: a description
  local keys, parts = {}, {}
  for k in pairs(value) do
    if type(k) == "string" or type(k) == "number" then keys[#keys + 1] = k end
  end
  table.sort(keys, function(a, b)
    if type(a) ~= type(b) then return type(a) == "number" end
    return a < b
  end)
  for _, k in ipairs(keys) do
    local key = type(k) == "string" and k:match "^[%a_][%w_]*$" and k or "[" .. M.serialize(k) .. "]"
    parts[#parts + 1] = indent .. "  " .. key .. " = " .. M.serialize(value[k], indent .. "  ")
  end
  return "{\n" .. table.concat(parts, ",\n") .. "\n" .. indent .. "}"
end

local KEYWORDS = { ["true"] = true, ["false"] = false, ["nil"] = true }
local ESCAPES = { n = "\n", r = "\r", t = "\t", a = "\a", b = "\b", f = "\f", v = "\v", ["\\"] = "\\",
                  ['"'] = '"', ["'"] = "'", ["\n"] = "\n" }

-- Read "-- comments, return <value>" where the value is made of tables,
-- strings, numbers and booleans only: nothing is executed.
function M.parse_data(text, name)
  if #text > 4 * 1024 * 1024 then error(string.format("%s: larger than 4 MB", name), 0) end
  local pos = 1
  local function fail(what) error(string.format("%s: byte %d: %s", name, pos, what), 0) end
  local function skip()
    while true do
      local _, e = text:find("^%s+", pos)
      if e then pos = e + 1 end
      if text:sub(pos, pos + 1) ~= "--" then return end
      local nl = text:find("\n", pos, true)
      pos = nl and nl + 1 or #text + 1
    end
  end
  local function expect(s)
    skip()
    if text:sub(pos, pos + #s - 1) ~= s then fail("expected '" .. s .. "'") end
    pos = pos + #s
  end
  local function quoted()
    local buf = {}
    pos = pos + 1
    while true do
      local c = text:sub(pos, pos)
      if c == "" or c == "\n" then fail "unfinished string" end
      if c == '"' then pos = pos + 1; return table.concat(buf) end
      if c == "\\" then
        local digits = text:match("^%d%d?%d?", pos + 1)
        local d = text:sub(pos + 1, pos + 1)
        if digits then
          if tonumber(digits) > 255 then fail "escape beyond 255" end
          buf[#buf + 1] = string.char(tonumber(digits))
          pos = pos + 1 + #digits
        elseif ESCAPES[d] then
          buf[#buf + 1] = ESCAPES[d]
          pos = pos + 2
        else
          fail "unknown escape in a string"
        end
      else
        local _, e = text:find('^[^"\\\n]+', pos)
        buf[#buf + 1] = text:sub(pos, e)
        pos = e + 1
      end
    end
  end
  local value
  value = function(depth)
    if depth > 64 then fail "nested too deep" end
    skip()
    local c = text:sub(pos, pos)
    if c == '"' then return quoted() end
    if c == "{" then
      pos = pos + 1
      local t, n = {}, 0
      while true do
        skip()
        if text:sub(pos, pos) == "}" then pos = pos + 1; return t end
        local key
        local word = text:match("^[%a_][%w_]*", pos)
        if word and KEYWORDS[word] == nil and text:match("^%s*=[^=]", pos + #word) then
          key = word
          pos = pos + #word
          expect "="
        elseif text:sub(pos, pos) == "[" then
          pos = pos + 1
          key = value(depth + 1)
          if key == nil or key ~= key then fail "a key must be a string or a number" end
          expect "]"
          expect "="
        end
        local v = value(depth + 1)
        if key == nil then n = n + 1; t[n] = v else t[key] = v end
        skip()
        local sep = text:sub(pos, pos)
        if sep == "," or sep == ";" then pos = pos + 1 elseif sep ~= "}" then fail "expected ',' or '}'" end
      end
    end
    local word = text:match("^[%w_%.%+%-]+", pos)
    if not word then fail "expected a value" end
    pos = pos + #word
    if word == "true" then return true elseif word == "false" then return false elseif word == "nil" then return nil end
    local num = tonumber(word)
    if not num then fail("'" .. word .. "' is not a value") end
    return num
  end
  skip()
  if text:sub(pos, pos + 5) ~= "return" then fail "expected 'return'" end
  pos = pos + 6
  local result = value(1)
  skip()
  if pos <= #text then fail "text after the value" end
  return result
end

-- ---- the output directory ---------------------------------------------------------------------

-- A study wrote here when one of these exists.
local MARKS = { "manifest.lua", "history.csv", "sweep.csv", "sweep.id" }
-- What resume = "restart" moves aside: the files studies write, nothing else.
local OUTPUTS = { "^manifest%.lua$", "^history%.csv$", "^sweep%.csv$", "^sweep%.id$", "^lfopc%.grf$",
                  "^lfopc%.out$", "^optimised_vehicle%.lua$", "^convergence%.png$", "^variables%.png$",
                  "^axle%d+_%a+%.png$", "^compare_%d+%.txt$", "^compare_%d+%.csv$", "^sweep_map%.png$",
                  "^sweep%.png$", "^start_%d+$", "%.tmp%d+%-%d+$" }

local function mkdir_p(dir, label)
  local path = ""
  for part in dir:gmatch "[^/]+" do
    path = (path == "" and (dir:sub(1, 1) == "/" and "/" or "") or path .. "/") .. part
    lfs.mkdir(path)
  end
  if lfs.attributes(dir, "mode") ~= "directory" then
    util.fail("%s: output: cannot create directory '%s'", label, dir)
  end
end

local function study_marks(dir)
  local found = {}
  for _, name in ipairs(MARKS) do
    if lfs.attributes(dir .. "/" .. name) then found[#found + 1] = name end
  end
  return found
end

local function restart_hint(dir)
  return string.format("use another output directory, or resume = \"restart\" to move the old files " ..
                       "into %s/previous-<time>/", dir)
end

-- resume = "restart": the old study's files into DIR/previous-<UTC time>/
local function move_aside(dir, label)
  local stamp = os.date("!%Y%m%dT%H%M%SZ")
  local target, k = dir .. "/previous-" .. stamp, 1
  while lfs.attributes(target) do k = k + 1; target = string.format("%s/previous-%s-%d", dir, stamp, k) end
  local ok, err = lfs.mkdir(target)
  if not ok then util.fail("%s: restart: cannot create '%s': %s", label, target, tostring(err)) end
  for name in lfs.dir(dir) do
    for _, pattern in ipairs(OUTPUTS) do
      if name:find(pattern) then
        local moved, why = os.rename(dir .. "/" .. name, target .. "/" .. name)
        if not moved then
          util.fail("%s: restart: cannot move '%s/%s' aside: %s", label, dir, name, tostring(why))
        end
        break
      end
    end
  end
  io.stderr:write(string.format("%s: restart: the previous files of %s are in %s\n", label, dir, target))
  return target
end

local function read_file(path)
  local f, why = io.open(path, "rb")
  if not f then return nil, why end
  local text, rerr = f:read "a"
  f:close()
  if not text then return nil, rerr end
  return text
end

-- ---- the checkpoint object --------------------------------------------------------------------

local Checkpoint = {}
Checkpoint.__index = Checkpoint

function Checkpoint:fail(fmt, ...) util.fail("%s: " .. fmt, self.label, ...) end

-- A checked write: the first failure stops the study naming the file.
local function checked(self, path, ok, why)
  if ok then return end
  self.broken = true
  self:fail("cannot write '%s': %s — the checkpoint keeps the %d evaluations before it; free the " ..
            "space (or fix the cause) and run again with resume = true", path, tostring(why), #self.lines)
end

local function open_stream(self, path, fresh, head)
  local f, why = io.open(path, fresh and "w" or "a")
  if not f then self:fail("cannot open '%s' for writing: %s", path, tostring(why)) end
  if fresh and head then
    checked(self, path, f:write(head, "\n"))
    checked(self, path, f:flush())
  end
  return f
end

-- The saved identity against the current one: the components that differ.
local function differences(saved, current)
  local out, known = {}, {}
  for _, c in ipairs(current) do
    known[c.key] = true
    if saved[c.key] ~= c.hash then out[#out + 1] = c.what .. (saved[c.key] == nil and " (new)" or "") end
  end
  local gone = {}
  for key in pairs(saved) do if not known[key] then gone[#gone + 1] = key .. " (removed)" end end
  table.sort(gone)
  for _, g in ipairs(gone) do out[#out + 1] = g end
  return out
end

function Checkpoint:read_manifest()
  local path = self.dir .. "/manifest.lua"
  if not lfs.attributes(path) then
    self:fail("resume: '%s' holds a %s but no manifest.lua, so what made it cannot be checked: %s",
              self.dir, self.table, restart_hint(self.dir))
  end
  local text, why = read_file(path)
  if not text then self:fail("resume: the checkpoint manifest '%s' is unreadable (%s)", path, tostring(why)) end
  local ok, manifest = pcall(M.parse_data, text, path)
  if not ok or type(manifest) ~= "table" then
    self:fail("resume: the checkpoint manifest in '%s' is unreadable (%s)", self.dir,
              ok and "it is not a table" or tostring(manifest))
  end
  return manifest
end

-- The identity check: the kind of study, then every component.
function Checkpoint:check_identity(manifest)
  local id = manifest.identity
  if type(id) ~= "table" or type(id.components) ~= "table" then
    self:fail("resume: the checkpoint in '%s' records no identity by component (an older vehsim made " ..
              "it), so what made its numbers cannot be checked: %s", self.dir, restart_hint(self.dir))
  end
  if id.study ~= self.kind then
    self:fail("resume: the checkpoint in '%s' was made by vs.%s, not vs.%s: %s", self.dir, tostring(id.study),
              self.kind, restart_hint(self.dir))
  end
  local diff = differences(id.components, self.identity)
  if #diff > 0 then
    self:fail("resume: the checkpoint in '%s' was made by a different study: %s changed since: %s",
              self.dir, table.concat(diff, ", "), restart_hint(self.dir))
  end
end

-- The rows: sealed, in order, every number readable; a cut last row dropped.
function Checkpoint:read_rows()
  if not lfs.attributes(self.table_path) then self:fail("resume: no %s in '%s'", self.table, self.dir) end
  local text, why = read_file(self.table_path)
  if not text then self:fail("resume: cannot read '%s': %s", self.table_path, tostring(why)) end
  local got, err = core.checkpoint.read(text, self.table_path, self.layout)
  if not got then self:fail("resume: %s", err) end
  for i = 1, got.n do
    self.rows[i] = { x = got.x[i], f = got.f[i], g = got.g[i] }
  end
  local start = #self.layout.header + 2
  for line in text:sub(start, got.keep):gmatch "([^\n]*)\n" do self.lines[#self.lines + 1] = line end
  if got.cut then
    -- a write stopped mid-row: what the study would have written is the file without it
    files.write(self.table_path, function(f) assert(f:write(text:sub(1, got.keep))) end)
  end
  self.fresh_table = got.keep == 0 -- not even the header: written anew
end

-- Streams beside the table (lfopc.grf): cut to the rows the table keeps.
function Checkpoint:trim_streams()
  for _, s in ipairs(self.streams) do
    local path = self.dir .. "/" .. s.name
    local text = read_file(path) or ""
    local keep, why = s.keep(text, #self.rows)
    if not keep then
      self:fail("resume: %s does not match %s (%s): %s", path, self.table_path, why, restart_hint(self.dir))
    end
    if keep < #text then files.write(path, function(f) assert(f:write(text:sub(1, keep))) end) end
  end
end

-- Create dir and hold its lock (until lock:release() or the process ends).
function M.lock(dir, label)
  mkdir_p(dir, label)
  local lock, why, pid = core.lock.acquire(dir .. "/.lock")
  if not lock then
    util.fail("%s: output directory '%s' is in use by another study%s (%s): wait for it to end, " ..
              "or use another output directory", label, dir, pid and string.format(" (process %d)", pid) or "", why)
  end
  return lock
end

local RESUME_VALUES = "resume must be true, false or \"restart\""

function M.open(spec)
  local self = setmetatable({ label = spec.label, kind = spec.kind or spec.label, dir = spec.dir,
                              identity = spec.identity, table = spec.table, layout = spec.layout,
                              streams = spec.streams or {}, rows = {}, lines = {}, handles = {} }, Checkpoint)
  local resume = spec.resume
  if not (resume == nil or resume == false or resume == true or resume == "restart") then
    self:fail("%s, got %s", RESUME_VALUES, tostring(resume))
  end
  self.lock = M.lock(self.dir, self.label)
  local ok, err = pcall(function()
    local marks = study_marks(self.dir)
    if #marks > 0 and resume == "restart" then
      move_aside(self.dir, self.label)
      marks = {}
    elseif #marks > 0 and not resume then
      self:fail("output directory '%s' holds another study's files (%s): give resume = true to continue " ..
                "it, or %s", self.dir, table.concat(marks, ", "), restart_hint(self.dir))
    elseif #marks == 0 and resume == true then
      io.stderr:write(string.format("%s: resume: nothing to resume in '%s', starting\n", self.label, self.dir))
    end
    self.table_path = self.dir .. "/" .. self.table
    self.resumed = #marks > 0
    if self.resumed then
      self:check_identity(self:read_manifest())
      self:read_rows()
      self:trim_streams()
    end
  end)
  if not ok then self:close(); error(err, 0) end
  return self
end

-- The hash of one identity component (e.g. "scenarios[1].route").
function Checkpoint:component(key)
  for _, c in ipairs(self.identity) do if c.key == key then return c.hash end end
end

-- Re-evaluate the first recorded point: it must give the same bits.
function Checkpoint:probe(evaluate)
  local first = self.rows[1]
  if not first then return end
  local t0 = core.wall_clock()
  local got = evaluate(first.x)
  local same = string.format("%a", got.f) == string.format("%a", first.f) and #(got.g or {}) == #(first.g or {})
  for j, g in ipairs(first.g or {}) do same = same and string.format("%a", got.g[j]) == string.format("%a", g) end
  if not same then
    local xs = {}
    for k, v in ipairs(first.x) do xs[k] = string.format("%.6g", v) end
    self:fail("resume: the checkpoint's first point X = {%s} evaluates to F = %.17g now, not to the " ..
              "F = %.17g recorded in %s (or its constraint values differ): something that decides the " ..
              "numbers changed (vehsim's version, a file the objective reads, ...): %s",
              table.concat(xs, ", "), got.f, first.f, self.table_path, restart_hint(self.dir))
  end
  self.probe_seconds = core.wall_clock() - t0
end

-- Open the table and the streams for appending (after the probe).
function Checkpoint:start()
  self.handles[self.table] = open_stream(self, self.table_path, not self.resumed or self.fresh_table,
                                         self.layout.header)
  for _, s in ipairs(self.streams) do
    self.handles[s.name] = open_stream(self, self.dir .. "/" .. s.name, not self.resumed)
  end
end

function Checkpoint:write(name, text)
  local f, path = self.handles[name], self.dir .. "/" .. name
  checked(self, path, f:write(text))
  checked(self, path, f:flush())
end

-- One evaluation: the sealed row, written and flushed in one go.
function Checkpoint:append(body)
  local line = core.checkpoint.seal(body)
  self:write(self.table, line .. "\n")
  self.lines[#self.lines + 1] = line
  return line
end

function Checkpoint:write_manifest(manifest)
  local components = {}
  for _, c in ipairs(self.identity) do components[c.key] = c.hash end
  manifest.identity = { study = self.kind, components = components }
  local path = self.dir .. "/manifest.lua"
  local ok, err = pcall(files.write, path, function(f)
    assert(f:write("-- vehsim ", self.kind, " manifest: what produced the files in this directory\n"))
    assert(f:write("return ", M.serialize(manifest), "\n"))
  end)
  if not ok then checked(self, path, nil, (tostring(err):gsub("^cannot write '.-': ", ""))) end
end

-- Close the table and the streams, checked: after it the checkpoint is whole on disk.
function Checkpoint:close_files()
  local first_error
  for name, f in pairs(self.handles) do
    local ok, why = f:close()
    if not ok and not first_error then first_error = { name, why } end
  end
  self.handles = {}
  if first_error and not self.broken then
    checked(self, self.dir .. "/" .. first_error[1], nil, first_error[2])
  end
end

-- Close every file and release the directory; safe to call twice.
function Checkpoint:close()
  local ok, err = pcall(self.close_files, self)
  if self.lock then self.lock:release(); self.lock = nil end
  if not ok then error(err, 0) end
end

-- as a <close> variable: released however the study ends (never raising here)
function Checkpoint:__close() pcall(self.close, self) end

return M
