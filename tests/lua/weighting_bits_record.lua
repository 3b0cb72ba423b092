-- weighting_bits_record — writes weighting_bits_reference.lua, the
-- fingerprints of lazy_channels_cases.weightings, for test_weighting_bits.lua.
-- Run it with the build the reference is to come from:
--   build/vehsim tests/lua/weighting_bits_record.lua COMMIT > tests/lua/weighting_bits_reference.lua
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local cases = require "lazy_channels_cases"
local lines = { string.format("-- recorded by weighting_bits_record.lua from %s, %s", arg[1] or "?", os.date "!%Y-%m-%d"),
                "return {" }
cases.weightings(function(name, print_) lines[#lines + 1] = string.format("  [%q] = %q,", name, print_) end)
lines[#lines + 1] = "}"
print(table.concat(lines, "\n"))
