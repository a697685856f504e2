#!/bin/bash
# junit_no_checks.sh -- no check at all with --junit: exit 1, and the JUnit file has the error too
# expect: exit 0
# stdout: "status 1"
# stdout: "in junit: 1"
# present: s.lua
printf 'local eha = require "ehalab"\n' > s.lua
"$EHALAB" --out out --junit out/j.xml test s.lua > /dev/null
echo "status $?"
echo "in junit: $(grep -c "no test procedure was found" out/j.xml)"
