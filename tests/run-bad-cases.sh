#!/bin/sh
# Runs every tests/bad/NAME.yaml and compares exit code and stderr with
# NAME.expect (line 1: exit code, then the exact diagnostic).  Each case is
# run twice: with --check, and writing into a fresh output folder, which must
# not exist afterwards (bad input never leaves output behind).
# usage: run-bad-cases.sh VIBREPORT BAD_DIR [NAME]   REGENERATE=1 rewrites the .expect files
#   NAME: that case alone (meson runs one test per bad case); else every one
set -u
prog=$1
cd "$2" || exit 1
cases=${3:+$3.yaml}
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
for f in ${cases:-*.yaml}; do
	n=${f%.yaml}
	"$prog" --check "$f" >/dev/null 2>"$tmp/err"
	code=$?
	if [ "${REGENERATE:-}" = 1 ]; then
		{ echo "$code"; cat "$tmp/err"; } >"$n.expect"
	fi
	{ echo "$code"; cat "$tmp/err"; } >"$tmp/got"
	if cmp -s "$tmp/got" "$n.expect"; then
		pass=$((pass + 1))
	else
		fail=$((fail + 1))
		echo "FAIL $n: expected / got:"
		cat "$n.expect" "$tmp/got"
	fi
	"$prog" -q -o "$tmp/out-$n" "$f" >/dev/null 2>&1
	code2=$?
	if [ "$code2" = "$code" ] && [ ! -e "$tmp/out-$n" ]; then
		pass=$((pass + 1))
	else
		fail=$((fail + 1))
		echo "FAIL $n: writing run exited $code2 or left $tmp/out-$n behind"
	fi
done
echo "bad-cases: $pass passed, $fail failed"
[ "$fail" = 0 ]
