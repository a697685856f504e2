-- nul_title.lua -- a NUL in a title (C would cut it): refused before anything reaches gnuplot
-- expect: exit 0
-- args: --plot-dump
-- stdout: "result "
-- nostdout: "set terminal" "result ./p.txt" "result out"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
local ok, a, b = pcall(r.plot, r, { "x", output = "p.txt", title = "safe\0'; system('id')" })
print("result", tostring(ok and a), tostring(ok and b or a))
