-- lin_bode_input_table.lua -- lin:bode input = {}
-- expect: exit 2
-- stderr: "bode: 'input'"
-- nostderr: "bad argument #-"
local eha = require "ehalab"
local act = require "act" ()
local l = act:linearize {}
local b = l:bode({ 1, 2 }, { input = {} })
