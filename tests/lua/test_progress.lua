-- vehsim.progress, driven by a fake clock and a fake stream: on a terminal the line is
-- rewritten in place ("\r" ... erase to the end), at most 10 times a second, cut to the
-- width; elsewhere a whole line at most every `interval` seconds and the final one; the
-- ETA of bounded work, the rate, the variables' names, the final newline (also on an
-- error and an interruption), warnings that clear the line. Then vs.sweep's own line.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"
local progress = require "vehsim.progress"

-- a fake stream (everything written, in order) and a fake clock (set by hand)
local function fake()
  local s = { out = {} }
  function s:write(...) for _, piece in ipairs { ... } do self.out[#self.out + 1] = piece end return self end
  function s:text() return table.concat(self.out) end
  local now = 0
  local function clock() return now end
  local function set(t) now = t end
  return s, clock, set
end

-- the texts drawn on a terminal: what stands between "\r" and the erase "\27[K"
local function drawn(text)
  local t = {}
  for piece in text:gmatch "\r([^\r]-)\27%[K" do t[#t + 1] = piece end
  return t
end

-- ---- on a terminal ------------------------------------------------------------------------
do
  local s, clock, set = fake()
  local line = progress.line { what = "lfopc", names = { "compression", "rebound" }, stream = s, terminal = true,
                               clock = clock, width = 200 }
  line:update { phase = "phase 0 step 1", evaluations = 3, simulations = 6 }
  T.eq(#drawn(s:text()), 1, "terminal: the first update is drawn at once")
  set(0.05)
  line:update { phase = "phase 0 step 2" }
  T.eq(#drawn(s:text()), 1, "terminal: an update 0.05 s later is not drawn (at most 10 a second)")
  set(0.2)
  line:update { phase = "phase 0 step 3", best_f = 41.6933, best_x = { 0.3467, 0.2 }, feasible = true,
                evaluations = 9, simulations = 18 }
  local d = drawn(s:text())
  T.eq(#d, 2, "terminal: 0.2 s later it is drawn again")
  T.ok(d[2]:find("phase 0 step 3", 1, true), "the newest state is drawn: " .. d[2])
  T.ok(d[2]:find("best feasible F 41.6933", 1, true), "best feasible F")
  T.ok(d[2]:find("at compression 0.3467, rebound 0.2", 1, true), "X with the variables' names, not X1/X2")
  T.ok(d[2]:find("9 evaluations, 18 simulations", 1, true), "evaluations and simulations")
  T.ok(d[2]:find("90.0 sim/s", 1, true), "rate: 18 simulations in 0.2 s = 90 a second: " .. d[2])
  T.ok(not d[2]:find("ETA", 1, true), "no ETA for unbounded work (an optimiser)")
  T.ok(not s:text():find("\n", 1, true), "no newline while the line is live")
  set(75)
  line:finish "converged"
  local text = s:text()
  T.eq(text:sub(-1), "\n", "finish ends the line with a newline")
  T.ok(text:sub(-80):find("elapsed 1:15", 1, true), "elapsed as m:ss at the end")
  T.ok(text:sub(-80):find("converged", 1, true), "the final status")
  local n = #s.out
  line:update { evaluations = 99 }
  line:finish()
  T.eq(#s.out, n, "nothing is written after finish")
end

-- the width: every live text fits in width - 1 columns (UTF-8 characters, not bytes),
-- the final one is written whole (it is not rewritten, so it may wrap)
do
  local s, clock, set = fake()
  local names = { "Δ compression (front)", "Δ rebound (front)", "Δ compression (rear)", "Δ rebound (rear)" }
  local line = progress.line { what = "dynamic-q", names = names, stream = s, terminal = true, clock = clock, width = 60 }
  for k = 1, 5 do
    set(k)
    line:update { phase = "step " .. k, best_f = 1 / k, best_x = { 1, 2, 3, 4 }, feasible = true, evaluations = k,
                  simulations = 4 * k }
  end
  local d = drawn(s:text())
  T.eq(#d, 5, "five updates a second apart, five drawings")
  local longest = 0
  for _, piece in ipairs(d) do longest = math.max(longest, utf8.len(piece)) end
  T.eq(longest, 59, "cut to width - 1 = 59 characters (UTF-8), never wrapping")
  T.ok(d[5]:find("…$"), "a cut line ends in …")
  line:finish()
  local last = s:text():match "\r([^\r]*)\27%[K\n$"
  T.ok(last and last:find("Δ rebound (rear) 4", 1, true), "the final line is whole, X included")
end

-- COLUMNS sets the width when none is given (the user's say over the terminal's)
do
  local s, clock = fake()
  local line = progress.line { what = "sweep", total = 10, stream = s, terminal = true, clock = clock }
  local columns = os.getenv "COLUMNS"
  if columns == nil then -- only when the environment gives none: then 80 or the terminal's
    line:update { done = 1, best_x = { 1 }, names = {}, phase = string.rep("x", 300) }
    local d = drawn(s:text())
    T.ok(#d[1] <= 400 and utf8.len(d[1]) < 300, "without a width the line is cut (80 or the terminal's)")
  end
end

-- ---- not a terminal: a whole line every `interval` seconds, and the final one -----------------
do
  local s, clock, set = fake()
  local line = progress.line { what = "lfopc", names = { "c" }, stream = s, terminal = false, enabled = true,
                               clock = clock, interval = 5 }
  for t = 0, 12 do
    set(t)
    line:update { phase = "step " .. t, evaluations = t }
  end
  local text = s:text()
  T.ok(not text:find("\r", 1, true) and not text:find("\27", 1, true), "not a terminal: no \\r, no escapes")
  local lines = {}
  for l in text:gmatch "([^\n]*)\n" do lines[#lines + 1] = l end
  T.eq(#lines, 2, "13 updates over 12 s, interval 5 s: lines at 5 s and 10 s")
  T.ok(lines[1] and lines[1]:find("step 5", 1, true), "the first line at t = 5 s: " .. tostring(lines[1]))
  T.ok(lines[2] and lines[2]:find("step 10", 1, true), "the second at t = 10 s")
  set(12.5)
  line:finish()
  lines = {}
  for l in s:text():gmatch "([^\n]*)\n" do lines[#lines + 1] = l end
  T.eq(#lines, 3, "and the final line")
  T.ok(lines[3]:find("step 12", 1, true) and lines[3]:find("elapsed 0:12", 1, true), "final: the last state")
  T.eq(s:text():sub(-1), "\n", "ends with a newline")
end

do -- a short study away from a terminal prints its final line only
  local s, clock, set = fake()
  local line = progress.line { what = "sweep", stream = s, terminal = false, enabled = true, clock = clock }
  line:update { done = 1 }
  set(2)
  line:update { done = 2 }
  T.eq(s:text(), "", "nothing before the first interval")
  line:finish()
  T.ok(s:text():find("^%[sweep%].*\n$"), "the final line: " .. s:text())
end

do -- enabled = false, or nil away from a terminal: nothing at all
  local s, clock = fake()
  local off = progress.line { what = "x", stream = s, terminal = false, clock = clock }
  off:update { done = 1 }
  off:finish()
  local s2 = fake()
  local off2 = progress.line { what = "x", stream = s2, terminal = true, enabled = false, clock = clock }
  off2:update { done = 1 }
  off2:finish()
  T.eq(s:text() .. s2:text(), "", "progress off: no output")
end

-- ---- ETA of bounded work, rate, elapsed --------------------------------------------------------
do
  local s, clock, set = fake()
  local line = progress.line { what = "sweep", total = 10, unit = "points", stream = s, terminal = true,
                               clock = clock, width = 300 }
  for k = 1, 4 do set(2 * k); line:update { done = k, simulations = k } end -- a point every 2 s
  local d = drawn(s:text())
  -- 4 points in 8 s: 2 s a point, 6 left: 12 s
  T.ok(d[#d]:find("[sweep 4/10 points]", 1, true), "done/total in the head: " .. d[#d])
  T.ok(d[#d]:find("ETA 0:12", 1, true), "ETA = 8 s / 4 points × 6 points = 12 s: " .. d[#d])
  T.ok(d[#d]:find("30 sim/min", 1, true), "4 simulations in 8 s: 30 a minute")
end

do -- points from a checkpoint are done but took no time: the ETA counts the fresh ones
  local s, clock, set = fake()
  local line = progress.line { what = "sweep", total = 10, stream = s, terminal = true, clock = clock, width = 300 }
  line:update { done = 4, fresh = 0, cached = 4 }
  T.ok(not drawn(s:text())[1]:find("ETA", 1, true), "no ETA before a point was evaluated here")
  set(3)
  line:update { done = 5, fresh = 1, cached = 4 }
  local d = drawn(s:text())
  T.ok(d[#d]:find("ETA 0:15", 1, true), "3 s a fresh point, 5 left: 15 s: " .. d[#d])
  T.ok(d[#d]:find("4 from the checkpoint", 1, true), "checkpoint hits are shown")
  set(3725)
  line:update { done = 6, fresh = 2 }
  d = drawn(s:text())
  T.ok(d[#d]:find("elapsed 1:02:05", 1, true), "elapsed past an hour as h:mm:ss: " .. d[#d])
end

do -- an infeasible answer so far
  local s, clock = fake()
  local line = progress.line { what = "lfopc", stream = s, terminal = true, clock = clock, width = 300 }
  line:update { feasible = false, violation = 0.0312 }
  T.ok(drawn(s:text())[1]:find("no feasible point yet (least violation 0.0312)", 1, true), "no feasible point yet")
end

-- ---- a line inside another (multistart): the outer heads it and gives the ETA ---------------------
do
  local s, clock, set = fake()
  local outer = progress.line { what = "multistart", total = 4, unit = "starts", context = true, stream = s,
                                terminal = true, clock = clock }
  set(10)
  outer:update { done = 1 } -- the first start took 10 s
  local inner = progress.line { what = "lfopc", parent = outer, stream = s, terminal = true, clock = clock, width = 300 }
  set(14)
  inner:update { phase = "phase 0 step 2" }
  local d = drawn(s:text())
  T.eq(#d, 1, "the outer line is not drawn itself")
  T.ok(d[1]:find("^%[multistart 1/4 starts%] %[lfopc%] phase 0 step 2"), "headed by the outer line: " .. d[1])
  -- 10 s a start, 3 to go, 4 s into the second: 26 s
  T.ok(d[1]:find("ETA 0:26", 1, true), "the outer ETA: 10 s × 3 − 4 s = 26 s: " .. d[1])
  inner:finish()
  outer:finish()
  T.eq(s:text():sub(-1), "\n", "each start's line ends with a newline")
end

-- ---- errors, interruptions, warnings --------------------------------------------------------------
do
  local s, clock = fake()
  local ok = pcall(function()
    local line <close> = progress.line { what = "lfopc", stream = s, terminal = true, clock = clock }
    line:update { phase = "step 1" }
    error("boom")
  end)
  T.ok(not ok, "the error goes on up")
  T.ok(s:text():find("stopped\27%[K\n$"), "an error finishes the line with a newline: " .. s:text())
  local s2 = fake()
  pcall(function()
    local line <close> = progress.line { what = "sweep", stream = s2, terminal = true, clock = clock }
    line:update { done = 1 }
    error("study.lua:12: interrupted", 0) -- how Ctrl-C arrives (vehsim.interrupt)
  end)
  T.ok(s2:text():find("interrupted\27%[K\n$"), "Ctrl-C finishes the line, saying so: " .. s2:text())  local _, e = pcall(error, "boom")
  local _, i = pcall(require "vehsim.util".fail_as, "interrupted", nil, "optimise: interrupted after 3 evaluations")
  T.eq(progress.why(e), "stopped by an error", "why: an error")
  T.eq(progress.why(i), "interrupted", "why: an interruption (an error value of class interrupted)")
end

do -- a warning while a line is live: the line is cleared first and drawn again after it
  local s, clock = fake()
  local line = progress.line { what = "lfopc", stream = s, terminal = true, clock = clock, width = 100 }
  line:update { phase = "phase 0 step 4" }
  local before = #s.out
  progress.write("warning: something\n")
  local after = table.concat(s.out, "", before + 1)
  T.eq(after, "\r\27[Kwarning: something\n[lfopc] phase 0 step 4  elapsed 0:00",
       "cleared, the warning on a line of its own, the line again")
  line:finish()
  local real = io.stderr
  local got = {}
  io.stderr = { write = function(_, ...) for _, p in ipairs { ... } do got[#got + 1] = p end end }
  progress.write("note: after\n")
  io.stderr = real
  T.eq(table.concat(got), "note: after\n", "with no line live, the text goes to stderr as it is")
end

do -- a name holding a control character cannot break the line
  local s, clock = fake()
  local line = progress.line { what = "x", names = { "a\nb" }, stream = s, terminal = true, clock = clock, width = 100 }
  line:update { best_f = 1, best_x = { 2 }, feasible = true }
  T.ok(not s:text():find("\n", 1, true) and s:text():find("a?b 2", 1, true), "control characters shown as ?")
end

-- ---- vs.sweep's line (not a terminal here: progress = true forces it) ----------------------------
do
  local v = vs.vehicle.load(T.source_dir .. "/vehicles/demo4x4.lua")
  local bump = vs.route.half_round { lead_in = 2, radius = 0.1, run_out = 5 }
  local dir = T.outdir("progress")
  local err, r = T.stderr_of(function()
    return vs.sweep { vehicle = v, scenarios = { { route = bump, speed = 20, options = { t_end = 3 } } },
                      objective = function(runs) return runs[1]:vdv4h "cg" end, output = dir .. "/sweep", progress = true,
                      variables = { { links = { "axle*.damper.c1" }, values = { 0.5, 1, 2 }, name = "compression" },
                                    { links = { "axle*.damper.c4" }, values = { 0.5, 1, 1.5 }, name = "rebound" } } }
  end)
  local last = err:match "([^\n]*)\n$" or ""
  -- 3 × 3 grid; the baseline X = (1, 1) is one of its points: 9 distinct points
  T.ok(last:find("[sweep 9/9 points]", 1, true), "9 distinct points (the baseline is on the grid): " .. last)
  T.ok(last:find("9 evaluations, 9 simulations", 1, true), "one simulation a point")
  T.ok(last:find(string.format("best F %.6g", r.best.f), 1, true), "the best F is the sweep's best")
  T.ok(last:find(string.format("at compression %.4g, rebound %.4g", r.best.x[1], r.best.x[2]), 1, true),
       "its X, named")
  T.ok(not err:find("\r", 1, true), "no \\r away from a terminal")
end

T.done()
