# sigint_once_c_function.sh -- one Ctrl-C in a stuck C function: the watchdog ends it after the grace, exit 130
# expect: exit 130
# stderr: "script stopped: interrupted inside a C function (string.find)"
# nostdout: "escaped"
# time: 30
cat > out/s.lua <<'LUA'
local eha = require "ehalab"
assert(eha.write_text("started", "1"))
string.find(("a"):rep(60), ("a-"):rep(12) .. "b")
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
