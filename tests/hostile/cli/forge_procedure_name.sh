#!/bin/bash
# forge_procedure_name.sh -- a procedure name with a newline cannot forge a TAP line
# expect: exit 0
# stdout: "forged: 0"
# present: s.lua
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p\nok 9 - forged", function(t) error("x") end)
EOF
echo "forged: $("$EHALAB" --out out test s.lua | grep -c "^ok 9")"
