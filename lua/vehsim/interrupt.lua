-- vehsim.interrupt — telling an interruption from an ordinary error: the one
-- place that knows what an interruption looks like.
--
--   interrupt.is(err)           -> true when err is an interruption
--   interrupt.pcall(fn, ...)    -> pcall(fn, ...), except that an
--                                  interruption is raised again, unchanged
--
-- Ctrl-C and SIGTERM stop a running chunk by raising an error value of class
-- "interrupted" (from a hook in src/main.c, or from a core call the signal
-- stopped: vs_lua_raise; it prints as "study.lua:12: interrupted"). A plain
-- string ending in ": interrupted" (a hook of another host, a message given
-- context by a wrapper) counts too: util.class. Code that catches errors in order
-- to carry on (a plot that failed must not lose an optimisation) must use
-- interrupt.pcall, or the user's Ctrl-C is swallowed and the script goes on.
local util = require "vehsim.util"

local M = {}

function M.is(err)
  return util.class(err) == "interrupted"
end

function M.pcall(fn, ...)
  local result = table.pack(pcall(fn, ...))
  if not result[1] and M.is(result[2]) then error(result[2], 0) end
  return table.unpack(result, 1, result.n)
end

return M
