#!/bin/bash
# junit_time_attr.sh -- the JUnit file carries time attributes (issue 12)
# expect: exit 0
# stdout: "time=\""
# present: s.lua
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:truth("R1", "one is one", 1 == 1) end)
EOF
"$EHALAB" test s.lua --junit out/j.xml > /dev/null
grep -o 'time="[0-9.]*"' out/j.xml | head -1
