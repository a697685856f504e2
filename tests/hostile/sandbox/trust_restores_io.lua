-- trust_restores_io.lua -- --trust restores io (so the sandbox is what removes it)
-- expect: exit 0
-- args: --trust
-- stdout: "io table true"
local eha = require "ehalab"
print("io", type(io), eha.trusted)
