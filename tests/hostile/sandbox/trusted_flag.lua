-- trusted_flag.lua -- eha.trusted is false in the sandbox
-- expect: exit 0
-- stdout: "trusted false"
local eha = require "ehalab"
print("trusted", eha.trusted)
