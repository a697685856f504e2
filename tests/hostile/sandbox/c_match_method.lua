-- c_match_method.lua -- s:match through the string metatable is named too
-- args: --time-limit 1
-- expect: exit 2
-- stderr: "inside a C function (string.match)"
-- time: 15
local s = ("a"):rep(60)
print(s:match(("a-"):rep(12) .. "b"))
