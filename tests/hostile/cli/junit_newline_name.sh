#!/bin/bash
# junit_newline_name.sh -- --junit with a newline in its name: exit 2, a control character
# expect: exit 0
# stdout: "status 2"
# stderr: "control character"
# present: s.lua
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:truth("R", "w", true) end)
EOF
"$EHALAB" --out out --junit $'out/a\nb.xml' test s.lua > /dev/null
echo "status $?"
