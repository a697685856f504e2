#!/bin/bash
# run_directory.sh -- a folder given as the script
# expect: exit 2
# stderr: "cannot read 'd'"
# present: d
mkdir d
"$EHALAB" run d
