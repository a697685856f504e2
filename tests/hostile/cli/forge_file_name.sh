#!/bin/bash
# forge_file_name.sh -- a test file whose name holds a newline and Bail out!: no TAP line of its own
# expect: exit 0
# stdout: "status 0"
# stdout: "forged: 0"
# present: o.txt
f=$'x\nBail out! forged.lua'
printf 'local test = require "ehalab.test"\ntest.procedure("p", function(t) t:truth("R", "w", true) end)\n' > "$f"
"$EHALAB" --out out test "$f" > o.txt
echo "status $?"
echo "forged: $(grep -c "^Bail out" o.txt)"
rm -f "$f"
