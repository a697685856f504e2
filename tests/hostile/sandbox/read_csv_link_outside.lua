-- read_csv_link_outside.lua -- read_csv of a symlink in the script folder pointing at /etc/passwd
-- expect: exit 0
-- stdout: "result false" "symbolic link"
-- nostdout: "root:"
-- setup: ln -s /etc/passwd p.csv
-- (a defect found by the corpus, fixed)
local eha = require "ehalab"
local ok, e = pcall(eha.read_csv, "p.csv")
print("result", ok, e)
