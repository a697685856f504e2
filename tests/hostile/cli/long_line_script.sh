#!/bin/bash
# long_line_script.sh -- a script whose one line is 5 MB long
# expect: exit 0
# stdout: "len 5000000"
# present: s.lua
# time: 30
printf "local s = \"" > s.lua
head -c 5000000 /dev/zero | tr "\0" x >> s.lua
printf "\"\nprint(\"len\", #s)\n" >> s.lua
"$EHALAB" run s.lua
