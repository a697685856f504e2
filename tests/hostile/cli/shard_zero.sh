#!/bin/bash
# shard_zero.sh -- --shard 1/0
# expect: exit 2
# stderr: "--shard 1/0"
# present: s.lua
: > s.lua
"$EHALAB" --shard 1/0 run s.lua
