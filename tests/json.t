#!/bin/bash
# JSON: eha.json_encode and eha.write_json (jansson underneath).  The exact
# text of a nested value (indent 2, sorted keys, integers, shortest reals),
# null for NaN/inf and eha.json_null, arrays against objects and
# eha.json_array, every refusal with its key path and script line, and the
# file: below --out, through a temporary name, the same text as json_encode.
. "$(dirname "$0")/lib.sh"
cd "$T" || exit 1

# ------------------------------------------------------------ exact text
cat > nested.lua <<'LUA'
local eha = require "ehalab"
local v = {
  source = "Yang 2024, Table 7 (condition a)",
  load_spectrum = {
    eha = {
      a = { input_W = 592.3 + 27.6 + 233.6 + 117.7, output_W = 592.3, efficiency = 592.3 / 971.2,
            losses_W = { 27.6, 233.6, 117.7 }, periods = 2, ok = true },
    },
  },
  empty_object = {},
  empty_array = eha.json_array(),
  none = eha.json_null,
  ["with space"] = "\"quoted\" \\ é",
  [10] = "ten", [9] = "nine",
}
print(eha.json_encode(v))
LUA
run "$EHALAB" run nested.lua
is "$RC" 0 "json_encode of a nested value runs"
is "$OUT" '{
  "10": "ten",
  "9": "nine",
  "empty_array": [],
  "empty_object": {},
  "load_spectrum": {
    "eha": {
      "a": {
        "efficiency": 0.6098640856672157,
        "input_W": 971.2,
        "losses_W": [
          27.6,
          233.6,
          117.7
        ],
        "ok": true,
        "output_W": 592.3,
        "periods": 2
      }
    }
  },
  "none": null,
  "source": "Yang 2024, Table 7 (condition a)",
  "with space": "\"quoted\" \\ é"
}' "the exact text: indent 2, keys sorted (byte order), integer keys as strings, shortest reals"

# ------------------------------------------------------ numbers and null
cat > numbers.lua <<'LUA'
local eha = require "ehalab"
local function line(v) return (eha.json_encode(v):gsub("%s+", " ")) end
print(line { 0 / 0, math.huge, -math.huge, eha.json_null })
print(line { 3.0, -7, 2 ^ 53, 2 ^ 53 - 1, math.maxinteger, 0.1, 0.1 + 0.2, 1 / 3, 1e-7, 6.02e23, -0.0 })
print(eha.json_encode(nil), eha.json_encode(eha.json_null), eha.json_encode(0 / 0), eha.json_encode(42),
      eha.json_encode(false), eha.json_encode("a\nb"))
print(type(eha.json_null), eha.json_null == eha.json_null)
LUA
run "$EHALAB" run numbers.lua
is "$RC" 0 "numbers script runs"
is "$(printf '%s\n' "$OUT" | sed -n 1p)" "[ null, null, null, null ]" "NaN, +inf and -inf are null, like eha.json_null"
is "$(printf '%s\n' "$OUT" | sed -n 2p)" \
	"[ 3, -7, 9007199254740992.0, 9007199254740991, 9223372036854775807, 0.1, 0.30000000000000004, 0.3333333333333333, 1e-7, 6.02e23, 0 ]" \
	"integral numbers below 2^53 as integers, Lua integers exactly, reals in their shortest exact form"
is "$(printf '%s\n' "$OUT" | sed -n 3p)" "null	null	null	42	false	\"a\\nb\"" "a value that is not a table: nil, null, NaN, integer, boolean, string"
is "$(printf '%s\n' "$OUT" | sed -n 4p)" "userdata	true" "eha.json_null is one light userdata"

