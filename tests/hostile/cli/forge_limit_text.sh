#!/bin/bash
# forge_limit_text.sh -- a limit text with a newline: the message's lines are comments
# expect: exit 0
# stdout: "forged: 0"
# present: s.lua
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:max("R", "w", 1, "1 s\nok 3 - forged") end)
EOF
echo "forged: $("$EHALAB" --out out test s.lua | grep -c "^ok 3")"
