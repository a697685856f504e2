#!/bin/bash
# missing_file.sh -- tui on a file that does not exist: a message, exit 2
# expect: exit 0
# stdout: "nope.lua" "exit 2"
# present: w.lua
# time: 40
# skip: tmux
. "$HOSTILE/wb.sh"
printf 'return { actuator = require "act" () }\n' > w.lua
wb_start -- tui nope.lua
wb_wait WB-ENDED 15
wb_screen
echo "exit $(wb_exit_status)"
