#!/bin/bash
# The command line: --help, --version, usage errors, `ehalab test` (TAP,
# exit status, JUnit XML), --out.
. "$(dirname "$0")/lib.sh"
cp "$TOP/tests/lua/act.lua" "$T/"
cd "$T" || exit 1

# ------------------------------------------------------------ help, version
run "$EHALAB" --help
is "$RC" 0 "--help exits 0"
for opt in --out --junit --trust --time-limit --memory-limit --plot-dump --help --version; do
	like "$OUT" "$opt" "--help lists $opt"
done
like "$OUT" "usage: ehalab" "--help starts with the usage"
like "$OUT" "run FILE" "--help lists the run command"
like "$OUT" "test FILE" "--help lists the test command"
is "$ERR" "" "--help writes nothing on stderr"
run "$EHALAB" -h
is "$RC" 0 "-h exits 0"
run "$EHALAB" --version
is "$RC" 0 "--version exits 0"
like "$OUT" "ehalab 0.1.0" "--version prints the version"
run "$EHALAB" -V
like "$OUT" "ehalab 0.1.0" "-V prints the version"

# ------------------------------------------------------------ usage errors
run "$EHALAB" --frobnicate run x.lua
is "$RC" 2 "an unknown option exits 2"
like "$ERR" "unknown option '--frobnicate'" "... names the option on stderr"
like "$ERR" "ehalab --help" "... and points at --help"
is "$OUT" "" "... and writes nothing on stdout"
run "$EHALAB"
is "$RC" 2 "no argument exits 2"
like "$ERR" "usage: ehalab" "no argument: the usage on stderr"
run "$EHALAB" frobnicate x.lua
is "$RC" 2 "an unknown command exits 2"
like "$ERR" "unknown command 'frobnicate'" "... names the command"
run "$EHALAB" run
is "$RC" 2 "run without a script exits 2"
like "$ERR" "run needs a script" "... says so"
run "$EHALAB" test
is "$RC" 2 "test without a file exits 2"
like "$ERR" "test needs at least one file" "... says so"
run "$EHALAB" --time-limit abc run x.lua
is "$RC" 2 "--time-limit with a bad number exits 2"
like "$ERR" "--time-limit needs 0 (no limit) or a number of seconds" "... says what it needs"
run "$EHALAB" --memory-limit -5 run x.lua
is "$RC" 2 "--memory-limit with a negative number exits 2"
run "$EHALAB" --out
is "$RC" 2 "--out without a folder exits 2"
run "$EHALAB" run no_such_file.lua
is "$RC" 2 "run of a missing file exits 2"
like "$ERR" "cannot read 'no_such_file.lua'" "... and says it cannot read it"

# ------------------------------------------------------------ ehalab test
cat > failing.lua <<'LUA'
local test = require "ehalab.test"
local act = require "act" ()
test.procedure("quick step", function(t)
  local r = assert(act:step { to = "10 mm", duration = "1 s" })
  t:max("REQ-DYN-01", "settling time", r.metrics.settling_time, "1 s")
  t:max("REQ-DYN-02", "rise time", r.metrics.rise_time, "1 ms")
  t:within("REQ-POS-03", "final position", r:final("x"), "9 mm", "11 mm")
end)
LUA
cat > passing.lua <<'LUA'
local test = require "ehalab.test"
local act = require "act" ()
test.procedure("passing", function(t)
  local r = assert(act:step { to = "10 mm", duration = "1 s" })
  t:max("REQ-OK-01", "settling time", r.metrics.settling_time, "1 s")
  t:min("REQ-OK-02", "peak", r.metrics.peak, "9.9 mm")
  t:near("REQ-OK-03", "final position", r:final("x"), "10 mm", "0.1 mm")
  t:truth("REQ-OK-04", "the step settled", r.metrics.settled)
end)
LUA
printf 'local test = require "ehalab.test"\nlocal x = = 1\n' > syntax.lua

run timeout 60 "$EHALAB" test passing.lua
is "$RC" 0 "test of a passing file exits 0"
like "$OUT" "1..4" "... and prints the plan 1..4"
is "$(printf '%s\n' "$OUT" | grep -c '^ok ')" 4 "... with 4 ok lines"
unlike "$OUT" "not ok" "... and no 'not ok'"
like "$OUT" "ok 1 - REQ-OK-01: settling time: " "an ok line names the requirement and what it checks"

run timeout 60 "$EHALAB" test failing.lua
is "$RC" 1 "test of a file with a failing check exits 1"
line=$(printf '%s\n' "$OUT" | grep '^not ok')
like "$line" "not ok 2 - REQ-DYN-02: rise time: " "the 'not ok' line names the requirement id"
like "$line" " ms (<= 1 ms)" "the 'not ok' line shows the measured value and the limit"
like "$OUT" "#   requirement REQ-DYN-02 failed in procedure 'quick step': measured " "a TAP comment repeats it"
measured=$(printf '%s\n' "$line" | sed -n 's/.*rise time: \([0-9.]*\) ms.*/\1/p')
awk -v m="$measured" 'BEGIN { exit !(m > 100 && m < 1000) }'; ok $? "the measured rise time is a real value ($measured ms)"
like "$OUT" "1..3" "the plan counts every check"

