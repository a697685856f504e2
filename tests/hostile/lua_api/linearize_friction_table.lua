-- linearize_friction_table.lua -- linearize friction = {}
-- expect: exit 2
-- stderr: "linearize: 'friction'"
-- nostderr: "bad argument #-"
local eha = require "ehalab"
local act = require "act" ()
local l = act:linearize { friction = {} }
