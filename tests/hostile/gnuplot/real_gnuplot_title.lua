-- real_gnuplot_title.lua -- with the real gnuplot: a backquote title writes the file and runs nothing
-- expect: exit 0
-- stdout: "result out/p.txt"
-- present: out/p.txt
-- absent: pwned out/pwned
-- skip: gnuplot
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
print("result", r:plot { "x", output = "p.txt", title = "`touch pwned`" })
