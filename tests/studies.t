#!/bin/bash
# act:load_spectrum, act:velocity_step, act:holding and eha.mission against
# closed forms on a linear actuator, bad input (tests/lua/studies.lua, run
# beside the examples).
. "$(dirname "$0")/lib.sh"
cp "$TOP"/examples/*.lua "$TOP/tests/lua/studies.lua" "$T/"
cd "$T" || exit 1
run "$EHALAB" test studies.lua
printf '%s\n' "$OUT" | grep -E '^(not )?ok ' | sed 's/^\(not \)\{0,1\}ok [0-9]* - /&studies.lua: /' | while read -r line; do echo "# $line"; done
is "$RC" 0 "studies.lua: every check passes${ERR:+ ($ERR)}"
n=$(printf '%s\n' "$OUT" | grep -c '^ok ')
[ "$n" -ge 81 ]; ok $? "studies.lua: at least 81 checks passed ($n)"
unlike "$OUT" "not ok" "studies.lua: no check fails"
done_testing
