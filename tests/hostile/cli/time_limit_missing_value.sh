#!/bin/bash
# time_limit_missing_value.sh -- --time-limit without a value
# expect: exit 2
# stderr: "--time-limit"
"$EHALAB" run s.lua --time-limit
