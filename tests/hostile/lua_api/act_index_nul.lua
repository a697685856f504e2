-- act_index_nul.lua -- act["spec\0x"]: C would find the method spec
-- expect: exit 2
-- stderr: "NUL"
local eha = require "ehalab"
local act = require "act" ()
print(act["spec\0x"])
