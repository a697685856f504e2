-- c_pattern_fast_ok.lua -- the same pattern on a short subject finishes: the wrappers change no results
-- args: --time-limit 5
-- expect: exit 0
-- stdout: "nil" "1 abc" "x-b-c 3"
print(string.find(("a"):rep(6), ("a-"):rep(3) .. "b"))
print(("abc"):find("(%a+)"), ("abc"):match("%a+"))
print(("abc"):gsub("%a", function(c) return c == "a" and "x" or "-" .. c end))
