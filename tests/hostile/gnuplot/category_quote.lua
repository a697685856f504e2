-- category_quote.lua -- category names are quoted like every other text
-- expect: exit 0
-- args: --plot-dump
-- stdout: "'m''o`t`'"
local eha = require "ehalab"
print(eha.plot { output = "p.txt", panels = { { categories = { "m'o`t`", "p" }, series = { { y = { 1, 2 }, style = "bars" } } } } })
