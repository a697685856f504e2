-- test_procedure_nil_fn.lua -- eha.test.procedure with no function
-- expect: exit 2
-- stderr: "ehalab: test_procedure_nil_fn.lua:5:" "procedure"
local test = require "ehalab.test"
test.procedure("p", nil)
