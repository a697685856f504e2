#!/bin/bash
# Bad input gets a clear error: every case below is a script error (exit 2)
# whose message names the component, the parameter, the value and the
# accepted range, at the script's file:line -- and a failing script leaves
# nothing half-written in the --out folder.
. "$(dirname "$0")/lib.sh"
cp "$TOP/tests/lua/act.lua" "$T/"
cd "$T" || exit 1

# bad NAME LINE NEEDLE... < script: `ehalab run NAME.lua` exits 2, and stderr
# holds "NAME.lua:LINE:" and every NEEDLE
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
}

# a cylinder that is valid except for what a case replaces
CYL='line_volume = "1e-3 m3"'

# ---- unknown names, with the nearest known name suggested
bad kind_typo 2 "unknown component kind 'pump.mapp'" "did you mean 'pump.map'?" <<'LUA'
local eha = require "ehalab"
local p = eha.pump.mapp { displacement = "9.94 cm3/rev" }
LUA
bad kind_unknown 2 "unknown component kind 'motor.steam'" "known: motor.lag2" <<'LUA'
local eha = require "ehalab"
local m = eha.motor.steam { wn = "20 rad/s" }
LUA
bad top_typo 3 "ehalab has no 'cylindr'" "did you mean 'cylinder'?" <<'LUA'
local eha = require "ehalab"
-- a typo in the component constructor itself
local c = eha.cylindr { area = "23.72 cm2", stroke = "0.1 m" }
LUA
bad param_typo 2 "cylinder: unknown parameter 'arae'" "did you mean 'area'?" <<LUA
local eha = require "ehalab"
local c = eha.cylinder { arae = "23.72 cm2", stroke = "0.1 m", $CYL }
LUA
bad param_unknown 2 "fluid: unknown parameter 'colour'" "known: bulk_modulus, density" <<'LUA'
local eha = require "ehalab"
local f = eha.fluid { bulk_modulus = "1.3e9 Pa", colour = "red" }
LUA
bad slot_typo 3 "actuator: unknown component 'cylindre'" "did you mean 'cylinder'?" <<'LUA'
local eha = require "ehalab"
local spec = { cylindre = {} }
local act = eha.actuator(spec)
LUA

# ---- units: wrong dimension, unknown unit, text that is no quantity
bad unit_dim 2 "cylinder: parameter 'area'" "'23.72 cm'" "is a length (m)" "expected an area (m^2)" <<LUA
local eha = require "ehalab"
local c = eha.cylinder { area = "23.72 cm", stroke = "0.1 m", $CYL }
LUA
bad unit_dim_pressure 2 "reservoir: parameter 'pressure'" "'1 MN'" "expected a pressure" <<'LUA'
local eha = require "ehalab"
local r = eha.reservoir { pressure = "1 MN" }
LUA
bad unit_unknown 2 "cylinder: parameter 'area'" "unknown unit 'furlongs'" "'23.72 furlongs^2'" <<LUA
local eha = require "ehalab"
local c = eha.cylinder { area = "23.72 furlongs^2", stroke = "0.1 m", $CYL }
LUA
bad unit_garbage 2 "cylinder: parameter 'area'" "'square' does not start with a number" <<LUA
local eha = require "ehalab"
local c = eha.cylinder { area = "square", stroke = "0.1 m", $CYL }
LUA
bad unit_exponent 2 "cylinder: parameter 'area'" "missing exponent after '^'" <<LUA
local eha = require "ehalab"
local c = eha.cylinder { area = "23.72 cm^", stroke = "0.1 m", $CYL }
LUA
bad unit_type 2 "cylinder: parameter 'area'" "expected a number in m^2 or a string with units, got a boolean" <<LUA
local eha = require "ehalab"
local c = eha.cylinder { area = true, stroke = "0.1 m", $CYL }
LUA

