-- c_pattern_malformed.lua -- a malformed pattern is an error, not a hang
-- expect: exit 2
-- stderr: "malformed pattern"
print(("abc"):find("%"))
