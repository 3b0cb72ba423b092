-- Lazy channels (issue 18): a run stores each output instant's state, q̈ and
-- axle values, and derives a channel when it is first asked for. Every
-- channel of 2-, 3- and 4-axle runs, point follower and sector tyre, must be
-- bit for bit what main recorded before the change (lazy_channels_reference.lua,
-- recorded from main 6424583, simd merged, by lazy_channels_record.lua), whatever order
-- the channels are asked in, and asking again gives the same numbers.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"
local cases = require "lazy_channels_cases"
local reference = require "lazy_channels_reference"

for _, case in ipairs(cases.cases) do
  local want = reference[case.name]
  T.ok(want ~= nil, case.name .. ": in the reference")
  -- asked in reverse order (a point's .az before its .z), then forwards again
  local run = case.run()
  local names = run:channels()
  T.eq(#names, #want, case.name .. ": channel count")
  for k = #want, 1, -1 do
    local name, print_ = want[k][1], want[k][2]
    T.eq(names[k], name, case.name .. ": channel " .. k .. " name")
    T.eq(cases.fingerprint(run:channel(name)), print_, case.name .. ": " .. name .. " (first access)")
  end
  for k = 1, #want do
    T.eq(cases.fingerprint(run:channel(want[k][1])), want[k][2], case.name .. ": " .. want[k][1] .. " (again)")
  end
  -- statistics straight from the C side (run:stats) on a fresh run, before any run:channel
  local fresh = case.run()
  local az = fresh:stats "cg.az"
  local x = run:channel "cg.az"
  local lo, hi = math.huge, -math.huge
  for i = 1, #x do lo, hi = math.min(lo, x[i]), math.max(hi, x[i]) end
  T.eq(az.min, lo, case.name .. ": stats on a fresh run, min")
  T.eq(az.max, hi, case.name .. ": stats on a fresh run, max")
end

T.done()
