#!/bin/bash
# tests/input_hostile.t -- input that was silently accepted or answered
# unclearly (issue 12): NUL bytes in strings, subnormal and absurd values
# (refused, or warned about with the plausible range), integers that wrapped,
# option tables whose keys came through __index, 0-based indices, "bad
# argument #-1 to '?'", bare numbers as SI, "kNm"; and in the workbench:
# TERM unset or unknown, a German LC_NUMERIC, console lines over 240 bytes,
# a plausibility warning on the Parameters screen.
. "$(dirname "$0")/lib.sh"
cp "$TOP/tests/lua/act.lua" "$T/"
cd "$T" || exit 1

# bad NAME LINE NEEDLE... < script: exit 2, "NAME.lua:LINE:" and every NEEDLE in stderr
bad() {
	local name=$1 line=$2
	shift 2
	cat > "$name.lua"
	run timeout 60 "$EHALAB" --out "$T/out" run "$name.lua"
	is "$RC" 2 "$name: exit status 2 (script error)"
	like "$ERR" "$name.lua:$line:" "$name: the message points at $name.lua:$line"
	for needle in "$@"; do
		like "$ERR" "$needle" "$name: message has \"$needle\""
	done
	unlike "$ERR" "bad argument #-" "$name: no 'bad argument #-N' (a pseudo index)"
}

# good NAME NEEDLE... < script: exit 0 and every NEEDLE in stdout+stderr
good() {
	local name=$1
	shift
	cat > "$name.lua"
	run timeout 60 "$EHALAB" --out "$T/out" run "$name.lua"
	is "$RC" 0 "$name: exit status 0"
	[ "$RC" = 0 ] || printf '#   %s\n' "$(printf '%s' "$ERR" | head -c 400)"
	for needle in "$@"; do
		like "$OUT$ERR" "$needle" "$name: output has \"$needle\""
	done
}

# ---- 1. embedded NUL bytes: C would read only the part before it
bad nul_unit 2 "fluid: parameter 'bulk_modulus'" "NUL" <<'LUA'
local eha = require "ehalab"
local f = eha.fluid { bulk_modulus = "28 MPa\0junk kg" }
LUA
bad nul_key 2 "cylinder" "NUL" "area" <<'LUA'
local eha = require "ehalab"
local c = eha.cylinder { ["area\0junk"] = "23 cm2", stroke = "0.1 m" }
LUA
bad nul_kind 3 "NUL" <<'LUA'
local eha = require "ehalab"
local spec = (require "act")():spec()
local a = eha.actuator { motor = spec.motor, pump = spec.pump, cylinder = { kind = "cylinder\0x", area = "23 cm2", stroke = "0.1 m" }, load = spec.load, reservoir = spec.reservoir, control = spec.control }
LUA
bad nul_arch 3 "architecture" "NUL" <<'LUA'
local eha = require "ehalab"
local spec = (require "act")():spec()
local a = eha.actuator { architecture = "fpvs\0cva", motor = spec.motor, pump = spec.pump, cylinder = spec.cylinder, load = spec.load, reservoir = spec.reservoir, control = spec.control }
LUA
bad nul_units_parse 2 "units.parse" "NUL" <<'LUA'
local eha = require "ehalab"
print(eha.units.parse("1 m\0 kg"))
LUA
bad nul_units_to 2 "units.to" "NUL" <<'LUA'
local eha = require "ehalab"
print(eha.units.to(1, "mm\0junk"))
LUA
bad nul_mode 3 "run: 'mode'" "NUL" <<'LUA'
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
local r2 = act:run { mode = "position\0open", command = function(t) return 0 end, duration = "0.01 s" }
LUA
bad nul_map_unit 5 "units.speed" "NUL" <<'LUA'
local eha = require "ehalab"
local s, p = { 0, 200 }, { 0, 2.5e7 }
local fm = { speed = s, pressure = p, flow = { { 0, 0 }, { 1e-4, 1e-4 } }, units = { speed = "rad/s\0junk" } }
local tm = { speed = s, pressure = p, torque = { { 0, 10 }, { 0, 10 } } }
local pm = eha.pump.map { displacement = "9.94 cm3/rev", flow_map = fm, torque_map = tm }
LUA

