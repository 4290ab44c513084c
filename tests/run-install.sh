#!/bin/sh
# The installed program needs no checkout: meson install into a
# DESTDIR, the prefix moved elsewhere, then the installed binary, run from
# another folder with the source's templates out of reach of its lookup,
# renders an installed example with the installed templates (a marker put
# into the installed report.yaml shows in the PDF), and every shipped case
# is among the examples.
# usage: run-install.sh MESON BUILD_DIR SOURCE_ROOT
set -u
meson=$1
build=$2
root=$3
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL $*"; }
"$meson" install -C "$build" --no-rebuild --quiet --destdir "$tmp/d" >"$tmp/log" 2>&1 && ok ||
	bad "meson install: $(tail -3 "$tmp/log")"
prefix=$(find "$tmp/d" -path '*/bin/vibreport' | head -1)
prefix=${prefix%/bin/vibreport}
[ -n "$prefix" ] && mv "$prefix" "$tmp/moved" && ok || bad "no installed binary under $tmp/d"
share=$tmp/moved/share
[ -f "$share/vibreport/templates/report.yaml" ] && [ -f "$share/vibreport/templates/paper.yaml" ] && ok ||
	bad "templates not installed: $(find "$tmp/moved" | head)"
[ -f "$tmp/moved/share/man/man1/vibreport.1" ] && ok || bad "vibreport(1) not installed"
if command -v man >/dev/null; then
	for p in man1/vibreport.1 man5/vibreport-case.5; do
		MANWIDTH=80 man -l "$tmp/moved/share/man/$p" 2>/dev/null | grep -q 'NAME' && ok || bad "man -l cannot show $p"
	done
fi
# the schema --schema prints, where the installed examples' modelines point
"$tmp/moved/bin/vibreport" --schema >"$tmp/schema.json" && cmp -s "$tmp/schema.json" "$share/vibreport/case.schema.json" &&
	ok || bad "share/vibreport/case.schema.json is not what --schema prints"
"$tmp/moved/bin/vibreport" -q --init "$tmp/start.yaml" &&
	[ "$(head -n 1 "$tmp/start.yaml")" = "# yaml-language-server: \$schema=$(realpath "$share/vibreport/case.schema.json")" ] &&
	ok || bad "the installed --init's modeline is '$(head -n 1 "$tmp/start.yaml")'"
for c in "$share"/doc/vibreport/examples/*.yaml; do
	rel=$(head -n 1 "$c" | sed -n 's/^# yaml-language-server: \$schema=//p')
	cmp -s "$(dirname "$c")/$rel" "$tmp/schema.json" || bad "$(basename "$c")'s modeline does not reach the schema"
done
ok
[ -f "$share/bash-completion/completions/vibreport" ] && [ -f "$share/zsh/site-functions/_vibreport" ] &&
	[ -f "$share/fish/vendor_completions.d/vibreport.fish" ] && ok || bad "shell completions not installed"
for c in "$root"/cases/*.yaml; do
	[ -f "$share/doc/vibreport/examples/$(basename "$c")" ] || bad "example $(basename "$c") not installed"
done
ok
printf '  - type: paragraph\n    text: INSTALLED-TEMPLATE-MARKER\n' >>"$share/vibreport/templates/report.yaml"
cd "$tmp" || exit 1
env -u VIBREPORT_TEMPLATES "$tmp/moved/bin/vibreport" -q -f pdf -o "$tmp/out" \
	"$share/doc/vibreport/examples/quarter-car.yaml" 2>"$tmp/err" && ok || bad "installed run: $(cat "$tmp/err")"
pdftotext "$tmp/out/report.pdf" - 2>/dev/null | grep -q INSTALLED-TEMPLATE-MARKER && ok ||
	bad "the installed binary did not use the installed templates"
VIBREPORT_TEMPLATES=$root/templates "$tmp/moved/bin/vibreport" -q -f pdf -o "$tmp/out2" \
	"$share/doc/vibreport/examples/quarter-car.yaml" 2>/dev/null &&
	! pdftotext "$tmp/out2/report.pdf" - | grep -q INSTALLED-TEMPLATE-MARKER && ok ||
	bad "VIBREPORT_TEMPLATES is not obeyed"
echo "install: $pass passed, $fail failed"
[ "$fail" = 0 ]
