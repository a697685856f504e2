-- err_nil.lua -- error(nil): the position and what the value was
-- expect: exit 2
-- stderr: "err_nil.lua:4: (error object is a nil value)"
error(nil)
