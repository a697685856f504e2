-- format_huge_width.lua -- string.format with a huge width is refused by Lua, no crash
-- expect: exit 2
-- stderr: "format"
local eha = require "ehalab"
print(string.format("%99999999d", 1))
