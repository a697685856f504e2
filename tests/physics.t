#!/bin/bash
# Issue 7's physics through `ehalab test`: the procedures of
# tests/lua/physics.lua, run beside the examples they load, and a
# requirement on a rod that cannot move, which must fail with the reason.
. "$(dirname "$0")/lib.sh"
cp "$TOP"/examples/*.lua "$TOP/tests/lua/physics.lua" "$T/"
cd "$T" || exit 1
run "$EHALAB" test physics.lua
printf '%s\n' "$OUT" | grep -E '^(not )?ok ' | sed 's/^\(not \)\{0,1\}ok [0-9]* - /&physics.lua: /' | while read -r line; do echo "# $line"; done
is "$RC" 0 "physics.lua: every check passes${ERR:+ ($ERR)}"
n=$(printf '%s\n' "$OUT" | grep -c '^ok ')
[ "$n" -ge 38 ]; ok $? "physics.lua: at least 38 checks passed ($n)"
unlike "$OUT" "not ok" "physics.lua: no check fails"

cat > stuck.lua <<'LUA'
local test = require "ehalab.test"
local sm = require "frischemeier_eha_sm"
local stuck = sm.actuator:with { ["cylinder.friction.breakaway"] = 1e9, ["cylinder.friction.coulomb"] = 1e9 }
test.procedure("a step requirement on a stuck rod", function(t)
  local r = assert(stuck:step { to = "10 mm", duration = "0.5 s" })
  t:max("REQ-RISE", "rise time", r.metrics.rise_time, "0.2 s")
  t:max("REQ-SETTLE", "settling time", r.metrics.settling_time, "0.5 s")
end)
LUA
run "$EHALAB" test stuck.lua
is "$RC" 1 "a stuck rod fails its step requirements (exit 1)"
like "$OUT" "not ok 1 - REQ-RISE: rise time: not reached (NaN) (<= 0.2 s)" "the rise-time check fails, saying it was not reached"
like "$OUT" "not ok 2 - REQ-SETTLE: settling time: not reached (NaN) (<= 0.5 s)" "the settling check fails, saying it was not reached"
done_testing
