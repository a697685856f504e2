#!/bin/bash
# Issue 9, item 2: act:linearize on Frischemeier's EHA-SM and EHA-SP examples
# through `ehalab test`: the procedures of tests/lua/linear.lua (eigenvalue
# tables, the loop gain, the hydraulic mode's closed form, the Bode, bad
# input), run beside the examples they load.
. "$(dirname "$0")/lib.sh"
cp "$TOP"/examples/frischemeier_eha_sm.lua "$TOP"/examples/frischemeier_eha_sp.lua "$TOP/tests/lua/linear.lua" "$T/"
cd "$T" || exit 1
run "$EHALAB" test linear.lua
printf '%s\n' "$OUT" | grep -E '^(not )?ok ' | sed 's/^\(not \)\{0,1\}ok [0-9]* - /&linear.lua: /' | while read -r line; do echo "# $line"; done
is "$RC" 0 "linear.lua: every check passes${ERR:+ ($ERR)}"
n=$(printf '%s\n' "$OUT" | grep -c '^ok ')
[ "$n" -ge 70 ]; ok $? "linear.lua: at least 70 checks passed ($n)"
unlike "$OUT" "not ok" "linear.lua: no check fails"
# the eigenvalue tables are in the report (TAP comments)
like "$OUT" "EHA-SM, sliding, 0.00 kN (sliding): rod: stuck (break-away 1500 N), taken as sliding" "the EHA-SM's table says which mode it used"
like "$OUT" "EHA-SP, operating_point, 48.75 kN (operating_point): rod: stuck (break-away 1500 N): x and v do not move" "the EHA-SP's too"
done_testing
