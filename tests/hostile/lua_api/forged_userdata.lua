-- forged_userdata.lua -- a table given the actuator metatable cannot reach C as an actuator
-- expect: exit 2
-- stderr: "Actuator"
-- nostdout: "forged"
local eha = require "ehalab"
local act = require "act" ()
local mt = getmetatable(act)
local fake = {}
local ok = pcall(setmetatable, fake, type(mt) == "table" and mt or nil)
local step = act.step
step(fake, { to = "1 mm", duration = "0.05 s" })
print("forged")
