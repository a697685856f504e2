#!/bin/bash
# many_args.sh -- 50 arguments (issue 12: bad free past ~30)
# expect: exit 0
# stdout: "n 50 50"
# present: s.lua
printf "print(\"n\", select(\"#\", ...), #arg)\n" > s.lua
"$EHALAB" run s.lua $(seq 1 50)
