#!/bin/bash
# test_stdout_full.sh -- ehalab test > /dev/full: exit 2 with a message (issue 12)
# expect: exit 2
# stderr: "standard output"
# present: s.lua
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:truth("R1", "one is one", 1 == 1) end)
EOF
"$EHALAB" test s.lua > /dev/full
