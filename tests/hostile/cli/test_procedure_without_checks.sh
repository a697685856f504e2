#!/bin/bash
# test_procedure_without_checks.sh -- a procedure that checks nothing: the run tested nothing, exit 1
# expect: exit 0
# stdout: "not ok 1 - no test procedure was found"
# stdout: "status 1"
# stderr: "no test procedure was found"
# present: s.lua
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) end)
EOF
"$EHALAB" --out out test s.lua
echo "status $?"
