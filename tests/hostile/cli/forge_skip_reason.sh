#!/bin/bash
# forge_skip_reason.sh -- a nothing_to_test reason with a newline: the plan stays one line
# expect: exit 0
# stdout: "status 0"
# stdout: "forged: 0"
# stdout: "plan: 1"
# present: s.lua
# present: o.txt
printf 'require("ehalab.test").nothing_to_test("r\\nok 1 - forged")\n' > s.lua
"$EHALAB" --out out test s.lua > o.txt; echo "status $?"; echo "forged: $(grep -c "^ok 1" o.txt)"; echo "plan: $(grep -c "^1..0 # SKIP r" o.txt)"
