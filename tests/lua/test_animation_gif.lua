-- vs.animate's GIF read back from its bytes (the tests' own reader, gifread.lua): the
-- frame count and every frame's delay as asked, one loop extension; drawn in parts by
-- several gnuplot processes and joined (vehsim.gif), the file shows the same pictures,
-- pixel for pixel, as when one process draws every frame. And vehsim.gif's refusals.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"
local gifread = require "gifread"

local v = T.test_vehicle { name = "Test vehicle", points = {} }
local road = vs.route.half_round { lead_in = 2, radius = 0.2, run_out = 5 }
local run = vs.simulate(v, road, { speed = 20, t_end = 1.2 })
local dir = T.outdir("animation_gif")

-- the frames asked for, counted from the run's own output instants: from 0.1 s to 1.1 s,
-- every 2nd instant (dt = 0.01 s): 51 frames of 2/100 s
local time = run:channel "time"
local dt = time[2] - time[1]
T.near(dt, 0.01, 1e-12, "the run's output step")
local want_frames = math.floor((1.1 - 0.1) / (2 * dt) + 0.5) + 1
T.eq(want_frames, 51, "51 frames asked for")
local opts = { from = 0.1, to = 1.1, every = 2, size = { 160, 100 } }

local function animate(workers, name)
  local before = vs.workers()
  vs.workers(workers)
  local ok, file, info = pcall(vs.animate, run, dir .. "/" .. name, opts)
  vs.workers(before)
  assert(ok, file)
  return T.read(file), info
end

local one, info1 = animate(1, "one.gif")   -- one gnuplot
local two, info2 = animate(2, "two.gif")   -- 51 frames // 25 = 2 parts: frames 1-25, 26-51
local three = animate(8, "three.gif")      -- at most 51 // 25 = 2 parts however many cores

for _, case in ipairs { { one, info1, "one process" }, { two, info2, "two processes" } } do
  local bytes, info, what = case[1], case[2], case[3]
  local g, why = gifread.read(bytes)
  T.ok(g ~= nil, what .. ": a well-formed GIF89a " .. tostring(why))
  if g then
    T.eq(#g.frames, want_frames, what .. ": the frame count in the file")
    T.eq(info.frames, want_frames, what .. ": the frame count reported")
    local delays_ok = true
    for _, f in ipairs(g.frames) do delays_ok = delays_ok and f.delay == 2 end
    T.ok(delays_ok, what .. ": every frame's delay is 2/100 s (every 2 × 0.01 s, real time)")
    T.eq(info.delay, 2, what .. ": the delay reported")
    T.eq(g.applications, 1, what .. ": one application extension")
    T.eq(g.loops, 0, what .. ": looping for ever (NETSCAPE2.0, count 0)")
    T.eq(g.width .. "x" .. g.height, "160x100", what .. ": the size asked for")
  end
end
T.eq(three, two, "more cores than parts: the same file as two")

-- the join, exactly: the parts gnuplot drew (caught on their way from G.render_all) shown
-- on their own are the joined file's frames 1-25 and 26-51, pixel for pixel
local G = require "vehsim.gnuplot"
local real, caught = G.render_all, nil
G.render_all = function(builds)
  local parts, why = real(builds)
  caught = parts
  return parts, why
end
local joined = animate(2, "caught.gif")
G.render_all = real
local differ, pictures = {}, gifread.pictures(gifread.read(joined))
T.eq(caught and #caught, 2, "drawn in two parts")
if caught and #caught == 2 then
  local a, b = gifread.pictures(gifread.read(caught[1])), gifread.pictures(gifread.read(caught[2]))
  T.eq(#a + #b, want_frames, "25 + 26 frames")
  for k = 1, want_frames do
    if pictures[k] ~= (k <= #a and a[k] or b[k - #a]) then differ[#differ + 1] = k end
  end
  T.eq(#differ, 0, "each frame as its part shows it (differing: " .. table.concat(differ, " ") .. ")")
  T.ok(pictures[25] ~= pictures[26] and pictures[26] ~= pictures[27], "and they move (frames 25, 26, 27 at the join)")
end

-- against one process: the same pictures but for a few pixels of anti-aliased text. libgd
-- gives a GIF one palette that fills up as frames are drawn and picks the nearest colour
-- already there for an edge pixel, so a part that starts afresh may shade a few of them
-- otherwise (2 to 6 of 16 000 pixels here, in the tick labels)
local g1 = gifread.read(one)
if g1 then
  local p1 = gifread.pictures(g1)
  local worst = 0
  for k = 1, want_frames do
    local n = 0
    for i = 1, #p1[k], 3 do
      if p1[k]:sub(i, i + 2) ~= pictures[k]:sub(i, i + 2) then n = n + 1 end
    end
    worst = math.max(worst, n)
  end
  T.ok(worst <= 16, string.format("one process or two: at most 0.1 %% of pixels differ in a frame (worst %d)", worst))
  T.eq(p1[25], pictures[25], "the first part's frames are the same, pixel for pixel")
end

-- vehsim.gif's own checks
local gif = require "vehsim.gif"
T.raises(function() gif.parse "PNG not a gif" end, "not a GIF file", "not a GIF")
T.raises(function() gif.parse(one:sub(1, #one - 1)) end, "no end", "a truncated GIF")
T.raises(function() gif.join { one, one:sub(1, 6) .. "\1\0" .. one:sub(9) } end, "another screen size",
         "parts of different sizes are refused")
local doubled = gifread.read(gif.join { one, one })
T.eq(doubled and #doubled.frames, 2 * want_frames, "join: the frames of both parts")

T.done()
