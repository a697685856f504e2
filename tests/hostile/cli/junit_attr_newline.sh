#!/bin/bash
# junit_attr_newline.sh -- a newline in an id is kept in the attribute as &#10;
# expect: exit 0
# stdout: "kept: 1"
# present: s.lua
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:truth("R\nS", "w", true) end)
EOF
"$EHALAB" --out out --junit out/j.xml test s.lua
echo "kept: $(grep -c "R&#10;S" out/j.xml)"
