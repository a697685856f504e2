-- failed_script_no_partial.lua -- a script that fails after writing: what it wrote is whole, no temporary file
-- expect: exit 2
-- stderr: "later failure"
-- present: out/a.txt
local eha = require "ehalab"
eha.write_text("a.txt", ("z"):rep(1e6))
error("later failure")
