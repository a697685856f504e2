#!/bin/bash
# key_storm.sh -- 500 random keys: the workbench survives and q quits
# expect: exit 0
# stdout: "exit 0"
# present: w.lua
# time: 60
# skip: tmux
. "$HOSTILE/wb.sh"
printf 'return { actuator = require "act" () }\n' > w.lua
wb_start -- tui w.lua
wb_wait "loaded w.lua" 20 || { echo "not loaded"; wb_screen; exit 1; }
for i in $(seq 1 100); do wb_keys -l "1a2r3x4+5-6A7l" ; done
sleep 1
wb_keys Escape
wb_keys F2
wb_keys q
wb_wait WB-ENDED 20
echo "exit $(wb_exit_status)"
