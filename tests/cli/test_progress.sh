#!/usr/bin/env bash
# The progress line at the command line, on a real pseudo-terminal (script(1), util-linux):
#  * a study's stderr holds "\r" redraws, each cut to the terminal's width (stty cols 70),
#    with the variables' names, and ends with a newline;
#  * away from a terminal: no progress by default; progress = true gives whole lines, no "\r";
#  * an error in the objective and Ctrl-C (SIGINT) finish the line with a newline, so the
#    error message starts on a line of its own.
# Usage: test_progress.sh PATH/TO/vehsim   (KEEP=1 keeps its temporary files)
set -u
VEHSIM=$1
tmp=$(mktemp -d)
trap "rm -rf \"$tmp\"" EXIT; [ -n "${KEEP:-}" ] && trap - EXIT
. "$(dirname "$0")/checks.sh"   # check (passed, failed)
command -v script >/dev/null || { echo "FAIL: script(1) (util-linux/bsdutils) is needed for this test" >&2; exit 1; }

# the small study: the demo's dampers over a half-round, max_steps 40 (about a second,
# paced by the objective);
# arg 2: "error" makes the objective fail at its 30th evaluation, "forced" sets progress = true,
# "long": max_steps 1000 (several seconds: time to press Ctrl-C)
cat >"$tmp/study.lua" <<'EOF'
local out, mode = arg[1], arg[2]
local v = vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua")
local bump = vs.route.half_round{ lead_in = 2, radius = 0.1, run_out = 5 }
local n = 0
vs.optimise{
  vehicle = v, output = out, progress = mode == "forced" or nil,
  scenarios = { { route = bump, speed = 20, name = "bump", options = { t_end = 3 } } },
  variables = { { links = { "axle*.damper.c1", "axle*.damper.c2", "axle*.damper.c3" }, min = 0.2, max = 4, name = "compression" },
                { links = { "axle*.damper.c4", "axle*.damper.c5", "axle*.damper.c6" }, min = 0.2, max = 4, name = "rebound" } },
  objective = function(runs)
    n = n + 1
    -- 10 ms an evaluation: the study lasts long enough for several redraws (at most
    -- 10 a second) however fast the simulations get (its ~100 runs take 0.1 s)
    local t = vs.wall_clock() + 0.01
    while vs.wall_clock() < t do end
    if mode == "error" and n == 30 then error("objective failed on purpose") end
    return runs.bump:vdv4h "cg" + runs.bump:vdv4h "mp1"
  end,
  options = { max_steps = mode == "long" and 1000 or 40 },
}
EOF
# what a terminal got: the live texts (between "\r" and the erase "\27[K"), checked by Lua
cat >"$tmp/segments.lua" <<'EOF'
local text, width = io.read "a", tonumber(arg[1])
local live, longest = 0, 0
for piece, after in text:gmatch "\r([^\r\n]-)\27%[K()" do
  if not text:sub(after, after + 1):find "^\r?\n" then -- not the final line
    live = live + 1
    longest = math.max(longest, utf8.len(piece) or #piece)
  end
end
print(live, longest, text:sub(-1) == "\n" and "newline" or "no-newline")
EOF
on_tty() { # on_tty OUT ARGS...: the study on a 70-column pseudo-terminal, stdout to OUT.stdout
  local out=$1; shift
  script -qec "stty cols 70 rows 24; exec '$VEHSIM' '$tmp/study.lua' '$out' $* 2>&1 >'$out.stdout'" /dev/null
}

# ---- on a terminal -----------------------------------------------------------------------
on_tty "$tmp/a" >"$tmp/tty_a"
read -r live longest ending < <("$VEHSIM" "$tmp/segments.lua" 70 <"$tmp/tty_a")
check "the line is redrawn in place (\\r updates: $live)" [ "$live" -ge 2 ]
check "every live text fits in 69 columns (longest $longest)" [ "$longest" -le 69 ]
check "the output ends with a newline" is "$ending" newline
check "the variables are named" grep -q "at compression" "$tmp/tty_a"
check "the final line says how it ended" grep -qE "converged|not converged" "$tmp/tty_a"
check "one final line (one newline)" is "$(tr -cd '\n' <"$tmp/tty_a" | wc -c)" 1

# ---- not a terminal ------------------------------------------------------------------------
"$VEHSIM" "$tmp/study.lua" "$tmp/b" 2>"$tmp/err_b" >/dev/null
check "away from a terminal no progress by default" is "$(grep -c '\[lfopc\]' "$tmp/err_b")" 0
"$VEHSIM" "$tmp/study.lua" "$tmp/c" forced 2>"$tmp/err_c" >/dev/null
check "progress = true: whole lines, the final one last" grep -q '^\[lfopc\] phase .* at compression' "$tmp/err_c"
check "no \\r or escapes in a log" is "$(tr -cd '\r\033' <"$tmp/err_c" | wc -c)" 0

# ---- an error and Ctrl-C end the line -----------------------------------------------------
on_tty "$tmp/d" error >"$tmp/tty_d"
check "an error finishes the line, saying so" grep -qa $'stopped by an error.*\033\\[K\r*$' "$tmp/tty_d"
check "the error message starts on a line of its own" grep -qa '^/.*objective failed on purpose' "$tmp/tty_d"

script -qec "stty cols 70; '$VEHSIM' '$tmp/study.lua' '$tmp/e' long 2>&1 >'$tmp/e.stdout' & echo \$! >'$tmp/pid'; wait" \
  /dev/null >"$tmp/tty_e" &
sp=$!
for _ in $(seq 1 400); do # until the study has written rows (at most 4 s)
  [ -f "$tmp/e/history.csv" ] && [ "$(wc -l <"$tmp/e/history.csv")" -gt 10 ] && break
  sleep 0.01
done
kill -INT "$(cat "$tmp/pid")"
wait $sp
check "Ctrl-C finishes the line, saying so" grep -qa $'  interrupted .*\033\\[K\r*$' "$tmp/tty_e"
check "the interruption's message starts on a line of its own" grep -qa '^/.*: optimise: interrupted after' "$tmp/tty_e"
read -r _ _ ending < <("$VEHSIM" "$tmp/segments.lua" 70 <"$tmp/tty_e")
check "and the output ends with a newline" is "$ending" newline

echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
