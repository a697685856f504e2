-- gnuplot_exit0_no_file.lua -- a gnuplot that exits 0 but writes nothing: not reported as written
-- expect: exit 0
-- stdout: "result nil"
-- present: gp
-- absent: out/p.png
-- setup: printf '#!/bin/sh\ncat > /dev/null\nexit 0\n' > gp && chmod +x gp
-- env: EHALAB_GNUPLOT=./gp
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
print("result", r:plot { "x", output = "p.png" })
