#!/bin/bash
# memory_limit_negative.sh -- --memory-limit -5
# expect: exit 2
# stderr: "--memory-limit"
# present: s.lua
: > s.lua
"$EHALAB" --memory-limit -5 run s.lua
