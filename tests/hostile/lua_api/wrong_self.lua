-- wrong_self.lua -- act.step called on a plain table names the expected type
-- expect: exit 2
-- stderr: "ehalab: wrong_self.lua:6:" "Actuator"
local eha = require "ehalab"
local act = require "act" ()
act.step({}, { to = "1 mm", duration = "0.05 s" })
