-- gnuplot_fails.lua -- a gnuplot that exits 1: nil, no file, no temporary file
-- expect: exit 0
-- stdout: "result nil"
-- present: gp
-- absent: out/p.png
-- setup: printf '#!/bin/sh\ncat > /dev/null\necho "gp: boom" >&2\nexit 1\n' > gp && chmod +x gp
-- env: EHALAB_GNUPLOT=./gp
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
print("result", r:plot { "x", output = "p.png" })
