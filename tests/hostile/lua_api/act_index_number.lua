-- act_index_number.lua -- act[1]
-- expect: exit 2
-- stderr: "actuator" "not indexed"
local eha = require "ehalab"
local act = require "act" ()
print(act[1])
