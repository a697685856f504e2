#!/bin/bash
# console_sandbox.sh -- os.execute in the console: the sandbox message
# expect: exit 0
# stdout: "saw the message" "console goes on" "exit 0"
# present: w.lua
# absent: pwned
# time: 40
# skip: tmux
. "$HOSTILE/wb.sh"
printf 'return { actuator = require "act" () }\n' > w.lua
wb_start -- tui w.lua
wb_wait "loaded w.lua" 20 || { echo "not loaded"; wb_screen; exit 1; }
wb_keys 5
wb_wait "Console" 5
wb_type 'os.execute("touch pwned")'
wb_keys Enter
wb_wait "os.execute" 15 && echo "saw the message"
wb_type "6*7"
wb_keys Enter
wb_wait "42" 5 && echo "console goes on"
wb_keys F2
wb_keys q
wb_wait WB-ENDED 10
echo "exit $(wb_exit_status)"
