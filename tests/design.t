#!/bin/bash
# eha.design: the rating method against hand calculations, Kloss, the
# iterations, what cannot be met and bad input (tests/lua/design.lua).
. "$(dirname "$0")/lib.sh"
cp "$TOP"/examples/*.lua "$TOP/tests/lua/design.lua" "$T/"
cd "$T" || exit 1
run "$EHALAB" test design.lua
printf '%s\n' "$OUT" | grep -E '^(not )?ok ' | sed 's/^\(not \)\{0,1\}ok [0-9]* - /&design.lua: /' | while read -r line; do echo "# $line"; done
is "$RC" 0 "design.lua: every check passes${ERR:+ ($ERR)}"
n=$(printf '%s\n' "$OUT" | grep -c '^ok ')
[ "$n" -ge 60 ]; ok $? "design.lua: at least 60 checks passed ($n)"
unlike "$OUT" "not ok" "design.lua: no check fails"
done_testing
