-- Ride-comfort weightings with kept FFTW plans and kept W(f) (issue 18):
-- every weighting of records of 1 to 20 071 samples at two sampling rates,
-- and amplitude spectra, bit for bit what main computed with a plan and W(f)
-- made per call (weighting_bits_reference.lua, recorded from main f620ee5 by
-- weighting_bits_record.lua); twice over, so the second pass runs on the kept ones.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"
local cases = require "lazy_channels_cases"
local reference = require "weighting_bits_reference"

for pass = 1, 2 do
  local count = 0
  cases.weightings(function(name, print_)
    count = count + 1
    T.eq(print_, reference[name], string.format("pass %d: %s", pass, name))
  end)
  local want = 0
  for _ in pairs(reference) do want = want + 1 end
  T.eq(count, want, "every reference case computed")
end

T.done()
