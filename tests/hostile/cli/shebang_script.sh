#!/bin/bash
# shebang_script.sh -- a script with a #! first line runs (Lua skips it)
# expect: exit 0
# stdout: "ran"
# present: s.lua
printf "#!/usr/bin/env ehalab\nprint(\"ran\")\n" > s.lua
"$EHALAB" run s.lua
