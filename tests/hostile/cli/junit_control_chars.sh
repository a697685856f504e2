#!/bin/bash
# junit_control_chars.sh -- control characters in a check text: the JUnit file stays well-formed XML
# expect: exit 0
# stdout: "parsed 1"
# present: s.lua
# skip: python3
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:truth("R", "a\1\2\27[31m\127b", false, "\8\11\12") end)
EOF
"$EHALAB" --out out --junit out/j.xml test s.lua
python3 -c 'import sys,xml.dom.minidom; d=xml.dom.minidom.parse(sys.argv[1]); print("parsed", len(d.getElementsByTagName("testcase")))' out/j.xml
