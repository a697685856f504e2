-- load_env_escape.lua -- load with a custom env cannot reach removed functions
-- expect: exit 0
-- stdout: "io from load nil"
local eha = require "ehalab"
local f = load("return io", "x", "t", {})
print("io from load", f())
