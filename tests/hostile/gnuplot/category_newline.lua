-- category_newline.lua -- a category name with a newline is refused
-- expect: exit 0
-- args: --plot-dump
-- stdout: "result"
-- nostdout: "set terminal" "result ./p.txt"
local eha = require "ehalab"
local ok, a, b = pcall(eha.plot, { output = "p.txt", panels = { { categories = { "a\nb" }, series = { { y = { 1 }, style = "bars" } } } } })
print("result", tostring(ok and a), tostring(ok and b or a))
