-- warn_forged_gc.lua -- warn() cannot forge a finalizer error (it does not reach the warning function)
-- expect: exit 0
-- stderr: "warning: error in __gc (x)"
-- nostderr: "the run fails"
warn("error in ", "__gc", " (x)")
