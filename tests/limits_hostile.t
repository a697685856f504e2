#!/bin/bash
# Limits against hostile scripts (issue 12): work the Lua hook cannot see --
# C functions (a backtracking pattern), __gc finalizers (Lua runs them with
# hooks off, also at lua_close) -- must still end at --time-limit and at
# Ctrl-C, by sandbox.c's watchdog, with a message that says where, exit 2
# (130 for Ctrl-C), the TAP verdict under `ehalab test`, and no temporary
# file left; errors in finalizers fail the run; a simulation started inside
# another one's callback is refused; error values that are tables keep their
# position; numeric options that would round to "no limit" are refused; a
# discrete controller's sample count is bounded before anything is
# allocated.  Bounds on wall time are generous (a slow machine must pass).
. "$(dirname "$0")/lib.sh"
cp "$TOP/tests/lua/act.lua" "$T/"
cd "$T" || exit 1

# stuck NAME OPTIONS NEEDLE... < script: ends with exit 2 within 15 s
# (limit 1 s + the watchdog's 2 s grace), every NEEDLE on stderr
stuck() {
	local name=$1 opts=$2
	shift 2
	cat > "$name.lua"
	local t0=$SECONDS
	# shellcheck disable=SC2086
	run timeout 60 "$EHALAB" $opts run "$name.lua"
	local took=$((SECONDS - t0))
	is "$RC" 2 "$name: stopped with exit 2"
	for needle in "$@"; do
		like "$ERR" "$needle" "$name: stderr says '$needle'"
	done
	unlike "$OUT" "escaped" "$name: the script did not carry on"
	[ "$took" -le 15 ]; ok $? "$name: stopped within 15 s (took ${took} s)"
}

C_MSG="time limit of 1 s exceeded (--time-limit) inside a C function"

stuck pattern "--time-limit 1" "$C_MSG (string.find)" "cannot be interrupted" <<'LUA'
print(string.find(("a"):rep(60), ("a-"):rep(12) .. "b"))
print("escaped")
LUA
stuck pattern_method_pcall "--time-limit 1" "$C_MSG (string.match)" <<'LUA'
local s = ("a"):rep(60)
print(pcall(s.match, s, ("a-"):rep(12) .. "b"))
print("escaped")
LUA
stuck pattern_gmatch "--time-limit 1" "$C_MSG (the iterator of string.gmatch)" <<'LUA'
for m in ("a"):rep(60):gmatch(("a-"):rep(12) .. "b") do print(m) end
print("escaped")
LUA
stuck pattern_gsub "--time-limit 1" "$C_MSG (string.gsub)" <<'LUA'
print((("a"):rep(60)):gsub(("a-"):rep(12) .. "b", "x"))
print("escaped")
LUA
stuck gc_loop_collect "--time-limit 1" "$C_MSG (collectgarbage)" <<'LUA'
setmetatable({}, { __gc = function() while true do end end })
collectgarbage()
print("escaped")
LUA
stuck gc_loop_at_exit "--time-limit 1" "a __gc finalizer at the end of the script ran past its time" <<'LUA'
keep = setmetatable({}, { __gc = function() while true do end end })
LUA
# the finalizers' budget at close is short even with a long time limit
stuck gc_loop_at_exit_long_limit "--time-limit 600" "a __gc finalizer at the end of the script" <<'LUA'
keep = setmetatable({}, { __gc = function() while true do end end })
LUA
# a stuck law inside a simulation is Lua: the hook stops it, no hard stop
stuck law_loop "--time-limit 1" "script stopped: time limit of 1 s exceeded (--time-limit)" <<'LUA'
local eha = require "ehalab"
local act = require "act" { actuator = { control = eha.control.lua { sample_rate = "1 kHz",
  flow_gain = "5.33e-3 m2/s", law = function(t, m) while true do end end } } }
print(pcall(act.step, act, { to = "1 mm", duration = "0.1 s" }))
print("escaped")
LUA
stuck command_loop "--time-limit 1" "script stopped: time limit of 1 s exceeded (--time-limit)" <<'LUA'
local act = require "act" ()
print(pcall(act.run, act, { command = function(t) while true do end end, duration = "0.1 s" }))
print("escaped")
LUA

