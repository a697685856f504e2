#!/bin/bash
# tests/tui_params.t -- the Parameters and Console screens driven through
# tmux (a private server, a detached session of a fixed size, send-keys and
# capture-pane polled with a timeout instead of sleeps).
#
# On Frischemeier's EHA-SM: run the step, edit the cylinder area to 45 cm2
# (a wrong unit first: refused with the reason, the value unchanged), re-run
# and find the previous run overlaid on the Step screen; in the Console
# evaluate 1+1, act.architecture and an error that stays on screen; q exits 0.
. "$(dirname "$0")/lib.sh"

if ! command -v tmux > /dev/null 2>&1; then
	echo "ok 1 # skip no tmux (the workbench tests need it)"
	echo "1..1"
	exit 0
fi

SOCK=ehalab-params-$$
tm() { tmux -L "$SOCK" -f /dev/null "$@"; }
trap 'tm kill-server > /dev/null 2>&1; rm -f "${TMUX_TMPDIR:-/tmp}/tmux-$(id -u)/$SOCK"; rm -rf "$T"' EXIT
S=p

# the workbench in a 120x36 pane; its exit status goes to $T/exit
tm new-session -d -s "$S" -x 120 -y 36 \
	"cd '$T' && env -u DISPLAY -u WAYLAND_DISPLAY TERM=xterm-256color LANG=C.UTF-8 LC_ALL=C.UTF-8 \
	 '$EHALAB' --out '$T/out' tui '$TOP/examples/frischemeier_eha_sm.lua'; echo \$? > '$T/exit'; exec sleep 600"

# wait_for TEXT [SECONDS]: capture every 0.1 s until TEXT is on the screen
# (SCREEN holds the last capture); 1 on timeout
wait_for() {
	local want=$1 limit=${2:-15} i=0
	while [ "$i" -lt $((limit * 10)) ]; do
		SCREEN=$(tm capture-pane -p -t "$S" 2>/dev/null)
		case "$SCREEN" in *"$want"*) return 0 ;; esac
		sleep 0.1
		i=$((i + 1))
	done
	return 1
}
# a line of the screen that is exactly TEXT (trailing blanks ignored)
has_line() {
	printf '%s\n' "$SCREEN" | sed 's/[[:space:]]*$//' | grep -qxF -- "$1"
}
wait_line() { # wait_line TEXT [SECONDS]
	local limit=${2:-15} i=0
	while [ "$i" -lt $((limit * 10)) ]; do
		SCREEN=$(tm capture-pane -p -t "$S" 2>/dev/null)
		has_line "$1" && return 0
		sleep 0.1
		i=$((i + 1))
	done
	return 1
}
keys() { tm send-keys -t "$S" "$@"; }
type_text() { tm send-keys -t "$S" -l -- "$1"; }
show() { printf '%s\n' "$SCREEN" | sed 's/^/#   /'; }

wait_for "loaded " 20; ok $? "the workbench opens on the example" || show

# a first run: the one the edited run is compared with
keys r
wait_for "run done" 30; ok $? "r runs the step" || show

# ---- Parameters
keys 4
wait_for "Parameters of actuator"; ok $? "key 4 shows the Parameters screen" || show
like "$SCREEN" "component          parameter" "the browser has component and parameter columns"
like "$SCREEN" "fluid.bulk_modulus (fluid) = 1200 MPa" "the selected row's value with its unit"
like "$SCREEN" "range > 0 Pa" "... and its range"
# Down, one row at a time: each press waits for the screen to change, so
# that the selection cannot run past the row
found=1
SCREEN=$(tm capture-pane -p -t "$S")
for i in $(seq 1 80); do
	before=$SCREEN
	keys Down
	j=0
	while [ "$j" -lt 50 ]; do
		SCREEN=$(tm capture-pane -p -t "$S")
		[ "$SCREEN" != "$before" ] && break
		sleep 0.05
		j=$((j + 1))
	done
	case "$SCREEN" in *"cylinder.area (cylinder)"*) found=0; break ;; esac
done
ok $found "Down moves to the cylinder area" || show
like "$SCREEN" "cylinder.area (cylinder) = 49.2754 cm^2   range > 0 m^2" "its value (102 kN / 20.7 MPa) and range"
like "$SCREEN" "piston area of side A" "... and its doc"

