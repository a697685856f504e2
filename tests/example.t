#!/bin/bash
# The example procedure of the EHA study (examples/eha_study_20kN_steps.lua):
# 9 checks pass, the three steps settle within 1 s, the energy balance of
# each closes within 0.5 %, and its report, CSVs and figures land in --out.
. "$(dirname "$0")/lib.sh"
EX=$TOP/examples/eha_study_20kN_steps.lua

run timeout 120 "$EHALAB" --plot-dump --out "$T/dump" test "$EX"
is "$RC" 0 "ehalab --plot-dump test examples/eha_study_20kN_steps.lua exits 0"
is "$(printf '%s\n' "$OUT" | grep -c '^ok ')" 12 "12 ok lines (per step: run, settling, settled to the command, balance)"
is "$(printf '%s\n' "$OUT" | grep -c '^not ok')" 0 "no 'not ok' line"
like "$OUT" "
1..12" "the plan 1..12"
like "$OUT" "set encoding utf8" "--plot-dump: the figures went to stdout as gnuplot streams"

# settling times of the three steps, as the TAP lines print them (in s)
for i in 1 2 3; do
	st=$(printf '%s\n' "$OUT" | sed -n "s/^ok [0-9]* - EHA-DYN-0$i: settling time (2 %), [0-9]* mm step: \([0-9.e+-]*\) s (<= 1 s)$/\1/p")
	[ -n "$st" ] && awk -v v="$st" 'BEGIN { exit !(v > 0 && v <= 1) }'
	ok $? "step $i: settling time $st s is <= 1 s"
done
# energy balance residuals (relative, so 0.005 is 0.5 %)
for i in 1 2 3; do
	res=$(printf '%s\n' "$OUT" | sed -n "s/^ok [0-9]* - EHA-PWR-0$i: energy balance residual, [0-9]* mm step: \([0-9.e+-]*\) (<= 0.005)$/\1/p")
	[ -n "$res" ] && awk -v v="$res" 'BEGIN { if (v < 0) v = -v; exit !(v <= 0.005) }'
	ok $? "step $i: energy balance residual $res is within 0.5 %"
done
# the same from the report table (the last column, in % of the input energy)
rep=$T/dump/eha_study_20kN_report.txt
[ -s "$rep" ]; ok $? "the report was written below --out"
n=0
for step in "10 mm" "25 mm" "50 mm"; do
	pct=$(grep "^$step .* J " "$rep" | awk '{ print $(NF - 1) }')
	[ -n "$pct" ] && awk -v v="$pct" 'BEGIN { if (v < 0) v = -v; exit !(v <= 0.5) }'
	ok $? "report: $step step balance residual $pct % is within 0.5 %"
	st=$(grep "^$step " "$rep" | head -1 | awk '{ print $5 }')
	[ -n "$st" ] && awk -v v="$st" 'BEGIN { exit !(v > 0 && v <= 1) }'
	ok $? "report: $step step settling time $st s is <= 1 s"
done
for tag in 10mm 25mm 50mm; do
	[ -s "$T/dump/eha_study_20kN_step_$tag.csv" ]; ok $? "the CSV of the $tag step is there"
done
is "$(find "$T/dump" -name '*.tmp.*' | wc -l)" 0 "no temporary file in --out"

# with a real gnuplot, the figures are PNG files
if command -v gnuplot > /dev/null; then
	run timeout 120 "$EHALAB" --out "$T/real" test "$EX"
	is "$RC" 0 "the procedure with gnuplot exits 0"
	for tag in 10mm 25mm 50mm; do
		png=$T/real/eha_study_20kN_step_$tag.png
		is "$(head -c 8 "$png" 2>/dev/null | od -An -tx1 | tr -d ' \n')" "89504e470d0a1a0a" "the $tag figure is a PNG"
	done
else
	for i in 1 2 3 4; do ok 0 "# SKIP gnuplot is not installed"; done
fi

done_testing
