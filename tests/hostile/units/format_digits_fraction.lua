-- format_digits_fraction.lua -- eha.format(1, "mm", 2.5): digits must be a whole number
-- expect: exit 2
-- stderr: "ehalab: format_digits_fraction.lua:6:" "digits"
-- (a defect found by the corpus, fixed)
local eha = require "ehalab"
print(eha.format(1, "mm", 2.5))
