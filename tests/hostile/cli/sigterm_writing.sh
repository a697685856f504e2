#!/bin/bash
# sigterm_writing.sh -- SIGTERM while a script writes files: no temporary file is left
# expect: exit 0
# stdout: "status"
# present: s.lua
# time: 15
printf "local eha = require \"ehalab\"\nfor i = 1, 1e9 do eha.write_text(\"f.txt\", (\"x\"):rep(1e5)) end\n" > s.lua
"$EHALAB" --out out run s.lua & pid=$!
sleep 1.5
kill -TERM $pid
wait $pid
echo "status $?"
