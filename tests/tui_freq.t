#!/bin/bash
# The workbench's Frequency screen, driven through a private tmux server
# (as tests/tui_screens.t): open the Frischemeier EHA-SM example, show the
# screen (6), sweep (r) and read what it shows from capture-pane.
#
# The reference is act:bode with the screen's default settings, run here by
# `ehalab test` on a small script: 25 log-spaced frequencies 0.1-30 Hz at
# 2 % of x_max (x_max = half the 100 mm stroke: 1 mm, Frischemeier Fig. 8),
# around mid-stroke, act:bode's defaults otherwise.  The screen runs the
# same runs (each frequency is a sweep of that one frequency through
# eha_freq_response with the same options, bit for bit the same point), so
# its -3 dB bandwidth and -90 degree frequency differ from act:bode's only
# by the screen's rounding to 4 significant digits: the tolerance is 0.002
# Hz.  The verdict must be test.lua's t:bode_upper's (PASS or FAIL, and the
# worst frequency), and the eigenvalue table must hold act:linearize's
# hydraulic mode (the oscillatory mode the rod's velocity takes part in
# most, as examples/frischemeier_bode.lua picks it) with its frequency and
# damping as the table prints them.
#
# Also: Esc stops a sweep and keeps the points done; g sends both panels to
# gnuplot with a logarithmic x axis (EHALAB_GNUPLOT is a script that records
# its input); a narrow terminal; an actuator with a control.lua law (runs
# one frequency after the other, no linear model) whose law raises after
# 1.2 s of a run, so that the longer runs fail (shown as failed, the message
# in the status line, the verdict FAIL); no actuator loaded.
. "$(dirname "$0")/lib.sh"

if ! command -v tmux >/dev/null 2>&1; then
	echo "1..0 # SKIP tmux is not installed"
	exit 0
fi

SOCK="ehalab-freq-$$"
tm() { tmux -L "$SOCK" -f /dev/null "$@"; }
trap 'tm kill-server 2>/dev/null; rm -rf "$T"' EXIT

screen() { tm capture-pane -p -t "${1:-w}" 2>/dev/null; }
# wait_for TEXT [SECONDS] [WINDOW]: poll the pane until it shows TEXT
wait_for() {
	local want=$1 limit=${2:-15} win=${3:-w} i=0
	while [ "$i" -lt $((limit * 10)) ]; do
		case "$(screen "$win")" in *"$want"*) return 0 ;; esac
		sleep 0.1
		i=$((i + 1))
	done
	return 1
}
# near GOT WANT TOL NAME
near() {
	if awk -v g="$1" -v w="$2" -v t="$3" 'BEGIN { d = g - w; if (d < 0) d = -d; exit !(g != "" && d <= t) }'; then
		ok 0 "$4 ($1, act:bode $2, +- $3)"
	else
		ok 1 "$4"
		echo "#   got '$1', want $2 +- $3"
	fi
}

cd "$TOP" || exit 1

# ---------------------------------------------------------------- reference
mkdir -p "$T/ref" "$T/out"
cp examples/frischemeier_eha_sm.lua "$T/ref/"
cat > "$T/ref/ref.lua" <<'LUA'
local test = require "ehalab.test"
local sm = require "frischemeier_eha_sm"
local act = sm.actuator
local x_max = sm.requirement.stroke / 2
local b = assert(act:bode { frequencies = { from = "0.1 Hz", to = "30 Hz", n = 25 }, amplitude = 0.02 * x_max })
local lin = act:linearize { at = b.around, friction = "sliding" }
local hm
for _, e in ipairs(lin.eigen) do
  if e.im > 0 and e.participant == "v" and (hm == nil or e.f < hm.f) then hm = e end
end
print(string.format("BW %.17g", b.bandwidth))
print(string.format("F90 %.17g", b.f_phase90))
print(string.format("MODE %8.4g %7.4f", hm.f, hm.zeta))
test.procedure("the screen's bound", function(t)
  t:bode_upper("B", "upper bound", b, { corner = "4 Hz", slope = -12, level = 1 })
end)
LUA
REF=$(cd "$T/ref" && "$EHALAB" test ref.lua 2>&1)
BW=$(printf '%s\n' "$REF" | sed -n 's/^# BW //p')
F90=$(printf '%s\n' "$REF" | sed -n 's/^# F90 //p')
MODE=$(printf '%s\n' "$REF" | sed -n 's/^# MODE //p')
VERDICT=$(printf '%s\n' "$REF" | grep -q '^ok 1 - B:' && echo PASS || echo FAIL)
WORST=$(printf '%s\n' "$REF" | sed -n 's/.*worst at \([0-9.e+-]*\) Hz.*/\1/p')
[ -n "$BW" ] && [ -n "$MODE" ] && [ -n "$WORST" ]; ok $? "the reference: act:bode and act:linearize ran (bandwidth $BW Hz, $VERDICT at $WORST Hz)"

