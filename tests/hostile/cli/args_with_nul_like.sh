#!/bin/bash
# args_with_nul_like.sh -- arguments with newlines and quotes reach arg as they are
# expect: exit 0
# stdout: "len 3 3"
# present: s.lua
printf "print(\"len\", #arg[1], #arg[2])\n" > s.lua
"$EHALAB" run s.lua "a
b" "\"x\""
