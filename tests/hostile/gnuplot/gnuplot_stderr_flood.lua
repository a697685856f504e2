-- gnuplot_stderr_flood.lua -- a gnuplot that floods stderr with 10 MB: the first error line is kept, no hang
-- expect: exit 0
-- stdout: "result nil"
-- present: gp
-- absent: out/p.png
-- setup: printf '#!/bin/sh\ncat > /dev/null\nhead -c 10000000 /dev/zero | tr "\\0" x >&2\nexit 1\n' > gp && chmod +x gp
-- env: EHALAB_GNUPLOT=./gp
-- time: 20
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
print("result", r:plot { "x", output = "p.png" })
