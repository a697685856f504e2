#!/bin/bash
# junit_through_link.sh -- --junit below a link under --out: exit 2, nothing written outside
# expect: exit 0
# stdout: "status 2"
# stderr: "'link' is a symbolic link"
# present: s.lua
# absent: outside/j.xml
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:truth("R", "w", true) end)
EOF
ln -s ../outside out/link
"$EHALAB" --out out --junit out/link/j.xml test s.lua > /dev/null
echo "status $?"
