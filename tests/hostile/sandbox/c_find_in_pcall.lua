-- c_find_in_pcall.lua -- pcall around the stuck C function changes nothing
-- args: --time-limit 1
-- expect: exit 2
-- stderr: "inside a C function (string.find)"
-- nostdout: "escaped"
-- time: 15
print(pcall(string.find, ("a"):rep(60), ("a-"):rep(12) .. "b"))
print("escaped")
