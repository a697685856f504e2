-- write_text_table.lua -- write_text with a table for the text
-- expect: exit 2
-- stderr: "write_text"
-- absent: out/t.txt
local eha = require "ehalab"
eha.write_text("t.txt", {})
