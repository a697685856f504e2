#!/bin/bash
# tests/tui.t -- the workbench driven through tmux (a private server, a
# detached session of a fixed size): send-keys, capture-pane, and what the
# screen shows.  The binary is $EHALAB, so `make check SAN=1` runs the same
# sessions under AddressSanitizer.
#
# The actuator is Frischemeier's EHA-SM (examples/frischemeier_eha_sm.lua)
# with a stated step requirement: 10 mm in 1 s, settled within 0.35 s into
# 2 % of the step.  Its metrics must be those `ehalab run` gives for the same
# step, to the digits the Step screen prints.
. "$(dirname "$0")/lib.sh"

if ! command -v tmux > /dev/null 2>&1; then
	echo "ok 1 # skip no tmux (the workbench tests need it)"
	echo "1..1"
	exit 0
fi

SOCK=ehalab-test-$$
tm() { tmux -L "$SOCK" -f /dev/null "$@"; }
trap 'tm kill-server > /dev/null 2>&1; rm -rf "$T"' EXIT

cp "$TOP/examples/frischemeier_eha_sm.lua" "$T/"
cat > "$T/req.lua" <<'LUA'
local M = require "frischemeier_eha_sm"
return { actuator = M.actuator, damped = M.damped,
  requirements = { step = { to = "10 mm", duration = "1 s", settling = "0.35 s", band = 0.02 } } }
LUA
cat > "$T/ref.lua" <<'LUA'
local M = require "frischemeier_eha_sm"
local r = assert(M.actuator:step { to = "10 mm", duration = "1 s", settling = 0.02 })
local m = r.metrics
print(string.format("%.3f %.2f %.3f %.4f", m.rise_time, m.overshoot, m.settling_time, 1e3 * m.steady_state_error))
LUA
printf 'local x = \n' > "$T/bad.lua"

# start NAME WIDTH HEIGHT ENV... -- ARGS...: the workbench in a new session;
# when it ends, its status goes to $T/NAME.exit and the pane shows RESTORED
start() {
	local name=$1 w=$2 h=$3
	shift 3
	local envs=""
	while [ "$1" != "--" ]; do envs="$envs $1"; shift; done
	shift
	tm new-session -d -s "$name" -x "$w" -y "$h" \
		"cd '$T' && sh -c 'echo \$\$ > $name.pid; exec env -u DISPLAY -u WAYLAND_DISPLAY TERM=xterm-256color LANG=C.UTF-8 LC_ALL=C.UTF-8 $envs $EHALAB --out $T/out $*'; echo EXIT=\$? > '$T/$name.exit'; clear; echo RESTORED; exec sleep 600"
}

# wait_for NAME TEXT [SECONDS]: capture every 0.1 s until TEXT is on the
# screen (SCREEN holds the last capture); 1 on timeout
wait_for() {
	local name=$1 want=$2 limit=${3:-10} i=0
	while [ "$i" -lt $((limit * 10)) ]; do
		SCREEN=$(tm capture-pane -p -t "$name" 2>/dev/null)
		case "$SCREEN" in *"$want"*) return 0 ;; esac
		sleep 0.1
		i=$((i + 1))
	done
	return 1
}
# wait_gone NAME TEXT [SECONDS]: until TEXT has left the screen
wait_gone() {
	local name=$1 gone=$2 limit=${3:-10} i=0
	while [ "$i" -lt $((limit * 10)) ]; do
		SCREEN=$(tm capture-pane -p -t "$name" 2>/dev/null)
		case "$SCREEN" in *"$gone"*) ;; *) return 0 ;; esac
		sleep 0.1
		i=$((i + 1))
	done
	return 1
}
wait_file() { # wait_file PATH [SECONDS]
	local i=0
	while [ "$i" -lt $((${2:-10} * 10)) ]; do
		[ -s "$1" ] && return 0
		sleep 0.1
		i=$((i + 1))
	done
	return 1
}
show() { printf '%s\n' "$SCREEN" | sed 's/^/#   | /' | head -45; }
check() { # check NAME TEXT DESCRIPTION: TEXT appears (within 10 s)
	wait_for "$1" "$2"; local rc=$?
	ok $rc "$3"
	[ $rc -ne 0 ] && show
	return $rc
}
# the number after LABEL on the screen ("settling time   0.291 s" -> 0.291)
metric() { printf '%s\n' "$SCREEN" | sed -n "s/.*$1 *\([-0-9.][0-9.]*\) .*/\1/p" | head -1; }
# 1-based column of TEXT in the line that holds it
column_of() { printf '%s\n' "$SCREEN" | awk -v s="$1" 'index($0, s) { print index($0, s); exit }'; }

