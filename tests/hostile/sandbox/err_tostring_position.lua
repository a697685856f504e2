-- err_tostring_position.lua -- an error object with __tostring: its text, its position and a traceback
-- expect: exit 2
-- stderr: "err_tostring_position.lua:5: my failure" "stack traceback"
local e = setmetatable({}, { __tostring = function() return "my failure" end })
local function f() error(e) end
f()
