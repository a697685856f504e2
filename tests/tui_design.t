#!/bin/bash
# tests/tui_design.t -- the Design screen (key 7) driven through a private
# tmux server, as tests/tui_band.t: a script that sizes Frischemeier's
# EHA-SM with eha.design (the requirement and the parts of
# examples/frischemeier_sizing.lua) and returns { actuator = d:actuator{...},
# design = d }.  At 80x24: the sheet with its values and units whole, the
# OP markers on both planes, the margins with their verdicts (NO_COLOR: the
# text marks); p_max edited to 25 MPa re-sizes the piston area to
# F0 / p_max and runs the step; a refused edit leaves the area and says why;
# a wider terminal adds the equation column; a script without a design says
# how to give one.
. "$(dirname "$0")/lib.sh"

if ! command -v tmux >/dev/null 2>&1; then
	echo "1..0 # SKIP tmux is not installed"
	exit 0
fi

SOCK="ehalab-design-$$"
tm() { tmux -L "$SOCK" -f /dev/null "$@"; }
trap 'tm kill-server 2>/dev/null; rm -rf "$T"' EXIT
W=w
screen() { tm capture-pane -p -t "$W" 2>/dev/null; }
# wait_for TEXT [SECONDS]: poll the pane until it shows TEXT (SCREEN: the last capture)
wait_for() {
	local want=$1 limit=${2:-15} i=0
	while [ "$i" -lt $((limit * 10)) ]; do
		SCREEN=$(screen)
		case "$SCREEN" in *"$want"*) return 0 ;; esac
		sleep 0.1
		i=$((i + 1))
	done
	return 1
}
# the screen's line that starts with TEXT after the gutter (trailing blanks cut)
line_of() { printf '%s\n' "$SCREEN" | sed 's/[[:space:]]*$//' | grep -m1 -E "^(e | {2})$1"; }
# row ROW-TEXT WANT NAME: the sheet's part of the line of ROW-TEXT (the charts
# follow it on the right, after a space) is exactly WANT
row() {
	local got
	got=$(line_of "$1")
	case "$got" in
	"$2" | "$2 "*) ok 0 "$3" ;;
	*) ok 1 "$3"; echo "#   got '$got', want '$2'" ;;
	esac
}
# a key, then wait until the screen changes (a selection cannot run ahead)
press() {
	local before
	before=$(screen)
	tm send-keys -t "$W" "$1"
	local i=0
	while [ "$i" -lt 50 ] && [ "$(screen)" = "$before" ]; do sleep 0.05; i=$((i + 1)); done
}
show() { printf '%s\n' "$SCREEN" | sed 's/^/#   /'; }

