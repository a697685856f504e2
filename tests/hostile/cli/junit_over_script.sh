#!/bin/bash
# junit_over_script.sh -- --junit naming the test file itself: refused, the script is not overwritten by the report (a careless user loses the source)
# expect: exit 0
# stdout: "status 2" "local test"
# nostdout: "<?xml"
# present: s.lua
# (a defect found by the corpus, fixed)
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:truth("R1", "one is one", 1 == 1) end)
EOF
"$EHALAB" test s.lua --junit s.lua > /dev/null
echo "status $?"
head -c 60 s.lua
