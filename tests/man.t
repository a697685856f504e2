#!/bin/bash
# tests/man.t -- the man pages against the program.
#
# 1. Every runnable example of man/ehalab.1 and man/ehalab-lua.7 (the text
#    between the roff comments `.\" example-begin NAME` and `.\" example-end`)
#    is extracted into $T/NAME.lua and run, with examples/eha_study_20kN.lua
#    beside it: NAME test_* with `ehalab test` (exit 0, no "not ok"), the
#    others with `ehalab run` (exit 0; --plot-dump when they plot).  Where the
#    page shows the output (`.\" example-output NAME` ... `example-output-end`)
#    the output must be exactly that.
# 2. ehalab.1 covers every option and exit status that `ehalab --help` prints,
#    and both pages carry the version that `ehalab --version` prints.
# 3. ehalab-lua.7 covers the Lua API as the program reports it at test time:
#    the parameter table of every component kind matches eha.describe(kind)
#    row by row (name, unit, default, range); every metric, statistics field,
#    channel, ledger term (with its kind), option, signal, method and module
#    field is documented (a checker script run with --trust reads the page).
# 4. groff renders both pages without a warning (skipped without groff).
#
# `tests/man.t --print-table KIND...` prints, instead of testing, the roff
# parameter table of each component kind from eha.describe, in the form the
# page uses (the meaning column is the descriptor's doc line: edit it there
# or in the page).  Use it when a descriptor changes or a kind is added.
. "$(dirname "$0")/lib.sh"
MAN1=$TOP/man/ehalab.1
MAN7=$TOP/man/ehalab-lua.7

if [ "${1:-}" = "--print-table" ]; then
	shift
	cat > "$T/table.lua" <<'LUA'
