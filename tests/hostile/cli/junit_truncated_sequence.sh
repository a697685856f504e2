#!/bin/bash
# junit_truncated_sequence.sh -- a text ending in half a UTF-8 sequence: replaced
# expect: exit 0
# stdout: "parsed 1"
# present: s.lua
# skip: python3
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:truth("R", "end\226\130", false, "\240\159") end)
EOF
"$EHALAB" --out out --junit out/j.xml test s.lua
python3 -c 'import sys,xml.dom.minidom; d=xml.dom.minidom.parse(sys.argv[1]); print("parsed", len(d.getElementsByTagName("testcase")))' out/j.xml
