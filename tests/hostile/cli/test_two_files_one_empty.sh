#!/bin/bash
# test_two_files_one_empty.sh -- two files, one without checks: the run made checks, exit 0
# expect: exit 0
# stdout: "1..1"
# stdout: "status 0"
# present: s.lua
# present: e.lua
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:truth("R", "w", true) end)
EOF
printf 'local x = 1\n' > e.lua
"$EHALAB" --out out test s.lua e.lua
echo "status $?"
