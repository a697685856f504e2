#!/bin/bash
# junit_unwritable_dir.sh -- --junit in a folder that does not exist and cannot be made (a file in the way)
# expect: exit 2
# stderr: "j.xml"
# present: s.lua
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:truth("R1", "one is one", 1 == 1) end)
EOF
touch out/f
"$EHALAB" test s.lua --junit out/f/j.xml
