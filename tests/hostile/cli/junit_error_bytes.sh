#!/bin/bash
# junit_error_bytes.sh -- an error message with invalid UTF-8: well-formed XML
# expect: exit 0
# stdout: "parsed 1"
# present: s.lua
# skip: python3
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) error("bad \255 <&> ]]>") end)
EOF
"$EHALAB" --out out --junit out/j.xml test s.lua
python3 -c 'import sys,xml.dom.minidom; d=xml.dom.minidom.parse(sys.argv[1]); print("parsed", len(d.getElementsByTagName("testcase")))' out/j.xml
