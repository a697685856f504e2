#!/bin/bash
# junit_to_directory.sh -- --junit naming a folder: exit 2 with a message, the verdicts still on stdout
# expect: exit 2
# stderr: "out/d"
# stdout: "ok 1"
# present: s.lua
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:truth("R1", "one is one", 1 == 1) end)
EOF
mkdir -p out/d
"$EHALAB" test s.lua --junit out/d
