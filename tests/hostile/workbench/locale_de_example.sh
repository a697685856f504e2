#!/bin/bash
# locale_de_example.sh -- LC_ALL=de_DE.UTF-8 on the default example (issue 12: the workbench refused every example)
# expect: exit 0
# stdout: "loaded the example" "exit 0"
# present: w.lua
# time: 60
# skip: tmux
. "$HOSTILE/wb.sh"
printf 'return { actuator = require "act" () }\n' > w.lua
wb_start LC_ALL=de_DE.UTF-8 LANG=de_DE.UTF-8 -- tui
wb_wait "loaded" 30 && echo "loaded the example"
wb_keys F2
wb_keys q
wb_wait WB-ENDED 10
echo "exit $(wb_exit_status)"
