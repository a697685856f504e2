#!/bin/bash
# test_nothing_in_module.sh -- a required module that says nothing_to_test does not make its user skip
# expect: exit 0
# stdout: "not ok 1 - no test procedure was found"
# stdout: "status 1"
# nostdout: "SKIP"
# present: s.lua
# present: m.lua
printf 'require("ehalab.test").nothing_to_test("data")\nreturn 1\n' > m.lua
printf 'local m = require "m"\n' > s.lua
"$EHALAB" --out out test s.lua
echo "status $?"
