-- core_error_nil.lua -- core._error() with no arguments
-- expect: exit 2
-- stderr: "ehalab: core_error_nil.lua:5:" "string"
local core = require "ehalab.core"
core._error()
