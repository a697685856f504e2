#!/bin/bash
# Every example's procedures pass: `ehalab test examples/*.lua` (issue 3:
# the five actuators, the EHA study procedure and the bench smoke test).
. "$(dirname "$0")/lib.sh"
cd "$TOP" && run "$EHALAB" --plot-dump --out "$T" test examples/*.lua
is "$RC" 0 "ehalab test examples/*.lua exits 0"
unlike "$OUT" "not ok" "no check fails"
for ex in eha_study_20kN_steps frischemeier_eha_sm frischemeier_eha_sp frischemeier_bode yang2024_eha yang2024_cva yang2024_calibration yang2024_study frischemeier_sizing bench; do
	like "$OUT" "# examples/$ex.lua" "examples/$ex.lua ran"
done
n=$(printf '%s\n' "$OUT" | grep -c '^ok ')
[ "$n" -ge 170 ]; ok $? "at least 170 checks passed ($n)"
done_testing
