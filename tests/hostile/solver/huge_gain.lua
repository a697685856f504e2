-- huge_gain.lua -- kp = 1e9: an unstable loop runs into the stroke ends or is reported
-- expect: exit 0 1 2
-- args: --time-limit 20
-- stdout: "finished"
-- nostdout: "finished nan" "finished 0"
-- time: 30
local eha = require "ehalab"
local act = require "act" { actuator = { control = eha.control.pi { kp = 1e9, ki = 0, flow_gain = "5.33e-3 m2/s" } } }
local r, err = act:step { to = "1 mm", duration = "0.05 s" }
if r and r.ok then print("finished", r.n) else print("not finished", r and r.n, r and r.error or err) end
