#!/bin/bash
# run_missing_file.sh -- a script that does not exist
# expect: exit 2
# stderr: "nope.lua" "No such file"
"$EHALAB" run nope.lua
