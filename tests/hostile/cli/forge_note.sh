#!/bin/bash
# forge_note.sh -- t:note with a newline: each line a comment
# expect: exit 0
# stdout: "forged: 0"
# present: s.lua
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:note("n\nok 7 - forged"); t:truth("R", "w", true) end)
EOF
echo "forged: $("$EHALAB" --out out test s.lua | grep -c "^ok 7")"
