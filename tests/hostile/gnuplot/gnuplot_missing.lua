-- gnuplot_missing.lua -- EHALAB_GNUPLOT naming nothing: nil and the install hint
-- expect: exit 0
-- stdout: "result nil" "gnuplot"
-- absent: out/p.png
-- env: EHALAB_GNUPLOT=/nonexistent/gnuplot
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
print("result", r:plot { "x", output = "p.png" })