# ---------------------------------------------------- arrays and objects
cat > shapes.lua <<'LUA'
local eha = require "ehalab"
local function line(v) return (eha.json_encode(v):gsub("%s+", " ")) end
print("list", line { 1, 2, 3 })
print("nested", line { { 1, { "x" } }, {} })
print("empty", line {})
print("marked", line(eha.json_array()))
print("marked-list", line(eha.json_array { "a", "b" }))
print("hole", line { 1, nil, 3 })
print("mixed", line { 1, 2, x = 3 })
print("zero", line { [0] = "z", [1] = "o" })
print("negative", line { [-1] = "m" })
local t = eha.json_array()
print("same", eha.json_array(t) == t, getmetatable(t))
t[1] = "later"
print("filled", line(t))
print("dag", line { a = t, b = t })
LUA
run "$EHALAB" run shapes.lua
is "$RC" 0 "shapes script runs"
like "$OUT" "list	[ 1, 2, 3 ]" "keys 1..n: an array"
like "$OUT" "nested	[ [ 1, [ \"x\" ] ], {} ]" "arrays in arrays; an empty table inside is {}"
like "$OUT" "empty	{}" "an empty table is an object"
like "$OUT" "marked	[]" "eha.json_array(): an empty array"
like "$OUT" "marked-list	[ \"a\", \"b\" ]" "eha.json_array{...} of a list: an array"
like "$OUT" 'hole	{ "1": 1, "3": 3 }' "a list with a hole is an object"
like "$OUT" 'mixed	{ "1": 1, "2": 2, "x": 3 }' "a list with a named key is an object"
like "$OUT" 'zero	{ "0": "z", "1": "o" }' "a key 0 makes an object"
like "$OUT" 'negative	{ "-1": "m" }' "a negative key makes an object"
like "$OUT" "same	true	eha.json_array" "eha.json_array(t) returns t; getmetatable says what marks it"
like "$OUT" 'filled	[ "later" ]' "a marked table filled later is still an array"
like "$OUT" 'dag	{ "a": [ "later" ], "b": [ "later" ] }' "a table used twice (not a cycle) is written twice"

# ------------------------------------------------------------- refusals
# each case: the value is refused with a message that names where
cat > refuse.lua <<'LUA'
local eha = require "ehalab"
local which = ...
local cycle = { a = {} }
cycle.a.back = cycle
local self = {}
self[1] = self
local deep = {}
local cur = deep
for _ = 1, 63 do cur.x = {} cur = cur.x end
local cases = {
  ["function"] = { results = { load_spectrum = { eha = { a = { input_W = print } } } } },
  thread = { runs = { coroutine.create(print) } },
  userdata = { out = rawget(_G, "io") and _G.io.stdout },   -- with --trust
  bool_key = { results = { [true] = 1 } },
  float_key = { results = { [1.5] = 1 } },
  table_key = { results = { [{}] = 1 } },
  utf8 = { names = { "ok", "caf\xe9" } },
  utf8_key = { ["caf\xe9"] = 1 },
  duplicate = { t = { [1] = "a", ["1"] = "b" } },
  cycle = { results = cycle },
  self = self,
  odd_key = { ["a b"] = { ["x.y"] = print } },
  marked = { list = eha.json_array { 1, 2, extra = 3 } },
  depth64 = deep,
}
if which == "depth65" then cur.x = {} which = "depth64" end
if which == "other_mt" then eha.json_array(setmetatable({}, {})) end
if which == "write" then print(eha.write_json("refused.json", cases["function"])) end
print(eha.json_encode(cases[which]))
LUA
refused() { # refused CASE WANTED-MESSAGE NAME [--trust]
	run "$EHALAB" ${4:-} run refuse.lua "$1"
	is "$RC" 2 "$3: a script error"
	like "$ERR" "$2" "$3: the message"
}
line=$(grep -n '^print(eha.json_encode(cases' refuse.lua | cut -d: -f1)
refused function "refuse.lua:$line: json_encode: results.load_spectrum.eha.a.input_W is a function, which JSON cannot hold (numbers, strings, booleans, tables and eha.json_null only)" \
	"a function deep inside"
