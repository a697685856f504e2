-- deny_binary_chunk.lua -- string.dump's bytecode cannot be loaded (text chunks only)
-- expect: exit 2
-- stderr: "attempt to load a binary chunk"
local f = assert(load(string.dump(function() return 1 end)))
print(f())
