#!/bin/bash
# test_stdout_closed_output_file.sh -- stdout closed: a file the script writes does not receive the TAP lines
# expect: exit 0
# stdout: "status 2"
# stdout: "mine"
# nostdout: "ok 1"
# present: s.lua
cat > s.lua <<'EOF'
local test = require "ehalab.test"
require("ehalab").write_text("w.txt", "mine")
test.procedure("p", function(t) t:truth("R", "w", true) end)
EOF
"$EHALAB" --out out test s.lua >&-
echo "status $?"
cat out/w.txt; echo
