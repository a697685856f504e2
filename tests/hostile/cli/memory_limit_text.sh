#!/bin/bash
# memory_limit_text.sh -- --memory-limit lots
# expect: exit 2
# stderr: "--memory-limit"
# present: s.lua
: > s.lua
"$EHALAB" --memory-limit lots run s.lua