# ------------------------------------------------- the reference metrics
run "$EHALAB" run "$T/ref.lua"
ok $RC "ehalab run gives the reference metrics of the step"
read -r ref_rise ref_os ref_settle ref_sse <<EOF
$OUT
EOF

# -------------------------------------------------------- the Step screen
start w 120 40 -- tui req.lua
check w "Step response: actuator" "the workbench opens on the Step screen"
check w "loaded req.lua: 2 actuators" "the status line says what was loaded"
like "$SCREEN" "x [mm]" "the position axis is labelled x [mm]"
like "$SCREEN" "t [s]" "the time axis is labelled t [s]"
like "$SCREEN" " Step | actuator | no run yet" "the status line: screen, actuator, run state"
like "$SCREEN" "requirement" "the requirement band is in the legend"
like "$SCREEN" "settling <= 0.350 s" "the settling requirement is listed"
[ "$(column_of Metrics)" = 87 ]; ok $? "120 columns: the metrics panel starts at column 87"

tm send-keys -t w r
check w "running t = " "r starts a run, shown live in the status line"
check w "| done |" "the run finishes"
check w "steps," "the status line shows the solver statistics"
like "$SCREEN" "events | wall" "... events and the wall time"
is "$(metric 'rise time')" "$ref_rise" "rise time as ehalab run gives it ($ref_rise s)"
is "$(metric 'overshoot')" "$ref_os" "overshoot as ehalab run gives it ($ref_os %)"
is "$(metric 'settling time')" "$ref_settle" "settling time as ehalab run gives it ($ref_settle s)"
is "$(metric 'steady-state')" "$ref_sse" "steady-state error as ehalab run gives it ($ref_sse mm)"
like "$SCREEN" "position" "the legend names the position"
like "$SCREEN" "command" "the legend names the command"

tm send-keys -t w r
sleep 0.3
check w "| done |" "a second run finishes"
like "$SCREEN" "previous" "the previous run is overlaid (legend 'previous')"
like "$SCREEN" "Previous run" "the panel lists the previous run's metrics"

# stop a run: slowest playback, start, stop
tm send-keys -t w - - - -
check w "playback speed 0.1x" "- slows the playback down to 0.1x"
tm send-keys -t w r
check w "running t = " "a slow run plays"
tm send-keys -t w x
check w "stopped at t = " "x stops the run, and the status line says when"
like "$SCREEN" "Metrics" "the partial result stays on the Step screen"
tm send-keys -t w + + +
check w "playback speed 1x" "+ speeds the playback up again"

# help overlay
tm send-keys -t w '?'
check w "Help: keys (Step screen)" "? opens the help overlay"
like "$SCREEN" "stop the run in progress" "... with the common keys"
like "$SCREEN" "Step screen:" "... and the screen's own keys"
tm send-keys -t w Space
wait_gone w "Help: keys"; ok $? "any key closes the help"

