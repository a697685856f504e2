#!/bin/bash
# junit_overlong.sh -- an overlong UTF-8 sequence (C0 AF, a '/'): replaced, not passed
# expect: exit 0
# stdout: "parsed 1"
# stdout: "replaced: 1"
# present: s.lua
# skip: python3
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:truth("R", "a\192\175b", true) end)
EOF
"$EHALAB" --out out --junit out/j.xml test s.lua
python3 -c 'import sys,xml.dom.minidom; d=xml.dom.minidom.parse(sys.argv[1]); print("parsed", len(d.getElementsByTagName("testcase")))' out/j.xml
echo "replaced: $(grep -c "a��b" out/j.xml)"
