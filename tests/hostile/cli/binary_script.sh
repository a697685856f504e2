#!/bin/bash
# binary_script.sh -- a precompiled (binary) chunk as the script is refused: text only
# expect: exit 2
# stderr: "b.lua"
# present: b.lua
printf "\033LuaT\000\031\223\r\n\032\n\004\010\010xxxxxxxx" > b.lua
"$EHALAB" run b.lua
