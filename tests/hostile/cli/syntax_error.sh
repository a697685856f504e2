#!/bin/bash
# syntax_error.sh -- a syntax error names file:line
# expect: exit 2
# stderr: "s.lua:"
# present: s.lua
printf "local x = \n" > s.lua
"$EHALAB" run s.lua