cat > "$T/designed.lua" <<'LUA'
-- Frischemeier 5.5 sized as an EHA-SM (examples/frischemeier_sizing.lua's requirement and parts)
local eha = require "ehalab"
local d = eha.design {
  architecture = "fpvs",
  requirements = { stall = "102 kN", op1 = { power = "3.9 kW", velocity = "80 mm/s" }, p_max = "20.7 MPa",
                   stroke = "0.1 m" },
  pump = { leak_speed = 0.02, leak_pressure_share = 0.05, eta_hm = 1 },
  motor = { speed_max = "10000 rpm", op1_speed = 0.9, bus_voltage = "270 V", emf_share = 0.85 },
}
local act = d:actuator {
  fluid = eha.fluid { bulk_modulus = "1.2e9 Pa" },
  cylinder = { dead_volume = "2e-5 m3", line_volume = "5e-5 m3",
               friction = eha.friction.coulomb { coulomb = "1 kN", breakaway = "1.5 kN", viscous = "5000 N*s/m" } },
  load = { mass = "1000 kg" },
  motor = { resistance = "0.08 Ohm", inductance = "0.4 mH", inertia = "3e-4 kg*m^2", viscous = "1e-5 N*m*s",
            friction = "0.02 N*m", breakaway = "0.04 N*m", t_pwm = "0.1 ms", eta_pwm = 0.97, i_max = "60 A" },
  pump = { inertia = "5e-5 kg*m^2", viscous = "2e-5 N*m*s", friction = "0.05 N*m" },
  relief = eha.valve.relief { p_open = "22 MPa", q_nom = "30 L/min" },
  check = eha.valve.check { k = 7.5e-7, p_crack = "0.2 bar" },
  reservoir = eha.reservoir { pressure = "5 bar" },
  control = function(dd) return eha.control.p { kp = 1, speed_gain = 15 * dd.area / dd.displacement } end,
}
return { actuator = act, design = d }
LUA
cd "$T" || exit 1
tm new-session -d -s w -x 80 -y 24 \
	"LANG=C.UTF-8 LC_ALL=C.UTF-8 NO_COLOR=1 '$EHALAB' --out '$T' tui designed.lua; echo \"EXIT=\$?\"; sleep 60"
wait_for "loaded designed.lua" 20; ok $? "the workbench opens on the designed actuator" || show
# a first run: the re-sized one is compared with it on the Step screen
tm send-keys -t w r
wait_for "run done" 30; ok $? "r runs the step of the designed actuator" || show

# ---- the sheet at 80x24
tm send-keys -t w 7
wait_for "piston area A" 5; ok $? "key 7 shows the Design screen with the sheet" || show
like "$SCREEN" " Design | actuator |" "the status line names the Design screen"
like "$SCREEN" "Design of actuator: EHA-SM (fpvs), sized by eha.design" "the title says what was sized"
# 28 rows (fpvs with a bus: the motor constant and the currents); 24 - 2 status - title, header,
# 4 margins and their title, the detail and the hint leave 13
like "$SCREEN" "[1-13 of 28]" "the title row says which rows of the sheet are shown"
# A = F0 / p_max = 102 kN / 20.7 MPa = 49.2754 cm^2, shown %.4g as d:text does
row 'piston area A' "  piston area A                   49.28 cm^2" "piston area A: 49.28 cm^2, value and unit whole"
# the widest unit and the longest quantity are not cut at 80 columns
row 'pump displacement V_g,max' "  pump displacement V_g,max       2.746 cm^3/rev" \
	"80x24: the displacement row keeps its value and its unit cm^3/rev"
row 'OP1 load F1' "e OP1 load F1 (with the damper)   48.75 kN" "the longest quantity whole, marked e (a requirement)"
row 'largest pressure p_max' "e largest pressure p_max           20.7 MPa" "p_max is a requirement row"
like "$SCREEN" "●OP0" "the OP0 marker is drawn"
# no op2 in the requirements: OP2 is OP1, one marker for both on each plane
n=$(printf '%s\n' "$SCREEN" | grep -oE '●OP1,2|OP1,2●' | wc -l)
[ "$n" -eq 2 ]; ok $? "OP1 = OP2 marked on both planes ($n)"
like "$SCREEN" "M [N m]" "the motor plane's torque axis"
like "$SCREEN" "n [rpm]" "... and its speed axis"
like "$SCREEN" "v [mm/s]" "the force-velocity plane"
# the margins (NO_COLOR: the verdict as text).  S_DC = 1 rates the motor at
# OP1 and OP0 exactly: 0 %, tight.  I0 = M0 / K_M = 41.28 A against 60 A: 60 / 41.28 - 1 = 45.4 %;
# p_L1 = F1 / A = 9.893 MPa against 20.7 MPa: 109.2 %
like "$SCREEN" "OP1,2 torque / continuous    +0.0 %  tight" "torque at OP1 on the continuous rating: tight"
like "$SCREEN" "OP0 current / i_max         +45.4 %  ok" "current holding F0 against i_max: ok"
like "$SCREEN" "OP1,2 pressure / p_max     +109.2 %  ok" "pressure at OP1 against p_max: ok"

# ---- a sized row is not edited
like "$SCREEN" "stall load F0 (OP0) = 102 kN   from requirement" "the detail line shows the selected row"
tm send-keys -t w End
wait_for "current holding F0 = " 5; ok $? "End selects the last row (the sheet scrolls)" || show
like "$SCREEN" "[16-28 of 28]" "... to its last 13 rows"
press e
wait_for "is sized" 5; ok $? "e on a sized row says it is sized and what to edit" || show
tm send-keys -t w Home
wait_for "stall load F0 (OP0) = " 5

# ---- p_max to 25 MPa: re-sized, rebuilt, run
for k in 1 2 3 4 5; do press Down; done
wait_for "largest pressure p_max = 20.7 MPa" 5; ok $? "Down five times: the p_max row" || show
press e
wait_for "now 20.7 MPa (bare number: MPa); Enter re-sizes, runs; Esc cancels; Up: value" 5
ok $? "e opens the input line, its hint in 80 columns, the unit said" || show
printf '%s\n' "$SCREEN" | sed 's/[[:space:]]*$//' | grep -qx 'largest pressure p_max ='
ok $? "... the empty line names the requirement"
tm send-keys -t w -l "25 MPa"
tm send-keys -t w Enter
wait_for "run done" 30; ok $? "Enter re-sizes and a run follows" || show
like "$SCREEN" "re-sized: A 40.8 cm^2; run done" "the status line: the new area, then the run"
# F0 / p_max = 102e3 / 25e6 = 4.08e-3 m^2 = 40.8 cm^2
row 'piston area A' "  piston area A                    40.8 cm^2" "piston area A: 40.8 cm^2 = 102 kN / 25 MPa"
row 'largest pressure p_max' "e largest pressure p_max             25 MPa" "p_max shows the edited 25 MPa"
# p_L1 = 48.75 kN / 40.8 cm^2 = 11.95 MPa, 25 / 11.95 - 1 = 109.2 % as before (both scale with p_max)
row 'load pressure at OP1' "  load pressure at OP1            11.95 MPa" "the load pressure follows the area"

# ---- a refused edit: OP1's load above the stall load
for k in 1 2 3 4; do press Up; done
wait_for "OP1 load F1 (with the damper) = 48.75 kN" 5; ok $? "Up four times: the OP1 load row" || show
press e
tm send-keys -t w -l "150 kN"
tm send-keys -t w Enter
# 150 kN / 40.8 cm^2 = 36.76 MPa
wait_for "OP1's load 150 kN (with the damper) needs 36.7647 MPa, above p_max = 25 MPa" 10
ok $? "the design's refusal in the status line" || show
like "$SCREEN" "refused, nothing changed" "the hint under the line says it was refused"
row 'piston area A' "  piston area A                    40.8 cm^2" "refused: the area is as it was"
row 'OP1 load F1' "e OP1 load F1 (with the damper)   48.75 kN" "refused: OP1's load is as it was"
tm send-keys -t w Escape
wait_for "edit cancelled" 5; ok $? "Esc closes the line" || show

# the Step screen overlays the run before the edit
tm send-keys -t w 1
wait_for "Step response" 5
like "$SCREEN" "previous" "the Step screen shows the previous run under the re-sized one"

# ---- wider: the equation column
tm send-keys -t w 7
tm resize-window -t w -x 150 -y 40
wait_for "A = F0 / p_max (section 3)" 5; ok $? "150 columns: the sheet shows where each value comes from" || show
like "$SCREEN" "eq 1: V_g = (A v1 + K_Lp p_L1) / (n1 (1 - K_Lin))" "... the displacement's equation whole"
like "$SCREEN" "41.28 of 60 A" "... and what each margin compares"

# q quits with 0
tm send-keys -t w q
wait_for "EXIT=" 10; ok $? "q quits"
like "$SCREEN" "EXIT=0" "the workbench exits 0"

# ---- a script without a design
cp "$TOP"/examples/frischemeier_eha_sm.lua "$T/"
W=plain
tm new-window -d -t w -n plain \
	"LANG=C.UTF-8 LC_ALL=C.UTF-8 NO_COLOR=1 '$EHALAB' --out '$T' tui frischemeier_eha_sm.lua; sleep 30"
wait_for "loaded frischemeier_eha_sm.lua" 20; ok $? "the plain example opens" || show
tm send-keys -t plain 7
wait_for "no design: the script returns { actuator = d:actuator{...}, design = d }" 5
ok $? "without a design the screen says how to give one" || show
like "$SCREEN" " Design | actuator |" "... on the Design screen"
unlike "$SCREEN" "margins" "... and shows nothing else"
done_testing
