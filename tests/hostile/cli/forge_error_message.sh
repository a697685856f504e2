#!/bin/bash
# forge_error_message.sh -- an error message with newlines: each line a comment
# expect: exit 0
# stdout: "forged: 0"
# present: s.lua
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) error("x\nok 5 - forged\nBail out! e", 0) end)
EOF
echo "forged: $("$EHALAB" --out out test s.lua | grep -cE "^(ok 5|Bail out)")"
