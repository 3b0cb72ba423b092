-- vs.animate's GIF read back from its bytes (the tests' own reader, gifread.lua): the
-- frame count and every frame's delay as asked, one loop extension; drawn in parts by
-- several gnuplot processes and joined (vehsim.gif), each frame is its part's picture,
-- pixel for pixel, and the file is the same on 1, 2 or 8 cores. And vehsim.gif's refusals.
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

local one, info1 = animate(1, "one.gif")   -- 51 frames // 25 = 2 parts: frames 1-25, 26-51,
local two, info2 = animate(2, "two.gif")   -- whatever the cores: the parts depend on the
local three = animate(8, "three.gif")      -- frames alone

for _, case in ipairs { { one, info1, "one core" }, { two, info2, "two cores" } } do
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
T.eq(one, two, "one core or two: the same file, byte for byte")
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

-- vehsim.gif's own checks
local gif = require "vehsim.gif"
T.raises(function() gif.parse "PNG not a gif" end, "not a GIF file", "not a GIF")
T.raises(function() gif.parse(one:sub(1, #one - 1)) end, "no end", "a truncated GIF")
T.raises(function() gif.join { one, one:sub(1, 6) .. "\1\0" .. one:sub(9) } end, "another screen size",
         "parts of different sizes are refused")
local doubled = gifread.read(gif.join { one, one })
T.eq(doubled and #doubled.frames, 2 * want_frames, "join: the frames of both parts")

T.done()
