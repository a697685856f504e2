#!/bin/bash
# test_limit_then_next.sh -- a file stopped by the time limit does not stop the next file; the run is an error (exit 2)
# expect: exit 2
# stdout: "not ok 1 - loop.lua" "ok 2 - R1" "1..2"
# present: loop.lua s.lua
# time: 15
printf 'while true do end' > loop.lua
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:truth("R1", "one is one", 1 == 1) end)
EOF
"$EHALAB" --time-limit 1 test loop.lua s.lua
