#!/bin/bash
# tests/hostile.t -- the hostile-input corpus (tests/hostile/, format in its
# README.md): every case runs in a fresh folder under `timeout`, and must end
# with its stated exit status and messages, with nothing written outside
# --out, nothing half-written, no hang and no sanitizer report.  Cases run
# HOSTILE_JOBS at a time (default: twice the cores); the verdicts are
# printed in corpus order, so the TAP stream does not depend on timing.
# HOSTILE_ONLY='PATTERN...' runs only the cases whose class/name.ext matches
# one of the shell patterns (e.g. HOSTILE_ONLY='units/* cli/many_args.sh');
# HOSTILE_TIME_SCALE=K multiplies every case's time limit (make valgrind).
. "$(dirname "$0")/lib.sh"
export HOSTILE=$TOP/tests/hostile EHALAB
export HOSTILE_WORK=$T
# a sanitizer build carries ASan's runtime; cases marked skip: SAN skip it
if grep -q __asan_init "$EHALAB" 2>/dev/null; then
	export HOSTILE_SAN=1
else
	export HOSTILE_SAN=0
fi
# twice the cores: many cases wait (on a time limit, on tmux) rather than compute
jobs=${HOSTILE_JOBS:-$((2 * $(nproc 2>/dev/null || echo 1)))}

mkdir -p "$T/res"
for f in "$HOSTILE"/*/*.lua "$HOSTILE"/*/*.sh; do
	[ -e "$f" ] || continue
	rel=${f#"$HOSTILE"/}
	case "$rel" in fixtures/*) continue ;; esac
	set -f    # the patterns are matched below, not expanded against the current folder
	for pat in ${HOSTILE_ONLY:-*}; do
		# shellcheck disable=SC2254
		case "$rel" in $pat) echo "$rel"; break ;; esac
	done
	set +f
done | LC_ALL=C sort | awk -v h="$HOSTILE" '{ printf "%04d %s/%s\n", NR, h, $0 }' > "$T/list"

if [ ! -s "$T/list" ]; then
	echo "not ok 1 - the corpus has cases"
	echo "1..1"
	exit 1
fi
xargs -P "$jobs" -L 1 bash "$HOSTILE/run-case.sh" < "$T/list"

# the verdicts, numbered in corpus order; a TODO that fails does not fail
# the file (prove counts it as a known-open defect)
n=0 failed=0 todo=0
while read -r idx path; do
	n=$((n + 1))
	r=$T/res/$idx
	if [ ! -s "$r" ]; then
		echo "not ok $n - ${path#"$HOSTILE"/} (the runner left no verdict)"
		failed=$((failed + 1))
		continue
	fi
	head -1 "$r" | sed "s/^\(not ok\|ok\) - /\1 $n - /"
	tail -n +2 "$r"
	first=$(head -1 "$r")
	case "$first" in
	*" # TODO "*) case "$first" in "not ok"*) todo=$((todo + 1)) ;; esac ;;
	"not ok"*) failed=$((failed + 1)) ;;
	esac
done < "$T/list"
echo "# $n cases, $failed failed, $todo known-open (TODO)"
echo "1..$n"
[ "$failed" -eq 0 ]