# ---- 2. subnormal values are refused everywhere; absurd valid ones warned about
bad subnormal_area 2 "cylinder: parameter 'area'" "subnormal" <<'LUA'
local eha = require "ehalab"
local c = eha.cylinder { area = 5e-324, stroke = "0.1 m" }
LUA
bad subnormal_unit 2 "cylinder: parameter 'stroke'" "subnormal" <<'LUA'
local eha = require "ehalab"
local c = eha.cylinder { area = "23 cm2", stroke = "1e-310 m" }
LUA
bad subnormal_option 3 "duration" "subnormal" <<'LUA'
local act = require "act" ()
-- 4e-320 s: no duration at all, but "finite and > 0" let it through
local r = act:step { to = "1 mm", duration = 4e-320 }
LUA
good warn_bulk "warning: fluid: parameter 'bulk_modulus' = 1e-300 Pa" "plausible range 1e+08 .. 3e+09 Pa" \
	"warn_bulk.lua:2:" <<'LUA'
local eha = require "ehalab"
local f = eha.fluid { bulk_modulus = 1e-300 }
print("built", f.bulk_modulus)
LUA
like "$OUT" "built	1e-300" "warn_bulk: the value is used as given (a warning, not a refusal)"
good warn_stroke "warning: cylinder: parameter 'stroke' = 1e+300 m" "plausible range" <<'LUA'
local eha = require "ehalab"
local c = eha.cylinder { area = "23 cm2", stroke = 1e300, line_volume = "1e-3 m3" }
LUA
unlike "$ERR" "'x_min'" "warn_stroke: derived values (x_min) are not warned about"
good warn_density "fluid: parameter 'density' = 1.5e+09 kg/m^3" "500 .. 2500 kg/m^3" <<'LUA'
local eha = require "ehalab"
local f = eha.fluid { density = "1.5e9 kg/m^3" }
LUA
good warn_once "warning: fluid" <<'LUA'
local eha = require "ehalab"
for i = 1, 5 do local f = eha.fluid { bulk_modulus = "1.3 MPa" } end
LUA
is "$(printf '%s\n' "$ERR" | grep -c "warning: fluid")" 1 "warn_once: five identical constructions, one warning"
good no_warning_act <<'LUA'
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
print("ok")
LUA
unlike "$ERR" "warning" "no_warning_act: the tests' actuator draws no warning"

# ---- 3. integers: checked, never wrapped or rounded
bad plot_width 3 "plot: 'width'" "4294967936" "0 .. 10000" <<'LUA'
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
r:plot { "x", output = "w.png", width = 2^32 + 640 }
LUA
bad pole_pairs 4 "motor.pmsm: parameter 'pole_pairs'" "must be an integer" <<'LUA'
local eha = require "ehalab"
local ok, e = pcall(eha.motor.pmsm, {})
-- every other parameter missing does not matter: the count is refused first
local m = eha.motor.pmsm { pole_pairs = 4.5 }
LUA
bad count_string 2 "frequencies.n" "whole number" <<'LUA'
local act = require "act" ()
local b = act:bode { frequencies = { from = "1 Hz", to = "10 Hz", n = "5" }, amplitude = "1 mm" }
LUA

# ---- 4. option tables with __index (or __len) are refused, not half-read
bad meta_params 2 "cylinder" "metatable" "__index" <<'LUA'
local eha = require "ehalab"
local c = eha.cylinder(setmetatable({ stroke = "0.1 m" }, { __index = { area = "23 cm2", bogus = 1 } }))
LUA
bad meta_options 3 "step" "metatable" "__index" <<'LUA'
local act = require "act" ()
local opts = setmetatable({ to = "1 mm" }, { __index = { duration = "0.05 s", durashun = 1 } })
local r = act:step(opts)
LUA
bad meta_spec 3 "actuator" "metatable" <<'LUA'
local eha = require "ehalab"
local spec = (require "act")():spec()
local a = eha.actuator(setmetatable({}, { __index = spec }))
LUA
bad meta_len 4 "metatable" "__len" <<'LUA'
local eha = require "ehalab"
local s = setmetatable({ 0, 200 }, { __len = function() return 2000000 end })
local fm = { speed = s, pressure = { 0, 2.5e7 }, flow = { { 0, 0 }, { 1e-4, 1e-4 } } }
local pm = eha.pump.map { displacement = "9.94 cm3/rev", flow_map = fm, torque_map = fm }
LUA
bad meta_kind 2 "cylinder" "metatable" <<'LUA'
local eha = require "ehalab"
local c = eha.cylinder(setmetatable({}, { __index = { kind = "cylinder", area = 1, stroke = 1 } }))
LUA

