#!/bin/bash
# Hostile output (issue 12): files only below --out, through real folders
# (a link already under --out, or a NUL, newline or control character in a
# name, cannot send a file elsewhere); every file atomic and verified (a
# truncated PNG or SVG from a gnuplot that exits 0 is not renamed into
# place; a gnuplot that never exits is killed); CI verdicts that cannot be
# forged or lost (TAP and JUnit escaping, valid UTF-8 XML with times, "1..0",
# stdout closed or full); limits of the wrong dimension refused.
. "$(dirname "$0")/lib.sh"
cp "$TOP/tests/lua/act.lua" "$T/"
cd "$T" || exit 1
mkdir -p outside

notmp() { [ "$(find "$1" -name '*.tmp.*' 2>/dev/null | wc -l)" -eq 0 ]; }

# ------------------------------------------------------- paths below --out
rm -rf out && mkdir -p out/real && ln -s ../outside out/link && ln -s ../../outside out/real/deep
ln -s ../outside/final.txt out/final.txt
cat > paths.lua <<'LUA'
local eha = require "ehalab"
local function try(name, f, ...)
  local ok, a, b = pcall(f, ...)
  print(name, ok and (a and "WROTE " .. a or "NIL " .. tostring(b)) or "RAISED " .. tostring(a))
end
try("link", eha.write_text, "link/e.txt", "x")
try("deep", eha.write_text, "real/deep/e.txt", "x")
try("json", eha.write_json, "link/j.json", { 1 })
try("nul", eha.write_text, "ok.txt\0/../x", "x")
try("newline", eha.write_text, "a\nb.txt", "x")
try("tab", eha.write_text, "a\tb.txt", "x")
try("esc", eha.write_text, "a\27[2Jb.txt", "x")
try("plotnul", eha.plot, { output = "p.png\0x", panels = { { series = { { x = { 0, 1 }, y = { 0, 1 } } } } } })
try("final", eha.write_text, "final.txt", "inside")
try("made", eha.write_text, "new/sub/ok.txt", "fine")
try("dotdot", eha.write_text, "real/../../x.txt", "x")
LUA
run timeout 60 "$EHALAB" --out out run paths.lua
is "$RC" 0 "the path probes run"
like "$OUT" "link	NIL cannot write 'out/link/e.txt': 'link' is a symbolic link" "write_text through a link under --out is refused, naming the link"
like "$OUT" "deep	NIL cannot write 'out/real/deep/e.txt': 'deep' is a symbolic link" "... also a link deeper down"
like "$OUT" "json	NIL cannot write 'out/link/j.json': 'link' is a symbolic link" "write_json through a link is refused (the one checked path)"
is "$(ls outside | wc -l)" 0 "nothing was written outside --out"
like "$OUT" "nul	RAISED" "an embedded NUL in a name raises"
like "$OUT" "contains a NUL byte (at byte 7)" "... and says where the NUL is"
[ ! -e out/ok.txt ]; ok $? "... and ok.txt was not written (the name is not cut at the NUL)"
like "$OUT" "newline	RAISED" "a newline in a name raises"
like "$OUT" "'a\\nb.txt' contains a control character (0x0a at byte 2)" "... shown escaped, with its byte"
like "$OUT" "tab	RAISED" "a tab in a name raises"
like "$OUT" "esc	RAISED" "an escape sequence in a name raises"
like "$OUT" "plotnul	RAISED" "a plot output name with a NUL raises"
like "$OUT" "final	WROTE out/final.txt" "a link as the file's own name is replaced (rename does not follow it)"
[ -f out/final.txt ] && [ ! -L out/final.txt ] && [ "$(cat out/final.txt)" = inside ]; ok $? "... out/final.txt is now a plain file"
[ ! -e outside/final.txt ]; ok $? "... and the link's target outside was not written"
like "$OUT" "made	WROTE out/new/sub/ok.txt" "missing folders are created below --out"
like "$OUT" "dotdot	RAISED" "'..' leaving --out still raises"
notmp out; ok $? "no temporary file remains"

# --trust lifts it, as documented
rm -rf out2 && mkdir out2 && ln -s ../outside out2/link
printf 'print(require("ehalab").write_text("link/t.txt", "x"))\n' > trust.lua
run timeout 60 "$EHALAB" --trust --out out2 run trust.lua
[ "$RC" -eq 0 ] && [ -f outside/t.txt ]; ok $? "--trust: a link under --out is followed"
rm -f outside/t.txt

