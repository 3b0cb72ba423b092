-- vehsim.progress — the progress line of a long study on stderr: the one place that draws it.
--
--   local line <close> = progress.line{
--     what = "sweep",           -- the study's name, first on the line
--     total = 49, unit = "points", -- bounded work (an ETA); nil: unbounded (no ETA)
--     names = { "compression", "rebound" }, -- the variables' names, for X
--     enabled = nil,            -- nil: when stderr is a terminal; true: always; false: never
--     parent = outer_line,      -- a line this one runs inside (multistart: each start);
--     context = false,          -- true: never drawn itself, only heading its children's lines
--     stream = io.stderr, terminal = core.is_terminal(2), clock = core.wall_clock,
--     width = nil (COLUMNS, else the terminal's, else 80), interval = 5 (s, not a terminal) }
--   line:update{ phase =, done =, fresh =, best_f =, best_x =, feasible =, violation =,
--                evaluations =, simulations =, cached = }   -- fields merge into the state
--   line:finish([status])       -- the last line, ended by a newline; status e.g. "interrupted"
--   progress.why(err)           -- that status for an error caught by pcall
--   progress.write(text)        -- text for stderr while a line may be live (a warning)
--
-- On a terminal the line is rewritten in place ("\r", the text, erase to the end of the
-- line), cut to the terminal's width so it never wraps (a wrapped line cannot be rewritten
-- by "\r"), at most 10 times a second. Elsewhere (a log file, a pipe, CI) a full line is
-- written at most every `interval` seconds, and the final one. A <close> variable finishes
-- the line on an error or Ctrl-C too (both unwind as errors), so the shell prompt or the
-- error message starts on a line of its own.
local core = require "vehsim.core"
local interrupt = require "vehsim.interrupt"

local M = {}

local REDRAW = 0.1  -- s between redraws on a terminal: the eye sees no more, the terminal is spared
local live          -- the line now drawn on a terminal (progress.write clears it), or nil

local Line = {}
Line.__index = Line

-- the width to cut to: COLUMNS (the user's say), else the terminal's own, else 80
local function terminal_width(self)
  if self.width then return self.width end
  local columns = math.tointeger(tonumber(os.getenv "COLUMNS" or ""))
  if columns and columns > 0 then return columns end
  local w = core.terminal_width and core.terminal_width(2)
  return w and w > 0 and w or 80
end

-- text cut to at most n characters (UTF-8 aware; bytes when not valid UTF-8), "…" marking the cut
local function cut(text, n)
  local len = utf8.len(text)
  if not len then return #text <= n and text or text:sub(1, n - 3) .. "..." end
  if len <= n then return text end
  return text:sub(1, utf8.offset(text, n) - 1) .. "…"
end

local function clock_text(seconds)
  local s = math.floor(seconds) -- as a stopwatch shows it
  if s >= 3600 then return string.format("%d:%02d:%02d", s // 3600, s // 60 % 60, s % 60) end
  return string.format("%d:%02d", s // 60, s % 60)
end

local function rate_text(simulations, elapsed)
  if elapsed <= 0 or simulations == 0 then return nil end
  local per_s = simulations / elapsed
  if per_s >= 1 then return string.format("%.1f sim/s", per_s) end
  return string.format("%.2g sim/min", per_s * 60)
end

-- X with the variables' names: "compression 0.52, rebound 1.3"
local function x_text(names, x)
  local t = {}
  for k, v in ipairs(x) do t[k] = string.format("%s %.4g", names[k] or ("X" .. k), v) end
  return table.concat(t, ", ")
end

function M.line(opts)
  opts = opts or {}
  local stream = opts.stream or io.stderr
  local terminal = opts.terminal
  if terminal == nil then terminal = stream == io.stderr and core.is_terminal(2) end
  local enabled = opts.enabled
  if enabled == nil then enabled = terminal end
  local clock = opts.clock or core.wall_clock
  local self = setmetatable({
    what = opts.what, total = opts.total, unit = opts.unit or "", names = opts.names or {},
    parent = opts.parent, context = opts.context, stream = stream, terminal = terminal and true or false, enabled = enabled and true or false,
    clock = clock, width = opts.width, interval = opts.interval or 5, state = {},
    t0 = clock(), shown = nil, drawn = nil, -- last time written (nil: never), last text on a terminal
  }, Line)
  self.t_done = self.t0 -- when `done` last grew (the ETA's clock)
  return self
end

-- The ETA of bounded work: the time each unit took so far, times the units left, less
-- the time since the last unit was done (the current one is under way).
function Line:eta(now)
  local st = self.state
  local fresh = st.fresh or st.done
  if not self.total or not st.done or not fresh or fresh <= 0 then return nil end
  local per = (self.t_done - self.t0) / fresh
  return math.max(0, per * (self.total - st.done) - (now - self.t_done))
end

-- The line's text, most important first: a cut at the terminal's width loses X (the
-- longest part, and printed in full when the study ends) before the counts and times.
function Line:text(now)
  local st, parts = self.state, {}
  local head = {}
  if self.parent then head[#head + 1] = self.parent:head() end
  head[#head + 1] = self:head()
  if st.phase then head[#head + 1] = st.phase end
  parts[1] = table.concat(head, " ")
  if st.best_f then
    local word = st.feasible == nil and "best F" or "best feasible F"
    parts[#parts + 1] = string.format("%s %.6g", word, st.best_f)
  elseif st.feasible == false then
    parts[#parts + 1] = string.format("no feasible point yet (least violation %.3g)", st.violation or 0 / 0)
  end
  local counts = {}
  if st.evaluations then counts[#counts + 1] = string.format("%d evaluations", st.evaluations) end
  if st.simulations then counts[#counts + 1] = string.format("%d simulations", st.simulations) end
  if (st.cached or 0) > 0 then counts[#counts + 1] = string.format("%d from the checkpoint", st.cached) end
  if #counts > 0 then parts[#parts + 1] = table.concat(counts, ", ") end
  local elapsed = now - self.t0
  parts[#parts + 1] = rate_text(st.simulations or 0, elapsed)
  parts[#parts + 1] = "elapsed " .. clock_text(elapsed)
  local eta = self:eta(now) or (self.parent and self.parent:eta(now))
  if eta and not self.finished then parts[#parts + 1] = "ETA " .. clock_text(eta) end
  if self.status then parts[#parts + 1] = self.status end
  if st.best_x then parts[#parts + 1] = "at " .. x_text(self.names, st.best_x) end
  return table.concat(parts, "  ")
end

-- "[sweep 12/49 points]": the name and, for bounded work, how far it is
function Line:head()
  local st = self.state
  if self.total then
    return string.format("[%s %d/%d%s]", self.what or "", st.done or 0, self.total,
                         self.unit ~= "" and (" " .. self.unit) or "")
  end
  return string.format("[%s]", self.what or "")
end

local function draw(self, now, final)
  local text = self:text(now):gsub("%c", "?") -- a name holding a newline must not break the line
  if self.terminal then
    -- cut: a wrapped line cannot be rewritten by "\r" (and the last column wraps on some
    -- terminals); the final line is not rewritten, so it is written whole
    if not final then text = cut(text, terminal_width(self) - 1) end
    self.stream:write("\r", text, "\27[K", final and "\n" or "")
    self.drawn = not final and text or nil
    live = not final and self or nil
  else
    self.stream:write(text, "\n")
  end
  self.shown = now
end

function Line:update(fields)
  if self.finished then return end
  local st = self.state
  local done_before = st.done
  for k, v in pairs(fields) do st[k] = v end
  local now = self.clock()
  if st.done and st.done ~= done_before then self.t_done = now end
  if not self.enabled or self.context then return end
  local gap = self.terminal and REDRAW or self.interval
  -- not a terminal: the first line waits a whole interval too (a short study prints its final line only)
  local last = self.shown or (not self.terminal and self.t0) or nil
  if last and now - last < gap then return end
  draw(self, now, false)
end

function Line:finish(status)
  if self.finished then return end
  self.finished, self.status = true, status
  if not self.enabled or self.context then return end
  draw(self, self.clock(), true)
  if live == self then live = nil end
end

-- a <close> variable: the line ends on a normal exit, an error or an interruption. The
-- error seen here may already be a host's message text (Lua 5.4 runs the message handler
-- of lua_pcall before closing), so a caller that caught the error itself finishes the line
-- with the right word first; this is the fallback that keeps the prompt off the line.
function Line:__close(err)
  if err == nil then return self:finish() end
  self:finish(interrupt.is(err) and "interrupted" or "stopped")
end

-- the status word for an error caught by pcall
function M.why(err)
  return interrupt.is(err) and "interrupted" or "stopped by an error"
end

-- Text for stderr that may come while a line is live (a warning from a simulation):
-- the line is cleared first, so the text starts at the left, and drawn again after.
function M.write(text)
  local line = live
  if line and line.drawn then
    line.stream:write("\r\27[K", text, text:sub(-1) == "\n" and "" or "\n")
    line.stream:write(line.drawn)
  else
    io.stderr:write(text)
  end
end

return M
