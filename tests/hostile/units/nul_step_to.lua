-- nul_step_to.lua -- a NUL in act:step's target
-- expect: exit 2
-- stderr: "NUL" "to"
-- nostdout: "ran"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm\0 junk", duration = "0.05 s" }
print("ran")