# a JUnit file under --out goes through the same walk
rm -rf out3 && mkdir out3 && ln -s ../outside out3/link
printf 'local t = require "ehalab.test"\nt.procedure("p", function(c) c:truth("A", "a", true) end)\n' > okt.lua
run timeout 60 "$EHALAB" --out out3 --junit out3/link/j.xml test okt.lua
is "$RC" 2 "--junit through a link under --out: exit 2"
like "$ERR" "'link' is a symbolic link" "... the message names the link"
[ ! -e outside/j.xml ]; ok $? "... and nothing was written outside"
run timeout 60 "$EHALAB" --out out3 --junit "out3/j
x.xml" test okt.lua
is "$RC" 2 "--junit with a newline in its name: exit 2"
like "$ERR" "control character" "... refused as a control character"

# ------------------------------------------------ fake gnuplots, verified
PNGSIG='\211PNG\r\n\032\n'
IEND='\0\0\0\0IEND\256B`\202'
mk_gp() { # mk_gp NAME BODY: a fake gnuplot that reads its commands, then writes its output
	# where gnuplot would: the file of a 'set output' line, else its stdout
	printf '#!/bin/sh\ncat > "$0.in"\nout=$(sed -n "s/^set output %s\\(.*\\)%s$/\\1/p" "$0.in")\n[ -n "$out" ] && exec > "$out"\n%s\n' "'" "'" "$2" > "$1"
	chmod +x "$1"
}
mk_gp gp_trunc "printf '$PNGSIG' ; printf '\\0\\0\\0\\rIHDR'; exit 0"
mk_gp gp_good "printf '$PNGSIG' ; printf '$IEND'; exit 0"
mk_gp gp_svg_trunc "printf '<svg>\\n<g>'; exit 0"
mk_gp gp_svg_good "printf '<svg>\\n</svg>\\n\\n'; exit 0"
mk_gp gp_notpng "printf 'PNG'; exit 0"
printf '#!/bin/sh\nsleep 300 &\necho $! > "%s/sleeper.pid"\nwait\n' "$T" > gp_hang
chmod +x gp_hang
cat > plot.lua <<'LUA'
local eha = require "ehalab"
local name = ...
print(eha.plot{ output = name, panels = { { series = { { x = { 0, 1 }, y = { 0, 1 } } } } } })
LUA
rm -rf out && mkdir out
run timeout 60 env EHALAB_GNUPLOT="$T/gp_trunc" "$EHALAB" --out out run plot.lua f.png
like "$OUT" "the PNG gnuplot wrote is incomplete" "gnuplot exits 0 with a truncated PNG: an error, not 'written'"
like "$OUT" "no IEND end chunk" "... which names the missing end marker"
[ ! -e out/f.png ]; ok $? "... the truncated PNG is not renamed into place"
notmp out; ok $? "... and its temporary is removed"
run timeout 60 env EHALAB_GNUPLOT="$T/gp_notpng" "$EHALAB" --out out run plot.lua f.png
like "$OUT" "wrote no PNG" "bytes that are no PNG at all: an error"
run timeout 60 env EHALAB_GNUPLOT="$T/gp_good" "$EHALAB" --out out run plot.lua f.png
like "$OUT" "out/f.png" "a whole PNG (signature ... IEND) is written"
[ -f out/f.png ]; ok $? "... and is there"
run timeout 60 env EHALAB_GNUPLOT="$T/gp_svg_trunc" "$EHALAB" --out out run plot.lua f.svg
like "$OUT" "no closing </svg>" "an SVG without its closing tag: an error"
[ ! -e out/f.svg ]; ok $? "... not renamed into place"
run timeout 60 env EHALAB_GNUPLOT="$T/gp_svg_good" "$EHALAB" --out out run plot.lua f.svg
[ -f out/f.svg ]; ok $? "a whole SVG (trailing blank lines allowed) is written"
notmp out; ok $? "no temporary file remains after the fake gnuplots"

