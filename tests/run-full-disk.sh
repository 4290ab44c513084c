#!/bin/sh
# A full disk leaves no partial file and the previous results untouched.
# Needs root for a small tmpfs; elsewhere it says so and skips (exit 77).
# usage: run-full-disk.sh VIBREPORT SOURCE_ROOT
set -u
prog=$1
root=$2
tmp=$(mktemp -d) || exit 1
mnt="$tmp/small"
mkdir -p "$mnt"
if ! mount -t tmpfs -o size=160k tmpfs "$mnt" 2>/dev/null; then
	echo "full-disk: cannot mount a tmpfs here (not root?): skipped"
	rm -rf "$tmp"
	exit 77
fi
trap 'umount "$mnt"; rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL $*"; }
small="$root/tests/data/one-mass-reference.yaml"
# a first, small run fits
"$prog" -q -f json -o "$mnt/out" "$small" && ok || bad "the small run did not fit"
cp "$mnt/out/results.json" "$tmp/before.json"
# the full report does not: exit 74, the path in the message, nothing new left
"$prog" -q -o "$mnt/out" "$root/cases/lathe-paper.yaml" 2>"$tmp/err"
code=$?
[ "$code" = 74 ] && ok || bad "full disk: exit $code ($(cat "$tmp/err"))"
grep -q "$mnt/out/.*write failed" "$tmp/err" && ok || bad "message: $(cat "$tmp/err")"
left=$(find "$mnt/out" -type f ! -name results.json | wc -l)
[ "$left" = 0 ] && ok || bad "$left files left behind: $(find "$mnt/out" -type f)"
cmp -s "$mnt/out/results.json" "$tmp/before.json" && ok || bad "the previous results.json changed"
# --init on a full disk: an I/O error (74), not a file that could not be
# made (73), and nothing left
head -c 400k /dev/zero >"$mnt/fill" 2>/dev/null
"$prog" --init "$mnt/new.yaml" 2>"$tmp/err" >/dev/null
code=$?
[ "$code" = 74 ] && [ ! -e "$mnt/new.yaml" ] && [ -z "$(find "$mnt" -name '*.init-*')" ] && ok ||
	bad "--init on a full disk: exit $code ($(cat "$tmp/err"))"
rm -f "$mnt/fill"
echo "full-disk: $pass passed, $fail failed"
[ "$fail" = 0 ]
