#!/bin/bash
# stream_names_no_file.sh -- a real run gives gnuplot no file name: it writes to its stdout, the temporary file
# expect: exit 0
# stdout: "result out/p.png"
# stdout: "bare: 1"
# stdout: "named: 0"
# present: gp
# present: gp.in
# present: s.lua
# present: out/p.png
printf '#!/bin/sh\ncat > "$0.in"\nprintf "\\211PNG\\r\\n\\032\\n\\0\\0\\0\\0IEND\\256B\\140\\202"\n' > gp && chmod +x gp
printf 'print("result", require("ehalab").plot { output = "p.png", panels = { { series = { { x = { 0, 1 }, y = { 0, 1 } } } } } })\n' > s.lua
EHALAB_GNUPLOT=./gp "$EHALAB" --out out run s.lua
echo "bare: $(grep -c "^set output$" gp.in)"
echo "named: $(grep -c "^set output '" gp.in)"
