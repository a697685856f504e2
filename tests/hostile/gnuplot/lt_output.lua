-- lt_output.lua -- output "<id.txt"
-- expect: exit 0
-- stdout: "result"
-- absent: pwned
-- skip: gnuplot
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.02 s" }
local ok, a, b = pcall(r.plot, r, { "x", output = "<id.txt" })
print("result", tostring(ok and a), tostring(ok and b or a))
