#!/bin/bash
# junit_bad_utf8.sh -- invalid UTF-8 in a check text: the JUnit file is still UTF-8 XML (issue 12)
# expect: exit 0
# stdout: "status 1" "xml ok"
# present: s.lua
# skip: python3
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t)
  t:truth("R1", "caf\233 \255\254 <&> \1", false)
end)
EOF
"$EHALAB" test s.lua --junit out/j.xml > /dev/null
echo "status $?"
python3 -c 'import sys, xml.dom.minidom as m; m.parse(sys.argv[1]); print("xml ok")' out/j.xml 2>&1 | tail -1
