-- os_time_ok.lua -- os.time, os.clock, os.date and os.difftime are there
-- expect: exit 0
-- stdout: "t number number string 1.0"
local eha = require "ehalab"
print("t", type(os.time()), type(os.clock()), type(os.date("%Y")), os.difftime(2, 1))
