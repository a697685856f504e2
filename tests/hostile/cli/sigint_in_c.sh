#!/bin/bash
# sigint_in_c.sh -- SIGINT while C code runs (a backtracking string.find): stopped, exit 130 (issue 12: ignored two SIGINTs)
# expect: exit 0
# stdout: "status 130"
# nostdout: "had to kill"
# present: s.lua
# time: 20
printf "print(string.find((\"a\"):rep(60), (\"a-\"):rep(12) .. \"b\"))\n" > s.lua
"$EHALAB" run s.lua & pid=$!
sleep 1
kill -INT $pid
sleep 3
kill -INT $pid 2>/dev/null
sleep 3
kill -KILL $pid 2>/dev/null && echo "had to kill"
wait $pid
echo "status $?"
