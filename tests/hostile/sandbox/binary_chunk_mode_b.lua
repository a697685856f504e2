-- binary_chunk_mode_b.lua -- load(s, name, "b") is forced to text mode
-- expect: exit 0
-- stdout: "result nil"
-- nostdout: "result function"
local eha = require "ehalab"
local s = "\27Lua" .. ("\0"):rep(40)
local g, err = load(s, "x", "b")
print("result", type(g), err)
