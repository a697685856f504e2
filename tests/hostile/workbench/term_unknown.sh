#!/bin/bash
# term_unknown.sh -- TERM=xyzzy-unknown: a message naming the terminal type (issue 12)
# expect: exit 0
# stdout: "xyzzy-unknown" "exit 2"
# present: w.lua
# time: 40
# skip: tmux
. "$HOSTILE/wb.sh"
printf 'return { actuator = require "act" () }\n' > w.lua
wb_start TERM=xyzzy-unknown -- tui w.lua
wb_wait WB-ENDED 15
wb_screen
echo "exit $(wb_exit_status)"
