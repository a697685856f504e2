#!/bin/bash
# Study reports (ehalab.report): a report with three tables and a bar and a
# line figure (tests/lua/report_build.lua, whose procedures read the CSV
# back with eha.read_csv and compare with ==), compared here file by file
# with the exact text it must have; PNG and SVG that are real pictures of
# the size asked; hostile text that stays text in Markdown, CSV and gnuplot;
# the streams under --plot-dump; the report when gnuplot fails and the
# names that would leave --out (tests/lua/report_fail.lua).
. "$(dirname "$0")/lib.sh"
cp "$TOP/tests/lua/report_build.lua" "$TOP/tests/lua/report_fail.lua" "$T/"
cd "$T" || exit 1

# ------------------------------------------------------------- the report
run timeout 120 "$EHALAB" --out out test report_build.lua
printf '%s\n' "$OUT" | grep '^not ok' -A3 | sed 's/^/# /'
is "$RC" 0 "report_build.lua: every check passes${ERR:+ ($ERR)}"
n=$(printf '%s\n' "$OUT" | grep -c '^ok ')
[ "$n" -ge 55 ]; ok $? "report_build.lua: at least 55 checks passed ($n)"

# same GOT-FILE WANT-FILE NAME: the files are identical (a diff on failure)
same() {
	if cmp -s "$1" "$2"; then ok 0 "$3"; else ok 1 "$3"; diff "$2" "$1" | head -20 | sed 's/^/#   /'; fi
}

cat > want.md <<'EOF'
# Report test: EHA \| CVA

Step tests of two actuators; a run that failed is a cell with the reason.

**Table 1.** Step responses ([rep-steps.csv](rep-steps.csv))

| case | x (mm) | t\_rise (s) | ok |
| --- | ---: | ---: | --- |
| 10 mm | 10.00 | 0.0123 | true |
| 50 mm | 50.00 | 0.087 | false |
| failed \| run | - | - | - |
| 25 mm | solver failed at t = 0.25 s | 7 | - |

## Numbers

**Table 2.** Exact values ([rep-values.csv](rep-values.csv))

| a (m) | b |
| ---: | ---: |
| 0.1 | 0.333333 |
| 1e+300 | -2.5e-07 |
| 3.14159 | 4.94066e-324 |
| -0 | 1.23457e+17 |
| inf | -inf |
| 2 | - |
| 0.3 | 100 |

**Table 3.** x\](javascript:alert(1)) \| y ([rep-hostile.csv](rep-hostile.csv))

