-- vehsim.gnuplot — running gnuplot, for vehsim.plot and vehsim.animation
-- (internal; the user-facing names are vs.plot.program and set_program).
--
--   G.quote(s)          the ONE way text reaches a gnuplot script: a string
--                       expression that gnuplot reads back as exactly s and
--                       never executes (src/core/gnuplot_text.h: single-
--                       quoted pieces, control bytes as "\ooo", NUL as U+FFFD)
--   G.program(), G.set_program(path)
--   G.has_terminal(name)   -> boolean: this gnuplot knows the terminal
--   G.render(build, file)  -> file | text, or nil, message
--       build(output) returns the whole script; `output` is the quoted name
--       for `set output`: always a private temporary file, never a name of
--       the user's. gnuplot draws into it; then the picture is written to
--       `file` by files.write (atomic, symlinks and devices respected), or,
--       with file = nil, returned as text. The temporary file is removed
--       whatever happens (also when an interruption stops the run).
--   G.render_all(builds)   -> { text, ... }, or nil, message
--       several scripts at once, one gnuplot process each (on as many cores):
--       builds[i](output) as for render; the pictures come back as text.
local core = require "vehsim.core"
local files = require "vehsim.files"
local interrupt = require "vehsim.interrupt"

local M = {}

function M.quote(s) return core.gnuplot.quote(tostring(s)) end

local function shell_quote(s)
  return "'" .. s:gsub("'", "'\\''") .. "'"
end

local override          -- set by set_program; nil: $VEHSIM_GNUPLOT or "gnuplot"
local found = {}        -- program -> true/false, so `command -v` runs once
local terminals = {}    -- program -> set of terminal names it knows

function M.program()
  return override or os.getenv("VEHSIM_GNUPLOT") or "gnuplot"
end

function M.set_program(path)
  local previous = override
  override = path
  return previous
end

-- The program to run, or nil and why not.
local function find()
  local prog = M.program()
  if found[prog] == nil then
    found[prog] = os.execute("command -v " .. shell_quote(prog) .. " >/dev/null 2>&1") == true
  end
  if found[prog] then return prog end
  local hint = prog ~= "gnuplot"
    and string.format(" (program '%s' from VEHSIM_GNUPLOT or plot.set_program is not runnable)", prog)
    or ""
  return nil, string.format("gnuplot not found: install it with 'apt-get install gnuplot-nox'%s", hint)
end

-- The terminals this gnuplot was built with (gnuplot-nox has pngcairo, but a
-- build without cairo only has the libgd "png"). `print` goes to stderr
-- unless told otherwise, hence `set print "-"`.
function M.has_terminal(name)
  local prog = find()
  if not prog then return false end
  if not terminals[prog] then
    local set = {}
    local p = io.popen(shell_quote(prog) .. [[ -e 'set print "-"; print GPVAL_TERMINALS' 2>/dev/null]])
    if p then
      for t in p:read("a"):gmatch("%S+") do set[t] = true end
      p:close()
    end
    terminals[prog] = set
  end
  return terminals[prog][name] == true
end

local function read_all(path)
  local f = io.open(path, "rb")
  if not f then return nil end
  local s = f:read("a")
  f:close()
  return s
end

-- The lines of gnuplot's stderr that say what went wrong: the echoed
-- command, its caret, and the "line N: message" line; else the first lines.
local function error_excerpt(text)
  local lines = {}
  for line in (text or ""):gmatch("[^\n]+") do
    line = line:gsub("%s+$", "")
    if line ~= "" then lines[#lines + 1] = #line > 200 and (line:sub(1, 200) .. "...") or line end
  end
  for i, line in ipairs(lines) do
    if line:match("line %d+:") then
      return table.concat(lines, "\n  ", math.max(1, i - 2), i)
    end
  end
  if #lines == 0 then return "(no message)" end
  return table.concat(lines, "\n  ", 1, math.min(#lines, 5))
end

-- Run `text` through gnuplot: true, or nil and the first error lines.
local function run(text)
  local prog, why = find()
  if not prog then return nil, why end
  local errfile = os.tmpname()
  local pipe = io.popen(shell_quote(prog) .. " 2>" .. shell_quote(errfile), "w")
  if not pipe then os.remove(errfile); return nil, string.format("cannot start gnuplot ('%s')", prog) end
  pipe:write(text)
  local ok, how, code = pipe:close()
  local stderr = read_all(errfile)
  os.remove(errfile)
  if not ok then
    return nil, string.format("gnuplot failed (%s %s):\n  %s", tostring(how), tostring(code), error_excerpt(stderr))
  end
  return true
end

-- The picture: gnuplot -> private temporary file -> files.write. Ordinary
-- failures come back as nil, message; an interruption goes on up.
local function render(build, file, tmp)
  local ok, why = run(build(core.gnuplot.path(tmp)))
  if not ok then return nil, why end
  local bytes = read_all(tmp) or ""
  if file == nil then return bytes end
  local written, err = interrupt.pcall(files.write_string, file, bytes)
  if not written then return nil, err end
  return file
end

-- The scripts in files, one gnuplot each, each started as soon as its script is
-- written (the next script is made while it draws), then waited for in turn.
local function render_all(builds, tmps)
  local prog, why = find()
  if not prog then return nil, why end
  local running = {}
  for i, build in ipairs(builds) do
    local t = { script = os.tmpname(), out = os.tmpname(), err = os.tmpname() }
    tmps[i] = t
    local f, err = io.open(t.script, "wb") -- private temporary files: no atomic write needed
    if not (f and f:write(build(core.gnuplot.path(t.out))) and f:close()) then
      for _, pipe in ipairs(running) do pipe:close() end
      return nil, string.format("cannot write a gnuplot script to %s: %s", t.script, tostring(err))
    end
    running[i] = io.popen(string.format("%s %s 2>%s; echo $?", shell_quote(prog), shell_quote(t.script),
                                        shell_quote(t.err)), "r")
    if not running[i] then return nil, string.format("cannot start gnuplot ('%s')", prog) end
  end
  local pictures, failure = {}, nil
  for i, pipe in ipairs(running) do -- every one waited for, also after a failure
    local code = pipe:read("a"):match("%d+")
    pipe:close()
    if code ~= "0" and not failure then
      failure = string.format("gnuplot failed (exit %s):\n  %s", tostring(code), error_excerpt(read_all(tmps[i].err)))
    end
    pictures[i] = read_all(tmps[i].out) or ""
  end
  if failure then return nil, failure end
  return pictures
end

function M.render_all(builds)
  local tmps = {}
  local result = table.pack(pcall(render_all, builds, tmps))
  for _, t in ipairs(tmps) do os.remove(t.script); os.remove(t.out); os.remove(t.err) end
  if not result[1] then error(result[2], 0) end
  return table.unpack(result, 2, result.n)
end

function M.render(build, file)
  local tmp = os.tmpname()
  local result = table.pack(pcall(render, build, file, tmp))
  os.remove(tmp)
  if not result[1] then error(result[2], 0) end
  return table.unpack(result, 2, result.n)
end

return M
