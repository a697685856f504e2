#!/bin/bash
# The Power and Operating points screens of the workbench, driven through a
# private tmux server (tmux's regress/ style): open the Frischemeier EHA-SM
# example, run its step test, and read what each screen shows from
# capture-pane -- the chain's terms with watts and percent, the time cursor,
# the axes of both planes, the motor's limits and the operating points the
# script states (its requirement table gives OP0 = F_stall, OP1 = F_1 at v_1).
. "$(dirname "$0")/lib.sh"

if ! command -v tmux >/dev/null 2>&1; then
	echo "1..0 # SKIP tmux is not installed"
	exit 0
fi

SOCK="ehalab-screens-$$"
tm() { tmux -L "$SOCK" -f /dev/null "$@"; }
trap 'tm kill-server 2>/dev/null; rm -rf "$T"' EXIT

# screen: the pane's text now
screen() { tm capture-pane -p -t w 2>/dev/null; }
# wait_for TEXT [SECONDS]: poll the pane until it shows TEXT; 0 when it did
wait_for() {
	local want=$1 limit=${2:-15} i=0
	while [ "$i" -lt $((limit * 10)) ]; do
		case "$(screen)" in *"$want"*) return 0 ;; esac
		sleep 0.1
		i=$((i + 1))
	done
	return 1
}

cd "$TOP" || exit 1
tm new-session -d -s w -x 160 -y 50 \
	"LANG=C.UTF-8 LC_ALL=C.UTF-8 '$EHALAB' --out '$T' tui examples/frischemeier_eha_sm.lua; echo \"EXIT=\$?\"; sleep 30"
wait_for "Step" 10; ok $? "the workbench opens on the example"

# the Power screen before a run says how to get one
tm send-keys -t w 2
wait_for "no run yet" 5; ok $? "Power: before a run it says to press r"

# run, then the Power screen
tm send-keys -t w r
wait_for "run done" 30; ok $? "the step test runs to its end"
tm send-keys -t w 2
wait_for "Power flow" 5; ok $? "2 shows the Power screen"
S=$(screen)
for term in electrical motor_copper pump_leakage load; do
	like "$S" "$term" "Power: the term $term is shown"
done
like "$S" "-- drive: in" "Power: the drive stage with its in and out"
like "$S" "-- pump: in" "Power: the pump stage"
like "$S" "-- cylinder: in" "Power: the cylinder stage"
like "$S" "balance residual" "Power: the balance residual line"
like "$S" "(end)" "Power: the time cursor starts at the end of the run"
line=$(printf '%s\n' "$S" | grep 'motor_copper' | head -1)
printf '%s' "$line" | grep -Eq '[0-9]+\.[0-9]+ [mk]?W +-?[0-9]+\.[0-9] %'; ok $? "Power: motor_copper in W and in % ($line)"
line=$(printf '%s\n' "$S" | grep 'electrical' | head -1)
printf '%s' "$line" | grep -Eq '100\.0 %'; ok $? "Power: the electrical input is 100 % of the input"
like "$S" "instantaneous at 1.000 s" "Power: the bars show the instantaneous power at the end"

# i toggles the emphasis, Left moves the cursor into the run, End back
tm send-keys -t w i
wait_for "average over 0 .. 1.000 s" 5; ok $? "Power: i puts the average in the bars"
tm send-keys -t w i
wait_for "instantaneous at 1.000 s" 5; ok $? "Power: i again: instantaneous"
for k in 1 2 3 4 5 6 7 8 9 10; do tm send-keys -t w Left; done
wait_for "instantaneous at 0.900 s" 5; ok $? "Power: ten Left presses: 0.900 s (1 % steps)"
tm send-keys -t w Home
wait_for "instantaneous at 0.000 s" 5; ok $? "Power: Home: the start"
tm send-keys -t w End
wait_for "(end)" 5; ok $? "Power: End: the end again"

# the Operating points screen
tm send-keys -t w 3
wait_for "rpm" 5; ok $? "3 shows the Operating points screen"
S=$(screen)
like "$S" "N m" "Operating points: the torque axis in N m"
like "$S" "rpm" "Operating points: the speed axis in rpm"
like "$S" "kN" "Operating points: the force axis in kN"
like "$S" "mm/s" "Operating points: the velocity axis in mm/s"
like "$S" "motor.dc: peak 13.2 N m" "Operating points: the DC motor's peak torque k_m i_max = 0.22 x 60"
like "$S" "continuous: not rated" "Operating points: no continuous curve is invented"
like "$S" "trajectory" "Operating points: the trajectory in the legend"
like "$S" "peak limit" "Operating points: the peak limit curve in the legend"
if printf '%s' "$S" | grep -q 'requirement: OP0'; then
	n0=$(printf '%s\n' "$S" | grep -o 'OP0' | wc -l)
	[ "$n0" -ge 3 ]; ok $? "Operating points: OP0 named and marked in both planes ($n0)"
	like "$S" "OP1 48.75 kN at 80 mm/s" "Operating points: OP1 of the script's requirement"
	like "$S" "requirement" "Operating points: the requirement envelope"
else
	unlike "$S" "OP0" "Operating points: no requirement stated, no markers"
	like "$S" "no operating points stated" "Operating points: says that none are stated"
fi

# g: both planes to gnuplot (a PNG under --out without a display)
if command -v gnuplot >/dev/null 2>&1; then
	tm send-keys -t w g
	wait_for "ehalab-operating-points-1.png" 15; ok $? "Operating points: g writes the plot and says where"
	[ "$(head -c 4 "$T/ehalab-operating-points-1.png" 2>/dev/null | tail -c 3)" = PNG ]; ok $? "... a PNG file"
	tm send-keys -t w 2
	wait_for "Power flow" 5
	tm send-keys -t w g
	wait_for "ehalab-power-1.png" 15; ok $? "Power: g writes the power terms over time"
	[ "$(head -c 4 "$T/ehalab-power-1.png" 2>/dev/null | tail -c 3)" = PNG ]; ok $? "... a PNG file"
	tm send-keys -t w 3
	wait_for "rpm" 5
else
	ok 0 "# skip gnuplot is not installed"
fi

# a narrow terminal stacks the planes
tm resize-window -t w -x 90 -y 50
sleep 0.5
wait_for "mm/s" 5; ok $? "Operating points at 90 columns: both planes still drawn"
S=$(screen)
like "$S" "rpm" "Operating points at 90 columns: the motor plane"

# quit: the process exits 0
tm send-keys -t w q
wait_for "EXIT=" 10; ok $? "q quits"
like "$(screen)" "EXIT=0" "the workbench exits 0"
done_testing
