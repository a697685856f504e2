-- max_step_zero.lua -- max_step = 0 means no limit (documented), the run finishes
-- expect: exit 0
-- stdout: "finished true"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { to = "1 mm", duration = "0.05 s", max_step = 0 }
print("finished", r.ok)
