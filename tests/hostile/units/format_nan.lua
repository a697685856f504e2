-- format_nan.lua -- eha.format(0/0, "s") is "n/a" (documented)
-- expect: exit 0
-- stdout: "[n/a]"
local eha = require "ehalab"
print("[" .. eha.format(0/0, "s") .. "]")
