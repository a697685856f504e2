#!/bin/bash
# no_terminal.sh -- tui with no terminal (stdin not a tty): exit 2 with a message
# expect: exit 0
# stderr: "terminal"
# stdout: "exit 2"
# present: w.lua
# time: 40
# skip: tmux
. "$HOSTILE/wb.sh"
printf 'return { actuator = require "act" () }\n' > w.lua
"$EHALAB" tui w.lua < /dev/null
echo "exit $?"
