-- key_nul_signal.lua -- a signal field name with a NUL
-- expect: exit 2
-- stderr: "NUL" "signal.step"
local eha = require "ehalab"
local s = eha.signal.step { ["at\0"] = 0, to = 1 }
