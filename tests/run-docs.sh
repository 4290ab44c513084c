#!/bin/sh
# The front door and the documents: README.md stays a front door (at most
# 200 lines) whose example case is a valid case, every document it links
# exists, and no document or source tells how the project was made (that
# belongs to the commit log).
# usage: run-docs.sh VIBREPORT ROOT
prog=$1
root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL $*"; }
lines=$(wc -l <"$root/README.md")
[ "$lines" -le 200 ] && ok || bad "README.md has $lines lines (at most 200: the rest goes to docs/)"
awk '/^# yaml-language-server/,/^```$/' "$root/README.md" | sed '$d' >"$tmp/first.yaml"
"$prog" --check "$tmp/first.yaml" >/dev/null 2>"$tmp/err" && ok || bad "README's first case: $(cat "$tmp/err")"
for link in $(grep -o '](\(docs/[^)]*\|CODING_STYLE.md\))' "$root/README.md" | sed 's/^](//; s/)$//'); do
	[ -e "$root/$link" ] && ok || bad "README links $link, which does not exist"
done
hist=$(cd "$root" && grep -rniE '\bsessions?\b|\(issue [0-9]+\)|issue [0-9]+.s acceptance' README.md CODING_STYLE.md docs src tests \
	--include='*.md' --include='*.c' --include='*.h' --include='*.sh' --include='*.py' --include='*.1' --include='*.in' \
	--include='*.yaml' | grep -v '^tests/run-docs.sh' | head -3)
[ -z "$hist" ] && ok || bad "the project's history in its files: $hist"
echo "docs: $pass passed, $fail failed"
[ "$fail" = 0 ]
