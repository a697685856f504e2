#!/bin/bash
# junit_times.sh -- every testcase and the suite carry a time in seconds
# expect: exit 0
# stdout: "cases: 2"
# stdout: "suites: 1"
# present: s.lua
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:truth("A", "a", true); t:truth("B", "b", false) end)
EOF
"$EHALAB" --out out --junit out/j.xml test s.lua
echo "cases: $(grep -cE '<testcase [^>]*time="[0-9]+\.[0-9]{6}"' out/j.xml)"
echo "suites: $(grep -cE '<testsuite [^>]*time="[0-9]+\.[0-9]+"' out/j.xml)"
