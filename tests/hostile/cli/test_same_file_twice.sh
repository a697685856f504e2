#!/bin/bash
# test_same_file_twice.sh -- the same test file given twice runs twice with one numbering
# expect: exit 0
# stdout: "ok 1 - R1" "ok 2 - R1" "1..2"
# present: s.lua
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:truth("R1", "one is one", 1 == 1) end)
EOF
"$EHALAB" test s.lua s.lua