# under `ehalab test`: the TAP verdict and the plan are still printed
cat > stuck_test.lua <<'LUA'
local test = require "ehalab.test"
test.procedure("pattern", function(t) string.find(("a"):rep(60), ("a-"):rep(12) .. "b") end)
LUA
run timeout 60 "$EHALAB" --time-limit 1 test stuck_test.lua
is "$RC" 2 "test: a stuck C function gives exit 2"
like "$OUT" "not ok 1 - stuck_test.lua: the script failed" "test: a 'not ok' line"
like "$OUT" "1..1" "test: the plan"
like "$OUT" "string.find" "test: the TAP comment names the function"

# Ctrl-C: once, the watchdog ends a stuck C function after the grace; twice, at once
cat > stuck_sig.lua <<'LUA'
local eha = require "ehalab"
assert(eha.write_text("started", "1"))
print(string.find(("a"):rep(60), ("a-"):rep(12) .. "b"))
print("escaped")
LUA
sigint() { # sigint NAME COUNT
	rm -rf "$T/sig"
	# not under timeout(1): it would get the signals, not ehalab
	"$EHALAB" --time-limit 0 --out "$T/sig" run stuck_sig.lua > "$T/$1.out" 2> "$T/$1.err" &
	local pid=$! i t0
	( sleep 60; kill -KILL "$pid" 2> /dev/null ) &
	local guard=$!
	for i in $(seq 1 300); do [ -e "$T/sig/started" ] && break; sleep 0.1; done
	sleep 0.3
	t0=$SECONDS
	kill -INT "$pid"
	if [ "$2" -gt 1 ]; then sleep 0.3; kill -INT "$pid"; fi
	wait "$pid"
	RC=$?
	TOOK=$((SECONDS - t0))
	kill "$guard" 2> /dev/null
}
sigint sigint_once 1
is "$RC" 130 "one SIGINT in a stuck C function: exit 130"
like "$(cat "$T/sigint_once.err")" "script stopped: interrupted inside a C function (string.find)" "... says where"
[ "$TOOK" -le 10 ]; ok $? "... within 10 s (took $TOOK s)"
sigint sigint_twice 2
is "$RC" 130 "two SIGINTs: exit 130"
like "$(cat "$T/sigint_twice.err")" "interrupted again: stopped at once" "... at once"
[ "$TOOK" -le 2 ]; ok $? "... without the grace (took $TOOK s)"
[ -z "$(find "$T/sig" -name '*.tmp.*')" ]; ok $? "no temporary file left"

# SIGTERM while files are being written: the process ends by the signal,
# and the temporary of the file being written is removed (most of the time
# of this script is spent writing, so each try hits a write)
cat > term.lua <<'LUA'
local eha = require "ehalab"
local s = ("x"):rep(1 << 24)
assert(eha.write_text("started", "1"))
for i = 1, 1e9 do eha.write_text("big.txt", s) end
LUA
left=0
for try in 1 2 3 4 5; do
	rm -rf "$T/term"
	"$EHALAB" --out "$T/term" run term.lua > /dev/null 2>&1 &
	pid=$!
	for i in $(seq 1 200); do [ -e "$T/term/started" ] && break; sleep 0.05; done
	sleep 0.$((RANDOM % 5 + 2))
	kill -TERM "$pid"
	wait "$pid"
	rc=$?
	[ -n "$(find "$T/term" -name '*.tmp.*')" ] && left=$((left + 1))
done
is "$rc" 143 "SIGTERM: the process ends by the signal (143)"
is "$left" 0 "SIGTERM in 5 tries: no temporary file left"

