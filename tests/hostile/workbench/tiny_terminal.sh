#!/bin/bash
# tiny_terminal.sh -- a 20x6 terminal: no crash, q still quits
# expect: exit 0
# stdout: "exit 0"
# present: w.lua
# time: 40
# skip: tmux
. "$HOSTILE/wb.sh"
printf 'return { actuator = require "act" () }\n' > w.lua
wb_start -s 20x6 -- tui w.lua
sleep 3
wb_keys q
wb_wait WB-ENDED 10
echo "exit $(wb_exit_status)"
