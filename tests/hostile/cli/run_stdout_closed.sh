#!/bin/bash
# run_stdout_closed.sh -- ehalab run with stdout closed: exit 2 (the PASS lines are lost)
# expect: exit 0
# stderr: "status 2"
# stderr: "cannot write to standard output"
# present: s.lua
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:truth("R", "w", true) end)
EOF
"$EHALAB" --out out run s.lua >&-
echo "status $?" >&2