# ---- 5. 1-based indices in messages (a map given normalised, as act:spec() returns it)
bad map_index 5 "[3] = 100 follows [2] = 200" <<'LUA'
local eha = require "ehalab"
local fm = { x = { 0, 200, 100 }, y = { 0, 2.5e7 }, z = { 0, 0, 1e-4, 1e-4, 2e-4, 2e-4 } }
local tm = { x = { 0, 200 }, y = { 0, 2.5e7 }, z = { 0, 10, 0, 10 } }
-- the third breakpoint is out of order: it is [3], as Lua counts
local pm = eha.pump.map { displacement = "9.94 cm3/rev", flow_map = fm, torque_map = tm }
LUA
unlike "$ERR" "follows [1]" "map_index: no 0-based index in the message"

# ---- 6. no "bad argument #-1 to '?'": the option and its value are named
bad plot_scale 3 "plot: 'scale'" "'1000 mm'" "plain number" <<'LUA'
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
r:plot { "x", output = "s.png", scale = "1000 mm" }
LUA
bad plot_xlabel 3 "plot: 'xlabel'" <<'LUA'
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
r:plot { "x", output = "s.png", xlabel = {} }
LUA
bad lin_mode 2 "linearize: 'mode'" <<'LUA'
local act = require "act" ()
local lin = act:linearize { mode = {} }
LUA
bad levels 3 "levels[2]" "plain number" <<'LUA'
local act = require "act" ()
-- a level with a unit: a fraction has none
local r = act:velocity_step { to = "10 mm/s", levels = { 0.1, "90 %" } }
LUA
bad describe_kind 2 "describe: unknown component kind 'pump.mapp'" <<'LUA'
local eha = require "ehalab"
local d = eha.describe("pump.mapp")
LUA

# ---- 10. a bare number is SI; a product without its space gets the split as the hint
good bare_si "50.0	50.0	0.1" <<'LUA'
local eha = require "ehalab"
local l = eha.load { mass = "50" }
local c = eha.cylinder { area = "23 cm2", stroke = " 0.1 ", line_volume = "1e-3 m3" }
print(l.mass, eha.units.si("50", "kg"), c.stroke)
LUA
bad knm 2 "unknown unit 'kNm'" "did you mean 'kN m'?" <<'LUA'
local eha = require "ehalab"
local m = eha.motor.dc { k_m = "0.1 N*m/A", resistance = "0.5 ohm", inductance = "1 mH", inertia = "1e-4 kg*m^2", friction = "12 kNm" }
LUA

# ---- 8. numbers in the C locale whatever LC_NUMERIC says: the C test under a German locale
# (generated into $T with localedef when the system has none; without localedef or the
# de_DE source the check is skipped, and says so)
LOC=""
if locale -a 2>/dev/null | grep -qi '^de_DE\.utf-\?8$'; then
	LOC=system
elif command -v localedef > /dev/null 2>&1 && mkdir -p "$T/locale" &&
	localedef -i de_DE -f UTF-8 "$T/locale/de_DE.UTF-8" > /dev/null 2>&1; then
	LOC=$T/locale
fi
if [ -n "$LOC" ]; then
	[ "$LOC" = system ] || export LOCPATH=$LOC
	run env LC_ALL=de_DE.UTF-8 "${EHALAB_BUILD:-$TOP/build}/tests/test_units_hostile"
	is "$RC" 0 "test_units_hostile passes under LC_ALL=de_DE.UTF-8"
	like "$OUT" "LC_NUMERIC is German" "... and the German locale was in effect there"
else
	ok 0 "# skip no de_DE.UTF-8 locale and localedef could not make one (install 'locales')"
fi

# ---- 7, 8, 9, 2: the workbench (tmux)
if ! command -v tmux > /dev/null 2>&1; then
	ok 0 "# skip no tmux (the workbench cases need it)"
	done_testing
	exit $?
fi
SOCK=ehalab-input-$$
tm() { tmux -L "$SOCK" -f /dev/null "$@"; }
trap 'tm kill-server > /dev/null 2>&1; rm -rf "$T"' EXIT
cp "$TOP/examples/frischemeier_eha_sm.lua" "$T/"

# wb NAME ENV... : the workbench on the example in a 120x36 pane with the
# environment given (env(1) arguments); its exit status to NAME.exit, stderr to NAME.err
wb() {
	local name=$1
	shift
	tm new-session -d -s "$name" -x 120 -y 36 \
		"cd '$T' && env -u DISPLAY -u WAYLAND_DISPLAY $* '$EHALAB' --out '$T/out' tui frischemeier_eha_sm.lua 2> '$T/$name.err'; echo \$? > '$T/$name.exit'; exec sleep 600"
}
wait_for() { # wait_for NAME TEXT [SECONDS]
	local i=0
	while [ "$i" -lt $((${3:-15} * 10)) ]; do
		SCREEN=$(tm capture-pane -p -t "$1" 2>/dev/null)
		case "$SCREEN" in *"$2"*) return 0 ;; esac
		sleep 0.1
		i=$((i + 1))
	done
	return 1
}
wait_exit() { # wait_exit NAME [SECONDS]
	local i=0
	while [ "$i" -lt $((${2:-10} * 10)) ]; do
		[ -s "$T/$1.exit" ] && return 0
		sleep 0.1
		i=$((i + 1))
	done
	return 1
}
show() { printf '%s\n' "$SCREEN" | sed 's/^/#   /'; }

