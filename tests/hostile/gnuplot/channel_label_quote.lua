-- channel_label_quote.lua -- a series label with quotes in eha.plot
-- expect: exit 0
-- args: --plot-dump
-- stdout: "title 'a''b`c`'"
local eha = require "ehalab"
print(eha.plot { output = "p.txt", panels = { { series = { { label = "a'b`c`", x = { 1, 2 }, y = { 1, 2 } } } } } })
