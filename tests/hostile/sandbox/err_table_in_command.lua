-- err_table_in_command.lua -- a table error in a command function: the text and the position
-- expect: exit 2
-- stderr: "err_table_in_command.lua:5: bad command"
local act = require "act" ()
act:run { command = function(t) error(setmetatable({}, { __tostring = function() return "bad command" end })) end, duration = "0.1 s" }
