-- rep_huge.lua -- string.rep of 2^40 bytes: a memory error, not an attempt
-- expect: exit 2
-- stderr: "too large"
-- time: 15
local eha = require "ehalab"
local s = ("x"):rep(2^40)
print(#s)
