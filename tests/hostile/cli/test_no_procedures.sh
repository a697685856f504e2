#!/bin/bash
# test_no_procedures.sh -- ehalab test on a file with no procedures is no pass (issue 12: was 1..0, exit 0)
# expect: exit 0
# stdout: "not ok" "status 1"
# nostdout: "1..0" "status 0"
# present: s.lua
printf "print(1)\n" > s.lua
"$EHALAB" test s.lua
echo "status $?"
