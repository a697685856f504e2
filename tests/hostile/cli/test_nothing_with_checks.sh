#!/bin/bash
# test_nothing_with_checks.sh -- nothing_to_test beside a check: the plan counts the check
# expect: exit 0
# stdout: "1..1"
# stdout: "status 0"
# nostdout: "SKIP"
# present: s.lua
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.nothing_to_test("but it has one")
test.procedure("p", function(t) t:truth("R", "w", true) end)
EOF
"$EHALAB" --out out test s.lua
echo "status $?"
