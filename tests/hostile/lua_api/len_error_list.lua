-- len_error_list.lua -- a list whose __len raises: the error reaches the script, no crash or leak
-- expect: exit 2
-- stderr: "pwl"
-- nostdout: "made"
local eha = require "ehalab"
local t = setmetatable({ 0, 1 }, { __len = function() error("len boom") end })
local s = eha.signal.pwl { t = t, y = { 0, 1 } }
print("made")