# the gnuplot that records its input and writes something where it is told to
cat > "$T/gnuplot" <<EOF
#!/bin/sh
cat > "$T/gnuplot.in"
# the output is gnuplot's stdout (the temporary file); a whole PNG: the signature ... IEND
grep -q '^set output\$' "$T/gnuplot.in" && printf '\211PNG\r\n\032\n\0\0\0\0IEND\256B\`\202'
exit 0
EOF
chmod +x "$T/gnuplot"

# ---------------------------------------------------------------- the screen
tm new-session -d -s w -x 160 -y 50 \
	"env -u DISPLAY -u WAYLAND_DISPLAY LANG=C.UTF-8 LC_ALL=C.UTF-8 EHALAB_GNUPLOT='$T/gnuplot' '$EHALAB' --out '$T/out' tui examples/frischemeier_eha_sm.lua; echo \"EXIT=\$?\"; sleep 30"
wait_for "Step" 10; ok $? "the workbench opens on the example"

tm send-keys -t w 6
wait_for "Frequency response: actuator" 5; ok $? "6 shows the Frequency screen"
S=$(screen)
like "$S" "no sweep yet" "before a sweep it says so (panel and status line)"
like "$S" " Frequency | actuator | no sweep yet (r sweeps)" "the status line names the screen and the sweep's state"
like "$S" "Modes (linear at 0 mm, sliding)" "the linear model's modes are there before a sweep"

# Esc during a sweep: it stops, the points done are kept (and only they)
tm send-keys -t w r
sleep 0.2
tm send-keys -t w Escape
wait_for "sweep stopped:" 10; ok $? "Esc stops the sweep"
S=$(screen)
kept=$(printf '%s\n' "$S" | sed -n 's/.*sweep stopped: \([0-9]*\) of 25 frequencies kept.*/\1/p' | head -1)
[ -n "$kept" ] && [ "$kept" -lt 25 ]; ok $? "... and says how many frequencies it kept (${kept:-none} of 25)"
rows_done=$(printf '%s\n' "$S" | grep -cE '^.*[ >] +[0-9.]+ +-?[0-9]+\.[0-9]{2} +-?[0-9]+\.[0-9] +[0-9]+\.[0-9]{2} +[01]\.[0-9]{5}')
rows_todo=$(printf '%s\n' "$S" | grep -cE '[ >] +[0-9.]+  \.\.\.$')
[ "$rows_done" -eq "${kept:-x}" ] && [ $((rows_done + rows_todo)) -eq 25 ]; ok $? "the table: $rows_done points with values, $rows_todo not run"

# the whole sweep
tm send-keys -t w r
wait_for "sweep done: 25 frequencies" 20; ok $? "r sweeps 25 frequencies to the end"
S=$(screen)
vline=$(printf '%s\n' "$S" | grep -oE '(PASS|FAIL)  worst [0-9.e+-]+ Hz: -?[0-9.e+-]+ dB, limit -?[0-9.e+-]+ dB' | head -1)
[ -n "$vline" ]; ok $? "the verdict line: ${vline:-missing}"
case "$vline" in "$VERDICT  worst $WORST Hz:"*) ok 0 "... the verdict and worst frequency of test.lua's bode_upper ($VERDICT at $WORST Hz)" ;;
	*) ok 1 "... the verdict and worst frequency of test.lua's bode_upper"; echo "#   want $VERDICT at $WORST Hz" ;; esac
bw=$(printf '%s\n' "$S" | sed -n 's/.*-3 dB bandwidth \([0-9.]*\) Hz.*/\1/p' | head -1)
near "$bw" "$BW" 0.002 "the -3 dB bandwidth is act:bode's"
f90=$(printf '%s\n' "$S" | sed -n 's/.*-90 deg  *\([0-9.]*\) Hz.*/\1/p' | head -1)
near "$f90" "$F90" 0.02 "the -90 degree frequency is act:bode's (4 digits of ${F90%%.*}.x Hz)"
like "$S" "25/25 done, 0 failed" "every frequency done, none failed"
like "$S" " Frequency | actuator | sweep done: 25/25, 0 failed, bound $VERDICT" "the status line: the sweep's state and verdict"
printf '%s\n' "$S" | grep -qE "^.*$MODE +[-0-9.e+]+ +(±|\+-)[0-9.e+]+ v *$"; ok $? "the modes table: the hydraulic mode '$MODE ... v' (act:linearize)"
printf '%s\n' "$S" | grep -qE ' !$'; ok $? "points with explained < 0.99 are flagged"
like "$S" "THD" "the points' THD column"
like "$S" "explained 0.9" "the selected point's explained share"

