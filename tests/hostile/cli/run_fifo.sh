#!/bin/bash
# run_fifo.sh -- a FIFO given as the script: refused or stopped by the time limit, no hang
# expect: exit 2
# stderr: "s.lua"
# present: s.lua
# time: 6
mkfifo s.lua
"$EHALAB" --time-limit 2 run s.lua
