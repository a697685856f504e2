#!/bin/bash
# eha.fit, act:with and eha.read_csv through the built ehalab, on the small
# EHA-SM of tests/lua/sm.lua (a fixture, so that edits to the examples do not
# change what is measured).  The fits recover a setting the script itself
# made with act:with -- the reference is produced at test time by the same
# model, so the check is that the known setting comes back (within 2 %),
# not a number computed elsewhere.  Then the bad input, each with its message.
. "$(dirname "$0")/lib.sh"
cp "$TOP/tests/lua/sm.lua" "$TOP/tests/lua/act.lua" "$T/"
cd "$T" || exit 1

within() { # within GOT WANT REL NAME: |GOT/WANT - 1| <= REL
	awk -v g="$1" -v w="$2" -v r="$3" 'BEGIN { d = g / w - 1; if (d < 0) d = -d; exit !(g != "" && d <= r) }'
	ok $? "$4 ($1, want $2 within $3)"
}

# 1. a scalar target: the rise time of a step made with 0.7 x the voltage gain
cat > rise.lua <<'LUA'
local eha = require "ehalab"
local act = require "sm" ()
local g0 = act:spec().control.voltage_gain
local known = act:with { ["control.voltage_gain"] = 0.7 * g0 }
local target = assert(known:step { to = "5 mm", duration = "0.6 s" }).metrics.rise_time
local calls = 0
local f = eha.fit {
  actuator = act,
  parameters = { { "control.voltage_gain", lower = 0.3 * g0, upper = 2 * g0 } },
  evaluate = function(a)
    calls = calls + 1
    return { rise_time = assert(a:step { to = "5 mm", duration = "0.6 s" }).metrics.rise_time }
  end,
  targets = { { "rise_time", target, tolerance = "1 ms" } },
  max_evaluations = 60,
}
print(string.format("known %.10g", 0.7 * g0))
print(string.format("fitted %.10g", f.values["control.voltage_gain"]))
print(string.format("start %.10g %.10g", f.start["control.voltage_gain"], g0))
print(string.format("actuator %.10g", f.actuator:spec().control.voltage_gain))
print(string.format("original %.10g %.10g", act:spec().control.voltage_gain, g0))
print("determined", tostring(f.sensitivity["control.voltage_gain"].determined))
print("sigma", f.sensitivity["control.voltage_gain"].sigma > 0, f.sensitivity["control.voltage_gain"].sigma < 0.1 * g0)
print("calls", calls, f.evaluations + f.jacobian_evaluations, f.evaluations <= 60)
print("cost", f.cost < f.cost_start, f.cost < 1)
local r = f.residuals[1]
print("residual", r.name, r.target == target, math.abs(r.value - target - r.residual) < 1e-15,
      math.abs(r.normalised - r.residual / 1e-3) < 1e-9 * math.abs(r.normalised) + 1e-15)
