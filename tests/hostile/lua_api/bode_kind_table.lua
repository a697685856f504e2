-- bode_kind_table.lua -- act:bode kind = {}
-- expect: exit 2
-- stderr: "bode: 'kind'"
-- nostderr: "bad argument #-"
local eha = require "ehalab"
local act = require "act" ()
local b = act:bode { frequencies = { 1 }, amplitude = "2 %", kind = {} }
