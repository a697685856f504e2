#!/bin/bash
# crlf_script.sh -- a script with CRLF line ends
# expect: exit 0
# stdout: "ran 1"
# present: s.lua
printf "local x = 1\r\nprint(\"ran\", x)\r\n" > s.lua
"$EHALAB" run s.lua
