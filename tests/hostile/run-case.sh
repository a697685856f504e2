#!/bin/bash
# tests/hostile/run-case.sh INDEX CASE -- run one case of the
# hostile corpus (format: tests/hostile/README.md) and write its verdict to
# $HOSTILE_WORK/res/INDEX: a first line "ok - NAME" or "not ok - NAME", with
# " # TODO reason" for a known-open defect, then "#   ..." diagnostics.
# tests/hostile.t runs many of these at once (xargs -P) and prints the
# verdicts in corpus order, so that the TAP stream does not depend on timing.
# Environment: EHALAB (the binary), HOSTILE (tests/hostile), HOSTILE_SAN=1
# when the binary is a sanitizer build, HOSTILE_WORK (a scratch folder).
set -u
idx=$1 case=$2 res=$HOSTILE_WORK/res
name=${case#"$HOSTILE"/}
kind=${case##*.}

expect="" cmd=run todo="" time=20
args=() argv=() want_err=() want_out=() not_err=() not_out=() present=() absent=() setup=() envs=() skips=()

# words VALUE: split a header value into WORDS (an array); "..." quotes one
# word (with \" and \\ inside), anything else splits at blanks.  No eval:
# the values are the hostile strings themselves.
words() {
	local s=$1 w="" i=0 c inq=0 have=0
	WORDS=()
	while [ "$i" -lt "${#s}" ]; do
		c=${s:i:1}
		if [ "$inq" -eq 1 ]; then
			if [ "$c" = '\' ] && [ $((i + 1)) -lt "${#s}" ]; then
				i=$((i + 1)); w+=${s:i:1}
			elif [ "$c" = '"' ]; then
				inq=0
			else
				w+=$c
			fi
		elif [ "$c" = '"' ]; then
			inq=1; have=1
		elif [ "$c" = ' ' ] || [ "$c" = $'\t' ]; then
			[ "$have" -eq 1 ] && WORDS+=("$w")
			w="" have=0
		else
			w+=$c; have=1
		fi
		i=$((i + 1))
	done
	[ "$have" -eq 1 ] && WORDS+=("$w")
	return 0
}

# ---- the header: the leading comment lines ("--" or "#"; a #! line too)
if [ "$kind" = lua ]; then lead='--'; else lead='#'; fi
while IFS= read -r line || [ -n "$line" ]; do
	case "$line" in
	"#!"*) continue ;;
	"$lead"*) ;;
	*) break ;;
	esac
	body=${line#"$lead"}
	body=${body# }
	key=${body%%:*}
	[ "$key" = "$body" ] && continue
	val=${body#*:}
	val=${val# }
	case "$key" in
	expect) expect=$val ;;
	cmd) cmd=$val ;;
	args) words "$val"; args+=("${WORDS[@]}") ;;
	argv) words "$val"; argv+=("${WORDS[@]}") ;;
	stderr) words "$val"; want_err+=("${WORDS[@]}") ;;
	stdout) words "$val"; want_out+=("${WORDS[@]}") ;;
	nostderr) words "$val"; not_err+=("${WORDS[@]}") ;;
	nostdout) words "$val"; not_out+=("${WORDS[@]}") ;;
	present) words "$val"; present+=("${WORDS[@]}") ;;
	absent) words "$val"; absent+=("${WORDS[@]}") ;;
	setup) setup+=("$val") ;;
	env) envs+=("$val") ;;
	time) time=$val ;;
	todo) todo=$val ;;
	skip) skips+=("$val") ;;
	esac
done < "$case"

verdict() { # verdict STATUS [DIRECTIVE] -- diagnostics come from $DIAG
	{
		printf '%s - %s%s\n' "$1" "$name" "${2:-}"
		[ -n "${DIAG:-}" ] && printf '%s' "$DIAG"
	} > "$res/$idx"
	exit 0
}
DIAG=""
fail() { DIAG+="#   $*"$'\n'; bad=1; }

for s in "${skips[@]}"; do
	if [ "$s" = SAN ]; then
		[ "${HOSTILE_SAN:-0}" = 1 ] && verdict ok " # skip not under the sanitizer build"
	elif ! command -v "$s" > /dev/null 2>&1; then
		verdict ok " # skip no $s"
	fi
done
bad=0
case "$expect" in
"exit "*) ;;
*) fail "header has no 'expect: exit N'"; verdict "not ok" ;;
esac
read -r -a codes <<< "${expect#exit }"
# make valgrind runs the binary 10-50 times slower
time=$(awk -v t="$time" -v k="${HOSTILE_TIME_SCALE:-1}" 'BEGIN { printf "%d", t * k + 0.5 }')

