#!/bin/bash
# sigint_busy.sh -- SIGINT during a busy loop: exit 130, "interrupted"
# expect: exit 0
# stderr: "interrupted"
# stdout: "status 130"
# present: s.lua
# time: 15
printf "while true do end\n" > s.lua
"$EHALAB" run s.lua & pid=$!
sleep 1
kill -INT $pid
wait $pid
echo "status $?"