# a gnuplot that never exits: killed with its process group, nothing left
start=$(date +%s)
run timeout 60 env EHALAB_GNUPLOT="$T/gp_hang" EHALAB_GNUPLOT_TIMEOUT=1 "$EHALAB" --out out run plot.lua h.png
took=$(($(date +%s) - start))
[ "$took" -lt 10 ]; ok $? "a hanging gnuplot is stopped after its timeout ($took s, timeout 1 s)"
like "$OUT" "gnuplot did not finish within 1 s and was killed; nothing written to out/h.png" "... and the message says so"
[ ! -e out/h.png ]; ok $? "... no output file"
notmp out; ok $? "... no temporary file"
sleep 0.2
pid=$(cat sleeper.pid 2>/dev/null)
# gone, or a zombie waiting for a reaper (a container's init may not reap)
st=$(ps -o stat= -p "${pid:-0}" 2>/dev/null | tr -d ' ')
[ -n "$pid" ] && case "$st" in ""|Z*) true ;; *) false ;; esac; ok $? "... and what it started (its process group) was killed too (state '${st:-gone}')"
start=$(date +%s)
run timeout 60 env EHALAB_GNUPLOT="$T/gp_hang" "$EHALAB" --time-limit 2 --out out run plot.lua h.png
took=$(($(date +%s) - start))
[ "$took" -lt 15 ]; ok $? "the script's --time-limit 2 stops a hanging gnuplot too ($took s)"
notmp out; ok $? "... no temporary file"
run timeout 60 env EHALAB_GNUPLOT="$T/gp_good" EHALAB_GNUPLOT_TIMEOUT=soon "$EHALAB" --out out run plot.lua f.png
like "$OUT" "EHALAB_GNUPLOT_TIMEOUT='soon'" "a bad EHALAB_GNUPLOT_TIMEOUT is named"

# SIGTERM while gnuplot writes: the temporary goes, and gnuplot with it
rm -f sleeper.pid
env EHALAB_GNUPLOT="$T/gp_hang" "$EHALAB" --out out run plot.lua term.png > /dev/null 2>&1 & epid=$!
for i in $(seq 50); do [ -s sleeper.pid ] && break; sleep 0.1; done
[ "$(find out -name 'term.png.tmp.*' | wc -l)" -eq 1 ]; ok $? "while gnuplot runs, its output is a temporary file"
kill -TERM "$epid"; wait "$epid"; rc=$?
is "$rc" 143 "SIGTERM ends ehalab as SIGTERM does (143)"
notmp out; ok $? "... and the temporary of the plot is removed"
sleep 0.2
pid=$(cat sleeper.pid 2>/dev/null)
st=$(ps -o stat= -p "${pid:-0}" 2>/dev/null | tr -d ' ')
[ -n "$pid" ] && case "$st" in ""|Z*) true ;; *) false ;; esac; ok $? "... and gnuplot's process group is killed (state '${st:-gone}')"

# a NUL in a plot text is refused, not cut
printf 'print(pcall(require("ehalab").plot, { title = "safe\\0x", output = "n.txt", panels = { { series = { { x = { 0, 1 }, y = { 0, 1 } } } } } }))\n' > nul.lua
run timeout 60 "$EHALAB" --plot-dump --out out run nul.lua
like "$OUT" "false" "a NUL in a plot title raises"
like "$OUT" "NUL" "... naming the NUL"
unlike "$OUT" "set terminal" "... before anything reaches gnuplot"

# a real gnuplot, when there is one: its PNG passes the check
if command -v gnuplot >/dev/null 2>&1; then
	run timeout 60 "$EHALAB" --out out run plot.lua real.png
	[ -f out/real.png ] && [ "$(tail -c 8 out/real.png | od -An -c | tr -d ' ')" = 'IEND256B`202' ]; ok $? "a real gnuplot's PNG ends with IEND and is written"
	run timeout 60 "$EHALAB" --out out run plot.lua real.svg
	tail -c 20 out/real.svg 2>/dev/null | grep -q '</svg>'; ok $? "a real gnuplot's SVG is written"
else
	ok 0 "# SKIP no gnuplot"
	ok 0 "# SKIP no gnuplot"
fi

