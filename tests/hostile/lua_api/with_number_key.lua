-- with_number_key.lua -- act:with{ [1] = 2 }
-- expect: exit 2
-- stderr: "parameter paths"
local eha = require "ehalab"
local act = require "act" ()
local a2 = act:with { [1] = 2 }
