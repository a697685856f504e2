#!/bin/bash
# ehalab.weight: Frischemeier's weight and envelope estimates (section 4)
# for the designs of examples/frischemeier_sizing.lua with the illustrative
# coefficients of examples/frischemeier_weight_example.lua, against hand
# calculations; the envelope rules; bad input (tests/lua/weight.lua).
. "$(dirname "$0")/lib.sh"
cp "$TOP"/examples/*.lua "$TOP/tests/lua/weight.lua" "$T/"
cd "$T" || exit 1
run "$EHALAB" test weight.lua
printf '%s\n' "$OUT" | grep -E '^(not )?ok ' | sed 's/^\(not \)\{0,1\}ok [0-9]* - /&weight.lua: /' | while read -r line; do echo "# $line"; done
is "$RC" 0 "weight.lua: every check passes${ERR:+ ($ERR)}"
n=$(printf '%s\n' "$OUT" | grep -c '^ok ')
[ "$n" -ge 75 ]; ok $? "weight.lua: at least 75 checks passed ($n)"
unlike "$OUT" "not ok" "weight.lua: no check fails"
# the estimate's text carries the mark
cat > "$T/mark.lua" <<'LUA'
local test = require "ehalab.test"
local register = test.procedure
test.procedure = function() end      -- the sizing example's own simulations are tests/examples.t's
local d = require("frischemeier_sizing").designs[1].design
test.procedure = register
print(require("ehalab.weight").estimate(d, require "frischemeier_weight_example", { valves = 6 }):text())
LUA
run "$EHALAB" run mark.lua
like "$OUT" "ILLUSTRATIVE: illustrative coefficients, not data" "the printed sheet is marked illustrative"
like "$OUT" "total wet mass" "the printed sheet has the total"
done_testing
