#!/bin/bash
# options_after_file.sh -- ehalab options after FILE apply; after -- they are arguments
# expect: exit 2
# stderr: "time limit"
# stdout: "arg --x"
# present: s.lua
# time: 12
printf "print(\"arg\", arg[1])\nwhile true do end\n" > s.lua
"$EHALAB" run s.lua --time-limit 1 -- --x
