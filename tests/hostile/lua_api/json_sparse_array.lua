-- json_sparse_array.lua -- a sparse array becomes an object with string keys (documented), no million nulls
-- expect: exit 0
-- stdout: "\"1000000\": 2"
-- nostdout: "null"
local eha = require "ehalab"
print(eha.json_encode { [1] = 1, [1000000] = 2 })
