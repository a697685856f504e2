-- mean_nan_window.lua -- r:mean over a window starting at NaN is refused, not a number
-- expect: exit 2
-- stderr: "mean"
-- nostdout: "mean 6"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s" }
print("mean", r:mean("x", 0/0, 1))
