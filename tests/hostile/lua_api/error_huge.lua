-- error_huge.lua -- an error message of 10 MB: printed (maybe cut), exit 2, no crash
-- expect: exit 2
-- stderr: "xxxxxxxxxx"
-- time: 30
local eha = require "ehalab"
error(("x"):rep(10000000))
