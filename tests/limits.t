#!/bin/bash
# Limits: a runaway script is stopped by --time-limit, a memory bomb by
# --memory-limit, and neither can be swallowed by the script's own pcall;
# Ctrl-C (SIGINT) stops a script or a simulation cleanly with exit 130.
# Bounds on wall time are generous (a slow machine must not fail them).
. "$(dirname "$0")/lib.sh"
cp "$TOP/tests/lua/act.lua" "$T/"
cd "$T" || exit 1

# limited NAME LIMIT-OPTION VALUE NEEDLE < script: stopped with exit 2,
# NEEDLE on stderr, within 20 s, and the script's "escaped" line never printed
limited() {
	local name=$1 opt=$2 val=$3 needle=$4
	cat > "$name.lua"
	local t0=$SECONDS
	run timeout 60 "$EHALAB" "$opt" "$val" run "$name.lua"
	local took=$((SECONDS - t0))
	is "$RC" 2 "$name: stopped with exit 2"
	like "$ERR" "$needle" "$name: the message says why"
	unlike "$OUT" "escaped" "$name: the script did not carry on after the stop"
	[ "$took" -le 20 ]; ok $? "$name: stopped within 20 s (took ${took} s)"
}

TIME_MSG="script stopped: time limit of 1 s exceeded (--time-limit)"
MEM_MSG="script stopped: memory limit of 64 MiB exceeded (--memory-limit)"

limited busy_loop --time-limit 1 "$TIME_MSG" <<'LUA'
while true do end
LUA
limited busy_loop_pcall --time-limit 1 "$TIME_MSG" <<'LUA'
-- pcall cannot swallow the stop, nor can a loop of pcalls
for i = 1, 1e9 do
  local ok, err = pcall(function() while true do end end)
end
print("escaped")
LUA
limited busy_loop_error_handler --time-limit 1 "$TIME_MSG" <<'LUA'
local n = 0
local ok = xpcall(function() while true do end end, function(e) n = n + 1; return e end)
print("escaped", ok, n)
LUA
limited busy_coroutine --time-limit 1 "$TIME_MSG" <<'LUA'
local co = coroutine.create(function() while true do end end)
print(coroutine.resume(co))
print("escaped")
LUA
# a simulation that runs past the limit stops inside the solver; a pcall
# around it gets the error but the script still stops at once
limited long_simulation_pcall --time-limit 1 "$TIME_MSG" <<'LUA'
local eha = require "ehalab"
local act = require "act" ()
local ok, err = pcall(act.run, act, { command = eha.signal.sine { amplitude = "10 mm", frequency = "6.283 rad/s" },
                                      duration = "1e5 s", dt = "1 s" })
print("escaped", ok, err)
LUA

limited memory_bomb --memory-limit 64 "$MEM_MSG" <<'LUA'
local t, i = {}, 0
while true do
  i = i + 1
  t[i] = string.rep("x", 1000) .. i
end
LUA
limited memory_bomb_pcall --memory-limit 64 "$MEM_MSG" <<'LUA'
for k = 1, 10 do
  local ok, err = pcall(function()
    local t, i = {}, 0
    while true do i = i + 1; t[i] = string.rep("x", 1000) .. i end
  end)
end
print("escaped")
LUA
limited memory_bomb_coroutine --memory-limit 64 "$MEM_MSG" <<'LUA'
local co = coroutine.wrap(function()
  local t = {}
  while true do t[#t + 1] = string.rep("y", 4000) .. #t end
end)
print(pcall(co))
print("escaped")
LUA
limited memory_bomb_concat --memory-limit 64 "$MEM_MSG" <<'LUA'
local s = "x"
while true do
  local ok = pcall(function() s = s .. s end)
end
print("escaped")
LUA

# garbage is not a bomb: 2 GB allocated in all, about 20 MiB alive at a time
cat > garbage.lua <<'LUA'
local keep = {}
for i = 1, 20 do keep[i] = string.rep("k", 1 << 20) end
for i = 1, 200000 do local s = string.rep("g", 10000) .. i end
print("finished")
LUA
run timeout 60 "$EHALAB" --memory-limit 64 run garbage.lua
is "$RC" 0 "garbage within --memory-limit 64 is collected, not stopped"
like "$OUT" "finished" "... the script ran to its end"

# the limits also hold under `ehalab test`, as a "not ok" line
cat > limit_test.lua <<'LUA'
local test = require "ehalab.test"
test.procedure("runaway", function(t)
  while true do end
end)
LUA
run timeout 60 "$EHALAB" --time-limit 1 test limit_test.lua
is "$RC" 2 "test mode: a runaway procedure gives exit 2"
like "$OUT" "not ok 1 - limit_test.lua: the script failed" "test mode: a 'not ok' line for it"
like "$OUT" "$TIME_MSG" "test mode: the TAP comment says why"
like "$OUT" "1..1" "test mode: the plan is still printed"

# with --time-limit 0 there is no limit: a script of a few seconds finishes
cat > no_limit.lua <<'LUA'
local t0 = os.clock()
while os.clock() - t0 < 1.5 do end
print("finished")
LUA
run timeout 60 "$EHALAB" --time-limit 0 run no_limit.lua
is "$RC" 0 "--time-limit 0: no limit"
like "$OUT" "finished" "--time-limit 0: the script ran to its end"

# SIGINT: start in the background, wait for the script's marker file, send
# kill -INT, expect exit 130 and a clean message
interrupt() {
	local name=$1 needle=$2
	cat > "$name.lua"
	rm -rf "$T/sig"
	timeout 60 "$EHALAB" --out "$T/sig" run "$name.lua" > "$T/$name.out" 2> "$T/$name.err" &
	local pid=$! i
	for i in $(seq 1 300); do [ -e "$T/sig/started" ] && break; sleep 0.1; done
	sleep 0.3
	kill -INT "$pid"
	wait "$pid"
	local rc=$?
	is "$rc" 130 "$name: SIGINT gives exit 130"
	like "$(cat "$T/$name.err")" "$needle" "$name: clean message on stderr"
	unlike "$(cat "$T/$name.err")" "Segmentation" "$name: no crash"
	unlike "$(cat "$T/$name.out")" "escaped" "$name: the script did not carry on"
}

interrupt sigint_loop "script stopped: interrupted" <<'LUA'
local eha = require "ehalab"
assert(eha.write_text("started", "1"))
while true do end
LUA
interrupt sigint_loop_pcall "script stopped: interrupted" <<'LUA'
local eha = require "ehalab"
assert(eha.write_text("started", "1"))
while true do pcall(function() while true do end end) end
print("escaped")
LUA
interrupt sigint_simulation "script stopped: interrupted" <<'LUA'
local eha = require "ehalab"
local act = require "act" ()
assert(eha.write_text("started", "1"))
local r, msg = act:run { command = eha.signal.sine { amplitude = "10 mm", frequency = "6.283 rad/s" },
                         duration = "1e5 s", dt = "1 s" }
print("escaped", r, msg)
LUA
interrupt sigint_simulation_pcall "script stopped: interrupted" <<'LUA'
local eha = require "ehalab"
local act = require "act" ()
assert(eha.write_text("started", "1"))
print(pcall(act.step, act, { to = "10 mm", duration = "1e4 s", dt = "1 s", max_step = "1 ms" }))
print("escaped")
LUA
[ -z "$(find "$T/sig" -name '*.tmp.*')" ]; ok $? "SIGINT leaves no temporary file in --out"

done_testing
