-- gnuplot_hangs.lua -- an EHALAB_GNUPLOT that never exits: the time limit holds and no .tmp is left (issue 12)
-- expect: exit 0 2
-- args: --time-limit 1
-- nostdout: "result out"
-- present: gp
-- absent: out/p.png
-- setup: printf '#!/bin/sh\nexec sleep 1000\n' > gp && chmod +x gp
-- env: EHALAB_GNUPLOT=./gp
-- time: 15
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
print("result", r:plot { "x", output = "p.png" })