refused thread "json_encode: runs[1] is a thread, which JSON cannot hold" "a coroutine in a list"
refused userdata "json_encode: out is a userdata (FILE*), which JSON cannot hold" "a userdata, named by its type" --trust
refused bool_key "json_encode: results has the key true (JSON object keys are strings; integer keys are written as strings)" "a boolean key"
refused float_key "json_encode: results has the key 1.5 (JSON object keys" "a fractional key"
refused table_key "json_encode: results has the key a table (JSON object keys" "a table as a key"
refused utf8 "json_encode: names[2] is a string that is not valid UTF-8 (JSON text is UTF-8)" "a string that is not UTF-8"
refused utf8_key 'json_encode: ["caf\233"]: the key is not valid UTF-8' "a key that is not UTF-8"
refused duplicate 'json_encode: t["1"]: the integer key 1 and the string key "1" are the same JSON key' "keys 1 and \"1\""
refused cycle "json_encode: results.a.back is the table results again (a cycle cannot be written as JSON)" "a cycle, named where it closes"
refused self "json_encode: [1] is the table of the value itself again" "a table that holds itself"
refused odd_key 'json_encode: ["a b"]["x.y"] is a function' "keys that are not names are shown quoted"
refused marked 'json_encode: list is marked by eha.json_array but has the key "extra" (an array has the keys 1..n only)' \
	"a marked table with a named key"
refused depth65 "json_encode: x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x.x: tables nested deeper than 64 levels" \
	"65 nested tables"
refused other_mt "bad argument #1 to 'json_array' (the table already has a metatable)" \
	"eha.json_array refuses a table with another metatable"
run "$EHALAB" run refuse.lua depth64
is "$RC" 0 "64 nested tables are written"
is "$(printf '%s\n' "$OUT" | grep -c '"x"')" 63 "... all of them"
mkdir -p out
run "$EHALAB" --out "$T/out" run refuse.lua write
is "$RC" 2 "write_json of a function: a script error"
like "$ERR" "write_json: results.load_spectrum.eha.a.input_W is a function" "write_json names the key path too"
[ -z "$(ls -A "$T/out")" ]; ok $? "a refused value writes no file and no temporary"

# ----------------------------------------------------------------- files
cat > write.lua <<'LUA'
local eha = require "ehalab"
local v = { run = { n = 3, x = { 0.001, 0.0025, 0 / 0 } }, name = "step" }
local path = assert(eha.write_json("reports/run.json", v))
print("path", path)
print("text", eha.json_encode(v))
local ok, msg = eha.write_json("reports", v)        -- a folder is there: cannot rename over it
print("dir", ok, msg)
print("escape", pcall(eha.write_json, "../outside.json", v))
print("absolute", pcall(eha.write_json, "/tmp/outside.json", v))
LUA
run "$EHALAB" --out "$T/out" run write.lua
is "$RC" 0 "write_json script runs"
like "$OUT" "path	$T/out/reports/run.json" "write_json returns the path below --out (folders created)"
file=$T/out/reports/run.json
text=$(printf '%s\n' "$OUT" | awk '/^text\t/ { sub(/^text\t/, ""); on = 1 } /^dir\t/ { on = 0 } on')
is "$(cat "$file")" "$text" "the file holds the text json_encode gives"
is "$(tail -c 1 "$file" | od -An -c | tr -d ' ')" '\n' "... and ends with a newline"
like "$(cat "$file")" '"x": [
      0.001,
      0.0025,
      null
    ]' "... NaN as null inside the file"
like "$OUT" "dir	nil	cannot write '$T/out/reports' (rename): " "a path that cannot be replaced: nil and the reason"
like "$OUT" "escape	false	" "sandbox: '..' is refused"
like "$OUT" "leaves the output folder" "... with the output-folder message"
like "$OUT" "absolute	false	" "sandbox: an absolute path is refused"
is "$(find "$T/out" -name '*.tmp.*' | wc -l)" 0 "no temporary file remains"
ino1=$(stat -c %i "$file")
run "$EHALAB" --out "$T/out" run write.lua
ino2=$(stat -c %i "$file")
[ "$ino1" != "$ino2" ]; ok $? "written again: replaced by a rename (new inode), not rewritten in place"
if command -v python3 > /dev/null 2>&1; then
	run python3 -c 'import json, sys; v = json.load(open(sys.argv[1])); print(v["run"]["x"][1], v["run"]["n"], v["name"])' "$file"
	is "$OUT" "0.0025 3 step" "another JSON reader (Python) reads the file"
else
	ok 0 "# SKIP python3 is not installed"
fi
done_testing
