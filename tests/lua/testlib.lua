-- testlib — the assertions of vehsim's Lua tests.
--
-- local T = require "testlib"     (tests put their own folder on package.path)
-- T.near(got, want, tol, what)    |got - want| <= tol
-- T.rel(got, want, rel, what)     |got - want| <= rel * |want|
-- T.ok(cond, what), T.eq(got, want, what)
-- T.raises(fn, fragment, what)    fn() must fail with a message containing fragment
-- T.read(path)                    a file's bytes (nil: cannot open)
-- T.stderr_of(fn)                 what fn writes to io.stderr, and its result
-- T.done()                        prints "N passed, M failed" and sets the exit status
local T = { passed = 0, failed = 0 }

local function where()
  local info = debug.getinfo(3, "Sl")
  return info and (info.short_src .. ":" .. info.currentline) or "?"
end

local function record(ok, what, detail)
  if ok then
    T.passed = T.passed + 1
  else
    T.failed = T.failed + 1
    io.stderr:write(string.format("FAIL %s: %s%s\n", where(), what or "", detail and (" — " .. detail) or ""))
  end
  return ok
end

function T.ok(cond, what) return record(cond and true or false, what) end

function T.eq(got, want, what)
  return record(got == want, what, string.format("got %s, want %s", tostring(got), tostring(want)))
end

function T.near(got, want, tol, what)
  local ok = type(got) == "number" and math.abs(got - want) <= tol
  return record(ok, what, string.format("got %.17g, want %.17g ± %g", tonumber(got) or 0 / 0, want, tol))
end

function T.rel(got, want, rel, what)
  local ok = type(got) == "number" and math.abs(got - want) <= rel * math.abs(want)
  return record(ok, what, string.format("got %.17g, want %.17g (rel %g)", tonumber(got) or 0 / 0, want, rel))
end

function T.raises(fn, fragment, what)
  local ok, err = pcall(fn)
  if ok then return record(false, what, "no error raised") end
  err = tostring(err)
  return record(err:find(fragment, 1, true) ~= nil, what,
                string.format("error %q does not contain %q", err, fragment))
end

-- A scratch directory for files a test writes: created on demand and emptied
-- the first time a test process asks for it (studies refuse a directory that
-- holds another study's files, so a rerun must not see the last run's).
local emptied = {}
function T.outdir(name)
  local lfs = require "lfs"
  local base = os.getenv("VEHSIM_TEST_OUT") or "test-out"
  lfs.mkdir(base)
  local dir = base .. "/" .. name
  if not emptied[dir] then
    emptied[dir] = true
    os.execute(string.format("rm -rf '%s'", dir:gsub("'", "'\\''")))
  end
  lfs.mkdir(dir)
  return dir
end

-- write(name, text) -> path: a writer of scratch files in dir (binary, whole).
function T.writer(dir)
  return function(name, text)
    local path = dir .. "/" .. name
    local f = assert(io.open(path, "wb"))
    f:write(text)
    f:close()
    return path
  end
end

-- A table of test rows by category (the hostile-input tables): t:add(category)
-- counts a row, t:report(title) prints the counts in order of first use.
function T.row_table()
  local t = { rows = 0, counts = {}, order = {} }
  function t:add(category)
    self.rows = self.rows + 1
    if not self.counts[category] then
      self.counts[category] = 0
      self.order[#self.order + 1] = category
    end
    self.counts[category] = self.counts[category] + 1
  end
  function t:report(title)
    print(title)
    for _, c in ipairs(self.order) do print(string.format("  %-32s %3d rows", c, self.counts[c])) end
    print(string.format("  %-32s %3d rows", "total", self.rows))
  end
  return t
end

-- What fn writes to io.stderr (warnings and notes), and fn's first result.
function T.stderr_of(fn)
  local real, lines = io.stderr, {}
  io.stderr = { write = function(_, ...) for _, s in ipairs { ... } do lines[#lines + 1] = s end end }
  local ok, a = pcall(fn)
  io.stderr = real
  assert(ok, a)
  return table.concat(lines), a
end

-- The bytes of a file, or nil when it cannot be opened.
function T.read(path)
  local f = io.open(path, "rb")
  if not f then return nil end
  local s = f:read "a"
  f:close()
  return s
end

-- the repository: from the environment (CTest sets it) or two levels above this file
local here = debug.getinfo(1, "S").source:match("^@(.*)/[^/]*$") or "."
T.source_dir = os.getenv("VEHSIM_SOURCE_DIR") or (here .. "/../..")
T.shared_dir = os.getenv("VEHSIM_SHARED_DIR") or T.source_dir  -- holds data/roads/

-- A linear 4x4 for tests that need some vehicle: 13.6 t sprung on two axles
-- 3.4 m apart, 280 kN/m springs, 8 kN·s/m dampers, 600 kN/m tyres (two of
-- each per axle). extra: fields to add or replace (name, points, ...).
function T.test_vehicle(extra)
  local function axle(spacing)
    return { unsprung_mass = 360, spacing = spacing, arm = { d = 0.8, e = 0.05 },
             spring = { count = 2, initial = -0.12, characteristic = vs.characteristic.linear(280e3, 0.3) },
             damper = { count = 2, characteristic = vs.characteristic.linear(8000, 3) },
             tyre = { radius = 0.6, initial = -0.058, count = 2,
                      stiffness = vs.characteristic.linear(600e3, 0.2) } }
  end
  local t = { name = "Test 4x4", body = { mass = 13600, pitch_inertia = 45000, cg = { x = 1.7, h = 1.3 } },
              points = { { name = "mp1", x = -0.3, h = 1.9 }, { name = "mp2", x = 3.6, h = 1.7 } },
              axles = { axle(), axle(3.4) } }
  for k, v in pairs(extra or {}) do t[k] = v end
  return vs.vehicle(t)
end

function T.done()
  print(string.format("%d passed, %d failed", T.passed, T.failed))
  os.exit(T.failed == 0 and 0 or 1)
end

return T
