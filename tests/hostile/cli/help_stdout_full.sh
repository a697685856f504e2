#!/bin/bash
# help_stdout_full.sh -- ehalab --help > /dev/full: exit 2
# expect: exit 0
# stdout: "status 2"
# stderr: "standard output"
"$EHALAB" --help > /dev/full
echo "status $?"
