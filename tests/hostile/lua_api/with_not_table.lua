-- with_not_table.lua -- act:with(5)
-- expect: exit 2
-- stderr: "with" "table"
local eha = require "ehalab"
local act = require "act" ()
local a2 = act:with(5)