# errors in finalizers fail the run (Lua only warns of them)
cat > gc_error.lua <<'LUA'
setmetatable({}, { __gc = function() error("boom in gc") end })
collectgarbage()
print("after")
LUA
run timeout 60 "$EHALAB" run gc_error.lua
is "$RC" 2 "an error in __gc: exit 2"
like "$ERR" "error in __gc (gc_error.lua:1: boom in gc)" "... the error and its position on stderr"
like "$OUT" "after" "... the script itself goes on (Lua's semantics)"
cat > gc_error_close.lua <<'LUA'
keep = setmetatable({}, { __gc = function() error({}) end })
LUA
run timeout 60 "$EHALAB" run gc_error_close.lua
is "$RC" 2 "an error in __gc at lua_close: exit 2"
like "$ERR" "error in __gc" "... reported"
cat > gc_error_test.lua <<'LUA'
local test = require "ehalab.test"
test.procedure("p", function(t) t:near("C", "fine", 1, 1, 0.1) end)
keep = setmetatable({}, { __gc = function() error("late") end })
LUA
run timeout 60 "$EHALAB" test gc_error_test.lua
is "$RC" 2 "test: an error in __gc fails the file"
like "$OUT" "not ok 2 - gc_error_test.lua: the script failed" "test: ... with a 'not ok' line"
cat > warn.lua <<'LUA'
warn("@on")
warn("just ", "a warning")
print("after")
LUA
run timeout 60 "$EHALAB" run warn.lua
is "$RC" 0 "warn() is not an error"
like "$ERR" "warn.lua:2: warning: just a warning" "warn() shows on stderr with its line"

# a simulation inside another's callback is refused
cat > nested_command.lua <<'LUA'
local act = require "act" ()
local r, msg = act:run { command = function(t) act:step { to = "1 mm", duration = "0.01 s" }; return 0.001 end,
                         duration = "0.1 s" }
print("escaped", r, msg)
LUA
run timeout 60 "$EHALAB" run nested_command.lua
is "$RC" 2 "act:step inside a command function: exit 2"
like "$ERR" "nested_command.lua:2: act:step called inside a running simulation's command function" "... says so, with the line"
cat > nested_law.lua <<'LUA'
local eha = require "ehalab"
local act
act = require "act" { actuator = { control = eha.control.lua { sample_rate = "1 kHz", flow_gain = "5.33e-3 m2/s",
  law = function(t, m) act:run { command = 0.001, duration = "0.01 s" }; return 0 end } } }
print(act:step { to = "1 mm", duration = "0.1 s" })
LUA
run timeout 60 "$EHALAB" run nested_law.lua
is "$RC" 2 "act:run inside a control.lua law: exit 2"
like "$ERR" "act:run called inside a running simulation's control.lua law" "... says so"
cat > nested_after.lua <<'LUA'
local act = require "act" ()
assert(act:run { command = function(t) return 0.001 end, duration = "0.05 s" })
assert(act:step { to = "1 mm", duration = "0.05 s" })   -- after the run: allowed
print("fine")
LUA
run timeout 60 "$EHALAB" run nested_after.lua
is "$RC" 0 "a run after a run with a command function is allowed${ERR:+: $ERR}"

# error values that are tables keep the position where they were raised
cat > err_tostring.lua <<'LUA'
local e = setmetatable({}, { __tostring = function() return "custom failure" end })
local function f() error(e) end
f()
LUA
run timeout 60 "$EHALAB" run err_tostring.lua
is "$RC" 2 "an error object with __tostring: exit 2"
like "$ERR" "err_tostring.lua:2: custom failure" "... its text with its position"
like "$ERR" "stack traceback" "... and a traceback"
cat > err_table.lua <<'LUA'
local x = 1
error({ code = 3 })
LUA
run timeout 60 "$EHALAB" run err_table.lua
like "$ERR" "err_table.lua:2: (error object is a table value)" "a plain table error: its position"
cat > err_table_cmd.lua <<'LUA'
local act = require "act" ()
act:run { command = function(t) error(setmetatable({}, { __tostring = function() return "bad command" end })) end,
          duration = "0.1 s" }
LUA
run timeout 60 "$EHALAB" run err_table_cmd.lua
like "$ERR" "err_table_cmd.lua:2: bad command" "a table error in a command function: its text and position"

