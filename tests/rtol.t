#!/bin/bash
# Issue 14, goal 3: every example and the benchmark model take fewer steps
# at a looser tolerance (tests/lua/rtol.lua), under a time limit that only a
# stall reaches.
. "$(dirname "$0")/lib.sh"
cp "$TOP"/examples/*.lua "$TOP/tests/lua/rtol.lua" "$T/"
cd "$T" || exit 1
run "$EHALAB" --time-limit 300 test rtol.lua
printf '%s\n' "$OUT" | sed 's/^/# /'
is "$RC" 0 "rtol.lua: every check passes${ERR:+ ($ERR)}"
n=$(printf '%s\n' "$OUT" | grep -c '^ok ')
[ "$n" -ge 66 ]; ok $? "rtol.lua: at least 66 checks passed ($n)"
unlike "$OUT" "not ok" "rtol.lua: no check fails"
done_testing