# ------------------------------------------------------------ CI verdicts
# TAP injection through every text that reaches a TAP line
cat > forge.lua <<'LUA'
local test = require "ehalab.test"
test.procedure("proc\nok 90 - forged by a procedure name", function(t)
  t:truth("ID\nok 91 - forged by an id", "a check\nok 92 - forged\nBail out! stop prove", false, "detail\nok 93 - forged by detail")
  t:truth("B", "carriage\rok 94 - return # TODO hidden", true)
  print("printed\nok 95 - forged by print\rok 96")
  error("raised\nok 97 - forged by an error\nBail out! from error")
end)
LUA
cp forge.lua "$T/name
ok 98 - forged by a file name
Bail out! file.lua"
run timeout 60 "$EHALAB" --out out test forge.lua "$T/name
ok 98 - forged by a file name
Bail out! file.lua"
forged=$(printf '%s\n' "$OUT" | grep -cE '^(ok 9[0-9]|Bail out!)')
is "$forged" 0 "no check text, id, detail, print, error or file name starts a TAP line of its own"
bad=$(printf '%s\n' "$OUT" | grep -cvE '^(ok [0-9]+ - |not ok [0-9]+ - |#|1\.\.[0-9]+$)')
is "$bad" 0 "every line of the stream is a test line, a comment or the plan"
like "$OUT" 'a check\nok 92 - forged\nBail out! stop prove' "the newlines show as \\n in the description"
like "$OUT" 'return \# TODO hidden' "a '#' in a description is escaped (no forged TODO directive)"
if command -v prove >/dev/null 2>&1; then
	printf '#!/bin/sh\ncd "%s" && "%s" --out out test forge.lua\n' "$T" "$EHALAB" > forge.t
	chmod +x forge.t
	PR=$(prove ./forge.t 2>&1)
	unlike "$PR" "Bail out" "prove sees no Bail out!"
	like "$PR" "Failed" "prove counts the failures"
else
	ok 0 "# SKIP no prove"
	ok 0 "# SKIP no prove"
fi

# JUnit: valid UTF-8 XML whatever the bytes, with time attributes
cat > utf.lua <<'LUA'
local test = require "ehalab.test"
test.procedure("bytes", function(t)
  t:truth("U1", "invalid \255\254 utf-8 \192\175 overlong \237\160\128 surrogate", false, "ctl \1\2\27 bell \7 <&>\"'")
  t:truth("U2", "fine: 20 \226\132\131 and \240\159\152\128", true)
  t:max("U3", "nul \0 in text", 1, 2)
end)
LUA
run timeout 60 "$EHALAB" --out out --junit out/u.xml test utf.lua
is "$RC" 1 "a failing check: exit 1"
if command -v python3 >/dev/null 2>&1; then
	P=$(python3 - out/u.xml <<'PY'
import sys, xml.dom.minidom
raw = open(sys.argv[1], "rb").read()
raw.decode("utf-8")                     # valid UTF-8, or an exception
d = xml.dom.minidom.parseString(raw)    # well-formed XML, or an exception
cases = d.getElementsByTagName("testcase")
suite = d.getElementsByTagName("testsuite")[0]
assert len(cases) == 3, len(cases)
assert all(c.getAttribute("time") != "" for c in cases), "testcase time"
float(suite.getAttribute("time"))
assert "\ufffd" in cases[0].getAttribute("name")
print("VALID", cases[0].getAttribute("name"))
PY
)
	like "$P" "VALID" "the JUnit file is valid UTF-8, well-formed XML, with a time on each testcase and the suite"
	like "$P" "VALID U1 invalid" "... (invalid bytes became U+FFFD)"
else
	grep -q 'time="' out/u.xml; ok $? "JUnit has time attributes"
	ok 0 "# SKIP no python3 to parse the XML"
fi
grep -q ' fine: 20 ℃ and ' out/u.xml; ok $? "valid UTF-8 is kept as it is"

# a file with nothing to test
printf 'local eha = require "ehalab"\n' > none.lua
run timeout 60 "$EHALAB" --out out test none.lua
is "$RC" 1 "ehalab test on a file without procedures fails (exit 1)"
like "$ERR" "no test procedure was found" "... with a message on stderr"
like "$OUT" "not ok 1 - no test procedure was found" "... and a failing TAP line, not a bare 1..0"
unlike "$OUT" "1..0" "... no 1..0 (prove reads it as a skip)"
printf 'require("ehalab.test").nothing_to_test("a library of procedures")\n' > skip.lua
run timeout 60 "$EHALAB" --out out test skip.lua
is "$RC" 0 "test.nothing_to_test(reason): exit 0"
like "$OUT" "1..0 # SKIP a library of procedures" "... and the plan says why it skips"
printf 'require("ehalab.test").nothing_to_test("a data module")\nreturn 1\n' > datamod.lua
printf 'local d = require "datamod"\n' > lost.lua
run timeout 60 "$EHALAB" --out out test lost.lua
is "$RC" 1 "a module that says nothing_to_test does not make the file requiring it skip"
like "$OUT" "not ok 1 - no test procedure was found" "... the file without checks still fails"
printf 'require("ehalab.test").nothing_to_test("")\n' > skip2.lua
run timeout 60 "$EHALAB" --out out test skip2.lua
[ "$RC" -ne 0 ]; ok $? "nothing_to_test without a reason is an error"

