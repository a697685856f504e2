#!/bin/bash
# test_stdout_closed_junit.sh -- stdout closed with --junit: exit 2, and the TAP lines did not land in the JUnit file
# expect: exit 0
# stdout: "status 2"
# stdout: "tap in junit: 0"
# stdout: "cases: 1"
# present: s.lua
# present: out/j.xml
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:truth("R", "w", true) end)
EOF
"$EHALAB" --out out --junit out/j.xml test s.lua >&-
echo "status $?"
echo "tap in junit: $(grep -c "^ok 1" out/j.xml)"
echo "cases: $(grep -c "<testcase" out/j.xml)"