# numeric options: a positive value that would round to "no limit" is refused
for v in 1e-9 0.5 -1 nan inf 1e300 "" 12x; do
	run "$EHALAB" --memory-limit "$v" run nested_after.lua
	is "$RC" 2 "--memory-limit '$v' refused"
	like "$ERR" "--memory-limit needs 0 (no limit) or a number of MiB between 1 and 1048576, got '$v'" "... with the range"
done
for v in 1e-9 0.0001 -1 nan inf 1e8; do
	run "$EHALAB" --time-limit "$v" run nested_after.lua
	is "$RC" 2 "--time-limit '$v' refused"
	like "$ERR" "--time-limit needs 0 (no limit) or a number of seconds between 0.001 and 10000000" "... with the range"
done
run "$EHALAB" --out "" run nested_after.lua
is "$RC" 2 "--out '' refused"
like "$ERR" "--out needs a folder name" "... clearly"

# a controller sample count is bounded before the list is made (was 80 GB)
cat > rate.lua <<'LUA'
local eha = require "ehalab"
local act = require "act" { actuator = { control = eha.control.lua { sample_rate = "1e9 Hz",
  flow_gain = "5.33e-3 m2/s", law = function(t, m) return 0 end } } }
print(act:step { to = "1 mm", duration = "10 s" })
LUA
# without a memory limit the run's own bound holds
# (ulimit -v only without AddressSanitizer, whose shadow memory it forbids:
# before the fix the list was allocated and filled, a risk to the machine)
if grep -q __asan_init "$EHALAB" 2> /dev/null; then ULIMIT=""; else ULIMIT="ulimit -v 4000000;"; fi
run timeout 60 bash -c "$ULIMIT exec '$EHALAB' --memory-limit 0 run rate.lua"
is "$RC" 2 "sample_rate = 1e9 Hz over 10 s: exit 2"
like "$ERR" "control.lua: sample_rate = 1e+09 Hz over a 10 s run is 1e+10 controller samples; at most 2e+07" "... names the parameter, the count and the bound"
like "$ERR" "rate.lua:4:" "... at the script line"

# C memory sized by the script counts against --memory-limit
sed 's/1e9 Hz/1e6 Hz/' rate.lua > rate_1mhz.lua
run timeout 60 "$EHALAB" --memory-limit 64 run rate_1mhz.lua
is "$RC" 2 "1 MHz over 10 s under --memory-limit 64: exit 2"
like "$ERR" "run: the output times and the control.lua law's samples: 76 MiB of working memory would pass --memory-limit 64 MiB" "... the C lists are counted"
cat > sweep_design.lua <<'LUA'
local eha = require "ehalab"
local ps = {}
for k = 1, 60 do ps[k] = { name = "p" .. k, range = { 0, 1 } } end
eha.sweep { parameters = ps, design = "lhs", samples = 1e7, workers = 1, evaluate = function(v, i) return { y = 1 } end }
LUA
run timeout 60 bash -c "$ULIMIT exec '$EHALAB' --memory-limit 256 run sweep_design.lua"
is "$RC" 2 "a sweep design of 1e7 x 60 values under --memory-limit 256: exit 2"
like "$ERR" "sweep: 10000000 runs of 60 parameters need 4959 MiB, more than the 256 MiB --memory-limit leaves" "... before it is made"

# a sweep's worker stuck in C is killed by its parent at the limit; one
# evaluated in-process (workers = 1) by the watchdog
for w in 2 1; do
	cat > sweep_stuck_$w.lua <<LUA
local eha = require "ehalab"
eha.sweep { parameters = { { name = "x", values = { 1, 2, 3, 4 } } }, design = "list", workers = $w,
  evaluate = function(v, i) string.find(("a"):rep(60), ("a-"):rep(12) .. "b"); return { y = 1 } end }
