-- vehsim.distribute — a study's design points over the ranks of an MPI job (issue 16).
--
-- Under `mpirun -n N vehsim study.lua` every rank runs the script (SPMD): every
-- rank builds the same vehicles, routes, objectives and constraints. In a
-- study (vs.optimise, vs.sweep, vs.multistart's optimisations) rank 0 drives
-- (the optimiser, the grid, the checkpoint, every file, every line printed);
-- ranks 1..N-1 serve: they receive a point X, evaluate it whole (all its
-- scenarios' simulations on their own threads, then the Lua objective and
-- constraints) and send back only numbers (F, g, the criteria terms). At the
-- end rank 0 sends its answer to every rank, so the script goes on alike.
--
--   local pool = distribute.begin(label)      rank 0: nil for one process; waits for
--                                             every rank to reach the study
--   pool:map(points, evaluate[, on_result])   results in point order (a dynamic queue of
--                                             chunks: evaluate(xs) -> a result per x);
--                                             on_result(i, result) as soon as 1..i are in
--   distribute.drive(pool, fn, pack)          rank 0: fn(), then pack(result) to every
--                                             rank; on an error every rank stops with it
--   distribute.serve(label, evaluate) -> data ranks 1..N-1: points until rank 0's answer
--   distribute.public                         vs.mpi: rank, size, host, available
--   distribute.share(label, n, work) -> list  every rank: pieces[i] = work(i) (a byte
--                                             string), each computed on one rank
--                                             (the same queue), on every rank (nil
--                                             for one process, or inside a study)
--
-- The queue: a chunk of consecutive points to each idle rank (up to 8, so a
-- rank integrates them together in lock step as one process would; smaller
-- as the queue empties, single points for a gradient's few); the next chunk
-- to whichever answers first (a sector-tyre scenario or a higher speed costs
-- more), and rank 0 evaluates one itself while every other rank is busy. Results are kept by
-- the point's index, so what rank 0 writes is in point order whatever the
-- order of arrival: the files are byte-identical to one process.
--
-- Faults: a Lua error on a rank comes back as its message (the user's
-- file:line), rank 0 waits for the points still out, tells every rank to
-- stop and raises "rank K (host): file:line: message"; a rank whose script
-- ended (its BYE, src/mpi/mpi_link.c) while rank 0 waits for it stops the
-- study the same way. A rank killed outright ends the whole job: mpirun
-- says which (docs/cluster.md).
--
-- Messages are Lua data with every float in hex (%a): exact, and read back
-- by load() in an empty environment (they come from the job's own ranks).
local core = require "vehsim.core"
local simulation = require "vehsim.simulation" -- the rank's threads (for the manifest)
local util = require "vehsim.util"

local have_link, link = pcall(require, "vehsim.mpi_link") -- the vehsim program's (src/mpi)
if not have_link then link = nil end

local M = {}

local TAG = { ready = 1, point = 2, result = 3, failed = 4, done = 5, stop = 8, bye = 9 }
-- share's own tags (a piece of work handed out, its bytes back, all of them to every rank)
local SHARE = { task = 11, piece = 12, all = 13 }

-- Inside a study (rank 0 driving, or a rank serving points) the ranks are
-- the study's: a vs.simulate_many in an objective stays on its rank.
local in_study = 0
local function within_study(fn, ...)
  in_study = in_study + 1
  local ok, res = pcall(fn, ...)
  in_study = in_study - 1
  if not ok then error(res, 0) end
  return res
end

M.rank = link and link.rank() or 0
M.size = link and link.size() or 1
M.root = M.rank == 0
M.public = { rank = M.rank, size = M.size, available = link ~= nil and link.available(),
             host = link and link.host() or "localhost" }

-- Whether rank 0 evaluates points itself while every other rank is busy (on
-- by default: measured in bench/bench_mpi.sh, docs/cluster.md).
M.root_works = os.getenv "VEHSIM_MPI_ROOT_WORKS" ~= "0"

-- The most points handed out at once: a lock-step batch's lanes (src/core/lockstep.h).
M.CHUNK = 8

-- ---- messages ---------------------------------------------------------------------

local function encode(v, out)
  local t = type(v)
  if t == "number" then
    if math.type(v) == "integer" then out[#out + 1] = string.format("%d", v)
    elseif v ~= v then out[#out + 1] = "(0/0)"
    elseif v == math.huge then out[#out + 1] = "(1/0)"
    elseif v == -math.huge then out[#out + 1] = "(-1/0)"
    else out[#out + 1] = string.format("%a", v) end
  elseif t == "string" then out[#out + 1] = string.format("%q", v)
  elseif t == "boolean" then out[#out + 1] = tostring(v)
  elseif t == "table" then
    out[#out + 1] = "{"
    for k, x in pairs(v) do
      if type(x) ~= "function" and type(x) ~= "userdata" then
        out[#out + 1] = "["
        encode(k, out)
        out[#out + 1] = "]="
        encode(x, out)
        out[#out + 1] = ","
      end
    end
    out[#out + 1] = "}"
  else
    util.fail("mpi: cannot send a %s", t)
  end
  return out
end

function M.encode(v) return "return " .. table.concat(encode(v, {})) end

function M.decode(bytes, from)
  local chunk, err = load(bytes, "=(message from rank " .. tostring(from) .. ")", "t", {})
  if not chunk then util.fail("mpi: unreadable message from rank %s: %s", tostring(from), err) end
  return chunk()
end

local function send(dest, tag, value) link.send(dest, tag, M.encode(value)) end

-- ---- the study's sequence: every rank must run the same studies -----------------------

local studies = 0

-- The error a rank raises when rank 0 stopped the study: the same text (and
-- class) as rank 0's, printed there only (link.set_quiet).
local function stopped(msg)
  link.set_quiet(true)
  if msg.class then error(setmetatable({ class = msg.class, message = msg.message }, core.error_metatable), 0) end
  error(msg.message, 0)
end

-- ---- ranks 1..N-1 -------------------------------------------------------------------

local serve_points
function M.serve(label, evaluate) return within_study(serve_points, label, evaluate) end
function serve_points(label, evaluate)
  studies = studies + 1
  send(0, TAG.ready, { study = studies, label = label, host = M.public.host,
                       threads = simulation.workers() })
  while true do
    local from, tag, bytes = link.recv(0)
    local msg = M.decode(bytes, from)
    if tag == TAG.point then
      local ok, res = pcall(evaluate, msg.xs)
      if ok then
        local answers = {}
        for k, r in ipairs(res) do answers[k] = { f = r.f, g = r.g, terms = r.terms } end
        send(0, TAG.result, { id = msg.id, results = answers })
      else
        send(0, TAG.failed, { id = msg.id, message = tostring(res), class = util.class(res) })
      end
    elseif tag == TAG.done then
      return msg.result
    elseif tag == TAG.stop then
      stopped(msg)
    else
      util.fail("%s: rank %d: unexpected message (tag %d) from rank 0", label, M.rank, tag)
    end
  end
end

-- ---- rank 0 ----------------------------------------------------------------------------

local Pool = {}
Pool.__index = Pool

-- take(from, tag, bytes) each message that has arrived, without waiting
local function take_arrived(take)
  while true do
    local from, tag, bytes = link.recv(-1, 0)
    if not from then return end
    take(from, tag, bytes)
  end
end

-- What rank 0 sent and received over the job (bench/bench_mpi.sh): points
-- handed out, bytes of their messages and of the answers, points evaluated
-- by each rank (by_rank[r + 1]: the balance of the queue).
M.stats = { points = 0, bytes_out = 0, bytes_in = 0, by_rank = {} }
local function count_point(r) M.stats.by_rank[r + 1] = (M.stats.by_rank[r + 1] or 0) + 1 end

local function rank_name(pool, r)
  return string.format("rank %d (%s)", r, pool.hosts[r + 1] or "?")
end

-- A rank that ended its script while rank 0 waits for it.
local function ended(pool, r, text)
  pool.gone = pool.gone or {}
  pool.gone[r] = true
  local why = text ~= "" and text ~= "quiet" and ": " .. text or " without this study"
  return string.format("%s: %s ended its script%s (every rank must run the same studies)", pool.label,
                       rank_name(pool, r), why)
end

-- Every rank reaches the study: its sequence number, host and threads.
function M.begin(label)
  if M.size == 1 or not link then return nil end
  studies = studies + 1
  local pool = setmetatable({ label = label, hosts = { M.public.host },
                              threads = { simulation.workers() } }, Pool)
  local waiting = M.size - 1
  while waiting > 0 do
    local from, tag, bytes = link.recv(-1)
    if tag == TAG.bye then util.fail("%s", ended(pool, from, bytes)) end
    local msg = M.decode(bytes, from)
    if tag ~= TAG.ready or msg.study ~= studies then
      util.fail("%s: rank %d is at another study (its study %s, %s; rank 0's study %d): every rank must " ..
                "run the same studies in the same order", label, from, tostring(msg.study),
                tostring(msg.label), studies)
    end
    pool.hosts[from + 1], pool.threads[from + 1] = msg.host, msg.threads
    waiting = waiting - 1
  end
  pool.manifest = { ranks = M.size, threads = pool.threads, hosts = pool.hosts }
  return pool
end

-- The manifest's record of where a study ran (one process: rank 0 alone).
function M.manifest(pool)
  if pool then return pool.manifest end
  return { ranks = 1, threads = { simulation.workers() }, hosts = { M.public.host } }
end

-- Evaluate points on every rank: results[i] for points[i]. on_result(i,
-- results[i]), if given, is called in point order as soon as every point up
-- to i is in (a sweep checkpoints its whole grid this way as it goes).
function Pool:map(points, evaluate, on_result)
  local results, idle, out, next_i, busy = {}, {}, 0, 1, {}
  local delivered = 0
  local function deliver()
    if not on_result then return end
    while results[delivered + 1] do
      delivered = delivered + 1
      on_result(delivered, results[delivered])
    end
  end
  for r = M.size - 1, 1, -1 do idle[#idle + 1] = r end
  local failure
  -- the next chunk of points: consecutive, as many as leave every rank about
  -- two more chunks (guided self-scheduling: large chunks first, single points
  -- at the end and in a gradient's few), at most CHUNK, so that a rank's points
  -- are integrated together in lock step on its threads, as in one process
  local function chunk()
    local n = math.max(1, math.min(M.CHUNK, (#points - next_i + 1) // (2 * M.size)))
    local xs = table.move(points, next_i, math.min(#points, next_i + n - 1), 1, {})
    local first = next_i
    next_i = next_i + #xs
    return first, xs
  end
  local function hand_out()
    while next_i <= #points and #idle > 0 and not failure do
      local r = table.remove(idle)
      local first, xs = chunk()
      local bytes = M.encode { id = first, xs = xs }
      link.send(r, TAG.point, bytes)
      M.stats.points, M.stats.bytes_out = M.stats.points + #xs, M.stats.bytes_out + #bytes
      busy[r] = true
      out = out + 1
    end
  end
  local function take(from, tag, bytes)
    M.stats.bytes_in = M.stats.bytes_in + #bytes
    if tag == TAG.bye then -- its script ended: no answer will come from it
      failure = failure or ended(self, from, bytes)
      if busy[from] then busy[from], out = nil, out - 1 end
      for k = #idle, 1, -1 do if idle[k] == from then table.remove(idle, k) end end
      return
    end
    local msg = M.decode(bytes, from)
    busy[from], out = nil, out - 1
    if tag == TAG.result then
      for k, r in ipairs(msg.results) do
        count_point(from)
        results[msg.id + k - 1] = { f = r.f, g = r.g or {}, terms = r.terms }
      end
      idle[#idle + 1] = from
    elseif tag == TAG.failed then
      failure = failure or { class = msg.class, message = rank_name(self, from) .. ": " .. msg.message }
    end
  end
  while (next_i <= #points and not failure) or out > 0 do
    hand_out()
    if M.root_works and next_i <= #points and #idle == 0 and not failure then
      local first, xs = chunk()
      local ok, res = pcall(evaluate, xs) -- rank 0's share, while the others work
      if ok then
        for k = 1, #xs do results[first + k - 1] = res[k]; count_point(0) end
      else
        failure = { class = util.class(res), message = tostring(res), raw = res }
      end
      take_arrived(take) -- whatever arrived meanwhile, without waiting
    elseif out > 0 then
      take(link.recv(-1))
    end
    if not failure then deliver() end
  end
  if failure then
    if type(failure) == "string" then util.fail("%s", failure) end
    if failure.raw then error(failure.raw, 0) end -- rank 0's own, as one process raises it
    -- "rank K (host): file:line: message", of the class it had there
    if failure.class then error(setmetatable({ class = failure.class, message = failure.message }, core.error_metatable), 0) end
    error(failure.message, 0)
  end
  return results
end

-- Rank 0's study: fn() and then its answer, pack(result), to every rank; if
-- fn fails, every rank stops with the same error.
function M.drive(pool, fn, pack)
  if not pool then return fn() end
  local ok, result = pcall(within_study, fn)
  if not ok then
    local msg = { kind = "stop", message = tostring(result), class = util.class(result) }
    for r = 1, M.size - 1 do
      if not (pool.gone and pool.gone[r]) then send(r, TAG.stop, msg) end
    end
    error(result, 0)
  end
  local data = pack(result)
  for r = 1, M.size - 1 do send(r, TAG.done, { result = data }) end
  return result
end

-- ---- work shared by every rank: vs.simulate_many ----------------------------------

-- Every rank calls share(label, n, work) with the same n (SPMD); work(i)
-- returns piece i as a byte string. Rank 0 hands the pieces out in the
-- queue (taking one itself while every other rank is busy), the ranks send
-- them back as they finish, and rank 0 sends the whole list to every rank:
-- every rank returns the same pieces[1..n]. nil (nothing done) for one
-- process or inside a study, where the caller works alone. A Lua error in
-- work on any rank stops every rank with it ("rank K (host): ..." when it
-- was another rank's).
local function pack_pieces(pieces)
  local out = { string.pack("<I4", #pieces) }
  for i = 1, #pieces do out[i + 1] = string.pack("<s4", pieces[i]) end
  return table.concat(out)
end

local function unpack_pieces(bytes)
  local n, pos = string.unpack("<I4", bytes)
  local pieces = {}
  for i = 1, n do pieces[i], pos = string.unpack("<s4", bytes, pos) end
  return pieces
end

-- What share sent (bench and docs/cluster.md): pieces out, bytes back, bytes
-- sent to each rank at the end, and the seconds of that last send.
M.share_stats = { pieces = 0, bytes_in = 0, bytes_all = 0, seconds_all = 0 }

local function share_root(label, n, work)
  local pool = M.begin(label)
  local pieces, idle, busy, out, next_i, failure = {}, {}, {}, 0, 1, nil
  for r = M.size - 1, 1, -1 do idle[#idle + 1] = r end
  local function take(from, tag, bytes)
    if tag == TAG.bye then
      failure = failure or ended(pool, from, bytes)
      if busy[from] then busy[from], out = nil, out - 1 end
      for k = #idle, 1, -1 do if idle[k] == from then table.remove(idle, k) end end
      return
    end
    busy[from], out = nil, out - 1
    if tag == SHARE.piece then
      local id, pos = string.unpack("<I4", bytes)
      pieces[id] = bytes:sub(pos)
      M.share_stats.bytes_in = M.share_stats.bytes_in + #bytes
      count_point(from)
      idle[#idle + 1] = from
    elseif tag == TAG.failed then
      local msg = M.decode(bytes, from)
      failure = failure or { class = msg.class, message = rank_name(pool, from) .. ": " .. msg.message }
    else
      failure = failure or string.format("%s: unexpected message (tag %d) from rank %d", label, tag, from)
    end
  end
  while (next_i <= n and not failure) or out > 0 do
    while next_i <= n and #idle > 0 and not failure do
      local r = table.remove(idle)
      link.send(r, SHARE.task, string.pack("<I4", next_i))
      M.share_stats.pieces = M.share_stats.pieces + 1
      busy[r], next_i, out = true, next_i + 1, out + 1
    end
    if M.root_works and next_i <= n and #idle == 0 and not failure then
      local i = next_i
      next_i = i + 1
      local ok, res = pcall(within_study, work, i)
      if ok then pieces[i] = res; count_point(0) else failure = { raw = res } end
      take_arrived(take)
    elseif out > 0 then
      take(link.recv(-1))
    end
  end
  if failure then
    local stop = type(failure) == "string" and { message = failure }
      or failure.raw and { message = tostring(failure.raw), class = util.class(failure.raw) } or failure
    for r = 1, M.size - 1 do
      if not (pool.gone and pool.gone[r]) then send(r, TAG.stop, stop) end
    end
    if failure.raw then error(failure.raw, 0) end -- rank 0's own, as one process raises it
    if stop.class then error(setmetatable({ class = stop.class, message = stop.message }, core.error_metatable), 0) end
    error(stop.message, 0)
  end
  local all = pack_pieces(pieces)
  local t0 = core.wall_clock()
  for r = 1, M.size - 1 do link.send(r, SHARE.all, all) end
  M.share_stats.bytes_all = M.share_stats.bytes_all + #all
  M.share_stats.seconds_all = M.share_stats.seconds_all + (core.wall_clock() - t0)
  return pieces
end

local function share_serve(label, work)
  studies = studies + 1
  send(0, TAG.ready, { study = studies, label = label, host = M.public.host,
                       threads = simulation.workers() })
  while true do
    local from, tag, bytes = link.recv(0)
    if tag == SHARE.task then
      local id = string.unpack("<I4", bytes)
      local ok, res = pcall(within_study, work, id)
      if ok then
        link.send(0, SHARE.piece, string.pack("<I4", id) .. res)
      else
        send(0, TAG.failed, { id = id, message = tostring(res), class = util.class(res) })
      end
    elseif tag == SHARE.all then
      return unpack_pieces(bytes)
    elseif tag == TAG.stop then
      stopped(M.decode(bytes, from))
    else
      util.fail("%s: rank %d: unexpected message (tag %d) from rank 0", label, M.rank, tag)
    end
  end
end

function M.share(label, n, work)
  if M.size == 1 or not link or in_study > 0 then return nil end
  if M.root then return share_root(label, n, work) end
  return share_serve(label, work)
end

return M
