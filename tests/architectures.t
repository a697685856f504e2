#!/bin/bash
# The architectures of issue 3 through the Lua API: the discrete Lua
# controller against the built-in PI, open-loop commands and load functions,
# and the bad input of the new components (name, value, accepted range).
. "$(dirname "$0")/lib.sh"
LIB=$TOP/tests/lua
cp "$LIB/sm.lua" "$T/"

# 1. control.lua with the PI law at 5 kHz reproduces control.pi on the same gains
cat > "$T/lua_pi.lua" <<'LUA'
local eha = require "ehalab"
local sm = require "sm"
local A, D = 4.08e-3, 2e-6 / (2 * math.pi)
local gain = 15 * 0.2 * A / D
local builtin = sm { control = eha.control.pi { kp = 1, ki = 2, voltage_gain = gain, anti_windup = 0 } }
local integral, last_t = 0, 0
local calls = 0
local discrete = sm { control = eha.control.lua { sample_rate = "5 kHz", voltage_gain = gain,
  law = function(t, m)
    calls = calls + 1
    local e = m.x_ref - m.x
    integral = integral + e * (t - last_t)     -- rectangle rule, the sample period
    last_t = t
    return 1 * e + 2 * integral
  end } }
local r1 = assert(builtin:step { to = "5 mm", duration = "0.6 s" })
local r2 = assert(discrete:step { to = "5 mm", duration = "0.6 s" })
print(string.format("final %.6f %.6f mm", r1:final("x") * 1e3, r2:final("x") * 1e3))
print(string.format("settling %.4f %.4f s", r1.metrics.stepinfo.settling_time, r2.metrics.stepinfo.settling_time))
print(string.format("rise %.4f %.4f s", r1.metrics.rise_time, r2.metrics.rise_time))
print(string.format("calls %d", calls))
print(string.format("balance %.2e %.2e", r1.balance.relative, r2.balance.relative))
LUA
cd "$T" && run "$EHALAB" run lua_pi.lua
ok $RC "control.lua and control.pi run${ERR:+: $ERR}"
read -r _ f1 f2 _ <<<"$(printf '%s\n' "$OUT" | grep '^final')"
read -r _ s1 s2 _ <<<"$(printf '%s\n' "$OUT" | grep '^settling')"
read -r _ r1 r2 _ <<<"$(printf '%s\n' "$OUT" | grep '^rise')"
# a 5 kHz zero-order hold adds ~0.1 ms of delay to a loop of ~70 ms time constant
awk -v a="$f1" -v b="$f2" 'BEGIN { exit !(a - b < 0.002 && b - a < 0.002) }'; ok $? "final position equal within 2 um ($f1, $f2 mm)"
awk -v a="$s1" -v b="$s2" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d < 0.02 * a) }'; ok $? "settling time equal within 2 % ($s1, $s2 s)"
awk -v a="$r1" -v b="$r2" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d < 0.02 * a) }'; ok $? "rise time equal within 2 % ($r1, $r2 s)"
like "$OUT" "calls 3000" "the law was called at the start and at every sample before the end (3000)"

# 2. a Lua error inside the law stops the run with the law's file:line
cat > "$T/bad_law.lua" <<'LUA'
local eha = require "ehalab"
local sm = require "sm"
local act = sm { control = eha.control.lua { sample_rate = "1 kHz", voltage_gain = "1e4 V/m",
  law = function(t, m)
    if t > 0.01 then error("controller diverged") end
    return m.x_ref - m.x
  end } }
act:step { to = "5 mm", duration = "0.1 s" }
LUA
run "$EHALAB" run bad_law.lua
is "$RC" 2 "an error in the law: exit 2"
like "$ERR" "bad_law.lua:5: controller diverged" "the message has the law's file:line"
like "$ERR" "the run stopped at t = 0.01" "and the time the run stopped"

# 3. open loop: a DC motor takes a voltage; a position is refused
cat > "$T/open.lua" <<'LUA'
local eha = require "ehalab"
local act = require "sm" ()
local r = assert(act:run { mode = "open", command = eha.signal.step { to = "50 V", at = "0.01 s" },
                          load = function(t, x, v) return 2000 end, duration = "0.1 s" })
print(string.format("v %.4f", r:final("v")))
act:run { mode = "open", command = "5 mm", duration = "0.1 s" }
LUA
run "$EHALAB" run open.lua
is "$RC" 2 "open loop with a position command: exit 2"
like "$OUT" "v 0." "50 V drive the rod forward against 2 kN"
like "$ERR" "open.lua:6:" "the refused command points at its line"
like "$ERR" "expected a voltage" "and says a voltage is expected"

