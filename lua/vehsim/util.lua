-- vehsim.util — where vehsim's errors are raised (at the user's line, as error
-- values) and what kind of object a value is.
--
-- util.fail(fmt, ...)          raise string.format(fmt, ...) as an error value
--                              of class "input" at the user's line
-- util.fail_io(fmt, ...)       the same, class "io" (a file could not be read or written)
-- util.fail_as(class, field, fmt, ...)  any class ("input", "io", "divergence",
--                              "interrupted", "memory", "internal"), naming the
--                              field or option refused (nil when none)
-- util.reraise(err, fmt, ...)  raise string.format(fmt, ...) with the class of
--                              the caught err (an I/O failure caught and given
--                              context stays "io")
-- util.with_message(e, text)   the error value e with its message replaced,
--                              class and position kept
-- util.class(err)              the class of a caught error: an error value's,
--                              "interrupted" for a hook's plain "...: interrupted",
--                              nil for any other value
-- util.where()                 "file:line: " of the first frame outside vehsim's
--                              own modules ("" when there is none)
-- util.message(err)            an error's message without its leading "file:line: "
--                              (for messages caught and raised again with more context)
-- util.is(x, kind)             whether x is a vehsim object of that kind (the
--                              type table util.types: "run", "route", ...)
-- util.type_name(x)            "vehsim.run" for vehsim's objects, else type(x)
-- util.window(t, y, t0, t1)    the samples y[k] (and times t[k]) with t0 <= t[k] <= t1,
--                              either bound nil for none (y and t themselves when both are)
-- util.closest(key, names)     the name in the list `names` nearest to key (edit distance,
--                              case ignored) when near enough to be a typo, else nil
-- util.unknown_option(fn, key, names[, noun])  raise "fn: unknown option 'key' (did you
--                              mean 'name'?; options: a, b, ...)", class "input", field key;
--                              noun "field" says "unknown field ... fields: ..."
-- util.check_options(fn, opts, known[, noun])  every key of the table opts in the set known
--                              (name -> true), else unknown_option for the first that is not
--
-- An error value (src/lua/vs_lua.c builds them, for the C bindings and for
-- this file alike) is a table { class, message, file, line, field } whose
-- tostring is the one line vehsim always printed, "file:line: message"; the
-- vehsim program and a stock lua5.4 print it so. The first frame outside
-- vehsim is the user's script, the prompt's or -e's chunk, a vehicle or route
-- file being loaded, or the objective or constraint function the optimiser
-- called. vehsim's own modules are the files of this folder, recognised by
-- the C bindings (vs_lua_where, which also places the bindings' own argument
-- errors): this file registers the folder from its own chunk name, so that it
-- holds wherever package.path found the modules (the source tree, the vehsim
-- program's share/vehsim/lua, a stock Lua's share/lua/5.4).
local core = require "vehsim.core"

local M = {}

local folder = debug.getinfo(1, "S").source:match "^@(.-)util%.lua$"
if folder then core.set_module_dir(folder) end

M.where = core.where
M.class = core.error_class

function M.fail(fmt, ...)
  core.raise("input", string.format(fmt, ...))
end

function M.fail_io(fmt, ...)
  core.raise("io", string.format(fmt, ...))
end

function M.fail_as(class, field, fmt, ...)
  core.raise(class, string.format(fmt, ...), field)
end

function M.reraise(err, fmt, ...)
  local field = getmetatable(err) == core.error_metatable and err.field or nil
  core.raise(M.class(err) or "input", string.format(fmt, ...), field)
end

function M.with_message(err, text)
  return setmetatable({ class = err.class, message = text, file = err.file, line = err.line,
                        field = err.field }, core.error_metatable)
end

function M.message(err)
  if getmetatable(err) == core.error_metatable then return err.message end
  return (tostring(err):gsub("^[^\n]-:%d+: ", "", 1))
end

-- The type table: one name per kind of vehsim object, its metatable's __name.
M.types = {
  run = "vehsim.run",
  route = "vehsim.route",
  vehicle = "vehsim.vehicle",
  characteristic = "vehsim.characteristic",
  linear = "vehsim.linear",
  spectral_run = "vehsim.spectral_run",
  report = "vehsim.report",
  compare = "vehsim.report.compare",
  error = "vehsim.error",
}

function M.type_name(x)
  local mt = getmetatable(x)
  return type(mt) == "table" and type(mt.__name) == "string" and mt.__name or type(x)
end

function M.is(x, kind)
  local name = M.types[kind]
  if not name then M.fail("vs.is: unknown kind %q (kinds: %s)", tostring(kind), M.kinds()) end
  local mt = getmetatable(x)
  return type(mt) == "table" and mt.__name == name
end

function M.kinds()
  local names = {}
  for k in pairs(M.types) do names[#names + 1] = k end
  table.sort(names)
  return table.concat(names, ", ")
end

function M.window(t, y, t0, t1)
  if not t0 and not t1 then return y, t end
  local ys, ts = {}, {}
  for k = 1, #t do
    if (not t0 or t[k] >= t0) and (not t1 or t[k] <= t1) then ys[#ys + 1], ts[#ts + 1] = y[k], t[k] end
  end
  return ys, ts
end

-- Levenshtein distance, for "did you mean".
local function distance(a, b)
  local prev = {}
  for j = 0, #b do prev[j] = j end
  for i = 1, #a do
    local cur = { [0] = i }
    for j = 1, #b do
      local cost = a:sub(i, i) == b:sub(j, j) and 0 or 1
      cur[j] = math.min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost)
    end
    prev = cur
  end
  return prev[#b]
end

function M.closest(key, names)
  if type(key) ~= "string" or #key > core.key_compared_max then return nil end -- longer: no name is near
  local best, best_d
  for _, name in ipairs(names) do
    local d = distance(key:lower(), name)
    if not best_d or d < best_d then best, best_d = name, d end
  end
  if best_d and best_d <= math.max(2, #key // 3) then return best end
  return nil
end

function M.unknown_option(fn, key, names, noun)
  noun = noun or "option"
  local list = { table.unpack(names) }
  table.sort(list)
  local near = M.closest(key, list)
  M.fail_as("input", type(key) == "string" and key or nil, "%s: unknown %s '%s' (%s%ss: %s)", fn, noun,
            type(key) == "string" and core.key_shown(key) or tostring(key),
            near and string.format("did you mean '%s'?; ", near) or "", noun, table.concat(list, ", "))
end

function M.check_options(fn, opts, known, noun)
  for k in pairs(opts) do
    if not known[k] then
      local names = {}
      for name in pairs(known) do names[#names + 1] = name end
      M.unknown_option(fn, k, names, noun)
    end
  end
end

return M
