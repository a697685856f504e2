-- warn_plain.lua -- warn() shows on stderr with the line and is not an error
-- expect: exit 0
-- stderr: "warn_plain.lua:5: warning: careful here"
warn("@on")
warn("careful ", "here")
