#!/bin/bash
# console_error.sh -- error() in the console: the message, and the console goes on
# expect: exit 0
# stdout: "saw the message" "console goes on" "exit 0"
# present: w.lua
# time: 40
# skip: tmux
. "$HOSTILE/wb.sh"
printf 'return { actuator = require "act" () }\n' > w.lua
wb_start -- tui w.lua
wb_wait "loaded w.lua" 20 || { echo "not loaded"; wb_screen; exit 1; }
wb_keys 5
wb_wait "Console" 5
wb_type 'error("boom in console")'
wb_keys Enter
wb_wait "boom in console" 15 && echo "saw the message"
wb_type "6*7"
wb_keys Enter
wb_wait "42" 5 && echo "console goes on"
wb_keys F2
wb_keys q
wb_wait WB-ENDED 10
echo "exit $(wb_exit_status)"
