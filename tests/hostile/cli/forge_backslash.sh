#!/bin/bash
# forge_backslash.sh -- a backslash in a text is doubled, so that escapes read back
# expect: exit 0
# stdout: "doubled: 1"
# present: s.lua
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:truth("R", "a\\nb", true) end)
EOF
echo "doubled: $("$EHALAB" --out out test s.lua | grep -c "^ok 1 - R: a\\\\\\\\nb")"
