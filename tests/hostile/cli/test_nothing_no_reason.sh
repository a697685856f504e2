#!/bin/bash
# test_nothing_no_reason.sh -- nothing_to_test() without a reason: an error
# expect: exit 0
# stdout: "status 2"
# stdout: "say why"
# present: s.lua
printf 'require("ehalab.test").nothing_to_test()\n' > s.lua
"$EHALAB" --out out test s.lua
echo "status $?"
