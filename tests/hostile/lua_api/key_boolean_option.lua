-- key_boolean_option.lua -- a boolean key among options
-- expect: exit 2
-- stderr: "unknown option"
local eha = require "ehalab"
local act = require "act" ()
local r = act:step { [true] = 1, to = "1 mm" }
