#!/bin/bash
# junit_no_value.sh -- --junit without a file
# expect: exit 2
# stderr: "--junit"
"$EHALAB" --junit
