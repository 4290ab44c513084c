#!/bin/sh
# Every shipped case file must run cleanly and produce every output file.
# usage: run-shipped-cases.sh VIBREPORT SOURCE_ROOT
set -u
prog=$1
root=$2
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL $*"; }
for f in "$root"/cases/*.yaml; do
	n=$(basename "$f" .yaml)
	if "$prog" -q -o "$tmp/$n" "$f"; then ok; else bad "$n: exit $?"; fi
	[ -s "$tmp/$n/results.json" ] && ok || bad "$n: no results.json"
	# no temporaries left next to the results
	[ -z "$(find "$tmp/$n" -name '.*.tmp-*')" ] && ok || bad "$n: temporary files left"
	# a forced case's time response: one header and one row per sample
	grep -q '"analysis": "modal"' "$tmp/$n/results.json" && continue
	rows=$(wc -l <"$tmp/$n/time-response.csv" 2>/dev/null || echo 0)
	[ "$rows" -ge 3 ] && ok || bad "$n: time-response.csv has $rows lines"
done
# several cases at once: one folder each, the worst exit code wins
"$prog" -q -o "$tmp/batch" "$root"/cases/lathe.yaml "$root"/tests/bad/negative-mass.yaml 2>/dev/null
code=$?
[ "$code" = 65 ] && [ -s "$tmp/batch/lathe/results.json" ] && ok || bad "batch: exit $code"
# -j: parallel and sequential batches write the same bytes
"$prog" -q -j 2 -f json,csv -o "$tmp/par" "$root"/cases/*.yaml && "$prog" -q -j 1 -f json,csv -o "$tmp/seq" "$root"/cases/*.yaml
diff -r "$tmp/par" "$tmp/seq" >/dev/null && ok || bad "-j 2 and -j 1 differ"
"$prog" -q -j 0 x.yaml >/dev/null 2>&1; [ $? = 64 ] && ok || bad "-j 0 is not exit 64"
# Matrix Market files give the same model as the inline matrices
"$prog" -q -f json -o "$tmp/mtx" "$root/tests/data/mtx/lathe-mtx.yaml" && "$prog" -q -f json -o "$tmp/inl" "$root/cases/lathe-paper.yaml"
[ "$(grep '"rad_s"' "$tmp/mtx/results.json")" = "$(grep '"rad_s"' "$tmp/inl/results.json")" ] && ok || bad "Matrix Market frequencies differ"
[ "$(grep -A1 '"amplitude"' "$tmp/mtx/results.json" | sed -n 1p)" = "$(grep -A1 '"amplitude"' "$tmp/inl/results.json" | sed -n 1p)" ] && ok ||
	bad "Matrix Market responses differ"
# inputs the fuzzer found: each ends cleanly (0 or 65), no sanitizer report
for f in "$root"/tests/data/fuzz/*.yaml; do
	"$prog" -q -o "$tmp/fz" "$f" >/dev/null 2>"$tmp/err"
	code=$?
	{ [ $code = 0 ] || [ $code = 65 ]; } && ! grep -q "Sanitizer" "$tmp/err" && ok ||
		bad "fuzz regression $(basename "$f"): exit $code $(head -3 "$tmp/err")"
done
# usage errors
"$prog" >/dev/null 2>&1; [ $? = 64 ] && ok || bad "no arguments is not exit 64"
"$prog" --frobnicate x.yaml >/dev/null 2>&1; [ $? = 64 ] && ok || bad "unknown option is not exit 64"
"$prog" -f json,gif x.yaml >/dev/null 2>&1; [ $? = 64 ] && ok || bad "unknown format is not exit 64"
"$prog" --help >/dev/null; [ $? = 0 ] && ok || bad "--help is not exit 0"
"$prog" "$tmp/does-not-exist.yaml" 2>/dev/null; [ $? = 66 ] && ok || bad "missing input is not exit 66"
msg=$("$prog" "$tmp/does-not-exist.yaml" 2>&1)
case "$msg" in "$tmp/does-not-exist.yaml: error: cannot open: No such file or directory"*) ok ;; *) bad "message: $msg" ;; esac
touch "$tmp/file"
"$prog" -q -o "$tmp/file/sub" "$root/cases/lathe.yaml" 2>/dev/null; [ $? = 73 ] && ok || bad "output under a file is not exit 73"
# --strict: a mismatch exits 1 after writing everything; agreement exits 0
"$prog" -q --strict -f json -o "$tmp/strict" "$root/cases/lathe-paper.yaml" 2>"$tmp/err"
code=$?
[ "$code" = 1 ] && [ -s "$tmp/strict/results.json" ] && grep -q "mismatched (--strict)" "$tmp/err" && ok ||
	bad "--strict on the paper: exit $code, $(cat "$tmp/err")"
"$prog" -q --strict -f json -o "$tmp/strict-ok" "$root/tests/data/one-mass-reference.yaml"
[ $? = 0 ] && ok || bad "--strict with agreeing references is not exit 0"
grep -q '"mismatch": 0' "$tmp/strict-ok/results.json" && ok || bad "summary of agreeing references"
# warnings: on stderr with the location, in the report, and the run still succeeds
"$prog" -q -f pdf,json -o "$tmp/warn" "$root/tests/data/warnings.yaml" 2>"$tmp/err"
[ $? = 0 ] && ok || bad "a warning changed the exit code"
grep -q "warnings.yaml:5:9: warning: mass matrix is ill-conditioned (condition number 1e+12)" "$tmp/err" && ok ||
	bad "no ill-conditioning warning: $(cat "$tmp/err")"
grep -q "warnings.yaml:8:21: warning: forcing at 1414.5 rad/s is within 0.02 % of natural frequency" "$tmp/err" && ok ||
	bad "no near-resonance warning: $(cat "$tmp/err")"
pdftotext "$tmp/warn/report.pdf" - | tr '\n' ' ' | grep -q "Warning: near resonance" && ok || bad "report lacks the near-resonance warning"
pdftotext "$tmp/warn/report.pdf" - | grep -q "ill-conditioned" && ok || bad "report lacks the conditioning warning"
echo "shipped-cases: $pass passed, $fail failed"
[ "$fail" = 0 ]
