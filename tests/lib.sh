# tests/lib.sh -- TAP helpers for ehalab's shell tests (sourced by tests/*.t).
# Each test prints "ok N - name" or "not ok N - name"; done_testing prints the
# plan and sets the exit status.  $EHALAB is the binary under test (set by
# make check; defaults to build/ehalab).  Every test runs in its own temporary
# folder $T, removed at exit.
set -u
TOP=$(cd "$(dirname "$0")/.." && pwd)
EHALAB=${EHALAB:-$TOP/build/ehalab}
T=$(mktemp -d "${TMPDIR:-/tmp}/ehalab-test.XXXXXX")
trap 'rm -rf "$T"' EXIT
_n=0
_failed=0

ok() {   # ok CONDITION-EXIT-STATUS NAME
	_n=$((_n + 1))
	if [ "$1" -eq 0 ]; then echo "ok $_n - $2"; else echo "not ok $_n - $2"; _failed=$((_failed + 1)); fi
}

# run CMD...: captures stdout in $OUT, stderr in $ERR, status in $RC
run() {
	OUT=$("$@" 2>"$T/.stderr"); RC=$?
	ERR=$(cat "$T/.stderr")
}

is() {   # is GOT WANT NAME
	if [ "$1" = "$2" ]; then ok 0 "$3"; else ok 1 "$3"; echo "#   got '$1', want '$2'"; fi
}

like() { # like TEXT FIXED-STRING NAME
	case "$1" in
	*"$2"*) ok 0 "$3" ;;
	*) ok 1 "$3"; printf '#   missing: %s\n#   in: %s\n' "$2" "$(printf '%s' "$1" | head -c 600 | tr '\n' ' ')" ;;
	esac
}

unlike() { # unlike TEXT FIXED-STRING NAME
	case "$1" in
	*"$2"*) ok 1 "$3"; printf '#   unexpected: %s\n' "$2" ;;
	*) ok 0 "$3" ;;
	esac
}

done_testing() {
	echo "1..$_n"
	[ "$_failed" -eq 0 ]
}