print("escaped")
LUA
done
stuck_sweep() {
	local t0=$SECONDS
	run timeout 60 "$EHALAB" --time-limit 1 run "$1"
	TOOK=$((SECONDS - t0))
}
stuck_sweep sweep_stuck_2.lua
is "$RC" 2 "sweep, 2 workers stuck in C: exit 2"
like "$ERR" "time limit of 1 s exceeded (--time-limit) during a sweep" "... the parent reports the limit"
[ "$TOOK" -le 15 ]; ok $? "... within 15 s (took $TOOK s)"
sleep 0.5
[ -z "$(pgrep -f "run sweep_stuck_2.lua")" ]; ok $? "... no worker left running"
stuck_sweep sweep_stuck_1.lua
is "$RC" 2 "sweep in-process stuck in C: exit 2"
like "$ERR" "inside a C function (string.find)" "... the watchdog says where"

# a script or module that is not a regular file is refused, not waited on
# (opening a FIFO blocks in the kernel before any limit could act)
mkfifo fifo_mod.lua
echo 'require "fifo_mod"' > req_fifo.lua
run timeout 20 "$EHALAB" run req_fifo.lua
is "$RC" 2 "require of a FIFO: exit 2 (no hang)"
like "$ERR" "cannot read '$T/fifo_mod.lua': not a regular file" "... says why"
run timeout 20 "$EHALAB" run fifo_mod.lua
is "$RC" 2 "ehalab run FIFO: exit 2 (no hang)"
like "$ERR" "not a regular file" "... says why"
run timeout 20 "$EHALAB" run /dev/zero
is "$RC" 2 "ehalab run /dev/zero: exit 2 (no endless read)"
printf '#!/usr/bin/env ehalab\nlocal x = 1\nerror("line three")\n' > shebang.lua
run timeout 20 "$EHALAB" run shebang.lua
like "$ERR" "shebang.lua:3: line three" "a #! line is skipped and the lines still count"

# the workbench: a console line stuck in C ends the workbench with the
# message on the restored terminal (not a hang); one stuck in Lua is
# stopped and the console goes on
if command -v tmux > /dev/null 2>&1; then
	SOCK=ehalab-lh-$$
	tm() { tmux -L "$SOCK" -f /dev/null "$@"; }
	trap 'tm kill-server > /dev/null 2>&1; rm -rf "$T"' EXIT
	cp "$TOP/examples/frischemeier_eha_sm.lua" "$T/"
	tm new-session -d -s w -x 100 -y 30 "cd '$T' && env -u DISPLAY TERM=xterm-256color LANG=C.UTF-8 LC_ALL=C.UTF-8 \
		$EHALAB --time-limit 1 --out '$T/wout' tui frischemeier_eha_sm.lua; echo EXIT=\$? > '$T/w.exit'; echo RESTORED; exec sleep 600"
	screen_has() { # screen_has TEXT SECONDS
		local i
		for i in $(seq 1 $(($2 * 10))); do
			SCREEN=$(tm capture-pane -p -t w -S -60 2> /dev/null)
			case "$SCREEN" in *"$1"*) return 0 ;; esac
			sleep 0.1
		done
		return 1
	}
	screen_has "loaded frischemeier_eha_sm.lua" 20; ok $? "workbench: loaded"
	tm send-keys -t w 5
	screen_has "Console" 5
	tm send-keys -t w -l 'while true do end'
	tm send-keys -t w Enter
	screen_has "script stopped: time limit of 1 s exceeded (--time-limit)" 10; ok $? "workbench: a Lua loop in the console is stopped"
	tm send-keys -t w -l '6*7'
	tm send-keys -t w Enter
	screen_has "42" 5; ok $? "workbench: ... and the console goes on"
	tm send-keys -t w -l 'string.find(("a"):rep(60), ("a-"):rep(12) .. "b")'
	tm send-keys -t w Enter
	screen_has "RESTORED" 15; ok $? "workbench: a console line stuck in C ends the workbench (no hang)"
	like "$SCREEN" "inside a C function (string.find)" "workbench: ... the message names the function"
	like "$SCREEN" "the workbench could not abandon the action" "workbench: ... and says what happened"
	is "$(cat "$T/w.exit" 2> /dev/null)" "EXIT=2" "workbench: ... exit 2"
	tm kill-server > /dev/null 2>&1
else
	ok 0 "# skip no tmux"
fi

done_testing
