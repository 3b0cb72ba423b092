-- vehsim.interrupt — telling an interruption from an ordinary error: the one
-- place that knows what an interruption looks like.
--
--   interrupt.is(err)           -> true when err is an interruption
--   interrupt.pcall(fn, ...)    -> pcall(fn, ...), except that an
--                                  interruption is raised again, unchanged
--
-- Ctrl-C and SIGTERM stop a running chunk by raising the error "interrupted"
-- from a hook (src/main.c; luaL_error puts the position of the Lua line that
-- was running in front: "study.lua:12: interrupted"), and wrappers may add
-- their own prefix ("report:write: ..."). Code that catches errors in order
-- to carry on (a plot that failed must not lose an optimisation) must use
-- interrupt.pcall, or the user's Ctrl-C is swallowed and the script goes on.
local M = {}

function M.is(err)
  return type(err) == "string" and (err == "interrupted" or err:find(": interrupted$") ~= nil)
end

function M.pcall(fn, ...)
  local result = table.pack(pcall(fn, ...))
  if not result[1] and M.is(result[2]) then error(result[2], 0) end
  return table.unpack(result, 1, result.n)
end

return M
