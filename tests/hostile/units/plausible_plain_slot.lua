-- plausible_plain_slot.lua -- an absurd value in a plain table given to eha.actuator
-- expect: exit 0 1 2
-- stderr: "warning" "mass"
local eha = require "ehalab"
local spec = (require "act")():spec()
spec.load = { mass = 1e12 }
local ok = pcall(eha.actuator, spec)
