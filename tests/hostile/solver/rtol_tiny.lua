-- rtol_tiny.lua -- rtol = 1e-30: below what doubles resolve; refused or reported, never a hang
-- expect: exit 0 1 2
-- args: --time-limit 10
-- stderr: "rtol"
-- nostdout: "result true"
-- time: 20
local eha = require "ehalab"
local act = require "act" ()
local r, e = act:step { to = "1 mm", duration = "0.05 s", rtol = 1e-30 }
print("result", r and r.ok, e)
