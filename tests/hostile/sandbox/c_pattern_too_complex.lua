-- c_pattern_too_complex.lua -- deeply nested captures: Lua's own limit
-- expect: exit 2
-- stderr: "too many captures"
print(("a"):rep(40):find(("(a)"):rep(40)))
