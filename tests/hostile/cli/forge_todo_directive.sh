#!/bin/bash
# forge_todo_directive.sh -- a '#' in a failing check's text does not make it a TODO
# expect: exit 0
# stdout: "escaped: 1"
# present: s.lua
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:truth("R", "w # TODO not really", false) end)
EOF
echo "escaped: $("$EHALAB" --out out test s.lua | grep -cF 'not ok 1 - R: w \# TODO')"
