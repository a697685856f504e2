#!/bin/bash
# hang_sigterm.sh -- SIGTERM while gnuplot hangs: the temporary is removed, the status is SIGTERM's
# expect: exit 0
# stdout: "temporaries while plotting: 1"
# stdout: "status 143"
# present: gp
# present: s.lua
# absent: out/p.png
# time: 10
printf '#!/bin/sh\nexec sleep 100\n' > gp && chmod +x gp
printf 'print(require("ehalab").plot { output = "p.png", panels = { { series = { { x = { 0, 1 }, y = { 0, 1 } } } } } })\n' > s.lua
EHALAB_GNUPLOT=./gp "$EHALAB" --out out run s.lua & pid=$!
sleep 1
echo "temporaries while plotting: $(ls out | grep -c tmp)"
kill -TERM $pid
wait $pid
echo "status $?"
