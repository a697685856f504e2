#!/bin/bash
# ten_thousand_args.sh -- 10000 arguments
# expect: exit 0
# stdout: "n 10000"
# present: s.lua
printf "print(\"n\", select(\"#\", ...))\n" > s.lua
"$EHALAB" run s.lua $(seq 1 10000)
