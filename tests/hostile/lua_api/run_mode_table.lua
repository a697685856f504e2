-- run_mode_table.lua -- act:run mode = {}
-- expect: exit 2
-- stderr: "run: 'mode'"
-- nostderr: "bad argument #-"
local eha = require "ehalab"
local act = require "act" ()
local r = act:run { mode = {}, command = function(t) return 0 end, duration = "0.01 s" }
