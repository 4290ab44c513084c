#!/bin/sh
# Both templates render every model of the family
# (tests/gen-family.sh: 1 to 2000 DOF, topology and matrix form, dashpots,
# base excitation, a rigid-body mode, a degenerate group, a cancelled DOF)
# and the shipped cases and tests/data/layout (a split table that ends at a
# page foot), and no word of any PDF overprints another or
# leaves the margins (read back with pdftotext -bbox, tests/layout-check.awk).
# usage: run-layout.sh VIBREPORT SOURCE_ROOT
set -u
prog=$1
root=$2
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
sh "$root/tests/gen-family.sh" "$tmp/cases" >/dev/null || { echo "FAIL gen-family"; exit 1; }
for c in "$tmp"/cases/*.yaml "$root"/cases/*.yaml "$root"/tests/data/layout/*.yaml; do
	cn=$(basename "$c" .yaml)
	for t in "$root"/templates/*.yaml; do
		tn=$(basename "$t" .yaml)
		out="$tmp/out/$cn-$tn"
		if ! "$prog" -q -t "$t" -f pdf -o "$out" "$c" 2>"$tmp/err"; then
			fail=$((fail + 1))
			echo "FAIL $cn/$tn: exit status"; cat "$tmp/err"
			continue
		fi
		pdftotext -bbox "$out/report.pdf" - | awk -v name="$cn/$tn" -f "$root/tests/layout-check.awk" >"$tmp/defects"
		if [ -s "$tmp/defects" ]; then
			fail=$((fail + 1))
			echo "FAIL $cn/$tn: $(wc -l <"$tmp/defects") overprinted or out-of-margin words"
			head -20 "$tmp/defects"
		else
			pass=$((pass + 1))
		fi
	done
done
echo "layout: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
