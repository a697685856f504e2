#!/bin/bash
# run_dev_zero.sh -- ehalab run /dev/zero: refused (not a regular file), not an endless read
# expect: exit 2
# stderr: "cannot read '/dev/zero': not a regular file"
# time: 10
"$EHALAB" run /dev/zero
