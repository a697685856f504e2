#!/bin/bash
# act:bode, the sine dwell (issue 9, items 1, 7 and 8), through `ehalab
# test`: the procedures of tests/lua/freq.lua, run beside the examples they
# load.
. "$(dirname "$0")/lib.sh"
cp "$TOP"/examples/*.lua "$TOP/tests/lua/freq.lua" "$T/"
cd "$T" || exit 1
run "$EHALAB" test freq.lua
printf '%s\n' "$OUT" | grep -E '^(not )?ok |^# ' | sed 's/^\(not \)\{0,1\}ok [0-9]* - /&freq.lua: /' | while read -r line; do echo "# $line"; done
is "$RC" 0 "freq.lua: every check passes${ERR:+ ($ERR)}"
n=$(printf '%s\n' "$OUT" | grep -c '^ok ')
[ "$n" -ge 35 ]; ok $? "freq.lua: at least 35 checks passed ($n)"
unlike "$OUT" "not ok" "freq.lua: no check fails"
done_testing
