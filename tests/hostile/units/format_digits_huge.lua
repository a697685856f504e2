-- format_digits_huge.lua -- eha.format(1, "mm", 1e9): the message names format and digits, at the script line, not init.lua
-- expect: exit 2
-- stderr: "ehalab: format_digits_huge.lua:6:" "digits"
-- (a defect found by the corpus, fixed)
local eha = require "ehalab"
print(eha.format(1, "mm", 1e9))
