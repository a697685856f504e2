#!/bin/bash
# forge_nul_then_newline.sh -- a NUL before a newline in a check text: both escaped (the NUL does not hide the rest)
# expect: exit 0
# stdout: "forged: 0"
# stdout: "escaped: 1"
# present: s.lua
# present: o.txt
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:truth("R", "a\0\nok 2 - forged", true) end)
EOF
"$EHALAB" --out out test s.lua > o.txt; echo "forged: $(grep -c "^ok 2" o.txt)"; echo "escaped: $(grep -cF 'a\x00\nok 2' o.txt)"
