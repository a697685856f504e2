-- index_option.lua -- an option supplied through __index is neither used silently nor ignored (issue 12)
-- expect: exit 2
-- stderr: "__index"
-- nostdout: "ran"
local eha = require "ehalab"
local act = require "act" ()
local opts = setmetatable({ duration = "0.05 s" }, { __index = { to = "1 mm" } })
local r = act:step(opts)
print("ran")
