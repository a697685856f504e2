-- error_nil.lua -- error(nil): a message that says so, exit 2
-- expect: exit 2
-- stderr: "nil"
local eha = require "ehalab"
error(nil)
