#!/bin/bash
# nul_in_script.sh -- a NUL byte in the script: a syntax error with the line
# expect: exit 2
# stderr: "s.lua:2:"
# present: s.lua
printf "print(1)\n\000print(2)\n" > s.lua
"$EHALAB" run s.lua
