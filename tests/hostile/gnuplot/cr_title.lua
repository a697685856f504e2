-- cr_title.lua -- a carriage return in a title: refused before anything reaches gnuplot
-- expect: exit 0
-- args: --plot-dump
-- stdout: "result "
-- nostdout: "set terminal" "result ./p.txt" "result out"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
local ok, a, b = pcall(r.plot, r, { "x", output = "p.txt", title = "x\rreset" })
print("result", tostring(ok and a), tostring(ok and b or a))
