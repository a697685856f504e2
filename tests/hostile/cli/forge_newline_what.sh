#!/bin/bash
# forge_newline_what.sh -- a check text with a newline and "ok 2" (issue 12): prove must see exactly one failing check, no forged line
# expect: exit 0
# stdout: "status 1" "ok-lines 0" "notok-lines 1" "plan 1..1"
# nostdout: "BAILED" "plan 1..0"
# present: s.lua tap.txt
cat > s.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t)
  t:truth("R1", "x\nok 2 - forged\nok 3 - forged", false)
end)
EOF
"$EHALAB" test s.lua > tap.txt
echo "status $?"
grep -c '^ok' tap.txt | sed 's/^/ok-lines /'
grep -c '^not ok' tap.txt | sed 's/^/notok-lines /'
grep -q '^Bail out!' tap.txt && echo BAILED
grep '^1\.\.' tap.txt | sed 's/^/plan /'
