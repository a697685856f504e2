-- plausible_with.lua -- act:with to an implausible bulk modulus
-- expect: exit 0 1 2
-- stderr: "warning" "bulk_modulus"
local eha = require "ehalab"
local act = require "act" ()
local a2 = act:with { ["fluid.bulk_modulus"] = 1e5 }
