#!/bin/bash
# eha.sensitivity: Yang's sample-based index on outputs with known
# difference quotients, conditions, bad input, and a real EHA-SM case
# (tests/lua/sensitivity.lua, run beside the examples).
. "$(dirname "$0")/lib.sh"
cp "$TOP"/examples/*.lua "$TOP/tests/lua/sensitivity.lua" "$T/"
cd "$T" || exit 1
run "$EHALAB" test sensitivity.lua
printf '%s\n' "$OUT" | grep -E '^(not )?ok ' | sed 's/^\(not \)\{0,1\}ok [0-9]* - /&sensitivity.lua: /' | while read -r line; do echo "# $line"; done
is "$RC" 0 "sensitivity.lua: every check passes${ERR:+ ($ERR)}"
n=$(printf '%s\n' "$OUT" | grep -c '^ok ')
[ "$n" -ge 41 ]; ok $? "sensitivity.lua: at least 41 checks passed ($n)"
unlike "$OUT" "not ok" "sensitivity.lua: no check fails"
done_testing