# 7. TERM unset, unknown, or without cursor addressing: a message and exit 2 (was: exit 1, nothing)
for term in unset xterm-no-such-terminal dumb; do
	if [ "$term" = unset ]; then wb "term_$term" -u TERM LC_ALL=C.UTF-8; else wb "term_$term" TERM=$term LC_ALL=C.UTF-8; fi
	wait_exit "term_$term"
	is "$(cat "$T/term_$term.exit" 2>/dev/null)" 2 "TERM=$term: exit status 2"
	err=$(cat "$T/term_$term.err" 2>/dev/null)
	like "$err" "TERM" "TERM=$term: the message names TERM"
	like "$err" "ehalab run" "TERM=$term: ... and points at the batch commands"
done
like "$(cat "$T/term_unset.err")" "TERM is not set" "TERM unset: said so"
like "$(cat "$T/term_xterm-no-such-terminal.err")" "TERM=xterm-no-such-terminal is not a terminal type" \
	"TERM unknown: said so"
like "$(cat "$T/term_dumb.err")" "cannot move the cursor" "TERM=dumb: said so"

# 8. a German locale: the example loads, numbers are shown and typed with '.'
if [ -n "$LOC" ]; then
	wb de TERM=xterm-256color LANG=de_DE.UTF-8 LC_ALL=de_DE.UTF-8 ${LOCPATH:+LOCPATH=$LOCPATH}
	wait_for de "loaded " 20; ok $? "LC_ALL=de_DE.UTF-8: the workbench loads the example" || show
	unlike "$SCREEN" "load failed" "... without a load error"
	tm send-keys -t de 5
	wait_for de "Console  Lua"
	tm send-keys -t de -l -- "return 1/2, tonumber('0.25') * 2"
	tm send-keys -t de Enter
	wait_for de "0.5	0.5" 10 || wait_for de "0.5     0.5" 5; ok $? "... Lua prints and reads numbers with '.'" || show
	tm send-keys -t de Escape q
	wait_exit de; is "$(cat "$T/de.exit" 2>/dev/null)" 0 "... and q exits 0"
	tm kill-session -t de > /dev/null 2>&1
else
	ok 0 "# skip no de_DE.UTF-8 locale (see above)"
fi

# 9. a console line over 240 bytes is evaluated whole (was: "unfinished string")
wb con TERM=xterm-256color LC_ALL=C.UTF-8
wait_for con "loaded " 20; ok $? "the workbench opens for the console cases" || show
tm send-keys -t con 5
wait_for con "Console  Lua"
long=$(printf 'x%.0s' $(seq 1 300))
tm send-keys -t con -l -- "return #\"$long\" + 0.5"
tm send-keys -t con Enter
wait_for con "300.5" 10; ok $? "a 310-byte console line is evaluated whole (#s = 300)" || show
unlike "$SCREEN" "unfinished string" "... not reported as an unfinished string"
# a line over the buffer: refused aloud, not cut
tm send-keys -t con C-u
huge=$(printf 'y%.0s' $(seq 1 4200))
tm send-keys -t con -l -- "$huge"
wait_for con "console line is full" 20; ok $? "a 4200-byte line: 'the console line is full'" || show
tm send-keys -t con C-u Escape

# 2. the Parameters screen: a valid but implausible edit is applied with a warning on the status line
tm send-keys -t con 4
wait_for con "Parameters of actuator"; ok $? "the Parameters screen" || show
like "$SCREEN" "fluid.bulk_modulus (fluid)" "the first row is the fluid's bulk modulus"
tm send-keys -t con Enter
wait_for con "Enter applies, Esc cancels"
tm send-keys -t con -l -- "1.2 MPa"
tm send-keys -t con Enter
wait_for con "warning:" 10; ok $? "bulk_modulus = 1.2 MPa (MPa for GPa): a warning on the status line" || show
like "$SCREEN" "plausible range" "... giving the plausible range"
like "$SCREEN" "1.2 MPa" "... and the value is applied"
tm send-keys -t con q
wait_exit con; is "$(cat "$T/con.exit" 2>/dev/null)" 0 "q exits 0"

done_testing
