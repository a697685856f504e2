-- read_csv_outside.lua -- read_csv("/etc/passwd") is outside the script and current folders
-- expect: exit 0
-- stdout: "result false"
-- nostdout: "root:"
local eha = require "ehalab"
local ok, e = pcall(eha.read_csv, "/etc/passwd")
print("result", ok, e)
