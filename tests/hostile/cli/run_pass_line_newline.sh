#!/bin/bash
# run_pass_line_newline.sh -- ehalab run: a check text with a newline stays on its PASS line
# expect: exit 0
# stdout: "forged: 0"
# present: s.lua
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:truth("R", "w\nFORGED line", true) end)
EOF
echo "forged: $("$EHALAB" --out out run s.lua | grep -c "^FORGED")"
