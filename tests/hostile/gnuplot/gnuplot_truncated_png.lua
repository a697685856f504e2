-- gnuplot_truncated_png.lua -- a gnuplot that exits 0 after a truncated PNG (full disk, issue 12): nil, nothing renamed into place
-- expect: exit 0
-- stdout: "result nil"
-- present: gp
-- absent: out/p.png
-- setup: printf '#!/bin/sh\nout=$(sed -n "s/^set output .\\(.*\\).$/\\1/p" | head -1)\nprintf "\\211PNG\\r\\n\\032\\n0000" > "$out"\nexit 0\n' > gp && chmod +x gp
-- env: EHALAB_GNUPLOT=./gp
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
print("result", r:plot { "x", output = "p.png" })
