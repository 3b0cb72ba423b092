-- vehsim.files — the one way vehsim writes an output file: never half
-- written, and never by replacing what the path names.
--
-- files.write(path, fn) -> path
--   fn(f) writes through f (a file handle whose every write is checked: a
--   full disk or a write error raises "cannot write 'path': ..."). What
--   `path` names decides where the bytes go (src/core/outfile.h):
--   * a new name or a regular file: a temporary file beside it, renamed onto
--     it only when fn returned without error and the file closed cleanly;
--     an interrupted or failed write leaves the old file (or no file), never
--     a truncated one; the replacement keeps the old file's permissions;
--   * a symbolic link (also a dangling one): the same, beside the file the
--     link points to, so the link stays a link and its target is replaced;
--   * an existing FIFO or device (/dev/null, /dev/stdout): written directly,
--     as it cannot be replaced atomically and replacing it would destroy it;
--   * a directory, a missing directory or a link loop: an error.
-- files.write_string(path, text) -> path: the same for text at hand (plot
--   pictures rendered by gnuplot into a private temporary file).
-- Every writer of vehsim goes through here (run:csv, run:rcd, reports,
-- vehicle:save, study manifests, every plot and animation).
local core = require "vehsim.core"
local util = require "vehsim.util"
local fail, fail_io = util.fail, util.fail_io

local M = {}

-- f with its write method checked: the first failed write raises, naming
-- the path (buffered writes fail late: the close is checked too).
local function checked(f, path)
  local function write(self, ...)
    local ok, why = f:write(...)
    if not ok then fail_io("cannot write '%s': %s", path, why) end
    return self
  end
  return setmetatable({ write = write }, {
    __index = function(_, k)
      local m = f[k]
      if type(m) ~= "function" then return m end
      return function(_, ...) return m(f, ...) end
    end,
  })
end

function M.write(path, fn)
  if type(path) ~= "string" then fail("files.write: path must be a string, got %s", type(path)) end
  local write, target, atomic = core.files.begin(path)
  if not write then fail_io("%s", target) end
  local function abort() if atomic then os.remove(write) end end
  local f, why = io.open(write, "wb")
  if not f then
    abort()
    fail_io("cannot write '%s': %s", path, why)
  end
  local ok, err = pcall(fn, checked(f, path))
  local closed, cerr = f:close()
  if not ok then abort(); error(err, 0) end  -- as raised (an interruption stays one)
  if not closed then
    abort()
    fail_io("cannot write '%s': %s", path, cerr)
  end
  if atomic then
    local moved, merr = core.files.commit(write, target)
    if not moved then fail_io("%s", merr) end
  end
  return path
end

function M.write_string(path, text)
  local ok, err = pcall(M.write, path, function(f) f:write(text) end)
  if not ok then error(err, 0) end -- already at the user's line
  return path
end

return M
