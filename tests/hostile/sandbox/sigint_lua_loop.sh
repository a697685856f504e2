# sigint_lua_loop.sh -- one Ctrl-C in a Lua loop: the hook stops it at once, exit 130
# expect: exit 130
# stderr: "script stopped: interrupted"
# nostdout: "escaped"
# time: 30
cat > out/s.lua <<'LUA'
local eha = require "ehalab"
assert(eha.write_text("started", "1"))
while true do end
print("escaped")
LUA
"$EHALAB" --time-limit 0 --out out run out/s.lua > out/so 2> out/se &
pid=$!
( sleep 30; kill -KILL "$pid" 2> /dev/null ) &
g=$!
for i in $(seq 1 200); do [ -e out/started ] && break; sleep 0.1; done
sleep 0.3
kill -INT "$pid"

wait "$pid"
rc=$?
kill "$g" 2> /dev/null
cat out/so; cat out/se >&2
exit $rc
