-- csv_read_comment_blank.lua -- comment and blank lines are skipped
-- expect: exit 0
-- stdout: "result true 1 1.0"
-- present: d.csv
-- setup: printf '# made by hand\n\nt,x\n# a note\n0,1\n\n' > d.csv
local eha = require "ehalab"
local ok, d = pcall(eha.read_csv, "d.csv")
local x = ok and d.x or {}
print("result", ok, ok and #x or d, x[1], x[2])
