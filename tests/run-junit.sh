#!/bin/sh
# --junit: a batch of a case with reference values, one without
# and a bad case, two at a time; the file has the common JUnit shape
# (testsuites / testsuite / testcase with failure, skipped or error), one
# suite per case in case order, counts that agree with its test cases and
# with results.json's reference_summary, the bad case as an error with its
# diagnostic; nothing of the parts is left.
# usage: run-junit.sh VIBREPORT SOURCE_ROOT
set -u
prog=$1
root=$2
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL $*"; }
cp "$root/cases/lathe.yaml" "$root/cases/quarter-car.yaml" "$root/tests/bad/bad-phase.yaml" "$tmp/"
"$prog" -q -j 2 -f json -o "$tmp/out" --junit "$tmp/ci.xml" "$tmp/lathe.yaml" "$tmp/quarter-car.yaml" \
	"$tmp/bad-phase.yaml" 2>/dev/null
code=$?
[ $code = 65 ] && ok || bad "exit $code (expected 65, the bad case)"
[ "$(ls "$tmp" | grep -c 'ci\.xml\.')" = 0 ] && ok || bad "parts left: $(ls "$tmp")"
python3 - "$tmp" <<'PY' && ok || bad "the JUnit file"
import json, sys, xml.etree.ElementTree as ET
tmp = sys.argv[1]
root = ET.parse(tmp + "/ci.xml").getroot()
assert root.tag == "testsuites", root.tag
suites = root.findall("testsuite")
assert [s.get("name").split("/")[-1] for s in suites] == ["lathe.yaml", "quarter-car.yaml", "bad-phase.yaml"], suites
for s in suites:
    cases = s.findall("testcase")
    assert all(c.get("name") and c.get("classname") for c in cases)
    assert int(s.get("tests")) == len(cases), s.get("name")
    for kind, key in (("failure", "failures"), ("skipped", "skipped"), ("error", "errors")):
        got = sum(1 for c in cases for _ in c.findall(kind))
        assert int(s.get(key)) == got, (s.get("name"), key, got)
        assert all(e.get("message") for c in cases for e in c.findall(kind))
lathe = json.load(open(tmp + "/out/lathe/results.json"))["reference_summary"]
refs = [c for c in suites[0].findall("testcase") if c.get("classname") == "reference"]
assert len(refs) == lathe["ok"] + lathe["mismatch"] + lathe["not_comparable"], len(refs)
assert sum(1 for c in refs if c.find("failure") is not None) == lathe["mismatch"] == 3
assert sum(1 for c in refs if c.find("skipped") is not None) == lathe["not_comparable"]
checks = [c for c in suites[1].findall("testcase") if c.get("classname") == "checks"]
assert len(checks) >= 4 and all(c.find("failure") is None for c in checks), len(checks)
err = suites[2].find("testcase/error")
assert err is not None and "bad-phase.yaml:11:36: error: force phase" in err.get("message"), err
PY
# the JUnit file is never one of the cases: refused, the case untouched
cp "$root/tests/data/one-mass-reference.yaml" "$tmp/self.yaml"
before=$(cksum <"$tmp/self.yaml")
"$prog" -q -f json -o "$tmp/self" --junit "$tmp/self.yaml" "$tmp/self.yaml" 2>"$tmp/self-err"
code=$?
[ $code = 64 ] && [ "$(cksum <"$tmp/self.yaml")" = "$before" ] && grep -q "names the case file" "$tmp/self-err" && ok ||
	bad "--junit over the case file: exit $code, $(cat "$tmp/self-err")"
# no predictable name beside it: a link planted where the old temporary and
# the first part were written is neither followed nor read
mkdir "$tmp/plant" && echo victim >"$tmp/victim"
python3 - "$tmp" <<'PY' # the names a FILE.PID scheme would take next, planted by one process
import os, sys
t = sys.argv[1]
last = int(open("/proc/sys/kernel/ns_last_pid").read()) if os.path.exists("/proc/sys/kernel/ns_last_pid") else 1000
for p in range(last + 1, last + 400):
    os.symlink(t + "/victim", "%s/plant/ci.xml.%d.tmp" % (t, p))
    open("%s/plant/ci.xml.%d.0" % (t, p), "w").write('<testsuite name="planted"/>')
PY
"$prog" -q -f json -o "$tmp/plant/out" --junit "$tmp/plant/ci.xml" "$root/tests/data/one-mass-reference.yaml" 2>/dev/null
[ "$(cat "$tmp/victim")" = victim ] && ! grep -q planted "$tmp/plant/ci.xml" && [ ! -L "$tmp/plant/ci.xml" ] && ok ||
	bad "a planted name was used: $(ls -l "$tmp/plant")"
[ "$(ls "$tmp/plant" | grep -c '^ci\.xml\.[A-Za-z0-9]\{6\}$')" = 0 ] && ok || bad "the private folder was left: $(ls "$tmp/plant" | grep -v '[0-9]\.')"
# a case path with U+FFFE and U+FFFF: the JUnit file is still XML
odd=$(printf '%s/odd-\357\277\276\357\277\277.yaml' "$tmp")
cp "$root/tests/data/one-mass-reference.yaml" "$odd"
"$prog" -q -f json -o "$tmp/odd" --junit "$tmp/odd.xml" "$odd" 2>/dev/null
python3 -c 'import sys, xml.dom.minidom as m; m.parse(sys.argv[1])' "$tmp/odd.xml" 2>/dev/null && ok ||
	bad "U+FFFE in a case path makes the JUnit file malformed"
# a SIGTERM to a --junit batch: the run dies of it and its private folder
# of parts (FILE.XXXXXX/) goes with it; no JUnit file is left half made
mkdir -p "$tmp/kill"
for i in $(seq 30); do sed "s/^title: .*/title: case $i/" "$root/cases/lathe-paper.yaml" >"$tmp/kill/c$i.yaml"; done
(cd "$tmp/kill" && exec "$prog" -q -j 2 --junit "$tmp/kill/j.xml" -o "$tmp/kill/out" c*.yaml) &
pid=$!
sleep 0.4
kill -TERM $pid
wait $pid
code=$?
[ $code = 143 ] && [ -z "$(find "$tmp/kill" -maxdepth 1 -name 'j.xml*')" ] && ok ||
	bad "SIGTERM to a --junit batch: exit $code, left $(find "$tmp/kill" -maxdepth 1 -name 'j.xml*')"
echo "junit: $pass passed, $fail failed"
[ "$fail" = 0 ]
