#!/bin/bash
# examples/yang2024_measured.lua, the calibration data of Yang 2024 (condition
# (a) only): it loads with require from a folder of its own (as installed),
# holds condition (a) and nothing else, and its numbers agree with each
# other the way the paper defines them: model input = output + the listed
# losses, efficiency = output / input, the output power of the test
# condition, and the test conditions of examples/yang2024_tests.lua.
. "$(dirname "$0")/lib.sh"
mkdir -p "$T/lib"
cp "$TOP/examples/yang2024_measured.lua" "$TOP/examples/yang2024_tests.lua" "$T/lib/"
cd "$T/lib" || exit 1

cat > check.lua <<'LUA'
-- prints "PASS<tab>what" or "FAIL<tab>what<tab>detail" per check
local m = require "yang2024_measured"
local yt = require "yang2024_tests"
local function report(ok, what, detail)
  print((ok and "PASS\t" or "FAIL\t") .. what .. (ok and "" or "\t" .. tostring(detail)))
end
local function near(got, want, tol, what)
  report(type(got) == "number" and math.abs(got - want) <= tol,
    string.format("%s: %.6g (want %.6g +- %.3g)", what, tonumber(got) or 0 / 0, want, tol), tostring(got))
end
local function keys(t)
  local k = {}
  for name in pairs(t) do k[#k + 1] = tostring(name) end
  table.sort(k)
  return table.concat(k, ",")
end

report(type(m) == "table", "require \"yang2024_measured\" returns a table")
report(type(m.source) == "string" and m.source:find("Actuators 2024, 13(4), 118", 1, true) ~= nil
       and m.source:find("10.3390/act13040118", 1, true) ~= nil, "the source names the paper and its DOI", m.source)
report(type(m.withheld) == "string" and m.withheld:find("(b)-(e)", 1, true) ~= nil
       and m.withheld:find("Never add them", 1, true) ~= nil, "the withheld note says (b)-(e) must never be added", m.withheld)

-- condition (a) and nothing else, anywhere in the file
report(keys(m) == "load_spectrum,source,velocity_step,withheld", "top-level keys", keys(m))
report(keys(m.load_spectrum) == "a", "load_spectrum holds condition (a) only", keys(m.load_spectrum))
report(keys(m.velocity_step) == "a", "velocity_step holds condition (a) only", keys(m.velocity_step))
local blind = {}
local function scan(t, path)
  for k, v in pairs(t) do
    if k == "b" or k == "c" or k == "d" or k == "e" then blind[#blind + 1] = path .. "." .. k end
    if type(v) == "table" then scan(v, path .. "." .. tostring(k)) end
  end
end
scan(m, "m")
report(#blind == 0, "no key names a withheld condition (b)-(e)", table.concat(blind, ", "))

-- every number says its unit in its key; all are finite and not negative
local bad = {}
local function units(t, path)
  for k, v in pairs(t) do
    local p = path .. "." .. tostring(k)
    if type(v) == "table" then units(v, p)
    elseif type(v) == "number" then
      local ok = (tostring(k):match("_W$") or tostring(k):match("_s$") or tostring(k):match("_m$") or
                  tostring(k):match("_N$") or tostring(k):match("_Hz$") or tostring(k):match("_pct$") or
                  tostring(k):match("_deg$") or tostring(k):match("_m_per_s$") or k == "periods_averaged")
      if not ok or v ~= v or v < 0 or v == math.huge then bad[#bad + 1] = p .. " = " .. tostring(v) end
    end
  end
end
units(m, "m")
report(#bad == 0, "every number has its unit in its key name (_W, _s, _pct, ...), finite, >= 0", table.concat(bad, ", "))

-- the load spectrum: the paper's own models, input = output + listed losses
local ls = m.load_spectrum.a
local em, cm = ls.eha.model, ls.cva.model
near(em.input_W, em.output_W + em.cylinder_leakage_loss_W + em.motor_loss_W + em.pump_loss_W, 0.5,
     "EHA model (Table 7): input = output + cylinder + motor + pump losses")
near(cm.input_W, cm.output_W + cm.pipeline_loss_W + cm.valve_throttling_loss_W + cm.cylinder_leakage_loss_W, 0.5,
     "CVA model (Table 6): input = output + pipeline + throttling + cylinder losses")
near(em.input_W, 971.2, 0.05, "EHA model input 592.3 + 27.6 + 233.6 + 117.7 W")
near(cm.input_W, 1663.3, 0.05, "CVA model input 589.1 + 61.3 + 987.9 + 25.0 W")
near(100 * em.output_W / em.input_W, em.efficiency_pct, 0.1, "EHA model: efficiency = output / input [%]")
near(100 * cm.output_W / cm.input_W, cm.efficiency_pct, 0.1, "CVA model: efficiency = output / input [%]")
near(100 * ls.eha.prototype.output_W / ls.eha.prototype.input_W, ls.eha.prototype.efficiency_pct, 0.1,
     "EHA prototype (Table 14): efficiency = output / input [%]")
near(100 * ls.cva.prototype.output_W / ls.cva.prototype.input_W, ls.cva.prototype.efficiency_pct, 0.1,
     "CVA prototype (Table 13): efficiency = output / input [%]")
-- the shares the release notes quote: EHA losses 379 W, motor 62 %, pump 31 %, cylinder 7 %;
-- the CVA pipeline about 4 % of the supply power
local loss = em.cylinder_leakage_loss_W + em.motor_loss_W + em.pump_loss_W
near(loss, 379, 0.5, "EHA model losses in all [W]")
local function pct(x) return math.floor(100 * x + 0.5) end
report(pct(em.motor_loss_W / loss) == 62 and pct(em.pump_loss_W / loss) == 31 and pct(em.cylinder_leakage_loss_W / loss) == 7,
       "EHA loss shares: motor 62 %, pump 31 %, cylinder 7 %")
report(pct(cm.pipeline_loss_W / cm.input_W) == 4, "CVA pipeline loss about 4 % of the supply power",
       100 * cm.pipeline_loss_W / cm.input_W)

-- the output power of the condition: F in phase with v does (1/2) F0 x0 w;
-- with the printed 5 kN it would be 58.9 W, ten times too little
local w = 2 * math.pi * ls.frequency_Hz
local ideal = 0.5 * ls.force_amplitude_N * ls.displacement_amplitude_m * w
near(ideal, 589.05, 0.01, "(1/2) F0 x0 w of condition (a) with F0 = 50 kN [W]")
near(cm.output_W, ideal, 0.01 * ideal, "CVA model output within 1 % of (1/2) F0 x0 w")
near(em.output_W, ideal, 0.01 * ideal, "EHA model output within 1 % of (1/2) F0 x0 w")
near(ls.cva.prototype.output_W, ideal, 0.1 * ideal, "CVA prototype output within 10 % of (1/2) F0 x0 w")
near(ls.eha.prototype.output_W, ideal, 0.1 * ideal, "EHA prototype output within 10 % of (1/2) F0 x0 w")

-- the same conditions as the examples' test module
local c = yt.spectrum[1]
report(c.id == "a" and c.f == ls.frequency_Hz and c.x0 == ls.displacement_amplitude_m and c.F0 == ls.force_amplitude_N,
       "load spectrum (a) is yang2024_tests.spectrum[1]")
local vs, s = m.velocity_step.a, yt.steps[1]
report(s.id == "a" and s.v0 == vs.initial_velocity_m_per_s and s.v1 == vs.terminal_velocity_m_per_s and s.F == vs.load_N,
       "velocity step (a) is yang2024_tests.steps[1]")

-- velocity step (a): seconds, tens of milliseconds, the EHA about 3.5 times the CVA
for _, who in ipairs { "cva", "eha" } do
  for _, what in ipairs { "model_response_s", "prototype_response_s" } do
    local t = vs[who][what]
    report(type(t) == "number" and t > 0.005 and t < 0.2, string.format("%s %s in seconds (%s)", who, what, tostring(t)))
  end
end
local ratio = vs.eha.model_response_s / vs.cva.model_response_s
report(ratio > 3 and ratio < 4, string.format("EHA model step about 3.5 times the CVA's (%.2f)", ratio))
LUA

run "$EHALAB" run check.lua
ok $RC "the checker ran"
[ "$RC" -ne 0 ] && printf '%s\n' "$ERR" | sed 's/^/#   /'
n=0
while IFS="$(printf '\t')" read -r verdict what detail; do
	case "$verdict" in
	PASS) ok 0 "$what"; n=$((n + 1)) ;;
	FAIL) ok 1 "$what"; echo "#   $detail"; n=$((n + 1)) ;;
	esac
done <<EOF
$OUT
EOF
[ "$n" -ge 30 ]; ok $? "at least 30 checks ran ($n)"

# the file is an example too: `ehalab test examples/*.lua` runs it
cd "$TOP" && run "$EHALAB" --out "$T/out" test examples/yang2024_measured.lua
is "$RC" 0 "ehalab test examples/yang2024_measured.lua exits 0 (a data module, no procedures)"
unlike "$OUT" "not ok" "... and reports no failure"
done_testing
