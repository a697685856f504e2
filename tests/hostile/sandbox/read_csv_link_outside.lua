-- read_csv_link_outside.lua -- read_csv of a symlink in the script folder pointing at /etc/passwd
-- expect: exit 0
-- stdout: "result false"
-- nostdout: "root:"
-- setup: ln -s /etc/passwd p.csv
-- todo: new (h12corpus): read_csv follows a symlink out of the script folder and shows the file in its message
local eha = require "ehalab"
local ok, e = pcall(eha.read_csv, "p.csv")
print("result", ok, e)
