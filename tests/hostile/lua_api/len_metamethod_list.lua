-- len_metamethod_list.lua -- a pwl list with a __len that lies
-- expect: exit 2
-- stderr: "pwl"
-- nostdout: "made"
local eha = require "ehalab"
local t = setmetatable({ 0, 1 }, { __len = function() return 1000000 end })
local s = eha.signal.pwl { t = t, y = { 0, 1 } }
print("made")
