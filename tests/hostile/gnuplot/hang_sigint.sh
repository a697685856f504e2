#!/bin/bash
# hang_sigint.sh -- Ctrl-C while gnuplot hangs: exit 130 at once, no temporary, gnuplot gone
# expect: exit 0
# stdout: "status 130"
# stdout: "temporaries: 0"
# present: gp
# present: s.lua
# absent: out/p.png
# time: 10
printf '#!/bin/sh\nexec sleep 100\n' > gp && chmod +x gp
printf 'print(require("ehalab").plot { output = "p.png", panels = { { series = { { x = { 0, 1 }, y = { 0, 1 } } } } } })\n' > s.lua
EHALAB_GNUPLOT=./gp "$EHALAB" --out out run s.lua & pid=$!
sleep 1
kill -INT $pid
wait $pid
echo "status $?"
echo "temporaries: $(ls out | grep -c tmp)"
