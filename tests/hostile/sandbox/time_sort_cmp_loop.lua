-- time_sort_cmp_loop.lua -- a sort comparator that loops is stopped
-- args: --time-limit 1
-- expect: exit 2
-- stderr: "time limit of 1 s exceeded"
-- nostdout: "escaped"
local t = { 3, 2, 1 }
table.sort(t, function(a, b) while true do end end)
print("escaped")