# ---- zero and negative where only positive values make sense
bad area_zero 2 "cylinder: parameter 'area' = 0 m^2 is out of range" "accepted: > 0 m^2" <<LUA
local eha = require "ehalab"
local c = eha.cylinder { area = 0, stroke = "0.1 m", $CYL }
LUA
bad area_negative 2 "cylinder: parameter 'area' = -0.002372 m^2 is out of range" "accepted: > 0 m^2" <<LUA
local eha = require "ehalab"
local c = eha.cylinder { area = "-23.72 cm2", stroke = "0.1 m", $CYL }
LUA
bad mass_zero 2 "load: parameter 'mass' = 0 kg is out of range" "accepted: > 0 kg" <<'LUA'
local eha = require "ehalab"
local l = eha.load { mass = 0, spring = "4e5 N/m" }
LUA
bad mass_negative 2 "load: parameter 'mass' = -100 kg is out of range" "accepted: > 0 kg" <<'LUA'
local eha = require "ehalab"
local l = eha.load { mass = "-100 kg", spring = "4e5 N/m" }
LUA
# the plain-table load of an actuator is checked like eha.load{...}; the
# actuator is built in the fixture, so the message points there and the
# traceback leads back to the script
cat > mass_in_actuator.lua <<'LUA'
local act = require "act" {
  actuator = { load = { mass = 0, spring = "4e5 N/m" } } }
LUA
run timeout 60 "$EHALAB" run mass_in_actuator.lua
is "$RC" 2 "mass_in_actuator: exit status 2 (script error)"
like "$ERR" "act.lua:" "mass_in_actuator: the message points at the line of the fixture that built the actuator"
like "$ERR" "load: parameter 'mass' = 0 kg is out of range (accepted: > 0 kg)" "mass_in_actuator: names the load's mass, 0 kg and the range"
like "$ERR" "mass_in_actuator.lua:1: in main chunk" "mass_in_actuator: the traceback leads back to the script"
bad volume_negative 2 "cylinder: parameter 'line_volume' = -0.001 m^3 is out of range" "accepted: >= 0 m^3" <<'LUA'
local eha = require "ehalab"
local c = eha.cylinder { area = "23.72 cm2", stroke = "0.1 m", line_volume = "-1 L" }
LUA
bad volume_zero 2 "cylinder: dead_volume + line_volume must be > 0 m^3" <<'LUA'
local eha = require "ehalab"
local c = eha.cylinder { area = "23.72 cm2", stroke = "0.1 m", dead_volume = 0, line_volume = 0 }
LUA
bad displacement_zero 2 "pump.map: parameter 'displacement' = 0 m^3/rad is out of range" "accepted: > 0 m^3/rad" <<'LUA'
local eha = require "ehalab"
local p = eha.pump.map { displacement = 0 }
LUA
bad displacement_negative 2 "pump.map: parameter 'displacement' = -1.582e-06 m^3/rad is out of range" \
	"accepted: > 0 m^3/rad" <<'LUA'
local eha = require "ehalab"
local p = eha.pump.map { displacement = "-9.94 cm3/rev" }
LUA
bad bulk_zero 2 "fluid: parameter 'bulk_modulus' = 0 Pa is out of range" "accepted: > 0 Pa" <<'LUA'
local eha = require "ehalab"
local f = eha.fluid { bulk_modulus = "0 GPa" }
LUA

# ---- NaN and inf, as numbers and in strings
bad area_nan 2 "cylinder: parameter 'area' = nan must be a finite number (in m^2)" <<LUA
local eha = require "ehalab"
local c = eha.cylinder { area = 0/0, stroke = "0.1 m", $CYL }
LUA
bad area_inf 2 "cylinder: parameter 'area' = inf must be a finite number (in m^2)" <<LUA
local eha = require "ehalab"
local c = eha.cylinder { area = math.huge, stroke = "0.1 m", $CYL }
LUA
bad mass_inf_text 2 "load: parameter 'mass'" "'-inf kg'" "must be a finite number" <<'LUA'
local eha = require "ehalab"
local l = eha.load { mass = "-inf kg" }
LUA
bad map_nan 2 "pump.map: flow_map: flow[1][2] is not a finite number" <<'LUA'
local eha = require "ehalab"
local p = eha.pump.map {
  displacement = "9.94 cm3/rev",
  flow_map = { speed = { 0, 100 }, pressure = { 0, 1e7 }, flow = { { 0, 0/0 }, { 1e-4, 1e-4 } } },
  torque_map = { speed = { 0, 100 }, pressure = { 0, 1e7 }, torque = { { 0, 10 }, { 0, 10 } } } }
