#!/bin/bash
# Output: CSV files (header, channels, numbers), written to a temporary name
# and renamed; plots whose text cannot run gnuplot commands, through
# --plot-dump and a real gnuplot; gnuplot missing; a solver failure that
# keeps its partial result and makes `ehalab run` exit 1.
. "$(dirname "$0")/lib.sh"
cp "$TOP/tests/lua/act.lua" "$T/"
cd "$T" || exit 1

# ---------------------------------------------------------------- CSV
cat > csv.lua <<'LUA'
local act = require "act" ()
local r = assert(act:step { to = "10 mm", duration = "0.5 s", dt = "10 ms" })
local which = ...
if which == "subset" then
  assert(r:write_csv("step.csv", { "x", "v", "P_shaft" }))
else
  print("path", assert(r:write_csv("step.csv")))
  print("n", r.n)
end
LUA
run timeout 60 "$EHALAB" --out "$T/out" run csv.lua all
is "$RC" 0 "write_csv: the script runs"
like "$OUT" "path	$T/out/step.csv" "write_csv returns the path below --out"
csv=$T/out/step.csv
header=$(head -1 "$csv")
like "$header" "t [s],x_ref [m],x [m],v [m/s],p_A [Pa],p_B [Pa]" "CSV header: time first, then the command and the states with units"
like "$header" "P_shaft [W]" "CSV header: the power terms are there"
ncol=$(head -1 "$csv" | awk -F, '{ print NF }')
rows=$(($(wc -l < "$csv") - 1))
is "$rows" 51 "CSV: one row per sample (0.5 s at 10 ms: 51)"
bad=$(awk -F, -v n="$ncol" 'NR > 1 { if (NF != n) { print "line " NR ": " NF " fields"; exit }
	for (i = 1; i <= NF; i++) if ($i !~ /^-?[0-9]+(\.[0-9]+)?(e[-+][0-9]+)?$/) { print "line " NR ": " $i; exit } }' "$csv")
is "$bad" "" "CSV: every row has $ncol fields and every field is a number"
last_t=$(tail -1 "$csv" | cut -d, -f1)
is "$last_t" 0.5 "CSV: the last time is the duration"
# x at the end of a 10 mm step is close to 10 mm
xend=$(tail -1 "$csv" | cut -d, -f3)
awk -v x="$xend" 'BEGIN { exit !(x > 0.009 && x < 0.011) }'; ok $? "CSV: x at 0.5 s is near the 10 mm command (got $xend m)"

# replaced atomically: a new inode (rename), not the old file truncated
ino1=$(stat -c %i "$csv")
run timeout 60 "$EHALAB" --out "$T/out" run csv.lua subset
is "$RC" 0 "write_csv with a list of channels"
is "$(head -1 "$csv")" "t [s],x [m],v [m/s],P_shaft [W]" "CSV header of the chosen channels, time first"
ino2=$(stat -c %i "$csv")
[ "$ino1" != "$ino2" ]; ok $? "the CSV was replaced by a rename (new inode), not rewritten in place"
is "$(find "$T/out" -name '*.tmp.*' | wc -l)" 0 "no temporary file remains after writing"

# --------------------------------------------------------------- plots
# a title built to break out of gnuplot's quoting in every known way; the
# script prints nothing, so that --plot-dump's stdout is the stream alone
cat > nasty.lua <<'LUA'
local eha = require "ehalab"
local act = require "act" ()
local marker = arg[1]
local r = assert(act:step { to = "10 mm", duration = "0.2 s", dt = "10 ms" })
local title = "it's \"quoted\" `touch " .. marker .. "` system(\"touch " .. marker .. "\") " ..
              "'; system('touch " .. marker .. "'); ' \\ end\\"
local out = {}
local ok, msg = r:plot { "x_ref", "x", title = title, ylabel = "y `touch " .. marker .. "`", scale = 1000,
                         output = "fig/nasty.png" }
