#!/bin/bash
# shard_bad.sh -- --shard 3/2
# expect: exit 2
# stderr: "--shard 3/2"
# present: s.lua
: > s.lua
"$EHALAB" --shard 3/2 run s.lua
