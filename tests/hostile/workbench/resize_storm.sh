#!/bin/bash
# resize_storm.sh -- resizing the window to 1x1 and back during a run: no crash
# expect: exit 0
# stdout: "exit 0"
# present: w.lua
# time: 40
# skip: tmux
. "$HOSTILE/wb.sh"
printf 'return { actuator = require "act" () }\n' > w.lua
wb_start -- tui w.lua
wb_wait "loaded w.lua" 20 || { echo "not loaded"; wb_screen; exit 1; }
wb_keys r
for s in 1x1 200x60 3x2 100x30 10x3 100x30; do wb_tm resize-window -t wb -x ${s%x*} -y ${s#*x}; sleep 0.2; done
wb_keys F2
wb_keys q
wb_wait WB-ENDED 10
echo "exit $(wb_exit_status)"
