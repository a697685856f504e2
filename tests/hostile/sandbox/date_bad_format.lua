-- date_bad_format.lua -- os.date with an invalid conversion
-- expect: exit 2
-- stderr: "invalid conversion specifier"
print(os.date("%Q"))