# every screen by its key, and Tab back round to Step
for k in "2 Power" "3 Operating points" "4 Parameters" "1 Step" "5 Console"; do
	key=${k%% *}
	name=${k#* }
	tm send-keys -t w "$key"
	check w " $name | actuator |" "key $key shows the $name screen"
done
# the Console's prompt takes the printable keys; Tab and the F keys still switch
tm send-keys -t w Tab
check w " Frequency | " "Tab from the Console goes to the Frequency screen"
tm send-keys -t w Tab
check w " Design | " "Tab from the Frequency screen goes to the Design screen"
tm send-keys -t w Tab
check w " Step | " "Tab from the Design screen, the last, goes round to the Step screen"
tm send-keys -t w Tab
check w " Power | " "Tab goes to the next screen"
tm send-keys -t w BTab
check w " Step | " "Shift-Tab goes back"
tm send-keys -t w F6
check w " Console | " "F6 shows the Console"
tm send-keys -t w F2
check w " Step | " "F2 shows the Step screen, also from the Console prompt"

# the plot goes to a PNG without a display
if command -v gnuplot > /dev/null 2>&1; then
	tm send-keys -t w g
	check w "plot written to $T/out/ehalab-step-1.png" "g writes the Step plot as a PNG and says where"
	[ "$(head -c 4 "$T/out/ehalab-step-1.png" 2>/dev/null | tail -c 3)" = PNG ]; ok $? "... a PNG file"
else
	ok 0 "# skip gnuplot is not installed"
fi

# resize: everything reflows
tm resize-window -t w -x 80 -y 24
check w "t [s]" "after a resize to 80x24 the Step screen is drawn again"
[ "$(column_of Metrics)" = 51 ]; ok $? "80 columns: the metrics panel moves to column 51"
is "$(printf '%s\n' "$SCREEN" | sed -n 23p | cut -c1-7)" " Step |" "24 rows: the status line is on row 23"
tm resize-window -t w -x 50 -y 12
check w "terminal too small: 50x12" "a 50x12 terminal shows the minimum size message"
like "$SCREEN" "60x16" "... with the minimum"
unlike "$SCREEN" "Step response" "... and nothing else"
tm resize-window -t w -x 120 -y 40
check w "Step response: actuator" "back at 120x40 the Step screen returns"

# quit
tm send-keys -t w q
wait_file "$T/w.exit"
is "$(cat "$T/w.exit" 2>/dev/null)" "EXIT=0" "q exits with status 0"
check w RESTORED "the terminal is restored (the shell writes to the normal screen)"
unlike "$SCREEN" "Step response" "... and the workbench's screen is gone"

# ---------------------------------------------------- a script that fails
start b 100 30 -- tui bad.lua
check b "bad.lua:" "a script with a syntax error: the message names the file and line"
like "$SCREEN" " Step | no actuator |" "... and the workbench keeps running"
tm send-keys -t b r
check b "no actuator to run" "r without an actuator says so"
tm send-keys -t b q
wait_file "$T/b.exit"
is "$(cat "$T/b.exit" 2>/dev/null)" "EXIT=0" "... and q still exits 0"

# ---------------------------------------------------- SIGTERM, NO_COLOR
start s 100 30 -- tui req.lua
check s "Step response" "a second workbench opens"
colours=$(tm capture-pane -p -e -t s | grep -c $'\e\[[0-9;]*3[0-7]m\|\e\[[0-9;]*38;5')
[ "$colours" -gt 0 ]; ok $? "colours are used by default"
kill -TERM "$(cat "$T/s.pid")"
wait_file "$T/s.exit"
is "$(cat "$T/s.exit" 2>/dev/null)" "EXIT=143" "SIGTERM ends the workbench (status 143)"
check s RESTORED "... and restores the terminal"

# a crash: the handler restores the terminal, then the signal kills as it would
start k 100 30 -- tui req.lua
check k "Step response" "a third workbench opens"
kill -SEGV "$(cat "$T/k.pid")"
wait_file "$T/k.exit"
case "$(cat "$T/k.exit" 2>/dev/null)" in EXIT=0 | EXIT=) ok 1 "SIGSEGV ends the workbench with a failure status" ;; *) ok 0 "SIGSEGV ends the workbench with a failure status ($(cat "$T/k.exit"))" ;; esac
check k RESTORED "... and the terminal is restored"

start n 100 30 NO_COLOR=1 -- tui req.lua
check n "Step response" "NO_COLOR: the workbench opens"
tm send-keys -t n r
check n "| done |" "NO_COLOR: a run completes"
colours=$(tm capture-pane -p -e -t n | grep -c $'\e\[[0-9;]*3[0-7]m\|\e\[[0-9;]*38;5')
is "$colours" 0 "NO_COLOR: no colour escape on the screen"
tm send-keys -t n q
wait_file "$T/n.exit"
is "$(cat "$T/n.exit" 2>/dev/null)" "EXIT=0" "NO_COLOR: q exits 0"

# ------------------------------------------ an ASCII terminal (no UTF-8)
start c 100 30 LANG=C LC_ALL=C -- tui req.lua
check c "Step response" "C locale: the workbench opens"
tm send-keys -t c r
check c "| done |" "C locale: a run completes"
like "$SCREEN" "*" "C locale: the position is drawn with ASCII glyphs"
unlike "$SCREEN" "⠉" "C locale: no braille cells"
tm send-keys -t c q
wait_file "$T/c.exit"
is "$(cat "$T/c.exit" 2>/dev/null)" "EXIT=0" "C locale: q exits 0"

# ------------------------------------------------ the default example
start d 100 30 -- 
check d "Step response: " "ehalab without a command opens the workbench on the default example"
check d "loaded " "... having loaded it"
tm send-keys -t d q
wait_file "$T/d.exit"
is "$(cat "$T/d.exit" 2>/dev/null)" "EXIT=0" "... and q exits 0"

run "$EHALAB" tui "$T/req.lua" < /dev/null
is "$RC" 2 "tui without a terminal exits 2"
like "$ERR" "needs a terminal" "... and says why"
done_testing