print("status", f.status, f.method, #f.failures, f.iterations >= 1)
print(f:report())
LUA
run "$EHALAB" run rise.lua
ok $RC "a rise-time fit runs${ERR:+: $ERR}"
read -r _ known <<<"$(printf '%s\n' "$OUT" | grep '^known')"
read -r _ fitted <<<"$(printf '%s\n' "$OUT" | grep '^fitted')"
within "$fitted" "$known" 0.02 "the rise time gives back the voltage gain it was made with"
read -r _ s0 g0 <<<"$(printf '%s\n' "$OUT" | grep '^start')"
is "$s0" "$g0" "the start is the actuator's value when not given"
read -r _ av <<<"$(printf '%s\n' "$OUT" | grep '^actuator')"
is "$av" "$fitted" "f.actuator holds the fitted value"
read -r _ o1 o2 <<<"$(printf '%s\n' "$OUT" | grep '^original')"
is "$o1" "$o2" "the actuator fitted is not changed"
like "$OUT" "determined	true" "one parameter seen by the rise time: determined"
like "$OUT" "sigma	true	true" "its sigma is positive and small against its value"
read -r _ c1 c2 c3 <<<"$(printf '%s\n' "$OUT" | grep '^calls')"
is "$c1" "$c2" "evaluate ran once per evaluation (search and sensitivity: $c1)"
is "$c3" "true" "max_evaluations holds"
like "$OUT" "cost	true	true" "the cost fell below 1 from the start's"
like "$OUT" "residual	rise_time	true	true	true" "f.residuals: name, target, value - target = residual, normalised = residual/tolerance"
like "$OUT" "bobyqa	0	true" "the default method is bobyqa; no failures; improvements counted"
like "$OUT" "control.voltage_gain   V/m" "f:report() has the parameter with its unit"
like "$OUT" "determined" "f:report() gives the verdict"

# 1b. the same gain on a log scale over two decades [0.1, 10] x g0: the fit
#     works on u = ln(x/lower)/ln(upper/lower), so sigma in SI is the
#     linearised x ln(upper/lower) sigma_u, and sigma_fraction is sigma_u
cat > log.lua <<'LUA'
local eha = require "ehalab"
local act = require "sm" ()
local g0 = act:spec().control.voltage_gain
local target = assert(act:with { ["control.voltage_gain"] = 0.7 * g0 }:step { to = "5 mm", duration = "0.6 s" }).metrics.rise_time
local lo, hi = 0.1 * g0, 10 * g0
local f = eha.fit {
  actuator = act,
  parameters = { { "control.voltage_gain", lower = lo, upper = hi, scale = "log" } },
  evaluate = function(a) return { rise_time = assert(a:step { to = "5 mm", duration = "0.6 s" }).metrics.rise_time } end,
  targets = { { "rise_time", target, tolerance = "1 ms" } },
  max_evaluations = 60,
}
local s, x = f.sensitivity["control.voltage_gain"], f.values["control.voltage_gain"]
print(string.format("known %.10g", 0.7 * g0))
print(string.format("fitted %.10g", x))
print("scale", f.parameters[1].scale, s.scale)
print("sigma", s.sigma > 0, math.abs(s.sigma / (x * math.log(hi / lo) * s.sigma_fraction) - 1) < 1e-12)
print("determined", tostring(s.determined))
print(f:report())
local function lin(scale)
  return eha.fit { actuator = act, max_evaluations = 30, targets = { { "rise_time", target, tolerance = "1 ms" } },
    parameters = { { "control.voltage_gain", lower = 0.3 * g0, upper = 2 * g0, scale = scale } },
    evaluate = function(a) return { rise_time = assert(a:step { to = "5 mm", duration = "0.6 s" }).metrics.rise_time } end }
end
local l0, l1 = lin(nil), lin("linear")
print("linear", l1.parameters[1].scale, l0.values["control.voltage_gain"] == l1.values["control.voltage_gain"],
      l0.sensitivity["control.voltage_gain"].sigma == l1.sensitivity["control.voltage_gain"].sigma)
LUA
run "$EHALAB" run log.lua
ok $RC "a fit with scale = \"log\" runs${ERR:+: $ERR}"
read -r _ known <<<"$(printf '%s\n' "$OUT" | grep '^known')"
read -r _ fitted <<<"$(printf '%s\n' "$OUT" | grep '^fitted')"
within "$fitted" "$known" 0.02 "on a log scale over two decades the rise time gives back the voltage gain"
like "$OUT" "scale	log	log" "f.parameters and f.sensitivity give the scale"
like "$OUT" "sigma	true	true" "sigma = x ln(upper/lower) sigma_fraction on a log scale"
like "$OUT" "determined	true" "the gain is determined on the log scale"
like "$OUT" "  scale  " "f:report() has a scale column"
like "$OUT" "    log  " "... with the log scale of the parameter"
like "$OUT" "linear	linear	true	true" "scale = \"linear\" is the default: the same fit as without it"

# 2. a time series from a CSV file (read with eha.read_csv), and a parameter
#    the response does not depend on (the PWM stage's efficiency only scales
#    the electrical input power): poorly determined, sigma infinite
cat > series.lua <<'LUA'
local eha = require "ehalab"
local act = require "sm" ()
local g0 = act:spec().control.voltage_gain
local r = assert(act:with { ["control.voltage_gain"] = 0.7 * g0 }:step { to = "5 mm", duration = "0.6 s" })
assert(r:write_csv("ref.csv", { "x" }))
local data = eha.read_csv("ref.csv")
local x, same = r:series("x"), true
for i = 1, #x do same = same and data["x [m]"][i] == x[i] end
print("csv", #data["t [s]"], #x, same)
local f = eha.fit {
  actuator = act, method = "neldermead",
  parameters = { { "control.voltage_gain", lower = "1e4 V/m", upper = "8e4 V/m" },
                 { "motor.eta_pwm", lower = 0.8, upper = 0.99 } },
  evaluate = function(a) return { x = assert(a:step { to = "5 mm", duration = "0.6 s" }) } end,
  targets = { { "x", series = "ref.csv", columns = { "t [s]", "x [m]" }, tolerance = "0.05 mm" } },
  max_evaluations = 200,
}
print(string.format("known %.10g", 0.7 * g0))
print(string.format("fitted %.10g", f.values["control.voltage_gain"]))
local s = f.sensitivity
print("gain", tostring(s["control.voltage_gain"].determined))
print("eta", tostring(s["motor.eta_pwm"].determined), s["motor.eta_pwm"].sigma, s["motor.eta_pwm"].column_norm)
print("points", f.residuals[1].points, f.residuals[1].channel, f.residuals[1].normalised < 1)
print("condition", f.condition)
LUA
run "$EHALAB" --out "$T" run series.lua
ok $RC "a series fit runs${ERR:+: $ERR}"
like "$OUT" "csv	601	601	true" "read_csv gives back every sample r:write_csv wrote, bit for bit"
read -r _ known <<<"$(printf '%s\n' "$OUT" | grep '^known')"
read -r _ fitted <<<"$(printf '%s\n' "$OUT" | grep '^fitted')"
within "$fitted" "$known" 0.02 "x(t) from the CSV gives back the voltage gain it was made with"
like "$OUT" "gain	true" "the gain is determined"
like "$OUT" "eta	false	inf	0.0" "a parameter without effect: poorly determined, sigma inf, column norm 0"
like "$OUT" "points	601	x	true" "the series target: 601 points of channel x, RMS below its tolerance"
like "$OUT" "condition	inf" "the Jacobian is rank-deficient: condition inf"

# 3. a candidate that evaluate refuses is recorded, penalised, and the fit goes on
cat > failing.lua <<'LUA'
local eha = require "ehalab"
local act = require "sm" ()
local g0 = act:spec().control.voltage_gain
local target = assert(act:with { ["control.voltage_gain"] = 0.7 * g0 }:step { to = "5 mm", duration = "0.6 s" }).metrics.rise_time
local f = eha.fit {
  actuator = act,
  parameters = { { "control.voltage_gain", lower = 0.3 * g0, upper = 2 * g0 } },
  evaluate = function(a)
    if a:spec().control.voltage_gain > 1.1 * g0 then error("too fast for the test bench") end
    return { rise_time = assert(a:step { to = "5 mm", duration = "0.6 s" }).metrics.rise_time }
  end,
  targets = { { "rise_time", target, tolerance = "1 ms" } },
}
print(string.format("known %.10g", 0.7 * g0))
print(string.format("fitted %.10g", f.values["control.voltage_gain"]))
print("failures", #f.failures >= 1)
for _, x in ipairs(f.failures) do
  print("failure", x.stage, x.values["control.voltage_gain"] > 1.1 * g0, x.message)
end
LUA
run "$EHALAB" run failing.lua
ok $RC "a fit with failing candidates finishes${ERR:+: $ERR}"
like "$OUT" "failures	true" "the failed candidates are in f.failures"
like "$OUT" "failure	search	true	failing.lua:9: too fast for the test bench" \
	"each with its values, the stage and evaluate's message with its line"
read -r _ known <<<"$(printf '%s\n' "$OUT" | grep '^known')"
read -r _ fitted <<<"$(printf '%s\n' "$OUT" | grep '^fitted')"
within "$fitted" "$known" 0.02 "the fit still recovers the gain"

# 4. bad input: each stops the script (exit 2) with a message naming the value
bad() { # bad NAME LUA-FIT-FIELDS EXPECTED...
	local name=$1 fields=$2; shift 2
	cat > bad.lua <<LUA
local eha = require "ehalab"
local act = require "sm" ()
local function ev(a) return { rise_time = assert(a:step { to = "5 mm", duration = "0.3 s" }).metrics.rise_time } end
local f = eha.fit { actuator = act, evaluate = ev, max_evaluations = 5,
  $fields }
LUA
	run "$EHALAB" run bad.lua
	is "$RC" 2 "$name: exit 2"
	for want in "$@"; do like "$ERR" "$want" "$name: says '$want'"; done
	like "$ERR" "bad.lua:4:" "$name: points at the eha.fit line"
}
P='parameters = { { "control.kp", lower = 0.5, upper = 2 } }'
TG='targets = { { "rise_time", 0.1, tolerance = 0.01 } }'
bad "a path that does not exist" "parameters = { { \"control.kpp\", lower = 0.5, upper = 2 } }, $TG" \
	"fit: parameter 'control.kpp': control (control.pi) has no parameter 'kpp' (did you mean 'kp'?)"
bad "a component that does not exist" "parameters = { { \"motr.k_m\", lower = 0.1, upper = 0.3 } }, $TG" \
	"fit: parameter 'motr.k_m': the actuator has no component 'motr' (did you mean 'motor'?"
bad "lower >= upper" "parameters = { { \"control.kp\", lower = 2, upper = 1 } }, $TG" \
	"fit: parameter 'control.kp': lower = 2 must be < upper = 1"
bad "start outside the bounds" "parameters = { { \"control.kp\", lower = 0.5, upper = 2, start = 3 } }, $TG" \
	"fit: parameter 'control.kp': start = 3 is outside [lower, upper] = [0.5, 2]"
bad "a bound in the wrong unit" \
	"parameters = { { \"cylinder.friction.viscous\", lower = \"1 bar\", upper = \"4e4 N*s/m\" } }, $TG" \
	"fit: parameter 'cylinder.friction.viscous': lower: '1 bar' is a pressure"
bad "a bound outside what the parameter accepts" \
	"parameters = { { \"motor.resistance\", lower = \"-1 Ohm\", upper = \"1 Ohm\" } }, $TG" \
	"fit: parameter 'motor.resistance': lower is outside what the parameter accepts" "(accepted: > 0 Ohm)"
bad "a non-finite bound" "parameters = { { \"control.kp\", lower = 0/0, upper = 2 } }, $TG" \
	"fit: parameter 'control.kp': lower = " "is not a finite number"
bad "a non-finite target value" "$P, targets = { { \"rise_time\", math.huge, tolerance = 0.01 } }" \
	"fit: target 'rise_time': value = inf is not a finite number"
bad "a target without tolerance or weight" "$P, targets = { { \"rise_time\", 0.1 } }" \
	"fit: target 'rise_time' needs a tolerance (the absolute error that counts as one, in the units of its value) or a weight"
bad "a target evaluate does not return" "$P, targets = { { \"rise_tim\", 0.1, tolerance = 0.01 } }" \
	"fit: the start point (control.kp = 1) failed: evaluate returned no 'rise_tim' for the target of that name (it returned: rise_time)"
bad "an unknown method" "$P, $TG, method = \"bobyqo\"" \
	"fit: unknown method 'bobyqo' (did you mean 'bobyqa'? known: bobyqa, neldermead, cobyla)"
bad "an unknown option" "$P, $TG, max_evaluation = 3" \
	"fit: unknown option 'max_evaluation' (did you mean 'max_evaluations'?)"
bad "a tolerance of zero" "$P, targets = { { \"rise_time\", 0.1, tolerance = 0 } }" \
	"fit: target 'rise_time': tolerance = 0 must be > 0"
bad "a tolerance in another unit than the value" "$P, targets = { { \"rise_time\", \"0.1 s\", tolerance = \"1 mm\" } }" \
	"fit: target 'rise_time': tolerance is a length (m), the value is a time (s)"
bad "a series of an unknown channel" \
	"$P, targets = { { \"x\", series = { t = { 0, 0.1 }, y = { 0, 0.001 } }, channel = \"xx\", tolerance = \"1 mm\" } }" \
	"fit: target 'x': the actuator's results have no channel 'xx' (did you mean 'x'?)"
bad "a series tolerance in the wrong unit" \
	"$P, targets = { { \"x\", series = { t = { 0, 0.1 }, y = { 0, 0.001 } }, tolerance = \"1 bar\" } }" \
	"fit: target 'x': tolerance is a pressure (Pa); channel 'x' is in m"
bad "a series whose times do not increase" \
	"$P, targets = { { \"x\", series = { t = { 0, 0.2, 0.1 }, y = { 0, 1, 2 } }, tolerance = \"1 mm\" } }" \
	"fit: target 'x': the times of the series must increase: t[3] = 0.1 follows t[2] = 0.2"
bad "a series target evaluate gives a number for" \
	"$P, targets = { { \"rise_time\", series = { t = { 0, 0.1 }, y = { 0, 0.001 } }, channel = \"x\", tolerance = \"1 mm\" } }" \
	"target 'rise_time' is a series: evaluate must return a run result for it"
bad "evaluate is not a function" "$P, $TG, evaluate = 3" "fit: 'evaluate' must be a function"
bad "a log scale with lower = 0" \
	"parameters = { { \"pump.leak_pressure\", lower = 0, upper = \"1e-12 m^3/(Pa*s)\", scale = \"log\" } }, $TG" \
	"fit: parameter 'pump.leak_pressure': scale = \"log\" needs lower > 0 (got 0 m^3/(Pa s))"
bad "a log scale with lower < 0" "parameters = { { \"load.force\", lower = \"-1 kN\", upper = \"1 kN\", scale = \"log\" } }, $TG" \
	"fit: parameter 'load.force': scale = \"log\" needs lower > 0 (got -1000 N)"
bad "an unknown scale" "parameters = { { \"control.kp\", lower = 0.5, upper = 2, scale = \"logarithmic\" } }, $TG" \
	"fit: parameter 'control.kp': unknown scale 'logarithmic' (known: linear, log)"
bad "a scale that is not a string" "parameters = { { \"control.kp\", lower = 0.5, upper = 2, scale = 10 } }, $TG" \
	"fit: parameter 'control.kp': scale must be \"linear\" or \"log\", got a number"
bad "a misspelt scale key" "parameters = { { \"control.kp\", lower = 0.5, upper = 2, scal = \"log\" } }, $TG" \
	"fit: parameters[1]: unknown option 'scal' (did you mean 'scale'?)"

# evaluate failing at the start, or returning a non-finite value there
cat > start.lua <<'LUA'
local eha = require "ehalab"
local act = require "sm" ()
local f = eha.fit { actuator = act, parameters = { { "control.kp", lower = 0.5, upper = 2 } },
  evaluate = function(a) error("the bench is not ready") end,
  targets = { { "rise_time", 0.1, tolerance = 0.01 } } }
LUA
run "$EHALAB" run start.lua
is "$RC" 2 "evaluate failing at the start: exit 2"
like "$ERR" "start.lua:3: fit: the start point (control.kp = 1) failed: start.lua:4: the bench is not ready" \
	"the start's error is raised, with both lines"
sed -i 's/error("the bench is not ready")/return { rise_time = 0\/0 }/' start.lua
run "$EHALAB" run start.lua
like "$ERR" "failed: evaluate returned a non-finite value for 'rise_time'" "a non-finite value from evaluate is refused"

# a runaway evaluate is stopped by --time-limit like any script
cat > runaway.lua <<'LUA'
local eha = require "ehalab"
local act = require "sm" ()
local n = 0
local f = eha.fit { actuator = act, parameters = { { "control.kp", lower = 0.5, upper = 2 } },
  evaluate = function(a)
    n = n + 1
    if n == 3 then while true do end end
    return { rise_time = a:spec().control.kp }
  end,
  targets = { { "rise_time", 0.1, tolerance = 0.01 } } }
print("not reached")
LUA
run timeout 60 "$EHALAB" --time-limit 1 run runaway.lua
is "$RC" 2 "a runaway evaluate: exit 2"
like "$ERR" "time limit" "stopped by the time limit, not recorded as a failure"
unlike "$OUT" "not reached" "the script does not go on"

# 5. eha.read_csv: comments, quoted names, the sandbox
printf '# measured on the bench\nt,"x [m]", v\n\n0, 1.5e-3, 2\n0.1,2e-3,-3\n' > bench.csv
cat > csv.lua <<'LUA'
local eha = require "ehalab"
local d = eha.read_csv(...)
print(#d.t, d.t[2], d["x [m]"][1], d.v[2])
LUA
run "$EHALAB" run csv.lua bench.csv
ok $RC "read_csv reads a CSV with a comment, a blank line and a quoted name${ERR:+: $ERR}"
like "$OUT" "2	0.1	0.0015	-3.0" "the columns by name, numbers"
mkdir -p sub && cp csv.lua sub/ && cp bench.csv sub/
run "$EHALAB" run sub/csv.lua bench.csv
like "$OUT" "2	0.1" "a relative name is found in the script's folder first"
run "$EHALAB" run csv.lua /etc/passwd
is "$RC" 2 "an absolute path is refused in the sandbox"
like "$ERR" "read_csv: '/etc/passwd' leaves the script's folder" "... saying why"
run "$EHALAB" run csv.lua ../bench.csv
like "$ERR" "read_csv: '../bench.csv' leaves the script's folder" "'..' is refused in the sandbox"
run "$EHALAB" --trust run csv.lua "$T/bench.csv"
like "$OUT" "2	0.1" "--trust reads an absolute path"
run "$EHALAB" run csv.lua nope.csv
like "$ERR" "read_csv: cannot open 'nope.csv'" "a missing file is named"
printf 't,x\n0,1\n0.1,abc\n' > broken.csv
run "$EHALAB" run csv.lua broken.csv
like "$ERR" "read_csv: broken.csv:3: column 'x': 'abc' is not a number" "a bad number: file, line, column"
printf 't,x\n0,1,2\n' > wide.csv
run "$EHALAB" run csv.lua wide.csv
like "$ERR" "read_csv: wide.csv:2: more fields than the 2 header columns" "a row with too many fields"

# 6. act:with: a new actuator, checked like a script's component; the old one unchanged
cat > with.lua <<'LUA'
local eha = require "ehalab"
local act = require "sm" ()
local b = act:with { ["cylinder.area"] = "50 cm2", ["cylinder.friction.coulomb"] = "0.5 kN", ["control.kp"] = 2 }
local s, t = act:spec(), b:spec()
print("area", s.cylinder.area, t.cylinder.area, t.cylinder.area_b)
print("friction", s.cylinder.friction.coulomb, t.cylinder.friction.coulomb, t.cylinder.friction.breakaway)
print("kp", s.control.kp, t.control.kp)
local r1 = assert(act:step { to = "5 mm", duration = "0.3 s" })
local r2 = assert(act:with {}:step { to = "5 mm", duration = "0.3 s" })
print("same", r1:final("x") == r2:final("x"))
local lugre = require "act" { cylinder = { friction = eha.friction.lugre { Fc = "300 N", Fs = "400 N",
  vs = "5 mm/s", sigma0 = "1e6 N/m", sigma1 = "1e3 N*s/m", sigma2 = "500 N*s/m" } } }
local l = lugre:with { ["cylinder.friction.Fc"] = "350 N", ["cylinder.friction.negative.sigma0"] = "2e6 N/m" }:spec().cylinder.friction
print("lugre", l.positive.Fc, l.negative.Fc, l.positive.sigma0, l.negative.sigma0)
for _, c in ipairs {
  { ["motr.k_m"] = 1 }, { ["motor.k_n"] = 1 }, { ["motor.resistance"] = "-1 Ohm" },
  { ["motor.resistance"] = "1 m" }, { ["cylinder.friction"] = 1 }, { ["cylinder.friction.coulomb"] = "2 kN" },
  { [""] = 1 },
} do
  local ok, msg = pcall(function() return act:with(c) end)
  print("error", msg)
end
LUA
run "$EHALAB" run with.lua
ok $RC "act:with runs${ERR:+: $ERR}"
like "$OUT" "area	0.00408	0.005	0.005" "the new area; area_b, derived from it, follows"
like "$OUT" "friction	1000.0	500.0	1500.0" "the Coulomb force changes; the explicit break-away force stays"
like "$OUT" "kp	1.0	2.0" "the gain changes in the new actuator only"
like "$OUT" "same	true" "act:with{} runs exactly like the original"
like "$OUT" "lugre	350.0	350.0	1000000.0	2000000.0" "LuGre: a parameter of both sets, or of one set"
like "$OUT" "error	with.lua:20: act:with: the actuator has no component 'motr' (did you mean 'motor'?" \
	"an unknown component: named, the nearest suggested, at the line of the call"
like "$OUT" "act:with: motor (motor.dc) has no parameter 'k_n' (did you mean 'k_m'?)" "an unknown parameter: the nearest suggested"
like "$OUT" "act:with: motor.dc: parameter 'resistance' = -1 Ohm is out of range (accepted: > 0 Ohm)" \
	"a value out of range: the constructor's message"
like "$OUT" "act:with: motor.dc: parameter 'resistance': '1 m' is a length (m), expected a resistance" "a wrong unit"
like "$OUT" "act:with: 'cylinder.friction' is a component (friction.coulomb), not a parameter" "a path to a component"
like "$OUT" "act:with: friction: break-away force 'breakaway' = 1500 N must be >= 'coulomb' = 2000 N" \
	"the component's own cross-check"
like "$OUT" "act:with: '' is not a parameter path" "an empty path"
done_testing
