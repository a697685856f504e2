#!/bin/bash
# test_nothing_under_run.sh -- nothing_to_test under ehalab run: nothing printed, exit 0
# expect: exit 0
# stdout: "status 0"
# nostdout: "SKIP"
# present: s.lua
printf 'require("ehalab.test").nothing_to_test("data")\n' > s.lua
"$EHALAB" --out out run s.lua
echo "status $?"
