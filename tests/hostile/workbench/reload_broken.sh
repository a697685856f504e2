#!/bin/bash
# reload_broken.sh -- the script edited to a syntax error and reloaded (l): a message, the old actuator kept
# expect: exit 0
# stdout: "w.lua:" "exit 0"
# present: w.lua
# time: 40
# skip: tmux
. "$HOSTILE/wb.sh"
printf 'return { actuator = require "act" () }\n' > w.lua
wb_start -- tui w.lua
wb_wait "loaded w.lua" 20 || { echo "not loaded"; wb_screen; exit 1; }
printf "local x = \n" > w.lua
wb_keys l
wb_wait "w.lua" 10
sleep 1
wb_screen
wb_keys F2
wb_keys q
wb_wait WB-ENDED 10
echo "exit $(wb_exit_status)"