local eha = require "ehalab"
local kind = ...
local function esc(s) return (s:gsub("\\", "\\e"):gsub("%-", "\\-")) end
local function num(v) return (string.format("%g", v):gsub("e%+0*", "e"):gsub("e%-0*", "e-")) end
print('.\\" params ' .. kind)
print(".TS\ntab(@);\nlb2 lb2 lb2 lb2 lb\nlb2 l2 l2 l2 lx.\nname@unit@default@accepted@meaning\n_")
for _, d in ipairs(eha.describe(kind)) do
  local range = d.range == "any finite value" and "any" or d.unit ~= "" and d.range:sub(1, -#d.unit - 2) or d.range
  print(string.format("%s@%s@%s@%s@T{", d.name, d.unit ~= "" and esc(d.unit) or "\\(em",
    d.required and "required" or d.default ~= nil and esc(num(d.default)) or "\\(em", esc(range)))
  print((esc(d.doc):gsub("^%l", string.upper)) .. ".")
  print("T}")
end
print(".TE")
LUA
	for kind in "$@"; do
		"$EHALAB" run "$T/table.lua" "$kind" || exit 2
	done
	exit 0
fi

skip() { # skip REASON: one skipped test point
	_n=$((_n + 1))
	echo "ok $_n # skip $1"
}

# roff source to the text a reader sees: \- and \e unescaped, \& and fonts dropped
unroff() {
	perl -pe 's/\\f(\[[^]]*\]|.)//g; s/\\([-e&])/$1 eq "-" ? "-" : $1 eq "e" ? "\\" : ""/ge' "$@"
}

# the lines of section NAME (.SH NAME up to the next .SH) of a page
section() { # section FILE NAME
	unroff "$1" | awk -v want="$2" '
		/^\.SH / { s = substr($0, 5); gsub(/"/, "", s); on = (s == want); next }
		on { print }'
}

# ------------------------------------------------------------- 1. examples
mkdir -p "$T/ex"
cp "$TOP/examples/eha_study_20kN.lua" "$T/ex/"
for page in "$MAN1" "$MAN7"; do
	perl -e '
		my ($page, $dir) = @ARGV;
		open my $in, "<", $page or die "$page: $!";
		my ($name, $kind, $fh, %seen);
		while (<$in>) {
			if (/^\.\\" example-(begin|output) (\S+)\s*$/) {
				die "$page:$.: example-$1 inside $kind $name\n" if $fh;
				($kind, $name) = ($1, $2);
				my $file = $kind eq "begin" ? "$dir/$name.lua" : "$dir/$name.expected";
				die "$page:$.: example-$kind $name given twice\n" if $seen{"$kind $name"}++;
				die "$page:$.: example-output $name before its example\n" if $kind eq "output" && !$seen{"begin $name"};
				open $fh, ">", $file or die "$file: $!";
				print "$name\n" if $kind eq "begin";
				next;
			}
			if (/^\.\\" example-(end|output-end)\s*$/) {
				die "$page:$.: $& without a beginning\n" unless $fh;
				close $fh;
				undef $fh;
				next;
			}
			next unless $fh;
			next if /^\.(EX|EE|RS|RE)\b/;
			die "$page:$.: a roff request inside example $name: $_" if /^[.\x27]/;
			s/\\&//g;
			s/\\([-e])/$1 eq "-" ? "-" : "\\"/ge;
			print $fh $_;
		}
		die "$page: example $name not ended\n" if $fh;
	' "$page" "$T/ex" >> "$T/examples" 2>> "$T/extract.err"
	ok $? "examples extracted from $(basename "$page")"
done
[ -s "$T/extract.err" ] && sed 's/^/#   /' "$T/extract.err"

nex=0
cd "$T/ex" || exit 1
while read -r name; do
	nex=$((nex + 1))
	if [ "${name#test_}" != "$name" ]; then
		run "$EHALAB" --time-limit 60 --out "$T/out/$name" test "$name.lua"
		ok $RC "example $name: ehalab test exits 0"
		like "$OUT" "ok 1 - " "example $name: reports its checks"
		unlike "$OUT" "not ok" "example $name: every check holds"
	else
		dump=
		grep -q ':plot' "$name.lua" && dump=--plot-dump
		run "$EHALAB" --time-limit 60 --out "$T/out/$name" $dump run "$name.lua"
		ok $RC "example $name: ehalab run exits 0"
	fi
	[ "$RC" -ne 0 ] && printf '%s\n' "$ERR" | head -20 | sed 's/^/#   /'
	if [ -e "$name.expected" ]; then
		is "$OUT" "$(cat "$name.expected")" "example $name: prints what the page shows"
	fi
done < "$T/examples"
[ "$nex" -ge 15 ]; ok $? "at least 15 runnable examples ($nex)"
# one example per major feature
for want in units build_actuator step_metrics ledger write_csv plot errors; do
	grep -qx "$want" "$T/examples"; ok $? "the pages have the example '$want'"
done
grep -q '^test_' "$T/examples"; ok $? "the pages have a test procedure example"

# -------------------------------------------------------------- 2. ehalab.1
run "$EHALAB" --help
ok $RC "ehalab --help exits 0"
help=$OUT
options=$(printf '%s\n' "$help" | perl -ne 'print "$1\n$2\n" if /^\s+(-\w), (--[a-z-]+)/; print "$1\n" if /^\s+(--[a-z-]+)/')
[ "$(printf '%s\n' "$options" | wc -l)" -ge 8 ]; ok $? "--help lists the options"
opt_text=$(section "$MAN1" OPTIONS)
for o in $options; do
	like "$opt_text" "$o" "ehalab.1 OPTIONS documents $o"
done
cmd_text=$(section "$MAN1" COMMANDS)
for c in $(printf '%s\n' "$help" | awk '/^commands:/ { on = 1; next } /^$/ { on = 0 } on && /^  [a-z]/ { print $1 }'); do
	like "$cmd_text" "$c" "ehalab.1 COMMANDS documents '$c'"
done
exit_text=$(section "$MAN1" "EXIT STATUS")
for s in $(printf '%s\n' "$help" | perl -0ne 'if (/exit status:(.*?)\./s) { my $x = $1; print "$1\n" while $x =~ /(?:^|,)\s*(\d+) [a-z]/g }'); do
	printf '%s\n' "$exit_text" | grep -qx "\.B $s"; ok $? "ehalab.1 EXIT STATUS documents status $s"
done
run "$EHALAB" --version
version=$(printf '%s\n' "$OUT" | awk '{ print $2 }')
for page in "$MAN1" "$MAN7"; do
	grep -q "^\.TH .*\"ehalab $version\"" "$page"; ok $? "$(basename "$page") is the page of ehalab $version"
done

# ---------------------------------------------------------- 3. ehalab-lua.7
cat > "$T/ex/check_api.lua" <<'LUA'
-- prints "PASS<tab>what" or "FAIL<tab>what<tab>detail" per check
local eha = require "ehalab"
local test = require "ehalab.test"
local act = require "eha_study_20kN"

local f = assert(io.open(arg[1]))
local src = f:read("a")
f:close()
local lines = {}
for l in src:gmatch("([^\n]*)\n") do
  l = l:gsub("\\f%[[^%]]*%]", ""):gsub("\\f.", "")
  l = l:gsub("\\([-e&])", { ["-"] = "-", e = "\\", ["&"] = "" })
  lines[#lines + 1] = l
end
local text = table.concat(lines, "\n")

local function report(ok, what, detail)
  if ok then print("PASS\t" .. what) else print("FAIL\t" .. what .. "\t" .. (detail or "")) end
end
-- the lines of .SH name (or .SS name) up to the next heading of that level
local function part(level, name)
  local out, on = {}, false
  for _, l in ipairs(lines) do
    local h = l:match("^%." .. level .. " (.*)$")
    if h then on = h:gsub('"', "") == name
    elseif on then out[#out + 1] = l end
  end
  return out
end
-- the identifiers on the tag lines (the line after .TP) of some lines
local function tags(ls)
  local set = {}
  for i = 2, #ls do
    if ls[i - 1] == ".TP" then
      for w in ls[i]:gmatch("[%w_]+") do set[w] = true end
    end
  end
  return set
end
local function has(ls, s)
  for _, l in ipairs(ls) do if l:find(s, 1, true) then return true end end
  return false
end
local function missing(names, ok)
  local m = {}
  for _, n in ipairs(names) do if not ok(n) then m[#m + 1] = n end end
  return #m == 0, "missing: " .. table.concat(m, ", ")
end
local function keys(t)
  local k = {}
  for name in pairs(t) do if type(name) == "string" and name:sub(1, 1) ~= "_" then k[#k + 1] = name end end
  table.sort(k)
  return k
end
-- the "(known: a, b, c)" list of an error message
local function known(fn, ...)
  local ok, msg = pcall(fn, ...)
  local list = not ok and tostring(msg):match("%(known: ([^)]*)%)")
  local out = {}
  for w in (list or ""):gmatch("[%w_]+") do out[#out + 1] = w end
  return out
end

-- component kinds: every constructor eha.describe knows
local kinds = {}
for _, name in ipairs(keys(eha)) do
  local v = eha[name]
  if type(v) == "function" and pcall(eha.describe, name) then kinds[#kinds + 1] = name end
  if type(v) == "table" then
    for _, sub in ipairs(keys(v)) do
      if type(v[sub]) == "function" and pcall(eha.describe, name .. "." .. sub) then kinds[#kinds + 1] = name .. "." .. sub end
    end
  end
end
report(#kinds >= 10, "eha.describe knows the component kinds (" .. #kinds .. ")")

-- the rows of the parameter table after `.\" params KIND`
local function param_rows(kind)
  local rows, state = {}, "find"
  for _, l in ipairs(lines) do
    if state == "find" and l == '.\\" params ' .. kind then state = "ts"
    elseif state == "ts" and l == ".TS" then state = "format"
    elseif state == "format" and l:match("%.$") then state = "header"
    elseif state == "header" and l == "_" then state = "rows"
    elseif state == "rows" then
      if l == ".TE" then break end
      local name, unit, def, range = l:match("^([^@]+)@([^@]*)@([^@]*)@([^@]*)@")
      if name then rows[#rows + 1] = { name = name, unit = unit, default = def, range = range } end
    end
  end
  return rows, state == "rows"
end

for _, kind in ipairs(kinds) do
  report(has(lines, '.SS "eha.' .. kind .. '{...}"'), "ehalab-lua.7 has a section on eha." .. kind)
  local rows, found = param_rows(kind)
  local bad = {}
  if not found then bad[1] = "no parameter table" end
  local want = eha.describe(kind)
  if found and #rows ~= #want then bad[#bad + 1] = string.format("%d rows, %d parameters", #rows, #want) end
  for i, p in ipairs(want) do
    local row = rows[i] or {}
    local unit = p.unit == "" and "\\(em" or p.unit
    local range = p.range == "any finite value" and "any" or p.unit ~= "" and p.range:sub(1, -#p.unit - 2) or p.range
    local def_ok
    if p.required then def_ok = row.default == "required"
    elseif p.default == nil then def_ok = row.default == "\\(em"
    else
      local v = tonumber(row.default or "")
      def_ok = v ~= nil and math.abs(v - p.default) <= 1e-12 * math.abs(p.default)
    end
    if row.name ~= p.name then bad[#bad + 1] = string.format("row %d is '%s', want '%s'", i, tostring(row.name), p.name)
    else
      if row.unit ~= unit then bad[#bad + 1] = p.name .. ": unit '" .. row.unit .. "', want '" .. unit .. "'" end
      if not def_ok then bad[#bad + 1] = p.name .. ": default '" .. row.default .. "', want " ..
        (p.required and "required" or tostring(p.default or "\\(em")) end
      if row.range ~= range then bad[#bad + 1] = p.name .. ": range '" .. row.range .. "', want '" .. range .. "'" end
    end
  end
  report(#bad == 0, "the parameter table of " .. kind .. " matches eha.describe (" .. #want .. " parameters)",
         table.concat(bad, "; "))
end

-- results of a step and of a run
local r = assert(act:step { to = "10 mm", duration = "0.5 s" })
local metric_tags = tags(part("SH", "STEP METRICS"))
report(missing(keys(r.metrics), function (k) return metric_tags[k] end),
       "every field of r.metrics is defined in STEP METRICS (" .. #keys(r.metrics) .. ")")
local stat_tags = tags(part("SH", "SOLVER STATISTICS"))
report(missing(keys(r.stats), function (k) return stat_tags[k] end),
       "every field of r.stats is described in SOLVER STATISTICS (" .. #keys(r.stats) .. ")")
local result = part("SH", "THE RESULT")
report(missing(keys(r.balance), function (k) return has(result, k) end), "every field of r.balance is described")
local methods = keys(debug.getmetatable(r).methods)
report(missing(methods, function (k) return has(result, "r:" .. k) end),
       "every result method is described in THE RESULT (" .. #methods .. ")")

local ledger_rows = {}
for _, l in ipairs(part("SH", "POWER LEDGER")) do
  local name, kind = l:match("^([%w_]+)@(%a+)@")
  if name then ledger_rows[name] = kind end
end
local terms, bad = {}, {}
for _, term in ipairs(r.ledger) do
  terms[term.name] = true
  if ledger_rows[term.name] ~= term.kind then
    bad[#bad + 1] = term.name .. " (" .. term.kind .. "): " .. tostring(ledger_rows[term.name])
  end
end
report(#bad == 0, "every ledger term is in the POWER LEDGER table with its kind (" .. #r.ledger .. ")",
       table.concat(bad, ", "))
local channel_rows = {}
for _, l in ipairs(part("SH", "CHANNELS")) do
  local name, unit = l:match("^([%w_]+)@([^@]+)@")
  if name then channel_rows[name] = unit end
end
bad = {}
for _, c in ipairs(r.channels) do
  local term = c.name:match("^[PE]_(.*)$")
  if not (channel_rows[c.name] == c.unit or (term and terms[term])) then bad[#bad + 1] = c.name end
end
report(#bad == 0, "every channel is in the CHANNELS table with its unit (" .. #r.channels .. ")",
       "missing: " .. table.concat(bad, ", "))

-- options, fields and methods
local acts = part("SH", "THE ACTUATOR")
local act_fields = known(eha.actuator, { zzzzzzzzzzzz = 1 })
report(#act_fields >= 9 and missing(act_fields, function (k) return tags(acts)[k] end),
       "every field of eha.actuator is described (" .. #act_fields .. ")", table.concat(act_fields, ","))
local act_methods = keys(debug.getmetatable(act).methods)
report(missing(act_methods, function (k) return has(acts, "act:" .. k) end),
       "every actuator method is described (" .. #act_methods .. ")")
for _, m in ipairs { "step", "run" } do
  local opts = known(act[m], act, { zzzzzzzzzzzz = 1 })
  local tagset = tags(part("SS", "act:" .. m .. "{...}"))
  report(#opts >= 5 and missing(opts, function (k) return tagset[k] end),
         "every option of act:" .. m .. " is described (" .. #opts .. ")", table.concat(opts, ","))
end
local plot_opts = known(r.plot, r, { zzzzzzzzzzzz = 1 })
local outputs = part("SH", "OUTPUT FILES")
report(#plot_opts >= 8 and missing(plot_opts, function (k) return has(outputs, k) end),
       "every option of r:plot is described (" .. #plot_opts .. ")", table.concat(plot_opts, ","))
local signals = part("SH", "SIGNALS")
local sigtags = tags(signals)
for _, kind in ipairs(keys(eha.signal)) do
  local fields = known(eha.signal[kind], { zzzzzzzzzzzz = 1 })
  report(#fields >= 1 and has(signals, "eha.signal." .. kind .. "{") and
         missing(fields, function (k) return sigtags[k] end),
         "eha.signal." .. kind .. " and its fields are described", table.concat(fields, ","))
end
report(missing(keys(eha), function (k) return text:find("eha." .. k, 1, true) end),
       "every field of the module is documented (" .. #keys(eha) .. ")")
report(missing(keys(eha.units), function (k) return text:find("eha.units." .. k, 1, true) end),
       "every function of eha.units is documented")
local tests = part("SH", "TEST PROCEDURES")
report(missing(keys(test), function (k) return has(tests, "test." .. k) end), "every function of ehalab.test is documented")
test.procedure("methods of a procedure", function (t)
  local m = keys(getmetatable(t).__index)
  report(#m >= 6 and missing(m, function (k) return has(tests, "t:" .. k) end),
         "every check of a procedure is documented (" .. #m .. ")")
end)
LUA
run "$EHALAB" --trust run check_api.lua "$MAN7"
ok $RC "the API checker ran"
[ "$RC" -ne 0 ] && printf '%s\n' "$ERR" | sed 's/^/#   /'
while IFS="$(printf '\t')" read -r verdict what detail; do
	case "$verdict" in
	PASS) ok 0 "$what" ;;
	FAIL) ok 1 "$what"; echo "#   $detail" ;;
	esac
done <<EOF
$OUT
EOF

# --------------------------------------------------------------- 4. groff
for page in "$MAN1" "$MAN7"; do
	if command -v groff > /dev/null 2>&1; then
		# tbl's "table text block will not fit on one page" says where a page
		# break of the 66-line tty page falls in a long table (it moves with
		# every paragraph added above it), not that the page is wrong: it is
		# the one warning not counted
		w=$(groff -t -man -Tutf8 -ww -z "$page" 2>&1 | grep -v 'table text block will not fit on one page$')
		is "$w" "" "$(basename "$page") renders without a warning"
	else
		skip "groff is not installed: $(basename "$page") not rendered"
	fi
done
done_testing
