-- command_fn_huge.lua -- a command of 1e300 m: refused: the initial position is outside the stroke
-- expect: exit 2
-- stderr: "stroke" "1e+300"
local eha = require "ehalab"
local act = require "act" ()
local r, e = act:run { duration = "0.02 s", command = function(t) return 1e300 end }
print("result", r and r.ok, e)
