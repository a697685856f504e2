#!/bin/bash
# term_unset.sh -- TERM unset: a message that says so, not a silent exit 1 (issue 12)
# expect: exit 0
# stdout: "TERM" "exit 2"
# present: w.lua
# time: 40
# skip: tmux
. "$HOSTILE/wb.sh"
printf 'return { actuator = require "act" () }\n' > w.lua
wb_start !TERM -- tui w.lua
wb_wait WB-ENDED 15
wb_screen
echo "exit $(wb_exit_status)"
