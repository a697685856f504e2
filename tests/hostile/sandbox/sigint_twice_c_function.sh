# sigint_twice_c_function.sh -- two Ctrl-C in a stuck C function: the second ends the process at once
# expect: exit 130
# stderr: "interrupted again: stopped at once"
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
sleep 0.3; kill -INT "$pid"
wait "$pid"
rc=$?
kill "$g" 2> /dev/null
cat out/so; cat out/se >&2
exit $rc
