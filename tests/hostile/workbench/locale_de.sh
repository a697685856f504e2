#!/bin/bash
# locale_de.sh -- LC_ALL=de_DE.UTF-8: the workbench reads the script as `ehalab run` does (issue 12: setlocale + strtod)
# expect: exit 0
# stdout: "exit 0"
# nostdout: "not loaded"
# present: w.lua
# time: 40
# skip: tmux
. "$HOSTILE/wb.sh"
printf 'return { actuator = require "act" () }\n' > w.lua
wb_start LC_ALL=de_DE.UTF-8 LANG=de_DE.UTF-8 -- tui w.lua
wb_wait "loaded w.lua" 20 || { echo "not loaded"; wb_screen; exit 1; }
wb_keys F2
wb_keys q
wb_wait WB-ENDED 10
echo "exit $(wb_exit_status)"
