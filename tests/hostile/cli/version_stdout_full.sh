#!/bin/bash
# version_stdout_full.sh -- ehalab --version > /dev/full: exit 2
# expect: exit 0
# stdout: "status 2"
# stderr: "standard output"
"$EHALAB" --version > /dev/full
echo "status $?"
