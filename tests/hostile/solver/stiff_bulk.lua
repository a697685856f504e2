-- stiff_bulk.lua -- a bulk modulus of 1e15 Pa makes the hydraulics very stiff: finished or reported, never NaN
-- expect: exit 0 1 2
-- args: --time-limit 20
-- stdout: "finished"
-- nostdout: "finished nan" "finished 0"
-- time: 30
local eha = require "ehalab"
local act = require "act" { actuator = { fluid = eha.fluid { bulk_modulus = "1e15 Pa" } } }
local r, err = act:step { to = "1 mm", duration = "0.05 s" }
if r and r.ok then print("finished", r.n) else print("not finished", r and r.n, r and r.error or err) end
