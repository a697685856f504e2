#!/bin/bash
# empty_script.sh -- an empty script runs and exits 0
# expect: exit 0
# stdout: "status 0"
# present: s.lua
: > s.lua
"$EHALAB" run s.lua && echo "status $?"
