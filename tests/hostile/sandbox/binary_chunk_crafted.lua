-- binary_chunk_crafted.lua -- a crafted binary chunk string passed to load is refused, not run
-- expect: exit 0
-- stdout: "result nil" "binary"
local eha = require "ehalab"
local g, err = load("\27LuaT\0\25\147\r\n\26\n\4\8\8" .. ("\255"):rep(64))
print("result", type(g), err)
