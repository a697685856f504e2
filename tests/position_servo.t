#!/bin/bash
# Issue 14's benchmark model: the procedures of tests/lua/position_servo_test.lua
# (a converged reference and the default run against it, the parts the model
# needed, their bad-input errors), run beside the examples they load.
. "$(dirname "$0")/lib.sh"
cp "$TOP"/examples/*.lua "$TOP/tests/lua/position_servo_test.lua" "$T/"
cd "$T" || exit 1
run "$EHALAB" test position_servo_test.lua
printf '%s\n' "$OUT" | sed 's/^/# /'
is "$RC" 0 "position_servo_test.lua: every check passes${ERR:+ ($ERR)}"
n=$(printf '%s\n' "$OUT" | grep -c '^ok ')
[ "$n" -ge 35 ]; ok $? "position_servo_test.lua: at least 35 checks passed ($n)"
unlike "$OUT" "not ok" "position_servo_test.lua: no check fails"
done_testing
