-- gnuplot_reads_nothing.lua -- a gnuplot that exits at once without reading its input (SIGPIPE on the writer)
-- expect: exit 0
-- stdout: "result nil"
-- present: gp
-- absent: out/p.png
-- setup: printf '#!/bin/sh\nexit 0\n' > gp && chmod +x gp
-- env: EHALAB_GNUPLOT=./gp
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
print("result", r:plot { "x", output = "p.png" })
