-- tiny_mass.lua -- a 1 ug load mass: fast modes; finished or reported
-- expect: exit 0 1 2
-- args: --time-limit 20
-- stdout: "finished"
-- nostdout: "finished nan" "finished 0"
-- time: 30
local eha = require "ehalab"
local act = require "act" { actuator = { load = { mass = "1e-9 kg" } } }
local r, err = act:step { to = "1 mm", duration = "0.05 s" }
if r and r.ok then print("finished", r.n) else print("not finished", r and r.n, r and r.error or err) end
