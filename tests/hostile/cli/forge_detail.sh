#!/bin/bash
# forge_detail.sh -- a failure's detail with a newline and Bail out!: each line a comment
# expect: exit 0
# stdout: "forged: 0"
# present: s.lua
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:truth("R", "w", false, "d\nBail out! detail") end)
EOF
echo "forged: $("$EHALAB" --out out test s.lua | grep -c "^Bail out")"
