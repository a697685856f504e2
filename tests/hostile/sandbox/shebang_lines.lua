#!/usr/bin/env ehalab
-- shebang_lines.lua -- a #! first line is skipped (as lua does) and the line numbers still count it
-- expect: exit 2
-- stderr: "shebang_lines.lua:7: seventh line"
local x = 1
local y = 2
error("seventh line")
