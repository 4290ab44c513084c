#!/bin/sh
# --diagnostics=json: for every bad case the error is one JSON
# line whose file, line, column, message and hint put back together are
# the text diagnostic exactly; a warning keeps its severity; an option
# error before any case comes out as JSON too, and so does --timings.
# usage: run-diagnostics.sh VIBREPORT BAD_DIR
set -u
prog=$1
dir=$2
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL $*"; }
cd "$dir" || exit 1
for f in *.yaml; do
	"$prog" --check "$f" >/dev/null 2>"$tmp/$f.text"
	"$prog" --diagnostics=json --check "$f" >/dev/null 2>"$tmp/$f.json"
done
python3 - "$tmp" *.yaml <<'PY' && ok || bad "the JSON diagnostics"
import json, sys
bad = 0
for f in sys.argv[2:]:
    text = [l.rstrip("\n") for l in open(sys.argv[1] + "/" + f + ".text", encoding="utf-8", errors="replace")]
    objs = [json.loads(l) for l in open(sys.argv[1] + "/" + f + ".json", encoding="utf-8")]
    ok = len(text) == len(objs) and len(objs) > 0
    for t, o in zip(text, objs):
        ok &= set(o) == {"file", "line", "column", "severity", "message", "hint"}
        where = (o["file"] or "vibreport") + (":%d:%d" % (o["line"], o["column"]) if o["line"] else "")
        msg = o["message"] + (" (%s)" % o["hint"] if o["hint"] is not None else "")
        ok &= "%s: %s: %s" % (where, o["severity"], msg) == t
    if not ok:
        bad += 1
        print("FAIL", f, text, objs)
sys.exit(1 if bad else 0)
PY
"$prog" --diagnostics=json -j x a.yaml 2>"$tmp/opt" >/dev/null
python3 -c 'import json,sys; o=json.loads(open(sys.argv[1]).read()); assert o["severity"]=="error" and o["hint"].startswith("expected a whole number"), o' "$tmp/opt" &&
	ok || bad "an option error: $(cat "$tmp/opt")"
# --diagnostics as getopt_long takes it, abbreviated too, before a short
# option's value that looks like one (-o --diagnostics is a folder)
for form in "--diag json" "--diagnostics=json" "--diagn=json"; do
	# shellcheck disable=SC2086
	"$prog" $form -j x a.yaml 2>"$tmp/abbr" >/dev/null
	python3 -c 'import json,sys; json.loads(open(sys.argv[1]).read())' "$tmp/abbr" 2>/dev/null && ok ||
		bad "'$form': not JSON: $(cat "$tmp/abbr")"
done
"$prog" -o --diagnostics=json -j x a.yaml 2>"$tmp/abbr" >/dev/null
grep -q '^vibreport: error: -j' "$tmp/abbr" && ok || bad "-o's value taken as --diagnostics: $(cat "$tmp/abbr")"
# --timings under --diagnostics json is a JSON object too, as every line is
"$prog" -q --diagnostics json --timings -f json -o "$tmp/tim" "$dir/../../cases/lathe-paper.yaml" 2>"$tmp/tim.err" >/dev/null
python3 -c 'import json, sys
lines = [json.loads(l) for l in open(sys.argv[1])]
assert any("timings_s" in o and o["timings_s"]["total"] >= 0 for o in lines), lines' "$tmp/tim.err" 2>/dev/null && ok ||
	bad "--timings under --diagnostics json: $(cat "$tmp/tim.err")"
# a batch's workers share stderr: each line of theirs is one whole JSON
# object under -j 2 (48 bad cases, errors and warnings interleaved)
set -- $(ls ./*.yaml | head -48)
"$prog" --diagnostics=json -j 2 -f json -o "$tmp/batch" "$@" 2>"$tmp/batch-err" >/dev/null
python3 - "$tmp/batch-err" <<'PY' && ok || bad "a -j 2 batch's JSON diagnostics are not one object a line"
import json, sys
lines = open(sys.argv[1], encoding="utf-8").read().splitlines()
assert len(lines) >= 48, len(lines)
for l in lines:
    o = json.loads(l)
    assert set(o) == {"file", "line", "column", "severity", "message", "hint"}, o
PY
echo "diagnostics: $pass passed, $fail failed"
[ "$fail" = 0 ]
