#!/bin/bash
# junit_surrogate.sh -- an encoded surrogate (ED A0 80): replaced
# expect: exit 0
# stdout: "parsed 1"
# present: s.lua
# skip: python3
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:truth("R", "a\237\160\128b", true) end)
EOF
"$EHALAB" --out out --junit out/j.xml test s.lua
python3 -c 'import sys,xml.dom.minidom; d=xml.dom.minidom.parse(sys.argv[1]); print("parsed", len(d.getElementsByTagName("testcase")))' out/j.xml
