#!/bin/bash
# help.sh -- --help prints usage, exit 0
# expect: exit 0
# stdout: "usage: ehalab"
"$EHALAB" --help
