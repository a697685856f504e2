-- warn_bad_arg.lua -- warn() with a table is an argument error
-- expect: exit 2
-- stderr: "bad argument #1 to 'warn'"
warn({})
