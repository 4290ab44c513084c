#!/bin/sh
# The large-model path end to end: analysis.modes, the streamed CSVs of the
# sweeps and the start-up transient, their agreement with results.json, and
# the warning when the modes solved stop below the forcing.
# usage: run-scale.sh VIBREPORT SOURCE_ROOT
set -u
prog=$1
root=$2
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL $*"; }
case=$(sh "$root/tests/bench/gen-case.sh" chain 60 "$tmp" 8)
cat >>"$case" <<'YAML'
  csv: all
  frequency_response: {points: 300}
  speed_sweep: {points: 200}
  transient: {duration: 2, samples: 500}
YAML
"$prog" -q -f json,csv -o "$tmp/out" "$case" 2>"$tmp/err"
code=$?
[ "$code" = 0 ] && ok || bad "exit $code: $(cat "$tmp/err")"
grep -q "warning: the highest of the 8 modes solved, .* is below 1.5 times the forcing" "$tmp/err" && ok ||
	bad "no truncation warning: $(cat "$tmp/err")"
grep -q "warning: the lowest 8 modes leave .* % of the force unbalanced" "$tmp/err" && ok ||
	bad "no residual warning: $(cat "$tmp/err")"
grep -q '^  "modes": 8,' "$tmp/out/results.json" && ok || bad "results.json does not say 8 modes"
# with every mode the residual is round-off and neither warning comes
sed '/^  modes: 8$/d' "$case" >"$tmp/all.yaml"
"$prog" -q --check "$tmp/all.yaml" 2>"$tmp/err-all"
! grep -q "modes solved\|unbalanced" "$tmp/err-all" && ok || bad "warnings with all modes: $(cat "$tmp/err-all")"
# rows: a header plus one per point; columns: the x, 60 values, 60 lags
check_csv() { # file rows columns
	r=$(wc -l <"$1")
	c=$(head -1 "$1" | awk -F, '{print NF}')
	[ "$r" = "$2" ] && [ "$c" = "$3" ] && ok || bad "$1: $r rows x $c columns, expected $2 x $3"
}
check_csv "$tmp/out/frequency-response.csv" 301 121
check_csv "$tmp/out/speed-sweep.csv" 201 121
check_csv "$tmp/out/transient.csv" 501 61
# the CSV's last row is the sweep's last point in results.json (m1's amplitude)
csv=$(tail -1 "$tmp/out/frequency-response.csv" | cut -d, -f2)
json=$(awk '/"frequency_response"/ {s = 1} s && /"amplitude": \[/ {a = 1; next}
	a && /^ *\],?$/ {print last; exit} a {last = $0}' "$tmp/out/results.json" | tr -d ' [' | cut -d, -f1)
awk -v a="$csv" -v b="$json" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(b != "" && d <= 1e-12 * (a < 0 ? -a : a)) }' && ok ||
	bad "CSV last row m1 $csv, results.json $json"
[ -n "${VERBOSE:-}" ] && echo "m1 at the last point: CSV $csv, results.json $json"
# by default the CSVs hold what the report draws and the case names: the 12
# largest responders and the forced m1, the columns results.json lists
sed '/^  csv: all$/d' "$case" >"$tmp/drawn.yaml"
"$prog" -q -f json,csv -o "$tmp/drawn" "$tmp/drawn.yaml" 2>/dev/null
names=$(grep -o '"csv_dofs": \[[^]]*\]' "$tmp/drawn/results.json" | sed 's/.*\[//; s/\]//; s/[" ]//g')
n=$(echo "$names" | awk -F, '{print NF}')
head -1 "$tmp/drawn/transient.csv" | grep -qx "t,$names" && [ "$n" -ge 12 ] && [ "$n" -le 13 ] &&
	echo ",$names," | grep -q ",m1," && ok || bad "default CSV columns: $(head -1 "$tmp/drawn/transient.csv") vs $names"
check_csv "$tmp/drawn/frequency-response.csv" 301 $((1 + 2 * n))
# a long trace: 10^6 samples of the lathe's six masses draw as their
# envelope, each figure's SVG under 200 KB and well-formed
sed 's/^  time: {start: 0, end: 0.2, samples: 2000}/  time: {start: 0, end: 10, samples: 1000000}/' \
	"$root/cases/lathe.yaml" >"$tmp/long.yaml"
"$prog" -q -f svg -o "$tmp/long" "$tmp/long.yaml" 2>/dev/null && ok || bad "the long trace did not run"
for f in "$tmp"/long/figures/*.svg; do
	size=$(wc -c <"$f")
	[ "$size" -le 204800 ] && python3 -c 'import sys, xml.dom.minidom as m; m.parse(sys.argv[1])' "$f" && ok ||
		bad "$(basename "$f"): $size bytes"
done
# -f json only: no streamed files
"$prog" -q -f json -o "$tmp/json" "$case" 2>/dev/null
[ ! -e "$tmp/json/frequency-response.csv" ] && ok || bad "CSV written without -f csv"
# dashpots on 1000 DOF: the template's sweeps and transient would need a
# complex solve per point (or Newmark on the full system): left out, said
# on stderr and in the report; asked for in the case, they would run
dash=$(sh "$root/tests/bench/gen-case.sh" chain 1000 "$tmp/dash")
sed -i 's/stiffness: \([0-9.]*\)}/stiffness: \1, damping: 3}/' "$dash"
"$prog" -q -f pdf -o "$tmp/dash-out" "$dash" 2>"$tmp/dash-err"
n=$(grep -c "left out of the report: about .* floating-point operations with the dashpots of 1000 DOF" "$tmp/dash-err")
[ "$n" = 3 ] && ok || bad "$n analyses left out: $(cat "$tmp/dash-err")"
pdftotext "$tmp/dash-out/report.pdf" - 2>/dev/null | grep -q "Warnings of this run" && ok ||
	bad "the report does not list the run's warnings"
echo "scale: $pass passed, $fail failed"
[ "$fail" = 0 ]
