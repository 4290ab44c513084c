#!/bin/bash
# Hostile sizes: each is refused quickly (under a second), with a clear message
# and bounded memory (the run is capped with ulimit -v).
# usage: run-hostile.sh VIBREPORT [sanitized]   (ASan reserves terabytes of
# address space, so the memory cap applies to plain builds only)
set -u
prog=$1
cap=1048576
[ "${2:-}" = sanitized ] && cap=unlimited
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL $*"; }
head() { printf 'title: hostile\n'; }
# expect NAME FILE CODE MESSAGE-REGEX
expect() {
	local name=$1 file=$2 code=$3 re=$4 start end ms got
	start=$(date +%s%N)
	( ulimit -v $cap; exec "$prog" --check "$file" ) >/dev/null 2>"$tmp/err"
	got=$?
	end=$(date +%s%N)
	ms=$(( (end - start) / 1000000 ))
	[ "$got" = "$code" ] && ok || bad "$name: exit $got (expected $code): $(cat "$tmp/err")"
	grep -Eq "$re" "$tmp/err" && ok || bad "$name: message '$(cat "$tmp/err")' does not match '$re'"
	[ "$ms" -lt 1000 ] || [ "$cap" = unlimited ] && ok || bad "$name: took $ms ms"
	echo "$name: ${ms} ms: $(cut -c1-150 "$tmp/err")"
}

# a 20 MB scalar: over the file limit, refused from its size
{ head; printf 'description: '; dd if=/dev/zero bs=1M count=20 2>/dev/null | tr '\0' 'a'; echo; } >"$tmp/scalar20m.yaml"
expect "20 MB scalar" "$tmp/scalar20m.yaml" 65 "scalar20m.yaml: error: file is 20971[0-9]+ bytes, larger than 16 MiB"
# a 1 MB scalar inside the file limit: refused by the scalar limit, at its place
{ head; printf 'description: '; dd if=/dev/zero bs=1M count=1 2>/dev/null | tr '\0' 'a'; echo; } >"$tmp/scalar1m.yaml"
expect "1 MB scalar" "$tmp/scalar1m.yaml" 65 "scalar1m.yaml:2:14: error: a scalar of 1048576 bytes \(expected at most 65536 bytes\)"
# 100000 masses
{ head; echo "masses:"; for i in $(seq 100000); do echo "  - {name: m$i, mass: 1}"; done; } >"$tmp/masses.yaml"
expect "100000 masses" "$tmp/masses.yaml" 65 "masses.yaml:5003:5: error: more than 5000 masses"
# 100000 levels of nesting
{ head; printf 'masses: '; for i in $(seq 100000); do printf '['; done; for i in $(seq 100000); do printf ']'; done; echo; } >"$tmp/nest.yaml"
expect "100000 levels of nesting" "$tmp/nest.yaml" 65 "nest.yaml:2:[0-9]+: error: nesting deeper than 64 levels"
# an alias expansion bomb ("billion laughs")
{
	head
	echo 'a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol","lol"]'
	prev=a
	for l in b c d e f g h i; do
		printf '%s: &%s [' $l $l
		for k in 1 2 3 4 5 6 7 8 9 10; do printf '*%s%s' $prev "$([ $k -lt 10 ] && echo ,)"; done
		echo ']'
		prev=$l
	done
} >"$tmp/bomb.yaml"
expect "alias bomb" "$tmp/bomb.yaml" 65 "bomb.yaml:[0-9]+:[0-9]+: error: more than 4000000 YAML nodes once aliases are expanded"
# a 1 GB file (sparse: the size alone refuses it)
truncate -s 1G "$tmp/huge.yaml"
expect "1 GB file" "$tmp/huge.yaml" 65 "huge.yaml: error: file is 1073741824 bytes, larger than 16 MiB"
# an endless stream: read up to the limit, then refused
expect "/dev/zero" /dev/zero 65 "/dev/zero: error: file is larger than 16 MiB"
# a folder
expect "a folder" "$tmp" 66 "error: is a directory"
# a case that asks for more than a run takes on unasked: a 10^4-value
# study of a 500-mass chain (about 2.6e13 operations, an hour and more),
# refused at its values with the estimate; allowed, it is parsed as any
chain() { # N VALUES [ANALYSIS]
	awk -v n="$1" -v v="$2" -v a="${3:-}" 'BEGIN {
		print "title: a chain studied"; print "masses:"
		for (i = 0; i < n; i++) printf "  - {name: m%d, mass: 1}\n", i
		print "springs:"; print "  - {name: k0, between: [m0, ground], stiffness: 1000}"
		for (i = 1; i < n; i++) printf "  - {between: [m%d, m%d], stiffness: 1000}\n", i - 1, i
		print "excitation: {omega: 10, forces: [{at: m0, amplitude: 1}]}"
		if (a != "") print a
		printf "study: {parameter: springs.k0.stiffness, values: ["
		for (i = 0; i < v; i++) printf "%s%d", i ? ", " : "", 1000 + i
		print "]}" }'
}
chain 500 10000 >"$tmp/costly.yaml"
expect "a 10^4-value study of 500 DOF" "$tmp/costly.yaml" 65 \
	"costly.yaml:1005:50: error: the case asks for about 2.6e\\+13 floating-point operations, 2.6e\\+13 of them for the study's values"
chain 3 2 "analysis: {allow_cost: maybe}" >"$tmp/maybe.yaml"
expect "allow_cost: maybe" "$tmp/maybe.yaml" 65 "maybe.yaml:[0-9]+:[0-9]+: error: allow_cost is maybe \\(expected true or false\\)"
echo "hostile: $pass passed, $fail failed"
[ "$fail" = 0 ]
