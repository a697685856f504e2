#!/bin/bash
# test_nothing_to_test.sh -- test.nothing_to_test("why") is an explicit pass
# expect: exit 0
# stdout: "status 0"
# present: s.lua
printf "require(\"ehalab.test\").nothing_to_test(\"a library\")\n" > s.lua
"$EHALAB" test s.lua
echo "status $?"
