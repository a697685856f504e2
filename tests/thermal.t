#!/bin/bash
# thermal.accumulator (Frischemeier 3.3, eqs 5-7): the equations against hand
# calculations, a duty point from a run's ledger, the self-sufficient case and
# bad input (tests/lua/thermal.lua, run beside the examples it loads).
. "$(dirname "$0")/lib.sh"
cp "$TOP"/examples/*.lua "$TOP/tests/lua/thermal.lua" "$T/"
cd "$T" || exit 1
run "$EHALAB" test thermal.lua
printf '%s\n' "$OUT" | grep -E '^(not )?ok ' | sed 's/^\(not \)\{0,1\}ok [0-9]* - /&thermal.lua: /' | while read -r line; do echo "# $line"; done
is "$RC" 0 "thermal.lua: every check passes${ERR:+ ($ERR)}"
n=$(printf '%s\n' "$OUT" | grep -c '^ok ')
[ "$n" -ge 55 ]; ok $? "thermal.lua: at least 55 checks passed ($n)"
unlike "$OUT" "not ok" "thermal.lua: no check fails"
done_testing
