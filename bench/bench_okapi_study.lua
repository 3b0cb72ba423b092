-- bench/bench_okapi_study.lua — wall and CPU time of the Okapi case study
-- (scripts/okapi_case_study.lua: the seven scenarios and the combined run,
-- Dynamic-Q by default), run afresh in a scratch folder by this same vehsim.
-- Long (minutes): ./run bench runs it only with --okapi. Prints figures;
-- never fails on time. Issue 18's target: <= 2 minutes wall on 2 cores.
-- Run: build/vehsim bench/bench_okapi_study.lua [METHOD] [SCENARIO ...]
local method = arg and arg[1] or "dynamic-q"
local parts = {}
for i = 2, #(arg or {}) do parts[#parts + 1] = arg[i] end
if #parts == 0 then parts = { "all" } end
local dir = os.tmpname()
os.remove(dir)
local q = function(s) return "'" .. s:gsub("'", "'\\''") .. "'" end
local exe, script = arg[-1] or "vehsim", vs.data_dir .. "/scripts/okapi_case_study.lua"
-- the study runs in a scratch folder: a relative program path (build/vehsim) is made absolute
if exe:find "/" and not exe:find "^/" then exe = (os.getenv "PWD" or ".") .. "/" .. exe end
-- user and system CPU of the child from the shell's `times` (the study runs on every core)
local cmd = string.format("mkdir -p %s && cd %s && %s %s %s %s > okapi.txt 2>okapi.err; echo rc=$?; times",
                          q(dir), q(dir), q(exe), q(script), table.concat(parts, " "), q(method))
local t0 = vs.wall_clock()
local pipe = assert(io.popen(cmd))
local text = pipe:read "a"
pipe:close()
local wall = vs.wall_clock() - t0
local rc = text:match "rc=(%d+)"
local user_m, user_s, sys_m, sys_s = text:match "\n[^\n]*\n(%d+)m([%d.]+)s (%d+)m([%d.]+)s%s*$"
local user = user_m and (60 * user_m + user_s) or 0 / 0
local sys = sys_m and (60 * sys_m + sys_s) or 0 / 0
local sims = 0
for _, scenario in ipairs { "dirt40", "dirt60", "dirt70", "ditch20", "ditch30", "belgian30", "belgian40", "combined" } do
  local f = io.open(string.format("%s/out/okapi/%s/%s/manifest.lua", dir, method, scenario))
  if f then
    sims = sims + (tonumber(f:read("a"):match "simulations%s*=%s*(%d+)") or 0)
    f:close()
  end
end
print(string.format("Okapi case study (%s, %s): %.1f s wall (%.1f min), %.1f s user + %.1f s system CPU, " ..
                    "%d simulations, exit %s; target <= 120 s wall on 2 cores",
                    method, table.concat(parts, " "), wall, wall / 60, user, sys, sims, tostring(rc)))
print("  output kept in " .. dir)
