#!/bin/bash
# huge_script.sh -- a 20 MB script of comments loads (or fails cleanly) within the limits
# expect: exit 0
# stdout: "end"
# present: s.lua
# time: 30
yes "-- filler filler filler filler filler filler" | head -c 20000000 > s.lua
echo "print(\"end\")" >> s.lua
"$EHALAB" run s.lua
