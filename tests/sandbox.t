#!/bin/bash
# The default sandbox: no process, file or C-library access, text chunks only,
# require limited to the script's folder and ehalab's library, output only
# below --out; --trust lifts it.
. "$(dirname "$0")/lib.sh"
cd "$T" || exit 1
mkdir -p "$T/out"

# denied NAME NEEDLE < script: `ehalab run` exits 2 with NEEDLE on stderr,
# and the marker file the script would create does not exist
denied() {
	local name=$1 needle=$2
	cat > "$name.lua"
	rm -f "$T/pwned"
	run timeout 60 "$EHALAB" --out "$T/out" run "$name.lua"
	is "$RC" 2 "$name: refused (exit 2)"
	like "$ERR" "$needle" "$name: clear message"
	[ ! -e "$T/pwned" ]; ok $? "$name: nothing was run or written"
}

denied os_execute "os_execute.lua:1: os.execute is not available in ehalab's sandbox (ehalab --trust lifts it)" <<LUA
os.execute("touch $T/pwned")
LUA
denied io_popen "io_popen.lua:1: io is not available in ehalab's sandbox (ehalab --trust lifts it)" <<LUA
local p = io.popen("touch $T/pwned")
LUA
denied io_open "io_open.lua:1: io is not available in ehalab's sandbox" <<LUA
local f = io.open("$T/pwned", "w")
LUA
denied loadlib "loadlib.lua:1: package.loadlib is not available in ehalab's sandbox" <<'LUA'
local f = package.loadlib("libc.so.6", "system")
LUA
denied dofile_abs "dofile_abs.lua:1: dofile is not available in ehalab's sandbox" <<'LUA'
dofile("/etc/passwd")
LUA
denied loadfile_abs "loadfile_abs.lua:1: loadfile is not available in ehalab's sandbox" <<'LUA'
local f = loadfile("/etc/passwd")
LUA
denied debug_lib "debug_lib.lua:1: debug is not available in ehalab's sandbox" <<'LUA'
local info = debug.getinfo(1)
LUA
denied os_getenv "os_getenv.lua:1: os.getenv is not available in ehalab's sandbox" <<'LUA'
print(os.getenv("HOME"))
LUA
denied os_remove "os_remove.lua:1: os.remove is not available in ehalab's sandbox" <<'LUA'
os.remove("/tmp/anything")
LUA
denied require_debug "module 'debug' not found" <<'LUA'
local d = require "debug"
LUA
denied require_io "module 'io' not found" <<'LUA'
local d = require "io"
LUA
denied require_path "module name '../etc/passwd' may only contain letters, digits, '_' and '.'" <<'LUA'
local m = require "../etc/passwd"
LUA

# load() takes text only: a binary chunk from string.dump is refused
cat > binary_chunk.lua <<'LUA'
local f, msg = load(string.dump(function() return 42 end))
print("binary:", f, msg)
local g, msg2 = load(string.dump(function() return 42 end), "=x", "b")
print("binary, mode b:", g, msg2)
print("text:", load("return 6 * 7")())
LUA
run timeout 60 "$EHALAB" run binary_chunk.lua
is "$RC" 0 "binary_chunk: the script itself runs"
like "$OUT" "binary:	nil	attempt to load a binary chunk (mode is 't')" "load refuses a binary chunk"
like "$OUT" "binary, mode b:	nil	attempt to load a binary chunk (mode is 't')" "load refuses a binary chunk even when asked for mode 'b'"
like "$OUT" "text:	42" "load still runs text chunks"

# ... and so does require, for a binary file dropped next to the script
mkdir -p "$T/mods"
cat > "$T/mods/drop.lua" <<'LUA'
local eha = require "ehalab"
assert(eha.write_text("dumped.lua", string.dump(function() return 42 end)))
local ok, msg = pcall(require, "dumped")
print("require binary:", ok, msg)
LUA
run timeout 60 "$EHALAB" --out "$T/mods" run "$T/mods/drop.lua"
is "$RC" 0 "drop: the script runs"
like "$OUT" "require binary:	false	error loading module 'dumped'" "require refuses a binary module"
like "$OUT" "attempt to load a binary chunk (mode is 't')" "... because it is a binary chunk"

# require finds a module next to the script (run from another folder) and ehalab's library
mkdir -p "$T/proj/sub" "$T/elsewhere"
cat > "$T/proj/helper.lua" <<'LUA'
return { answer = 42 }
LUA
cat > "$T/proj/sub/init.lua" <<'LUA'
return { name = "sub" }
LUA
cat > "$T/proj/main.lua" <<'LUA'
local h = require "helper"
local s = require "sub"
local eha = require "ehalab"
local test = require "ehalab.test"
print("helper", h.answer, "sub", s.name, "ehalab", type(eha.cylinder), "test", type(test.procedure))
LUA
cd "$T/elsewhere" && run timeout 60 "$EHALAB" run ../proj/main.lua
cd "$T" || exit 1
is "$RC" 0 "require of modules next to the script and of ehalab's library works"
like "$OUT" "helper	42	sub	sub	ehalab	function	test	function" "... and returns them"

# output paths: only below --out (relative, no ..)
cat > paths.lua <<'LUA'
local eha = require "ehalab"
local act = require "act" ()
local r = assert(act:step { to = "10 mm", duration = "0.2 s" })
local which = ...
if which == "ok" then
  print(eha.write_text("sub/dir/ok.txt", "ok\n"))
  print(r:write_csv("r.csv"))
elseif which == "dotdot" then r:write_csv("../escaped.csv")
elseif which == "inner" then eha.write_text("a/../../escaped.txt", "x")
elseif which == "absolute" then eha.write_text(arg[2], "x")
elseif which == "plot" then r:plot { "x", output = "../escaped.png" }
end
LUA
cp "$TOP/tests/lua/act.lua" "$T/"
run timeout 60 "$EHALAB" --out "$T/out" run paths.lua ok
is "$RC" 0 "relative output paths are allowed"
[ -s "$T/out/sub/dir/ok.txt" ] && [ -s "$T/out/r.csv" ]; ok $? "... and land below --out (folders created)"
for w in dotdot inner absolute plot; do
	run timeout 60 "$EHALAB" --out "$T/out" run paths.lua "$w" "$T/escaped.txt"
	is "$RC" 2 "output path ($w) refused"
	like "$ERR" "leaves the output folder: sandboxed scripts write only below --out DIR" "output path ($w): clear message"
done
left=$(ls "$T" | grep -c escaped)
is "$left" 0 "no file was written outside --out"

# --trust lifts the sandbox
cat > trusted.lua <<LUA
local f = assert(io.open("$T/trusted.txt", "w"))
f:write("written\n")
f:close()
print("HOME=" .. tostring(os.getenv("HOME")))
print("debug", type(debug.traceback))
local eha = require "ehalab"
print(eha.write_text("$T/abs.txt", "absolute\n"))
LUA
run timeout 60 env HOME=/home/tester "$EHALAB" --trust run trusted.lua
is "$RC" 0 "--trust: io.open, os.getenv, debug and absolute output paths work"
like "$OUT" "HOME=/home/tester" "--trust: os.getenv reads the environment"
like "$OUT" "debug	function" "--trust: the debug library is there"
[ "$(cat "$T/trusted.txt" 2>/dev/null)" = written ]; ok $? "--trust: io.open wrote the file"
[ -s "$T/abs.txt" ]; ok $? "--trust: an absolute output path is allowed"
run timeout 60 "$EHALAB" run trusted.lua
is "$RC" 2 "the same script without --trust is refused"
like "$ERR" "io is not available in ehalab's sandbox" "... at io.open"

done_testing