# g: gain and phase to gnuplot, log x
tm send-keys -t w g
wait_for "plot written to" 15; ok $? "g plots the Bode and says where"
[ -f "$T/gnuplot.in" ] && grep -q '^set logscale x' "$T/gnuplot.in"; ok $? "... the stream has 'set logscale x'"
grep -q '^set multiplot layout 2,1' "$T/gnuplot.in" 2>/dev/null; ok $? "... two panels: gain and phase"
grep -q "linespoints.*'sine dwell" "$T/gnuplot.in" 2>/dev/null; ok $? "... the sine dwell as points"
grep -q "'upper bound: +1 dB, -12 dB/decade from 4 Hz'" "$T/gnuplot.in" 2>/dev/null; ok $? "... the bound"
grep -q "'linearised at 0 mm (sliding)'" "$T/gnuplot.in" 2>/dev/null; ok $? "... the linear model's curve"
[ -f "$T/out/ehalab-frequency-1.png" ]; ok $? "... into --out/ehalab-frequency-1.png"

# e: the modes' table first; Down: the next point's detail
tm send-keys -t w e Down
wait_for "0.1268 Hz: THD" 5; ok $? "Down selects the next point and shows its detail"

# a narrow terminal: the plots and the summary, no tables
tm resize-window -t w -x 80 -y 40
sleep 0.5
wait_for "the points and modes tables from 96 columns" 5; ok $? "at 80 columns: the narrow layout"
S=$(screen)
printf '%s\n' "$S" | grep -qE "^$VERDICT  worst"; ok $? "... with the verdict"
like "$S" "-3 dB $(printf '%.4g' "$BW") Hz" "... and the bandwidth"
tm resize-window -t w -x 160 -y 50

tm send-keys -t w q
wait_for "EXIT=" 10; ok $? "q quits"
like "$(screen)" "EXIT=0" "the workbench exits 0"

# ------------------------------------------------- a control.lua law, failing
mkdir -p "$T/law"
cp examples/frischemeier_eha_sm.lua "$T/law/"
cat > "$T/law/law.lua" <<'LUA'
local eha = require "ehalab"
local sm = require "frischemeier_eha_sm"
local s = sm.actuator:spec()
s.control = eha.control.lua { sample_rate = "4 kHz", voltage_gain = s.control.voltage_gain,
  law = function(t, m)
    if t > 1.2 then error("the law refuses t > 1.2 s") end
    return m.x_ref - m.x
  end }
return { lua_law = eha.actuator(s) }
LUA
tm new-session -d -s l -x 160 -y 50 \
	"env -u DISPLAY LANG=C.UTF-8 LC_ALL=C.UTF-8 '$EHALAB' --out '$T/out' tui '$T/law/law.lua'; echo \"EXIT=\$?\"; sleep 30"
wait_for "Step" 10 l; ok $? "the workbench opens the control.lua actuator"
# 7 frequencies from 1 to 30 Hz (n n, f f): runs of 0.6 to 1.5 s
tm send-keys -t l 6 n n f f
wait_for "n 7 frequencies" 5 l; ok $? "n and f set the next sweep: 7 frequencies"
like "$(screen l)" "f 1-30 Hz" "... from 1 to 30 Hz"
like "$(screen l)" "no linear model: a control.lua law" "no linear model for a Lua law"
tm send-keys -t l r
wait_for "frequencies done, one by one (a Lua law" 10 l; ok $? "the Lua law's sweep runs one frequency after the other"
wait_for "sweep done, " 30 l; ok $? "... to the end"
S=$(screen l)
printf '%s\n' "$S" | grep -qE 'sweep done: 7/7, [1-6] failed, bound FAIL \| [0-9.]+ s, 1 worker'; ok $? "... on one worker, some failed"
like "$S" "failed: at " "the status line: the failure's message"
like "$S" "the law refuses t > 1.2 s" "... the law's own error"
printf '%s\n' "$S" | grep -qE '[ >] +[0-9.]+  failed'; ok $? "failed points are shown as failed in the table"
printf '%s\n' "$S" | grep -qE '[ >] +[0-9.]+ +-?[0-9]+\.[0-9]{2} '; ok $? "... and the others with their values"
printf '%s\n' "$S" | grep -qE 'FAIL  worst [0-9.]+ Hz: nan dB'; ok $? "a failed point fails the bound, as in test.lua"
tm send-keys -t l q
wait_for "EXIT=0" 10 l; ok $? "q quits (exit 0)"

# ------------------------------------------------------- no actuator loaded
printf 'return 1 +\n' > "$T/broken.lua"
tm new-session -d -s n -x 120 -y 40 \
	"LANG=C.UTF-8 LC_ALL=C.UTF-8 '$EHALAB' --out '$T/out' tui '$T/broken.lua'; echo \"EXIT=\$?\"; sleep 30"
wait_for "Step" 10 n
tm send-keys -t n 6
wait_for "no actuator loaded: l loads the script again" 5 n; ok $? "no actuator: the screen says so"
tm send-keys -t n r
wait_for "sweep: no actuator loaded" 5 n; ok $? "... and r says why it cannot sweep"
tm send-keys -t n q
wait_for "EXIT=0" 10 n; ok $? "q quits (exit 0)"
done_testing
