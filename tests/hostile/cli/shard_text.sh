#!/bin/bash
# shard_text.sh -- --shard a/b
# expect: exit 2
# stderr: "--shard"
# present: s.lua
: > s.lua
"$EHALAB" --shard a/b run s.lua
