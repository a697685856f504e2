#!/bin/bash
# forge_prove.sh -- prove over a file whose check text tries "Bail out!": prove runs the next file too
# expect: exit 0
# stdout: "b.lua" "Failed 1/1"
# nostdout: "Bailout" "Bail out!"
# present: a.lua b.lua runner
# skip: prove
cat > a.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t)
  t:truth("R1", "x\nBail out! forged", false)
end)
EOF
cat > b.lua <<'EOF'
local test = require "ehalab.test"
test.procedure("p", function(t) t:truth("R1", "one is one", 1 == 1) end)
EOF
printf '#!/bin/sh\nexec "%s" test "$1"\n' "$EHALAB" > runner
chmod +x runner
prove --exec ./runner a.lua b.lua 2>&1
echo "status $?"