# lost verdicts: stdout closed or full, JUnit not writable
run sh -c "'$EHALAB' --out out test okt.lua >&-"
is "$RC" 2 "ehalab test with stdout closed: exit 2"
like "$ERR" "cannot write to standard output" "... and says so on stderr"
run sh -c "'$EHALAB' --out out test okt.lua > /dev/full"
is "$RC" 2 "ehalab test > /dev/full: exit 2"
like "$ERR" "No space left on device" "... with the reason"
run sh -c "'$EHALAB' --out out run okt.lua > /dev/full"
is "$RC" 2 "ehalab run > /dev/full: exit 2 too"
run sh -c "'$EHALAB' --out out --junit out/c.xml test okt.lua >&-"
[ "$RC" -eq 2 ] && [ -f out/c.xml ] && ! grep -q 'ok 1' out/c.xml; ok $? "stdout closed: the JUnit file is not where the TAP lines went"
run timeout 60 "$EHALAB" --out out --junit no/such/folder/j.xml test okt.lua
is "$RC" 2 "a JUnit file that cannot be written: exit 2"
like "$ERR" "cannot write 'no/such/folder/j.xml'" "... naming the file"

# ------------------------------------------------- limits in a dimension
cat > dims.lua <<'LUA'
local test = require "ehalab.test"
local act = require "act" ()
local r = assert(act:step { to = "10 mm", duration = "0.5 s" })
local m = r.metrics
local function probe(name, f)
  local ok, e = pcall(f)
  print(name, ok and "PASSED" or "RAISED " .. tostring(e))
end
test.procedure("dims", function(t)
  probe("kg", function() t:max("D", "settling", m.settling_time, "1 kg") end)
  probe("s", function() t:max("S", "settling", m.settling_time, "1 s") end)
  probe("xmm", function() t:max("X", "final position", r:final("x"), "20 mm") end)
  probe("xs", function() t:min("XS", "final position", r:final("x"), "1 s") end)
  probe("vmax", function() t:max("V", "speed", r:max("v"), "1 kg") end)
  probe("unit", function() t:max("U", "a stated unit", 0.46, "1 kg", "s") end)
  probe("unitok", function() t:max("UO", "a stated unit", 0.46, "1 s", "s") end)
  probe("within", function() t:within("W", "mixed", 1.5, "1 s", "2 kg") end)
  probe("near", function() t:near("N", "mixed", 1.5, "1 s", "2 mm") end)
  probe("nearok", function() t:near("NO", "same", 1.5e-3, "1.4 mm", "0.2 mm") end)
  probe("plain", function() t:max("PL", "derived", math.abs(m.settling_time) * 2, "1 kg") end)
  probe("band", function() t:step_bands(act, { id = "B", shares = { 0.05 }, limits = { rise_time = "1 mm" } }) end)
end)
LUA
run timeout 120 "$EHALAB" --out out test dims.lua
like "$OUT" "# kg	RAISED" "t:max(id, what, m.settling_time, \"1 kg\") raises"
like "$OUT" "the limit \"1 kg\" is in kg, but the value is in s (metrics.settling_time)" "... naming both dimensions and where the value came from"
like "$OUT" "# s	PASSED" "the same check with \"1 s\" runs"
like "$OUT" "# xmm	PASSED" "r:final(\"x\") against \"20 mm\" runs"
like "$OUT" "# xs	RAISED" "r:final(\"x\") against \"1 s\" raises"
like "$OUT" "# vmax	RAISED" "r:max(\"v\") against \"1 kg\" raises"
like "$OUT" "# unit	RAISED" "a stated unit (\"s\") against \"1 kg\" raises"
like "$OUT" "stated as \"s\"" "... saying the unit was stated"
like "$OUT" "# unitok	PASSED" "a stated unit that agrees runs"
like "$OUT" "# within	RAISED" "t:within with limits in two dimensions raises"
like "$OUT" "# near	RAISED" "t:near with target and tolerance in two dimensions raises"
like "$OUT" "# nearok	PASSED" "t:near in one dimension runs"
like "$OUT" "# band	RAISED" "step_bands: a rise time in mm raises"
like "$OUT" "rise_time = \"1 mm\" is in m, it must be a time" "... saying what it must be"

done_testing