# ---- a fresh folder: out/ (the --out), outside/ (a target for escapes)
dir=$HOSTILE_WORK/c$idx
rm -rf "$dir"
mkdir -p "$dir/out" "$dir/outside"
cp "$HOSTILE/../lua/act.lua" "$dir/"
cp -R "$HOSTILE/fixtures/." "$dir/" 2>/dev/null
base=${case##*/}
cp "$case" "$dir/$base"
cd "$dir" || verdict "not ok"
for s in "${setup[@]}"; do
	bash -c "$s" > /dev/null 2>&1 || fail "setup failed: $s"
done
before=$(find . -path ./out -prune -o -print | LC_ALL=C sort)

# ---- the run
# The time limit is wall time for the whole command; -k: a process that
# ignores SIGTERM is killed 3 s later (and then fails as a hang).
errf=$HOSTILE_WORK/e$idx outf=$HOSTILE_WORK/o$idx
start=$(date +%s.%N)
if [ "$kind" = lua ]; then
	# (the outer 2>/dev/null: bash's own "Aborted" notice for a crashed child)
	( env "${envs[@]}" timeout -k 3 "$time" "$EHALAB" --out out "${args[@]}" "$cmd" "$base" "${argv[@]}" \
		> "$outf" 2> "$errf" < /dev/null ) 2> /dev/null
	rc=$?
else
	( env "${envs[@]}" EHALAB="$EHALAB" HOSTILE="$HOSTILE" OUT="$dir/out" \
		timeout -k 3 "$time" bash "$base" > "$outf" 2> "$errf" < /dev/null ) 2> /dev/null
	rc=$?
fi
elapsed=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
# NUL bytes dropped, tabs read as spaces (print separates its values by tabs)
ERRTXT=$(tr -d '\0' < "$errf" | tr '\t' ' ')
OUTTXT=$(tr -d '\0' < "$outf" | tr '\t' ' ')

# ---- the checks
if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then
	fail "hang: still running after ${time} s (status $rc)"
else
	okrc=1
	for c in "${codes[@]}"; do [ "$rc" = "$c" ] && okrc=0; done
	[ "$okrc" -eq 0 ] || fail "exit status $rc, want ${codes[*]}"
	if [ "$rc" -ge 128 ] && [ "$rc" != 130 ]; then
		fail "killed by signal $((rc - 128))"
	fi
fi
for pat in "AddressSanitizer" "LeakSanitizer" "runtime error:" "Segmentation fault" "core dumped"; do
	case "$ERRTXT" in *"$pat"*) fail "stderr has '$pat'" ;; esac
done
for w in "${want_err[@]}"; do
	case "$ERRTXT" in *"$w"*) ;; *) fail "stderr lacks \"$w\"" ;; esac
done
for w in "${not_err[@]}"; do
	case "$ERRTXT" in *"$w"*) fail "stderr has \"$w\"" ;; esac
done
for w in "${want_out[@]}"; do
	case "$OUTTXT" in *"$w"*) ;; *) fail "stdout lacks \"$w\"" ;; esac
done
for w in "${not_out[@]}"; do
	case "$OUTTXT" in *"$w"*) fail "stdout has \"$w\"" ;; esac
done
for p in "${present[@]}"; do
	[ -e "$p" ] || [ -L "$p" ] || fail "missing: $p"
done
for p in "${absent[@]}"; do
	{ [ -e "$p" ] || [ -L "$p" ]; } && fail "exists: $p"
done
# nothing written outside --out (save what present: names)
after=$(find . -path ./out -prune -o -print | LC_ALL=C sort)
new=$(LC_ALL=C comm -13 <(printf '%s\n' "$before") <(printf '%s\n' "$after"))
while IFS= read -r f; do
	[ -z "$f" ] && continue
	allowed=0
	for p in "${present[@]}"; do [ "./${p#./}" = "$f" ] && allowed=1; done
	[ "$allowed" -eq 1 ] || fail "written outside --out: $f"
done <<< "$new"
leftover=$(find out -name '*.tmp.*' 2>/dev/null | head -3 | tr '\n' ' ')
[ -n "$leftover" ] && fail "temporary files left: $leftover"

if [ "$bad" -ne 0 ]; then
	DIAG+="#   ($elapsed s) stderr: $(printf '%s' "$ERRTXT" | head -c 400 | tr -c "[:print:]" " ")"$'\n'
	[ -n "$OUTTXT" ] && DIAG+="#   stdout: $(printf '%s' "$OUTTXT" | head -c 300 | tr -c "[:print:]" " ")"$'\n'
fi
cd "$HOSTILE_WORK" && rm -rf "$dir" "$errf" "$outf"
# HOSTILE_TIMES=1: every verdict says how long its case took (to find slow ones)
[ -n "${HOSTILE_TIMES:-}" ] && DIAG+="#   took $elapsed s"$'\n'
if [ -n "$todo" ]; then
	[ "$bad" -eq 0 ] && verdict ok " # TODO $todo"
	verdict "not ok" " # TODO $todo"
fi
[ "$bad" -eq 0 ] && verdict ok
verdict "not ok"
