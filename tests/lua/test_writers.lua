-- test_writers — every output file goes through vehsim.files: atomic for
-- regular files, never replacing what the path names.
--
-- Symbolic links (to a file, relative, chained, dangling, into a missing
-- directory, looping) stay links and their targets get the bytes; a FIFO and
-- private device nodes (mknod, as root) are written in place and survive;
-- a write error (a /dev/full-like node) names the path; a failed write leaves
-- the old file and no temporary file. Each writer of vehsim is run against
-- these: run:csv, run:rcd, rep:write, cmp:write, v:save, vs.plot.xy and
-- vs.animate.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"
local lfs = require "lfs"
local files = require "vehsim.files"
local interrupt = require "vehsim.interrupt"

local dir = T.outdir("writers")
dir = dir:sub(1, 1) == "/" and dir or (lfs.currentdir() .. "/" .. dir)
os.execute("rm -rf '" .. dir .. "'/*")

local read = T.read
local function put(path, text) local f = assert(io.open(path, "wb")); f:write(text); f:close() end
local function mode(path) return lfs.symlinkattributes(path, "mode") end
local function target(path) return lfs.symlinkattributes(path, "target") end
local function leftovers()
  local found = {}
  for name in lfs.dir(dir) do
    if name:find("%.tmp") or name:find("^%.vehsim%-tmp") then found[#found + 1] = name end
  end
  return found
end
local function no_leftovers(what)
  local l = leftovers()
  T.ok(#l == 0, what .. ": no temporary file left" .. (#l > 0 and (" (" .. table.concat(l, ", ") .. ")") or ""))
  for _, name in ipairs(l) do os.remove(dir .. "/" .. name) end
end
local function write(path, text) return files.write(path, function(f) f:write(text) end) end

-- ---- files.write on every kind of path ----------------------------------------------------

-- a new file and a replaced regular file (its permissions kept)
write(dir .. "/plain.txt", "one")
T.eq(read(dir .. "/plain.txt"), "one", "a new file")
os.execute("chmod 640 '" .. dir .. "/plain.txt'")
write(dir .. "/plain.txt", "two")
T.eq(read(dir .. "/plain.txt"), "two", "a replaced file")
T.eq(lfs.attributes(dir .. "/plain.txt", "permissions"), "rw-r-----", "the replacement keeps the permissions")
no_leftovers("plain")

-- a link to an existing file: the link stays, the target gets the bytes
put(dir .. "/real.txt", "old")
lfs.link(dir .. "/real.txt", dir .. "/link.txt", true)
write(dir .. "/link.txt", "new")
T.eq(mode(dir .. "/link.txt"), "link", "a link stays a link")
T.eq(target(dir .. "/link.txt"), dir .. "/real.txt", "pointing where it did")
T.eq(read(dir .. "/real.txt"), "new", "its target is written")
no_leftovers("link")

-- a relative link, and a chain of two links (into a subdirectory)
lfs.mkdir(dir .. "/sub")
put(dir .. "/sub/deep.txt", "old")
lfs.link("sub/deep.txt", dir .. "/rel.txt", true)
lfs.link("rel.txt", dir .. "/chain.txt", true)
write(dir .. "/chain.txt", "through two links")
T.eq(mode(dir .. "/chain.txt"), "link", "the first link stays")
T.eq(mode(dir .. "/rel.txt"), "link", "the second link stays")
T.eq(read(dir .. "/sub/deep.txt"), "through two links", "the end of the chain is written")
T.eq(mode(dir .. "/sub/deep.txt"), "file", "a regular file")
local sub_left = {}
for name in lfs.dir(dir .. "/sub") do if name:find("tmp") then sub_left[#sub_left + 1] = name end end
T.eq(#sub_left, 0, "no temporary file beside the target")
no_leftovers("chain")

-- a dangling link: the file it names is created, the link stays
lfs.link(dir .. "/sub/not_yet.txt", dir .. "/dangling.txt", true)
write(dir .. "/dangling.txt", "created")
T.eq(mode(dir .. "/dangling.txt"), "link", "a dangling link stays a link")
T.eq(read(dir .. "/sub/not_yet.txt"), "created", "the file it names is created")

-- errors, each naming the path: a dangling link into a missing directory, a
-- link loop, a directory, a name ending in /, a missing directory
lfs.link(dir .. "/nowhere/x.txt", dir .. "/lost.txt", true)
T.raises(function() write(dir .. "/lost.txt", "x") end, "lost.txt", "a link into a missing directory: an error naming the path")
T.ok(mode(dir .. "/lost.txt") == "link" and lfs.attributes(dir .. "/nowhere") == nil, "nothing created")
lfs.link(dir .. "/loop_b", dir .. "/loop_a", true)
lfs.link(dir .. "/loop_a", dir .. "/loop_b", true)
T.raises(function() write(dir .. "/loop_a", "x") end, "loop_a", "a link loop: an error naming the path")
T.raises(function() write(dir .. "/loop_a", "x") end, "symbolic links", "the loop is said")
T.raises(function() write(dir .. "/sub", "x") end, "is a directory", "a directory is refused")
T.ok(mode(dir .. "/sub") == "directory", "and stays one")
T.raises(function() write(dir .. "/sub/", "x") end, "names a directory", "a name ending in / is refused")
T.raises(function() write(dir .. "/missing/x.txt", "x") end, "missing", "a missing directory names it")
T.raises(function() write("", "x") end, "empty", "an empty name")
no_leftovers("errors")

-- a name so long that name + ".tmp..." would pass the 255-byte limit: the
-- temporary file gets a short name in the same directory
local long = dir .. "/" .. string.rep("n", 250) .. ".csv"
write(long, "long")
T.eq(read(long), "long", "a 254-byte name is written")
no_leftovers("long name")
os.remove(long)

-- a failed fn leaves the old file and no temporary file; its error passes unchanged
put(dir .. "/keep.txt", "precious")
local ok, err = pcall(files.write, dir .. "/keep.txt", function(f) f:write("half"); error("boom", 0) end)
T.ok(not ok and err == "boom", "fn's error passes unchanged: " .. tostring(err))
T.eq(read(dir .. "/keep.txt"), "precious", "the old file is kept")
ok, err = pcall(files.write, dir .. "/keep.txt", function(f) f:write("half"); error("x.lua:3: interrupted", 0) end)
T.ok(not ok and interrupt.is(err), "an interruption passes as one: " .. tostring(err))
T.eq(read(dir .. "/keep.txt"), "precious", "the old file is kept after an interruption")
no_leftovers("failed fn")

-- a FIFO: written in place (a reader gets the bytes), still a FIFO afterwards
local fifo = dir .. "/pipe"
T.ok(os.execute("mkfifo '" .. fifo .. "'"), "mkfifo")
os.execute("cat '" .. fifo .. "' > '" .. dir .. "/from_fifo' &")
write(fifo, "through the fifo\n")
os.execute("sleep 0.2")
for _ = 1, 50 do if read(dir .. "/from_fifo") == "through the fifo\n" then break end os.execute("sleep 0.1") end
T.eq(read(dir .. "/from_fifo"), "through the fifo\n", "the FIFO's reader got the bytes")
T.eq(mode(fifo), "named pipe", "the FIFO is still a FIFO")
no_leftovers("fifo")

-- device nodes of our own (root only): /dev/null-like and /dev/full-like
local root = io.popen("id -u"):read("l") == "0"
local null, full = dir .. "/null", dir .. "/full"
local have_nodes = root and os.execute("mknod '" .. null .. "' c 1 3 2>/dev/null && mknod '" .. full .. "' c 1 7 2>/dev/null")
if not have_nodes then
  io.stderr:write("test_writers: not root (or no mknod): device node cases skipped\n")
else
  write(null, "discarded")
  T.eq(mode(null), "char device", "a device written to stays a device")
  T.raises(function() write(full, string.rep("x", 100)) end, "No space left on device", "a full device: the write error is said")
  T.raises(function() write(full, "x") end, full, "naming the path")
  T.eq(mode(full), "char device", "and the device is not replaced")
  -- a link to a device: the device is written, the link stays
  lfs.link(null, dir .. "/to_null", true)
  write(dir .. "/to_null", "x")
  T.ok(mode(dir .. "/to_null") == "link" and mode(null) == "char device", "a link to a device: both stay")
  no_leftovers("devices")
end

-- ---- every writer of vehsim ---------------------------------------------------------------

local v = T.test_vehicle()
local road = vs.route.half_round { lead_in = 2, radius = 0.1, run_out = 3 }
local run = vs.simulate(v, road, { speed = 20, t_end = 0.5 })
local rep = run:report {}
local cmp = vs.report.compare(run, run)

local WRITERS = {
  { "run:csv", ".csv", function(p) return run:csv(p) end, "time [s],cg.z [m]," },
  { "run:rcd", ".rcd", function(p) return run:rcd(p) end, nil },
  { "rep:write", ".rms", function(p) rep:write(p:gsub("%.rms$", "")) end, "# vehsim RMS" },
  { "cmp:write", ".csv", function(p) cmp:write(p:gsub("%.csv$", "")) end, "channel,unit" },
  { "v:save", ".lua", function(p) v:save(p) end, nil },
  { "vs.plot.xy", ".png", function(p) vs.plot.xy { file = p, series = { { x = { 0, 1 }, y = { 0, 1 } } } } end, "\137PNG" },
  { "vs.plot.xy text", ".txt", function(p) vs.plot.xy { file = p, series = { { x = { 0, 1 }, y = { 0, 1 } } } } end, nil },
  { "vs.animate", ".png", function(p) vs.animate(run, p, { size = { 200, 120 } }) end, "\137PNG" },
}
for i, w in ipairs(WRITERS) do
  local name, ext, fn, head = w[1], w[2], w[3], w[4]
  local real = string.format("%s/w%d_real%s", dir, i, ext)
  local link = string.format("%s/w%d_link%s", dir, i, ext)
  put(real, "old")
  lfs.link(real, link, true)
  local ok1, e1 = pcall(fn, link)
  T.ok(ok1, name .. " through a link" .. (ok1 and "" or (": " .. tostring(e1))))
  T.eq(mode(link), "link", name .. ": the link stays a link")
  local got = read(real) or ""
  T.ok(got ~= "old" and #got > 0 and (head == nil or got:sub(1, #head) == head), name .. ": the target is written")
  -- a dangling link
  local dl = string.format("%s/w%d_dangling%s", dir, i, ext)
  local made = string.format("%s/sub/w%d_made%s", dir, i, ext)
  lfs.link(made, dl, true)
  local ok2, e2 = pcall(fn, dl)
  T.ok(ok2 and mode(dl) == "link" and mode(made) == "file",
       name .. " through a dangling link creates its file" .. (ok2 and "" or (": " .. tostring(e2))))
  if have_nodes then
    -- nodes named as the writer's file (null.csv, full.png, ...)
    local n_ext, f_ext = dir .. "/null" .. ext, dir .. "/full" .. ext
    os.execute(string.format("rm -f '%s' '%s'; mknod '%s' c 1 3; mknod '%s' c 1 7", n_ext, f_ext, n_ext, f_ext))
    local ok3, e3 = pcall(fn, n_ext)
    T.ok(ok3 and mode(n_ext) == "char device", name .. ": a device is written, not replaced" .. (ok3 and "" or (": " .. tostring(e3))))
    local ok4, e4 = pcall(fn, f_ext)
    T.ok(not ok4 and tostring(e4):find("No space left on device", 1, true) and tostring(e4):find(f_ext, 1, true),
         name .. ": a full device is an error naming it: " .. tostring(e4))
    T.eq(mode(f_ext), "char device", name .. ": the full device stays")
    os.remove(n_ext); os.remove(f_ext)
  end
  no_leftovers(name)
end

-- a FIFO through a plot (gnuplot draws into its private file; vehsim writes the FIFO)
os.execute("cat '" .. fifo .. "' > '" .. dir .. "/plot_from_fifo' &")
vs.plot.xy { file = fifo .. ".png", series = { { x = { 0, 1 }, y = { 0, 1 } } } }  -- a plain file beside
T.eq(mode(fifo .. ".png"), "file", "a new name beside the FIFO is a plain file")
local p_ok, p_err = pcall(files.write_string, fifo, "plot bytes")
T.ok(p_ok, "write_string to the FIFO: " .. tostring(p_err))
for _ = 1, 50 do if read(dir .. "/plot_from_fifo") == "plot bytes" then break end os.execute("sleep 0.1") end
T.eq(read(dir .. "/plot_from_fifo"), "plot bytes", "the FIFO's reader got them")
T.eq(mode(fifo), "named pipe", "the FIFO survives")

-- what counts as an interruption (vehsim.interrupt, the one place that knows)
for _, e in ipairs { "interrupted", "x.lua:3: interrupted", "report:write: x.lua:1: interrupted" } do
  T.ok(interrupt.is(e), string.format("%q is an interruption", e))
end
for _, e in ipairs { "gnuplot failed", "uninterrupted", "interrupted: no", false, {} } do
  T.ok(not interrupt.is(e), string.format("%s is not an interruption", tostring(e)))
end
T.ok(select(2, pcall(interrupt.pcall, error, "x.lua:1: interrupted", 0)) == "x.lua:1: interrupted",
     "interrupt.pcall raises an interruption again, unchanged")
local okp, errp = interrupt.pcall(error, "plain", 0)
T.ok(okp == false and errp == "plain", "and returns an ordinary error as pcall does")

os.execute("rm -rf '" .. dir .. "'")
T.done()
