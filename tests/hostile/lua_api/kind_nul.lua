-- kind_nul.lua -- a kind with a NUL: C would read "load"
-- expect: exit 2
-- stderr: "NUL"
local eha = require "ehalab"
local spec = (require "act")():spec()
spec.load = { kind = "load\0junk", mass = 100 }
local a = eha.actuator(spec)