LUA
bad step_nan 3 "step: option 'to' must be a finite number" <<'LUA'
local act = require "act" ()
-- a NaN command is refused before the solver sees it
local r = act:step { to = 0/0 }
LUA

# ---- stroke limits out of order
bad stroke_reversed 2 "cylinder: stroke limits out of order" "x_min = 0.05 m must be < x_max = -0.05 m" <<LUA
local eha = require "ehalab"
local c = eha.cylinder { area = "23.72 cm2", x_min = "5 cm", x_max = "-5 cm", $CYL }
LUA
bad stroke_equal 2 "cylinder: stroke limits out of order" "x_min = 0.05 m must be < x_max = 0.05 m" <<LUA
local eha = require "ehalab"
local c = eha.cylinder { area = "23.72 cm2", x_min = "50 mm", x_max = "5 cm", $CYL }
LUA
bad stroke_zero 2 "cylinder: parameter 'stroke' = 0 m is out of range" "accepted: > 0 m" <<LUA
local eha = require "ehalab"
local c = eha.cylinder { area = "23.72 cm2", stroke = 0, $CYL }
LUA

# ---- pump maps: breakpoints must be increasing, at least two of them
bad map_unsorted 2 "pump.map: flow_map: axis 'speed' must be strictly increasing" "[3] = 50 follows [2] = 100" <<'LUA'
local eha = require "ehalab"
local p = eha.pump.map { displacement = "9.94 cm3/rev",
  flow_map = { speed = { 0, 100, 50 }, pressure = { 0, 1e7 }, flow = { { 0, 0 }, { 1, 1 }, { 2, 2 } } },
  torque_map = { speed = { 0, 100 }, pressure = { 0, 1e7 }, torque = { { 0, 10 }, { 0, 10 } } } }
LUA
bad map_duplicate 2 "pump.map: torque_map: axis 'pressure' must be strictly increasing" "[2] = 0 follows [1] = 0" <<'LUA'
local eha = require "ehalab"
local p = eha.pump.map { displacement = "9.94 cm3/rev",
  flow_map = { speed = { 0, 100 }, pressure = { 0, 1e7 }, flow = { { 0, 0 }, { 1e-4, 1e-4 } } },
  torque_map = { speed = { 0, 100 }, pressure = { 0, 0 }, torque = { { 0, 10 }, { 0, 10 } } } }
LUA
bad map_too_few 2 "pump.map: flow_map: axis 'speed' needs at least 2 breakpoints, got 1" <<'LUA'
local eha = require "ehalab"
local p = eha.pump.map { displacement = "9.94 cm3/rev",
  flow_map = { speed = { 0 }, pressure = { 0, 1e7 }, flow = { { 0, 0 } } },
  torque_map = { speed = { 0, 100 }, pressure = { 0, 1e7 }, torque = { { 0, 10 }, { 0, 10 } } } }
LUA
bad map_rows 2 "pump.map: flow_map: 'flow' must be a list of 3 rows (one per speed breakpoint)" <<'LUA'
local eha = require "ehalab"
local p = eha.pump.map { displacement = "9.94 cm3/rev",
  flow_map = { speed = { 0, 50, 100 }, pressure = { 0, 1e7 }, flow = { { 0, 0 }, { 1, 1 } } },
  torque_map = { speed = { 0, 100 }, pressure = { 0, 1e7 }, torque = { { 0, 10 }, { 0, 10 } } } }
LUA

# ---- Lua errors: syntax (file:line), runtime (file:line and a traceback), require
bad syntax 3 "unexpected symbol near '='" <<'LUA'
local eha = require "ehalab"
local x = 1
local y = = 2
LUA
unlike "$ERR" "stack traceback" "syntax: a syntax error is reported without running anything"
bad runtime 2 "attempt to index a nil value (field 'x')" "stack traceback:" "runtime.lua:2: in local 'f'" \
	"runtime.lua:4: in main chunk" <<'LUA'