out[#out + 1] = "nasty: " .. tostring(ok) .. " " .. tostring(msg)
local ok2, msg2 = r:plot { "x", title = "line one\nsystem('touch " .. marker .. "')", output = "fig/newline.png" }
out[#out + 1] = "newline: " .. tostring(ok2) .. " " .. tostring(msg2)
assert(eha.write_text("results.txt", table.concat(out, "\n") .. "\n"))
LUA
rm -rf "$T/out" "$T/pwned"
run timeout 60 "$EHALAB" --plot-dump --out "$T/out" run nasty.lua "$T/pwned"
is "$RC" 0 "--plot-dump run of the nasty titles"
printf '%s\n' "$OUT" > "$T/stream.gp"
like "$OUT" "set encoding utf8" "--plot-dump writes the gnuplot stream to stdout"
like "$OUT" '$EHA_1 << EOD' "... with the data inline"
like "$OUT" "plot \$EHA_1 using 1:2 with lines title 'x_ref' noenhanced" "... and the plot command"
like "$OUT" "set title 'it''s \"quoted\" \`touch $T/pwned\` system(\"touch $T/pwned\") ''; system(''touch $T/pwned''); '' \\ end\\' noenhanced" \
	"the title is one single-quoted gnuplot string, quotes doubled"
unlike "$OUT" "line one" "the title with a newline never reaches the stream"
nplots=$(grep -c '^set encoding' "$T/stream.gp")
is "$nplots" 1 "one plot in the stream (the refused one wrote nothing)"
res=$(cat "$T/out/results.txt")
like "$res" "newline: nil plot text \"line one\" contains a control character (0x0a)" "a newline in a title: plot returns nil and says why"
[ ! -e "$T/pwned" ]; ok $? "--plot-dump: nothing was run"
# the dumped stream, given to a real gnuplot, draws and runs nothing
if command -v gnuplot > /dev/null; then
	mkdir -p "$T/out/fig"
	run timeout 60 gnuplot "$T/stream.gp"
	is "$RC" 0 "gnuplot reads the dumped stream without an error"
	is "$ERR" "" "... and says nothing on stderr"
	[ ! -e "$T/pwned" ]; ok $? "gnuplot ran none of the title's commands"
	[ -s "$T/out/fig/nasty.png" ]; ok $? "gnuplot drew the PNG the stream names"
else
	for i in 1 2 3 4; do ok 0 "# SKIP gnuplot is not installed"; done
fi

# eha.plot: any curves, a logarithmic x axis, the same quoting
cat > bodeplot.lua <<'LUA'
local eha = require "ehalab"
local marker = arg[1]
local ok, msg = eha.plot { title = "Bode `touch " .. marker .. "`", xlabel = "f [Hz]", logx = true, output = "fig/bode.png",
  panels = { { ylabel = "gain [dB]", series = { { label = "sine dwell", x = { 1, 2, 4 }, y = { 0, -1, -5 }, points = true },
                                                { label = "bound", x = { 1, 4, 16 }, y = { 0, 0, -7.2 } } } } } }
local bad, why = eha.plot { logx = true, output = "fig/zero.png", panels = { { series = { { x = { 0, 1 }, y = { 1, 2 } } } } } }
local raised, err = pcall(eha.plot, { panels = { { series = { { x = { 1, 2 }, y = { 1 } } } } } })
assert(eha.write_text("plot.txt", table.concat({ tostring(ok), tostring(bad), tostring(why), tostring(raised), err }, "\n") .. "\n"))
LUA
rm -rf "$T/out" "$T/pwned"
run timeout 60 "$EHALAB" --plot-dump --out "$T/out" run bodeplot.lua "$T/pwned"
is "$RC" 0 "eha.plot under --plot-dump"
like "$OUT" "set logscale x" "logx: a logarithmic x axis"
like "$OUT" "with linespoints pointtype 7 pointsize 0.6 title 'sine dwell' noenhanced" "points = true marks the points"
like "$OUT" "set title 'Bode \`touch $T/pwned\`' noenhanced" "the title is quoted as r:plot's"
res=$(cat "$T/out/plot.txt")
like "$res" "plot panel 1, series 1: x[1] = 0 on a logarithmic axis (must be > 0)" "x <= 0 on a log axis: nil and the point"
like "$res" "plot: panel 1, series 1: x has 2 points, y 1" "x and y of different lengths raise"
[ ! -e "$T/pwned" ]; ok $? "eha.plot: nothing was run"

# the same through ehalab's own gnuplot pipe
rm -rf "$T/out" "$T/pwned"
run timeout 60 "$EHALAB" --out "$T/out" run nasty.lua "$T/pwned"
is "$RC" 0 "a real gnuplot run of the nasty titles"
res=$(cat "$T/out/results.txt" 2>/dev/null)
like "$res" "nasty: $T/out/fig/nasty.png nil" "plot returns the PNG's path"
png=$T/out/fig/nasty.png
[ -s "$png" ]; ok $? "the PNG exists"
is "$(head -c 8 "$png" | od -An -tx1 | tr -d ' \n')" "89504e470d0a1a0a" "the file starts with the PNG magic bytes"
[ ! -e "$T/out/fig/newline.png" ]; ok $? "the refused plot wrote no file"
[ ! -e "$T/pwned" ]; ok $? "gnuplot ran none of the title's commands"
is "$(find "$T/out" -name '*.tmp.*' | wc -l)" 0 "no temporary file remains after plotting"

# gnuplot missing: a clear message; the CSV written before is there
cat > nognuplot.lua <<'LUA'
local act = require "act" ()
local r = assert(act:step { to = "10 mm", duration = "0.2 s" })
assert(r:write_csv("before.csv"))
local ok, msg = r:plot { "x", title = "x", output = "x.png" }
print("plot:", ok, msg)
LUA
rm -rf "$T/out"
run timeout 60 env EHALAB_GNUPLOT=/nonexistent/gnuplot "$EHALAB" --out "$T/out" run nognuplot.lua
is "$RC" 0 "gnuplot missing: the script goes on"
like "$OUT" "plot:	nil	gnuplot not found" "gnuplot missing: plot returns nil and \"gnuplot not found\""
like "$OUT" "/nonexistent/gnuplot" "gnuplot missing: the message names the program tried"
[ -s "$T/out/before.csv" ]; ok $? "gnuplot missing: the CSV written before is there"
[ ! -e "$T/out/x.png" ] && [ -z "$(find "$T/out" -name '*.tmp.*')" ]; ok $? "gnuplot missing: no figure, no temporary file"

# --------------------------------------------------------- solver failure
# a bulk modulus of 1e300 Pa is accepted (positive, finite) but its pressure
# derivatives overflow: CVODE's corrector fails within the first 0.1 s
cat > solver.lua <<'LUA'
local eha = require "ehalab"
local act = require "act" { actuator = { fluid = eha.fluid { bulk_modulus = "1e300 Pa" } } }
local r, msg, part = act:step { to = "10 mm", duration = "2 s" }
print("r:", r)
print("msg:", msg)
print("part:", part)
print("n:", part and part.n)
print("t_last:", part and part:final("t"))
print("t_reached:", part and part.stats.t_reached)
print("ok:", part and part.ok)
print("error:", part and part.error)
if part then assert(part:write_csv("partial.csv")) end
if arg[1] == "assert" then assert(r, msg) end
LUA
rm -rf "$T/out"
run timeout 60 "$EHALAB" --out "$T/out" run solver.lua
is "$RC" 1 "a simulation the solver could not finish: ehalab run exits 1"
like "$OUT" "r:	nil" "the run returns nil"
like "$OUT" "msg:	fpvs: solver failed at t = " "the message says where it failed"
like "$OUT" "CV_CONV_FAILURE" "the message says why (CVODE's reason)"
like "$OUT" "part:	ehalab.Result(fpvs, " "the partial result is returned third"
n=$(printf '%s\n' "$OUT" | awk -F'\t' '$1 == "n:" { print $2 }')
tl=$(printf '%s\n' "$OUT" | awk -F'\t' '$1 == "t_last:" { print $2 }')
awk -v n="$n" 'BEGIN { exit !(n + 0 > 0) }'; ok $? "the partial result has samples (n = $n)"
awk -v t="$tl" 'BEGIN { exit !(t + 0 < 2) }'; ok $? "its last time is before the 2 s duration (t = $tl s)"
like "$OUT" "ok:	false" "the partial result is marked not ok"
like "$OUT" "error:	fpvs: solver failed at t = " "... and carries the message"
like "$ERR" "solver.lua: 1 simulation could not be finished" "stderr says a simulation did not finish"
rows=$(($(wc -l < "$T/out/partial.csv") - 1))
is "$rows" "$n" "the partial result can be written: one CSV row per sample"
run timeout 60 "$EHALAB" --out "$T/out" run solver.lua assert
is "$RC" 2 "a script that asserts on the failure stops with a script error (exit 2)"
like "$ERR" "solver.lua:13: fpvs: solver failed at t = " "... at its line, with the solver's message"

done_testing
