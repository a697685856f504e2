-- c_find_in_coroutine.lua -- a stuck C function in a coroutine
-- args: --time-limit 1
-- expect: exit 2
-- stderr: "inside a C function (string.find)"
-- time: 15
print(coroutine.resume(coroutine.create(function() return string.find(("a"):rep(60), ("a-"):rep(12) .. "b") end)))