run timeout 60 "$EHALAB" test syntax.lua
is "$RC" 2 "test of a file with a syntax error exits 2"
like "$OUT" "not ok 1 - syntax.lua: the script failed" "... with a 'not ok' line"
like "$OUT" "#   syntax.lua:2: unexpected symbol near '='" "... and the error at file:line as a comment"
like "$OUT" "1..1" "... and a plan"

# several files: numbering runs on, the worst status wins; --junit
run timeout 60 "$EHALAB" test --junit "$T/report.xml" passing.lua failing.lua syntax.lua
is "$RC" 2 "passing + failing + syntax error: exit 2 (the worst)"
tap_count=$(printf '%s\n' "$OUT" | grep -cE '^(not )?ok ')
is "$tap_count" 8 "8 TAP lines (4 + 3 + 1)"
like "$OUT" "1..8" "the plan spans the files"
like "$OUT" "# 1 of 8 checks failed, 1 errors" "a summary comment"
[ -s "$T/report.xml" ]; ok $? "--junit wrote the report"
if command -v xmllint > /dev/null; then
	xmllint --noout "$T/report.xml"
else
	python3 -c 'import xml.dom.minidom,sys; xml.dom.minidom.parse(sys.argv[1])' "$T/report.xml"
fi
ok $? "the JUnit report is well-formed XML"
is "$(grep -c '<testcase ' "$T/report.xml")" "$tap_count" "one <testcase> per TAP line"
is "$(grep -c '<failure ' "$T/report.xml")" 1 "one <failure>"
like "$(grep '<failure ' "$T/report.xml")" 'name="REQ-DYN-02 rise time"' "the <failure> is the failing check's"
like "$(grep '<failure ' "$T/report.xml")" 'limit &lt;= 1 ms' "... with the limit (escaped)"
is "$(grep -c '<error ' "$T/report.xml")" 1 "one <error>, for the syntax error"
like "$(cat "$T/report.xml")" '<testsuites tests="8" failures="1" errors="1" time="' "the totals agree with TAP"
is "$(ls "$T" | grep -c 'report.xml.tmp')" 0 "no temporary file beside the report"

# --junit before the command also works, and the XML escapes what it must
cat > escape.lua <<'LUA'
local test = require "ehalab.test"
test.procedure("<&\"'>", function(t)
  t:truth("REQ-<&>", "text with <tags> & \"quotes\"", false, "detail <b>&</b>")
end)
LUA
run timeout 60 "$EHALAB" --junit "$T/esc.xml" test escape.lua
is "$RC" 1 "a failing truth check exits 1"
if command -v xmllint > /dev/null; then xmllint --noout "$T/esc.xml"
else python3 -c 'import xml.dom.minidom,sys; xml.dom.minidom.parse(sys.argv[1])' "$T/esc.xml"; fi
ok $? "markup characters in ids, names and details keep the XML well-formed"

# ------------------------------------------------------------ --out
cat > writes.lua <<'LUA'
local eha = require "ehalab"
require("ehalab.test").nothing_to_test("it only writes files")
local act = require "act" ()
local r = assert(act:step { to = "10 mm", duration = "0.2 s" })
assert(r:write_csv("r.csv"))
assert(eha.write_text("notes.txt", "hello\n"))
LUA
run timeout 60 "$EHALAB" --out "$T/new/deep/dir" run writes.lua
is "$RC" 0 "--out DIR: the script runs"
[ -s "$T/new/deep/dir/r.csv" ] && [ -s "$T/new/deep/dir/notes.txt" ]; ok $? "--out DIR: the files are there (folders created)"
[ ! -e "$T/r.csv" ] && [ ! -e "$T/notes.txt" ]; ok $? "--out DIR: nothing in the current folder"
run timeout 60 "$EHALAB" test --out "$T/tout" writes.lua
is "$RC" 0 "--out after 'test' works too"
[ -s "$T/tout/r.csv" ]; ok $? "... and the files land there"
touch "$T/afile"
run timeout 60 "$EHALAB" --out "$T/afile/sub" run writes.lua
is "$RC" 2 "--out below a file exits 2"
like "$ERR" "is not a folder" "... and says why"

# run passes arguments to the script
printf 'print(select("#", ...), arg[0], arg[1], arg[2], (select(2, ...)))\n' > args.lua
run "$EHALAB" run args.lua one two
is "$OUT" "2	args.lua	one	two	two" "run passes ARGS as ... and arg"

done_testing