# a wrong unit: refused, the reason shown, nothing changed
keys Enter
wait_for "Enter applies, Esc cancels"; ok $? "Enter opens the input line" || show
type_text "45 cm"
keys Enter
wait_for "refused:"; ok $? "45 cm is refused" || show
like "$SCREEN" "cylinder: parameter 'area': '45 cm' is a length" "the status line gives the reason"
like "$SCREEN" "now 49.2754 cm^2" "the value is unchanged"
keys Escape
wait_for "edit cancelled"; ok $? "Esc cancels the edit" || show
like "$SCREEN" "area                  49.2754 cm^2" "the list still shows 49.2754 cm^2"

# out of range: refused
keys Enter
wait_for "Enter applies, Esc cancels"
type_text "-5 cm2"
keys Enter
wait_for "refused:"; ok $? "-5 cm2 is refused" || show
like "$SCREEN" "out of range" "... as out of range"
keys Escape
wait_for "edit cancelled"

# the edit
keys Enter
wait_for "Enter applies, Esc cancels"
type_text "45 cm2"
keys Enter
wait_for "cylinder.area = 45 cm^2; r re-runs"; ok $? "45 cm2 is applied" || show
like "$SCREEN" "area                  45 cm^2  *" "the list shows the new value, marked edited"
before=$SCREEN
keys Down
wait_for "cylinder.area_b (cylinder) = 45 cm^2"; ok $? "area_b follows (a symmetric cylinder)" || show

# re-run: the Step screen overlays the previous run
keys r
wait_for "run done" 30; ok $? "r re-runs after the edit" || show
keys 1
wait_for "previous"; ok $? "the Step screen has a legend entry for the previous run" || show
# the metrics panel may come a frame after the legend (a capture can fall between): wait for it too
wait_for "Previous run"; ok $? "... and the previous run's metrics" || show

# ---- Console
keys 5
wait_for "Console  Lua"; ok $? "key 5 shows the Console" || show
like "$SCREEN" "in scope: actuator, damped; act = actuator" "the actuators are in scope"
type_text "1+1"
keys Enter
wait_line "2"; ok $? "1+1 -> 2" || show
type_text "act.architecture"
keys Enter
wait_line "fpvs"; ok $? "act.architecture -> fpvs" || show
type_text "act:spec().cylinder.area * 1e4"
keys Enter
wait_line "45.0"; ok $? "the edited actuator is act (area 45 cm2)" || show
type_text "nosuch.field"
keys Enter
wait_for "attempt to index a nil value (global 'nosuch')"; ok $? "an error is shown" || show
type_text "6*7"
keys Enter
wait_line "42"; ok $? "the console goes on after the error" || show
like "$SCREEN" "console:1: attempt to index a nil value (global 'nosuch')" "the error stays on screen"
type_text "print('a', 'b')"
keys Enter
wait_line "a       b"; ok $? "print() output goes to the console" || show
keys Up Up
wait_line "> 6*7"; ok $? "Up recalls the history" || show
keys C-u
type_text "x = ="
keys Enter
wait_for "unexpected symbol near '='"; ok $? "a syntax error is shown" || show
# line editing: Ctrl-A (Home), Ctrl-D (Delete), Ctrl-E (End), Left,
# Backspace -- the control keys, because the escape sequences tmux sends
# for Home/End/Delete depend on terminfo entries the test does not control
type_text "2+3"
keys C-a C-d
type_text "4"
keys C-e Left BSpace
type_text "*"
keys Enter
wait_line "12"; ok $? "line editing: '2+3' became '4*3'" || show

# q leaves the prompt first, then quits
keys Escape
wait_for "left the prompt"; ok $? "Esc leaves the prompt" || show
# a smaller terminal: both screens reflow
tm resize-window -t "$S" -x 64 -y 18 2> /dev/null || tm resize-pane -t "$S" -x 64 -y 18
keys 4
wait_for "Parameters of actuator"; ok $? "the Parameters screen in 64x18" || show
like "$SCREEN" "cylinder.area_b (cylinder) = 45 cm^2" "... still shows the selected row"
wide=$(printf '%s\n' "$SCREEN" | awk 'length($0) > 64' | wc -l)
is "$wide" "0" "... and no line is wider than the terminal"
keys 5
wait_for "Console  Lua"; ok $? "the Console in 64x18" || show
like "$SCREEN" "(prompt left: Enter or i returns" "... with the prompt left"
keys q
i=0
while [ ! -s "$T/exit" ] && [ "$i" -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
is "$(cat "$T/exit" 2> /dev/null)" "0" "q exits with status 0"
done_testing
