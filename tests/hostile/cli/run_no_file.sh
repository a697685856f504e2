#!/bin/bash
# run_no_file.sh -- run without a script
# expect: exit 2
# stderr: "run needs a script"
"$EHALAB" run
