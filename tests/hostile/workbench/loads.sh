#!/bin/bash
# loads.sh -- the workbench loads the fixture and quits with q (the baseline of the cases here)
# expect: exit 0
# stdout: "exit 0"
# present: w.lua
# time: 40
# skip: tmux
. "$HOSTILE/wb.sh"
printf 'return { actuator = require "act" () }\n' > w.lua
wb_start -- tui w.lua
wb_wait "loaded w.lua" 20 || { echo "not loaded"; wb_screen; exit 1; }
wb_keys F2
wb_keys q
wb_wait WB-ENDED 10
echo "exit $(wb_exit_status)"
