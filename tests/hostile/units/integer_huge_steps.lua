-- integer_huge_steps.lua -- a sample count as a float past 2^63 (no wrap to a small count)
-- expect: exit 2
-- stderr: "samples"
-- nostdout: "ran"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s", samples = 2^64 }
print("ran")
