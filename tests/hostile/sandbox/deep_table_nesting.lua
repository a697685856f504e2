-- deep_table_nesting.lua -- a 200000-deep nested table literal: parser limit message
-- expect: exit 0 2
-- stdout: "nil"
local eha = require "ehalab"
local s = ("{"):rep(200000) .. ("}"):rep(200000)
print(load("return " .. s))
