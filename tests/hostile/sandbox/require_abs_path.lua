-- require_abs_path.lua -- package.path pointed at /etc cannot make require read system files
-- expect: exit 0
-- stdout: "ok false"
-- nostderr: "read /etc/passwd"
local eha = require "ehalab"
package.path = "/etc/?;" .. package.path
local ok, e = pcall(require, "passwd")
print("ok", ok)
assert(not tostring(e):find("root:"), "read /etc/passwd")
