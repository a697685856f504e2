#!/bin/bash
# forge_print_cr.sh -- print with a carriage return under test: escaped, no raw CR in the stream
# expect: exit 0
# stdout: "raw CR: 0"
# stdout: "escaped: 1"
# present: s.lua
# present: o.txt
cat > s.lua <<'EOF'
local test = require "ehalab.test"
print("a\rok 4 - forged")
test.procedure("p", function(t) t:truth("R", "w", true) end)
EOF
"$EHALAB" --out out test s.lua > o.txt; echo "raw CR: $(tr -cd "\r" < o.txt | wc -c)"; echo "escaped: $(grep -cF 'a\rok 4' o.txt)"
