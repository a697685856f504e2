#!/bin/bash
# junit_over_script_link.sh -- --junit naming a link to the test file
# expect: exit 0
# stdout: "local test"
# nostdout: "<?xml"
# present: s.lua j.xml
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:truth("R1", "one is one", 1 == 1) end)
EOF
ln -s s.lua j.xml
"$EHALAB" test s.lua --junit j.xml > /dev/null
echo "status $?"
head -c 60 s.lua
