-- gnuplot_env_args.lua -- EHALAB_GNUPLOT with a shell command line in it is a program name, not a shell command
-- expect: exit 0
-- stdout: "result nil"
-- absent: pwned out/pwned
-- env: EHALAB_GNUPLOT=touch pwned; gnuplot
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
print("result", r:plot { "x", output = "p.png" })
