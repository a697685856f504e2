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
# the report each study writes (the procedure "studies: each writes its report")
for f in load-spectra velocity-steps holding mission sensitivity; do
	[ -s "studies-$f.csv" ]; ok $? "studies: the $f table's CSV is written"
	sig=$(head -c 4 "studies-$f.png" 2>/dev/null | od -An -tx1 | tr -d ' \n')
	[ "$f" = load-spectra ] && sig=$(head -c 4 "studies-$f-losses.png" | od -An -tx1 | tr -d ' \n')
	[ "$f" = mission ] && sig=$(head -c 4 "studies-$f-losses.png" | od -An -tx1 | tr -d ' \n')
	is "$sig" "89504e47" "studies: the $f figure is a PNG"
done
like "$(head -1 studies-load-spectra.csv)" "test,amplitude (mm),frequency (Hz),load (kN),input (W),output (W)" "the load spectra's CSV header"
like "$(cat studies.md)" "| slow | 5 | 0.5 | 2 |" "the Markdown's load-spectrum row"
like "$(cat studies.md)" "| up | 0 | 20 | 4 |" "the Markdown's velocity-step row"
like "$(cat studies.md)" "| mission | - | 100.0 |" "the Markdown's mission total"
done_testing