| text | n |
| --- | ---: |
| a \| b | 1 |
| line one<br>line two | 2 |
| say "hi", twice | 3 |
| \[click\](javascript:alert(1)) | 4 |
| \<script\>alert(1)\</script\> | 5 |
| \# not a heading | 6 |
| \*bold\* \_it\_ \`code\` | 7 |

## Figures

![Figure 1. Loss shares](rep-losses.png)

**Figure 1.** Loss shares ([rep-losses.svg](rep-losses.svg))

![Figure 2. A line](rep-step.png)

**Figure 2.** A line ([rep-step.svg](rep-step.svg))

## Files

- [rep-steps.csv](rep-steps.csv): Table 1
- [rep-values.csv](rep-values.csv): Table 2
- [rep-hostile.csv](rep-hostile.csv): Table 3
- [rep-losses.png](rep-losses.png): Figure 1
- [rep-losses.svg](rep-losses.svg): Figure 1
- [rep-step.png](rep-step.png): Figure 2
- [rep-step.svg](rep-step.svg): Figure 2
EOF
same out/rep.md want.md "the Markdown: title, text, pipe tables (numbers ---:), escaped cells, figures, the file list"
# the lines that matter most, one by one, so a failure says which
md=$(cat out/rep.md)
for line in '| case | x (mm) | t\_rise (s) | ok |' '| --- | ---: | ---: | --- |' \
	'| 10 mm | 10.00 | 0.0123 | true |' '| failed \| run | - | - | - |' \
	'| 25 mm | solver failed at t = 0.25 s | 7 | - |' '| 2 | - |' \
	'| line one<br>line two | 2 |' '| \[click\](javascript:alert(1)) | 4 |' \
	'| \<script\>alert(1)\</script\> | 5 |' \
	'**Table 3.** x\](javascript:alert(1)) \| y ([rep-hostile.csv](rep-hostile.csv))' \
	'![Figure 1. Loss shares](rep-losses.png)' '**Figure 1.** Loss shares ([rep-losses.svg](rep-losses.svg))'; do
	printf '%s\n' "$md" | grep -qxF -- "$line"; ok $? "Markdown line: $line"
done
printf '%s\n' "$md" | grep -qE '(^|[^\\])\]\(javascript:'; [ $? -ne 0 ]; ok $? "no unescaped ](javascript: link survives"

printf '%s\n' 'case,x (mm),t_rise (s),ok' '10 mm,10.004,0.0123456,true' '50 mm,49.9951,0.087,false' \
	'failed | run,nan,,' '25 mm,solver failed at t = 0.25 s,7,' > want-steps.csv
same out/rep-steps.csv want-steps.csv "CSV of the steps: units as 'name (unit)', full precision, NaN as nan, empty cells empty"
printf '%s\n' 'a (m),b' '0.1,0.3333333333333333' '1e300,-2.5e-7' '3.141592653589793,5e-324' \
	'-0,1.2345678901234566e17' 'inf,-inf' '2,nan' '0.30000000000000004,100' > want-values.csv
same out/rep-values.csv want-values.csv "CSV of the values: the shortest digits that read back exactly"
printf '%s\n' 'text,n' 'a | b,1' '"line one' 'line two",2' '"say ""hi"", twice",3' \
	'[click](javascript:alert(1)),4' '<script>alert(1)</script>,5' '"# not a heading",6' \
	'*bold* _it_ `code`,7' > want-hostile.csv
same out/rep-hostile.csv want-hostile.csv "CSV of hostile text: RFC 4180 quoting, quotes doubled, '#' quoted"

# --------------------------------------------------------------- figures
png_size() { od -An -tu1 -j16 -N8 "$1" | awk '{ print $1 * 16777216 + $2 * 65536 + $3 * 256 + $4 "x" $5 * 16777216 + $6 * 65536 + $7 * 256 + $8 }'; }
for f in losses step; do
	png=out/rep-$f.png
	is "$(head -c 8 "$png" | od -An -tx1 | tr -d ' \n')" "89504e470d0a1a0a" "rep-$f.png has the PNG signature"
	[ "$(stat -c %s "$png")" -gt 5000 ]; ok $? "rep-$f.png is a picture, not a stub ($(stat -c %s "$png") bytes)"
	svg=out/rep-$f.svg
	[ "$(head -c 5 "$svg")" = "<?xml" ] && [ "$(tr -d ' \n' < "$svg" | tail -c 6)" = "</svg>" ] &&
		[ "$(grep -o '<g[ >]' "$svg" | wc -l)" -eq "$(grep -o '</g>' "$svg" | wc -l)" ]
	ok $? "rep-$f.svg is one XML document (<?xml ... </svg>, <g> balanced)"
done
is "$(png_size out/rep-losses.png)" "900x600" "the bar PNG has the default size (900 x 600)"
is "$(png_size out/rep-step.png)" "640x480" "the line PNG has the size asked (640 x 480)"
svg=$(cat out/rep-losses.svg)
for text in '<text>motor</text>' '<text>pump</text>' "<text>a'; system('touch pwned'); '</text>" \
	'<text>FPVS</text>' '<text>VPFS</text>' '<text>energy per component</text>' '<text>E [J]</text>'; do
	like "$svg" "$text" "the bar SVG shows $text"
done
[ ! -e pwned ] && [ ! -e out/pwned ]; ok $? "the category a'; system('touch pwned'); ' ran nothing"
is "$(find . -name '*.tmp.*' | wc -l)" 0 "no temporary file is left"

# written to a temporary name and renamed: a new inode each time (the CSV
# and the PNG, written once per run; the Markdown is written twice, and the
# file system may hand its first inode back to the second)
ino1=$(stat -c %i out/rep-losses.png)
ino2=$(stat -c %i out/rep-steps.csv)
run timeout 120 "$EHALAB" --out out test report_build.lua
is "$RC" 0 "the report written again"
[ "$ino1" != "$(stat -c %i out/rep-losses.png)" ] && [ "$ino2" != "$(stat -c %i out/rep-steps.csv)" ]
ok $? "the PNG and the CSV were replaced by a rename, not rewritten in place"

# ------------------------------------------------------------ --plot-dump
mkdir dump && cp report_build.lua dump/
cd dump || exit 1
run timeout 120 "$EHALAB" --plot-dump --out out test report_build.lua
cd "$T" || exit 1
is "$RC" 0 "under --plot-dump the report is written too"
like "$OUT" "set xtics ('motor' 1, 'pump' 2, 'a''; system(''touch pwned''); ''' 3) noenhanced" \
	"--plot-dump: the categories as quoted tics"
like "$OUT" "plot \$EHA_1 using 1:2:3:4:5:6 with boxxyerror title 'FPVS' noenhanced, \$EHA_2 using 1:2:3:4:5:6 with boxxyerror title 'VPFS' noenhanced" \
	"--plot-dump: bars as filled boxes, side by side"
like "$OUT" "\$EHA_1 << EOD
0.80000000000000004 41.5 0.60000000000000009 1 0 41.5
" "--plot-dump: the first bar's corners"
[ -s dump/out/rep.md ] && [ -s dump/out/rep-values.csv ] && [ ! -e dump/out/rep-losses.png ] && [ ! -e dump/out/rep-losses.svg ]
ok $? "--plot-dump: the Markdown and CSVs are written, no figure file"

# ------------------------------------------------------- gnuplot failing
run timeout 60 env EHALAB_GNUPLOT=/bin/false "$EHALAB" --out out test report_fail.lua
printf '%s\n' "$OUT" | grep '^not ok' -A3 | sed 's/^/# /'
is "$RC" 0 "report_fail.lua: every check passes${ERR:+ ($ERR)}"
n=$(printf '%s\n' "$OUT" | grep -c '^ok ')
[ "$n" -ge 10 ]; ok $? "report_fail.lua: at least 10 checks passed ($n)"
cat > want-fail.md <<'EOF'
# Without gnuplot

**Table 1.** ([nognuplot-t.csv](nognuplot-t.csv))

| x | y |
| ---: | ---: |
| 1 | 2.5 |
| 2 | 0.1 |

**Figure 1.** Bars (not drawn: gnuplot failed (exit status 1))

## Files

- [nognuplot-t.csv](nognuplot-t.csv): Table 1
- nognuplot-bars.png: Figure 1, not written: gnuplot failed (exit status 1)
- nognuplot-bars.svg: Figure 1, not written: gnuplot failed (exit status 1)
EOF
same out/nognuplot.md want-fail.md "without gnuplot: the Markdown with the figure not drawn and why"
[ -s out/nognuplot-t.csv ] && [ ! -e out/nognuplot-bars.png ] && [ ! -e out/nognuplot-bars.svg ]
ok $? "without gnuplot: the CSV is there, no figure file"
is "$(find . -name '*.tmp.*' | wc -l)" 0 "without gnuplot: no temporary file is left"
[ -z "$(find "$T" -maxdepth 1 -name 'escape*')" ] && [ ! -e /tmp/abs.md ]
ok $? "the names that leave --out wrote nothing outside it"

done_testing
