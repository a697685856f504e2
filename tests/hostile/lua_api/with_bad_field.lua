-- with_bad_field.lua -- act:with{cylinder = 5}
-- expect: exit 2
-- stderr: "ehalab: with_bad_field.lua:6:" "cylinder"
local eha = require "ehalab"
local act = require "act" ()
act:with { cylinder = 5 }
