#!/bin/bash
# run_stdout_full.sh -- ehalab run that prints, > /dev/full: exit 2 with a message
# expect: exit 2
# stderr: "standard output"
# present: s.lua
printf "print(\"x\")\n" > s.lua
"$EHALAB" run s.lua > /dev/full
