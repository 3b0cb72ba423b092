-- vehsim.sandbox — how vehsim reads files of data written by others: vehicle files,
-- outline (*.geo.lua) files. One place for every loader of untrusted Lua.
--
--   ok, value = vs.sandbox.load(path, kind)   kind names the file in messages
--                                             ("vehicle file", "outline file");
--                                             on failure: false, message, class
--                                             ("io", "input", "memory", "interrupted")
--   vs.sandbox.limits                         the bounds below (may be changed)
--
-- The file runs in a Lua state of its own (src/lua/l_sandbox.c), seeing math,
-- string, table, vs.characteristic and pairs/ipairs/next/select/type/tostring/
-- tonumber/error/assert: no files, processes, other code or the host's
-- libraries (its math.randomseed seeds its own generator). Its result comes
-- back as plain data: tables, strings, numbers, booleans, characteristics.
-- It is stopped, with a message naming the file and the limit, when it runs
-- for more than `instructions` Lua instructions or `seconds` of wall-clock
-- time, needs more than `memory` bytes, is larger than `bytes`, or makes one
-- library call (a pattern search, string.rep, table.move, table.sort) whose
-- work could exceed `c_steps`; Ctrl-C and SIGTERM stop it at once.
local core = require "vehsim.core"

local M = {}

-- Ten thousand times what the shipped vehicle and outline files need (they run
-- in about 10^4 instructions, 100 kB and 10 kB of text).
M.limits = {
  instructions = 1e8,       -- about a second of Lua
  seconds = 10,             -- wall clock
  memory = 256 * 2 ^ 20,    -- bytes held by the file's Lua state
  bytes = 16 * 2 ^ 20,      -- size of the file
  c_steps = 1e8,            -- bound on the work of one library call
}

function M.load(path, kind)
  return core.sandbox.run(path, kind, M.limits)
end

return M
