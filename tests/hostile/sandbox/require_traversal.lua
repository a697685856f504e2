-- require_traversal.lua -- require "../../../../etc/passwd" does not leave the script and library folders
-- expect: exit 0
-- stdout: "ok false"
local eha = require "ehalab"
local ok, e = pcall(require, "../../../../../etc/passwd")
print("ok", ok)
assert(not tostring(e):find("root:"))