local function f(t)
  return t.x.y
end
f({})
LUA
bad runtime_error_call 3 "the pump is on fire" "stack traceback:" <<'LUA'
local eha = require "ehalab"
local function check(ok) if not ok then error("the pump is on fire", 2) end end
check(false)
LUA
bad require_missing 3 "module 'no_such_module' not found" "no file '$T/no_such_module.lua'" <<'LUA'
local eha = require "ehalab"
-- the module is looked for next to the script and in ehalab's library
local m = require "no_such_module"
LUA

# ---- nothing half-written is left in the --out folder by a failing script
rm -rf "$T/out"
cat > writes_then_fails.lua <<'LUA'
local eha = require "ehalab"
local act = require "act" ()
local r = assert(act:step { to = "10 mm", duration = "0.5 s" })
assert(r:write_csv("step.csv"))
assert(eha.write_text("notes/report.txt", "a report\n"))
-- a write that cannot be renamed into place (the name is a folder) fails cleanly
assert(eha.write_text("busy/keep.txt", "x"))
local ok, msg = r:write_csv("busy")
print("write_csv onto a folder:", ok, msg)
-- a plot that is refused (control character in the title) writes nothing
print("plot:", r:plot { "x", title = "two\nlines", output = "fig.png" })
error("failed after writing")
LUA
run timeout 60 "$EHALAB" --out "$T/out" run writes_then_fails.lua
is "$RC" 2 "a script that fails after writing exits 2"
like "$ERR" "writes_then_fails.lua:12: failed after writing" "its error is reported at its line"
like "$OUT" "write_csv onto a folder:	nil	cannot write" "write_csv onto a folder returns nil and a message"
like "$OUT" "plot:	nil	plot text" "the refused plot returns nil and a message"
[ -s "$T/out/step.csv" ] && [ -s "$T/out/notes/report.txt" ]
ok $? "the files completed before the error are there"
[ ! -e "$T/out/fig.png" ]; ok $? "no figure from the refused plot"
leftovers=$(find "$T/out" -name '*.tmp.*' | tr '\n' ' ')
is "$leftovers" "" "no temporary (*.tmp.*) file is left in --out"

# ---- the crashes of issue 12, each a clear error now (and clean under SAN=1)
# a map given in its normalised form (x, y, z) with more z values than x by y: was a heap overflow
bad map_z_overflow 3 "pump.map: flow_map: z has 20000 values; the 2 x 2 breakpoints need 4" <<'LUA'
local eha = require "ehalab"
local z = {} for i = 1, 20000 do z[i] = i end
eha.pump.map { displacement = "9.94 cm3/rev", flow_map = { x = { 0, 200 }, y = { 0, 2.5e7 }, z = z },
               torque_map = { x = { 0, 200 }, y = { 0, 2.5e7 }, z = { 0, 10, 0, 10 } } }
LUA
# a plain table naming its kind, with a short list: was read uninitialised; now checked as eha.motor.induction{...}
bad plain_kind_curve 2 "motor.induction: curve: 'speed' and 'torque' must have as many points" <<'LUA'
local eha = require "ehalab"
eha.actuator { architecture = "vpfs", motor = { kind = "motor.induction", sync_speed = 1000, breakdown_torque = 5,
  breakdown_slip = 0.2, inertia = 1e-4, curve = { speed = { 0, 0.5, 0.9, 1, 1.1 }, torque = { 0.5, 0.7 } } } }
LUA
# a long symbol whose normalised form does not fit: the suggestion read past the buffer
bad long_symbol 2 "unknown unit" <<'LUA'
local eha = require "ehalab"
eha.units.si("3 " .. string.rep("Ω", 40), "V")
LUA
# more script arguments than Lua's stack has room for by default: every one reaches the script
printf 'print(select("#", ...), arg[500])\n' > many_args.lua
run "$EHALAB" run many_args.lua $(seq 1 500)
is "$RC" 0 "500 script arguments: exit 0"
like "$OUT" "500	500" "500 script arguments: all passed, in order"

done_testing
