-- vehsim.util — where vehsim's errors are raised: at the user's line.
--
-- util.fail(fmt, ...)   raise string.format(fmt, ...) as "file:line: message"
-- util.where()          that "file:line: ": the first frame outside vehsim's own
--                       modules ("" when there is none)
-- util.message(err)     an error's message without its leading "file:line: "
--                       (for messages caught and raised again with more context)
--
-- The first frame outside vehsim is the user's script, the prompt's or -e's
-- chunk, a vehicle or route file being loaded, or the objective or constraint
-- function the optimiser called. vehsim's own modules are the files of this
-- folder, recognised by the C bindings (vs_lua_where, which also places the
-- bindings' own argument errors): this file registers the folder from its own
-- chunk name, so that it holds wherever package.path found the modules (the
-- source tree, the vehsim program's share/vehsim/lua, a stock Lua's
-- share/lua/5.4). Every error of the Lua layer is raised by fail, the one
-- place to change when errors become values.
local core = require "vehsim.core"

local M = {}

local folder = debug.getinfo(1, "S").source:match "^@(.-)util%.lua$"
if folder then core.set_module_dir(folder) end

M.where = core.where

function M.fail(fmt, ...)
  error(M.where() .. string.format(fmt, ...), 0)
end

function M.message(err)
  return (tostring(err):gsub("^[^\n]-:%d+: ", "", 1))
end

return M
