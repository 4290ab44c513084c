#!/bin/sh
# The case files' JSON Schema, checked with a standard validator
# (python3-jsonschema, draft 2020-12):
# - docs/case.schema.json is what --schema prints (the generator reads the
#   parser's own key tables, so a stale copy is the only way to drift) and
#   a valid draft 2020-12 schema;
# - every shipped case starts with the modeline, its path resolving;
# - every case file the parser accepts here validates (the shipped cases,
#   the test data, the family of tests/gen-family.sh, --init's): a key the
#   parser knows and the schema lacks fails here;
# - every schema key is used by one of them (tests/data/keys/ holds the
#   rest): a key the schema has and the parser refuses fails here;
# - vibreport-case(5) lists exactly the schema's keys;
# - the results.json of those cases validate against docs/results.schema.json;
# - every bad case whose fault is structural (unknown or missing keys, a
#   value of the wrong kind, out of a fixed range, not one of the words,
#   keys that exclude or need each other: two speeds, no forcing) is
#   rejected.
# usage: run-schema.sh VIBREPORT SOURCE_ROOT
set -u
prog=$1
root=$2
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL $*"; }
py=
for p in /usr/bin/python3 python3; do
	if "$p" -c 'import jsonschema, yaml' 2>/dev/null; then py=$p; break; fi
done
if [ -z "$py" ]; then
	echo "FAIL no python3 with jsonschema and yaml (expected python3-jsonschema and python3-yaml, as make installs)"
	exit 1
fi
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
check="$py $root/tests/schema-check.py"
schema=$root/docs/case.schema.json

"$prog" --schema >"$tmp/schema.json" && cmp -s "$tmp/schema.json" "$schema" && ok ||
	bad "docs/case.schema.json differs from --schema (regenerate: vibreport --schema > docs/case.schema.json)"
[ "$($check meta "$schema" 2>&1)" = ok ] && ok || bad "not a draft 2020-12 schema: $($check meta "$schema" 2>&1 | tail -1)"

for f in "$root"/cases/*.yaml; do
	line=$(head -n 1 "$f")
	rel=${line#"# yaml-language-server: \$schema="}
	if [ "$rel" = "$line" ]; then
		bad "$f: line 1 is not the yaml-language-server modeline"
	elif ! cmp -s "$(dirname "$f")/$rel" "$schema"; then
		bad "$f: its modeline's $rel is not docs/case.schema.json"
	fi
done
ok

# vibreport-case(5) lists the schema's keys, no more and no fewer
page5=$(dirname "$prog")/vibreport-case.5
sed -n '/^\.SH CASE FILE KEYS/,/^\.SH /p' "$page5" | sed -n '/^\.TP/{n;s/^\.B //p}' | sed 's/\[\]//g; s/\\-/-/g' |
	sort -u >"$tmp/man-keys"
$check paths "$schema" | sort -u >"$tmp/schema-keys"
if [ -s "$tmp/man-keys" ] && cmp -s "$tmp/man-keys" "$tmp/schema-keys"; then ok; else
	bad "vibreport-case(5) and the schema list other keys: $(diff "$tmp/man-keys" "$tmp/schema-keys" | grep '^[<>]' | head -5 | tr '\n' ' ')"
fi

# the cases the parser accepts
sh "$root/tests/gen-family.sh" "$tmp/family" >/dev/null 2>&1 || bad "gen-family.sh failed"
(cd "$tmp" && "$prog" -q --init starter.yaml) || bad "--init failed"
set -- "$root"/cases/*.yaml "$root"/tests/data/*.yaml "$root"/tests/data/keys/*.yaml "$tmp"/family/*.yaml \
	"$tmp/starter.yaml"
for f in "$@"; do
	"$prog" --check "$f" >/dev/null 2>&1 || bad "$f: --check refuses it (expected an accepted case)"
done
$check validate "$schema" "$@" >"$tmp/valid" 2>&1
n=$(grep -c '^ok ' "$tmp/valid")
[ "$n" -eq $# ] && ok || bad "$(($# - n)) of $# accepted cases fail the schema: $(grep -v '^ok ' "$tmp/valid" | head -5)"
unused=$($check keys "$schema" "$@" 2>&1)
[ -z "$unused" ] && ok || bad "schema keys no accepted case uses: $(echo $unused)"

# results.json of every accepted case but the 2000-DOF one (80 MB of mode
# shapes) against docs/results.schema.json, which forbids fields it does
# not describe: a field results.json gains without it fails here
rschema=$root/docs/results.schema.json
[ "$($check meta "$rschema" 2>&1)" = ok ] && ok || bad "results.schema.json is not a draft 2020-12 schema"
i=0
for f in "$@"; do
	case $f in *f2000*) continue ;; esac
	i=$((i + 1))
	"$prog" -q -f json -o "$tmp/r/$i" "$f" 2>/dev/null || bad "$f: -f json failed"
done
$check results "$rschema" "$tmp"/r/*/results.json >"$tmp/rvalid" 2>&1
n=$(grep -c '^ok ' "$tmp/rvalid")
[ "$n" -eq "$i" ] && ok || bad "$((i - n)) of $i results.json fail results.schema.json: $(grep -v '^ok ' "$tmp/rvalid" | head -3)"

# the bad cases: the structural faults must fail the schema too.  A base
# entry's keys depend on the model's form (springs: for masses, support:
# for matrices), which the schema allows either way.
structural="^(unknown key|unknown quantity|missing key '[a-z_]+' in)|is (a scalar|a list|a mapping|empty|an empty list) \(expected|is a quoted string|\(expected a number >|\(expected a whole number from 2 |is not a valid name|is reserved|\(expected true or false\)|is above (64|1000)|lists [0-9]+ ends|exploded lists 1 |is not known \(expected row_sums|\(expected (drawn or all|translation or rotation|displacement, velocity)|has no unit|(infinity|NaN) is not|gives (no|both) |^no model|^a force with(out)? |given together with|^no forcing speed|are given \(expected exactly one|^rayleigh gives|lists 0 supports|is 0 \(expected a whole number from 1|is [0-9]+\.[0-9]+ \(expected a whole number|^a body without inertia|is a fraction \(expected"
$check validate "$schema" "$root"/tests/bad/*.yaml >"$tmp/bad" 2>&1
nstruct=0 nrej=0 nbad=0
for f in "$root"/tests/bad/*.yaml; do
	nbad=$((nbad + 1))
	msg=$(sed -n 2p "${f%.yaml}.expect" | sed 's/^[^ ]* error: //')
	verdict=$(grep -F " $f" "$tmp/bad" | grep -E "^[a-z]+ $f(:|\$)" | cut -d' ' -f1)
	[ "$verdict" = invalid ] && nrej=$((nrej + 1))
	echo "$msg" | grep -Eq "$structural" || continue
	echo "$msg" | grep -q "in a base entry" && continue
	nstruct=$((nstruct + 1))
	[ "$verdict" = invalid ] || bad "$(basename "$f"): a structural fault the schema accepts: $msg"
done
[ "$nstruct" -ge 70 ] && ok || bad "only $nstruct bad cases counted structural (expected the 75 or so there are)"
echo "schema: $nstruct structural bad cases rejected; $nrej of $nbad bad cases rejected in all"
echo "schema: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
