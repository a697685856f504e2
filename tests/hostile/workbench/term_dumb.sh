#!/bin/bash
# term_dumb.sh -- TERM=dumb (no cursor addressing): a message, exit 2, or a working screen
# expect: exit 0
# stdout: "TERM" "exit 2"
# present: w.lua
# time: 40
# skip: tmux
. "$HOSTILE/wb.sh"
printf 'return { actuator = require "act" () }\n' > w.lua
wb_start TERM=dumb -- tui w.lua
wb_wait WB-ENDED 15
wb_screen
echo "exit $(wb_exit_status)"
