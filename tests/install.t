#!/bin/bash
# make install into a staging root: the installed binary finds its Lua
# library without environment variables, and the examples and man pages land.
. "$(dirname "$0")/lib.sh"
BUILD=${EHALAB_BUILD:-$TOP/build}

run make -C "$TOP" --no-print-directory -s install BUILD="$BUILD" PREFIX=/opt/ehalab DESTDIR="$T/root"
ok $RC "make install PREFIX=/opt/ehalab DESTDIR=... succeeds"
root=$T/root/opt/ehalab
for f in bin/ehalab share/ehalab/lua/ehalab/init.lua share/ehalab/lua/ehalab/test.lua \
         share/ehalab/examples/eha_study_20kN.lua share/ehalab/examples/yang2024_measured.lua \
         share/ehalab/doc/papers.md share/man/man1/ehalab.1 share/man/man7/ehalab-lua.7; do
	[ -e "$root/$f" ]; ok $? "installed $f"
done

# run the installed binary from an unrelated folder, with no EHALAB_* variables
mkdir -p "$T/work"
cp "$root/share/ehalab/examples/eha_study_20kN.lua" "$T/work/"
cat > "$T/work/use.lua" <<'LUA'
local eha = require "ehalab"
local act = require "eha_study_20kN"
local r = assert(act:step { to = "10 mm", duration = "2 s" })
print(string.format("settled %.3f s", r.metrics.settling_time))
LUA
cd "$T/work" && run env -u EHALAB -u EHALAB_BUILD "$root/bin/ehalab" run use.lua
ok $RC "the installed binary runs a script that requires ehalab"
like "$OUT" "settled 0." "the installed binary simulated the step"
# the calibration data load with require from the installed examples
cat > "$root/share/ehalab/examples/use_measured.lua" <<'LUA'
local m = require "yang2024_measured"
print(m.load_spectrum.a.eha.model.output_W)
LUA
run env -u EHALAB -u EHALAB_BUILD "$root/bin/ehalab" run "$root/share/ehalab/examples/use_measured.lua"
is "$OUT" "592.3" "the installed yang2024_measured.lua loads with require"
# moved after installation: still found next to the binary
mv "$T/root/opt/ehalab" "$T/moved"
cd "$T/work" && run "$T/moved/bin/ehalab" run use.lua
ok $RC "a relocated installation still finds its library"
done_testing
