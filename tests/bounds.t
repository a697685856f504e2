#!/bin/bash
# Bode requirement bounds: each verdict, and a failure names the id, the
# frequency, the value and the limit (tests/lua/bounds.lua).
. "$(dirname "$0")/lib.sh"
cp "$TOP/tests/lua/bounds.lua" "$T/"
cd "$T" || exit 1
run "$EHALAB" test bounds.lua
is "$RC" 1 "bounds.lua: exit 1, three bounds fail on purpose"
like "$OUT" "ok 1 - B-UP-PASS: upper bound, -12 dB/decade from 4 Hz: worst at 1 Hz: 0 dB (<= 0 dB at 1 Hz" "an upper bound that holds"
like "$OUT" "not ok 2 - B-UP-FAIL: upper bound, -20 dB/decade from 2 Hz: worst at 4 Hz: -2 dB (<= -6.021 dB at 4 Hz (0 dB, -20 dB/decade from 2 Hz))" \
	"a failing upper bound names the frequency, the value and the limit"
like "$OUT" "ok 3 - B-LO-PASS" "a lower bound that holds"
like "$OUT" "not ok 4 - B-LO-FAIL: lower bound, too high: worst at 8 Hz: -10 dB (>= -1 dB at 8 Hz (lower gain bound))" "a failing lower bound"
like "$OUT" "ok 5 - B-PH-PASS: phase lag bound: worst at 8 Hz: -90 deg (>= -100 deg at 8 Hz (phase bound))" "a phase bound that holds"
like "$OUT" "not ok 6 - B-PH-FAIL" "a failing phase bound"
like "$OUT" "ok 7 - B-CLASS" "amplitude classes"
like "$OUT" "ok 8 - B-HZ" "frequencies in Hz"
like "$OUT" "3 of 8 checks failed, 0 errors" "three of eight fail"
done_testing
