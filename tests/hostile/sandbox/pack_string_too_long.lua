-- pack_string_too_long.lua -- string.pack of a string too long for its length prefix
-- expect: exit 2
-- stderr: "does not fit"
print(#string.pack("s1", ("x"):rep(300)))
