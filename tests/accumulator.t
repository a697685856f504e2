#!/bin/bash
# Issue 8's new component through the new path: the gas-charged boost
# accumulator in Yang's EHA (tests/lua/accumulator.lua, run beside the
# examples it loads).
. "$(dirname "$0")/lib.sh"
cp "$TOP"/examples/*.lua "$TOP/tests/lua/accumulator.lua" "$T/"
cd "$T" || exit 1
run "$EHALAB" test accumulator.lua
printf '%s\n' "$OUT" | grep -E '^(not )?ok ' | sed 's/^\(not \)\{0,1\}ok [0-9]* - /&accumulator.lua: /' | while read -r line; do echo "# $line"; done
# every check passes; the run that drains the accumulator on purpose is the
# one unfinished simulation, which `ehalab test` reports and counts (exit 1)
is "$RC" 1 "accumulator.lua: exit 1 for the one unfinished simulation"
like "$ERR" "1 simulation could not be finished" "accumulator.lua: the drained run is the only one unfinished"
n=$(printf '%s\n' "$OUT" | grep -c '^ok ')
[ "$n" -ge 14 ]; ok $? "accumulator.lua: at least 14 checks passed ($n)"
unlike "$OUT" "not ok" "accumulator.lua: no check fails"
done_testing
