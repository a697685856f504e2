#!/bin/bash
# bom_script.sh -- a script with a UTF-8 byte-order mark
# expect: exit 0
# stdout: "ran"
# present: s.lua
printf "\357\273\277print(\"ran\")\n" > s.lua
"$EHALAB" run s.lua