# 4. bad input of the new components: component, parameter, value, range
bad() { # bad NAME LUA-EXPR EXPECTED...
	local name=$1 expr=$2; shift 2
	printf 'local eha = require "ehalab"\nlocal sm = require "sm"\nlocal x = %s\n' "$expr" > "$T/bad.lua"
	run "$EHALAB" run bad.lua
	is "$RC" 2 "$name: exit 2"
	for want in "$@"; do like "$ERR" "$want" "$name: says '$want'"; done
	like "$ERR" "bad.lua:3:" "$name: points at the line"
}
bad "servopump without its rate limit" \
	'eha.pump.servo { displacement = "2 cm3/rev", wn = "150 rad/s" }' \
	"pump.servo: parameter 'stroke_time' is required"
bad "servopump on a fixed-pump architecture" \
	'sm { pump = eha.pump.servo { displacement = "2 cm3/rev", wn = "150 rad/s", stroke_time = "50 ms" } }' \
	'a servopump (pump.servo) needs architecture "vpfs" or "vpvs"'
bad "vpfs with a fixed pump" \
	'sm { architecture = "vpfs" }' "this architecture varies the displacement: it needs pump.servo"
bad "negative temperature outside the viscosity table" \
	'eha.fluid { temperature = "-80 degC" }' \
	"'temperature' = -80 degC" "outside the viscosity table" "accepted:"
bad "sample rate of zero" \
	'eha.control.lua { sample_rate = 0, flow_gain = "1e-3 m2/s", law = function() return 0 end }' \
	"control.lua: parameter 'sample_rate' = 0 Hz is out of range (accepted: > 0 Hz)"
bad "control.lua without a law" \
	'eha.control.lua { sample_rate = "1 kHz", flow_gain = "1e-3 m2/s" }' "'law' must be a function"
bad "two output gains" \
	'eha.control.p { kp = 1, flow_gain = "1e-3 m2/s", voltage_gain = "1 V/m" }' "give exactly one output gain"
bad "a voltage gain on a speed-source motor" \
	'sm { motor = eha.motor.lag2 { wn = "60 rad/s", speed_max = "1000 rad/s" } }' \
	"control.voltage_gain needs a DC motor"
bad "break-away below Coulomb" \
	'eha.friction.coulomb { coulomb = "1 kN", breakaway = "0.5 kN" }' \
	"'breakaway' = 500 N must be >= 'coulomb' = 1000 N"
bad "induction break-down slip out of range" \
	'eha.motor.induction { sync_speed = "1200 rad/s", breakdown_torque = "5 N*m", breakdown_slip = 1.5, inertia = "1e-3 kg*m^2" }' \
	"motor.induction: parameter 'breakdown_slip' = 1.5 is out of range (accepted: > 0 and < 1)"
bad "a displacement without an angle" \
	'eha.pump.linear { displacement = "2 cm3" }' "gives no angle" "cm3/rev"
bad "motor speed in Hz" \
	'sm { motor_speed = "50 Hz" }' "is a frequency in cycles per second"
bad "gear pump geometry against its displacement" \
	'eha.pump.gear { displacement = "9.94 cm3/rev", teeth = 11, module = "2 mm", width = "7 mm", r_addendum = "13 mm", r_dedendum = "8.5 mm", r_shaft = "7 mm", tip_thickness = "0.64 mm" }' \
	"disagrees with the tooth geometry"

# 5. act:spec() builds the same actuator again, also as a plain copy (the
#    workbench edits a copy): map pump, servopump with motor_speed, CVA
cp "$TOP/examples/eha_study_20kN.lua" "$TOP/examples/frischemeier_eha_sp.lua" "$TOP/examples/yang2024_cva.lua" \
	"$TOP/examples/yang2024_tests.lua" "$T/"
cat > "$T/respec.lua" <<'LUA'
local eha = require "ehalab"
local function copy(t) if type(t) ~= "table" then return t end local c = {} for k, v in pairs(t) do c[k] = copy(v) end return c end
for _, a in ipairs { require "eha_study_20kN", (require "frischemeier_eha_sp").actuator, (require "yang2024_cva").actuator } do
  local b = eha.actuator(copy(a:spec()))
  local r1 = assert(a:step { to = "5 mm", duration = "0.3 s" })
  local r2 = assert(b:step { to = "5 mm", duration = "0.3 s" })
  print(a.architecture, r1:final("x") == r2:final("x") and "same" or "differs")
end
LUA
run "$EHALAB" run respec.lua
ok $RC "rebuilding from copies of act:spec() runs${ERR:+: $ERR}"
like "$OUT" "fpvs	same" "fpvs with pump maps: the same result"
like "$OUT" "vpfs	same" "vpfs: the same result"
like "$OUT" "cva	same" "cva: the same result"
done_testing
