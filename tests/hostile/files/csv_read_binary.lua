-- csv_read_binary.lua -- random bytes (no NUL): an error naming the file
-- expect: exit 0
-- skip: python3
-- stdout: "result false" "d.csv"
-- present: d.csv
-- setup: python3 -c "import random; random.seed(1); open('d.csv','wb').write(bytes(random.choice(range(1,256)) for _ in range(5000)))"
local eha = require "ehalab"
local ok, d = pcall(eha.read_csv, "d.csv")
local x = ok and d.x or {}
print("result", ok, ok and #x or d, x[1], x[2])
