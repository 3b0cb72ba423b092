-- lazy_channels_record — writes lazy_channels_reference.lua: the fingerprint
-- of every channel of every case of lazy_channels_cases.lua. Run it with the
-- build the reference is to come from (not the code a test checks):
--   build/vehsim tests/lua/lazy_channels_record.lua COMMIT > tests/lua/lazy_channels_reference.lua
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local cases = require "lazy_channels_cases"
local lines = { string.format("-- recorded by lazy_channels_record.lua from %s, %s", arg[1] or "?", os.date "!%Y-%m-%d"),
                "return {" }
for _, case in ipairs(cases.cases) do
  local run = case.run()
  lines[#lines + 1] = string.format("  [%q] = {", case.name)
  for _, name in ipairs(run:channels()) do
    lines[#lines + 1] = string.format("    { %q, %q },", name, cases.fingerprint(run:channel(name)))
  end
  lines[#lines + 1] = "  },"
end
lines[#lines + 1] = "}"
print(table.concat(lines, "\n"))
