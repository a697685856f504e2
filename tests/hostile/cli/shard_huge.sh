#!/bin/bash
# shard_huge.sh -- --shard 1/99999999999999999999 must not wrap
# expect: exit 2
# stderr: "--shard"
# present: s.lua
: > s.lua
"$EHALAB" --shard 1/99999999999999999999 run s.lua
