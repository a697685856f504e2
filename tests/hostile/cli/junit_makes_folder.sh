#!/bin/bash
# junit_makes_folder.sh -- --junit out/sub/j.xml: the folder below --out is made
# expect: exit 0
# stdout: "status 0"
# present: s.lua
# present: out/sub/j.xml
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:truth("R", "w", true) end)
EOF
"$EHALAB" --out out --junit out/sub/j.xml test s.lua > /dev/null
echo "status $?"
