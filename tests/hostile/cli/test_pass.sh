#!/bin/bash
# test_pass.sh -- a passing procedure: TAP ok, exit 0
# expect: exit 0
# stdout: "ok 1 - R1" "1..1"
# present: s.lua
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:truth("R1", "one is one", 1 == 1) end)
EOF
"$EHALAB" test s.lua
