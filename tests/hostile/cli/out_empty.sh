#!/bin/bash
# out_empty.sh -- --out "" is refused
# expect: exit 2
# stderr: "--out"
# present: s.lua
: > s.lua
"$EHALAB" --out "" run s.lua
